// The pure tools of synthesis: two-link analytic IK, Catmull-Rom keyframe interpolation, the
// centre-of-mass flight parabolas and the centre of mass of a pose.
#include <doodle/synthesis.hpp>

#include "synthesis/rig.hpp"

#include <algorithm>
#include <cmath>

namespace doodle {
namespace synthesis {

TwoLinkSolution solve_two_link_ik(Vec2 root, Vec2 target, double upper_length, double lower_length, int bend_side) {
  TwoLinkSolution solution;
  Vec2 to_target = target - root;
  double distance = std::hypot(to_target.x, to_target.y);
  double shortest = std::abs(upper_length - lower_length), longest = upper_length + lower_length;
  solution.reached = distance >= shortest - 1e-9 && distance <= longest + 1e-9;
  double reach = std::clamp(distance, shortest, longest);
  double heading = distance > 1e-12 ? std::atan2(to_target.y, to_target.x) : -kPi / 2;
  double bend = 0;
  if (upper_length > 0 && reach > 1e-12) {
    double cosine = (upper_length * upper_length + reach * reach - lower_length * lower_length) / (2 * upper_length * reach);
    bend = std::acos(std::clamp(cosine, -1.0, 1.0));
  }
  solution.upper_angle = heading + (bend_side >= 0 ? bend : -bend);
  solution.middle = root + direction(solution.upper_angle) * upper_length;
  solution.end = root + direction(heading) * reach;
  Vec2 lower = solution.end - solution.middle;
  solution.lower_angle = std::atan2(lower.y, lower.x);
  if (lower_length <= 0) solution.lower_angle = solution.upper_angle;
  return solution;
}

double catmull_rom(std::span<const double> times, std::span<const double> values, double t) {
  const size_t n = std::min(times.size(), values.size());
  if (n == 0) return 0;
  if (n == 1 || t <= times[0]) return values[0];
  if (t >= times[n - 1]) return values[n - 1];
  size_t i = size_t(std::upper_bound(times.begin(), times.begin() + long(n), t) - times.begin()) - 1;
  double h = times[i + 1] - times[i];
  if (h <= 1e-12) return values[i + 1];
  auto slope = [&](size_t k) {
    if (k == 0 || k + 1 >= n) return 0.0;
    double span = times[k + 1] - times[k - 1];
    return span > 1e-12 ? (values[k + 1] - values[k - 1]) / span : 0.0;
  };
  double s = (t - times[i]) / h, s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * values[i] + (s3 - 2 * s2 + s) * h * slope(i) + (-2 * s3 + 3 * s2) * values[i + 1] +
         (s3 - s2) * h * slope(i + 1);
}

Vec2 ComFlight::position(double t) const {
  double u = t1 > t0 ? std::clamp((t - t0) / (t1 - t0), 0.0, 1.0) : 1.0;
  double x = start.x + (end.x - start.x) * u;
  double y;
  if (t < t_apex) {
    double rise = t_apex > t0 ? std::clamp((t_apex - t) / (t_apex - t0), 0.0, 1.0) : 0.0;
    y = apex_height - (apex_height - start.y) * rise * rise;
  } else {
    double fall = t1 > t_apex ? std::clamp((t - t_apex) / (t1 - t_apex), 0.0, 1.0) : 0.0;
    y = apex_height - (apex_height - end.y) * fall * fall;
  }
  return {x, y};
}

Vec2 ComFlight::velocity(double t) const {
  double vx = t1 > t0 ? (end.x - start.x) / (t1 - t0) : 0.0;
  double vy = 0;
  if (t < t_apex && t_apex > t0) vy = 2 * (apex_height - start.y) * (t_apex - t) / ((t_apex - t0) * (t_apex - t0));
  else if (t >= t_apex && t1 > t_apex) vy = -2 * (apex_height - end.y) * (t - t_apex) / ((t1 - t_apex) * (t1 - t_apex));
  return {vx, vy};
}

ComFlight fit_com_flight(Vec2 start, double t0, double apex_height, double t_apex, Vec2 end, double t1) {
  ComFlight flight;
  flight.t0 = t0;
  flight.t1 = std::max(t0, t1);
  flight.t_apex = std::clamp(t_apex, flight.t0, flight.t1);
  flight.start = start;
  flight.end = end;
  flight.apex_height = std::max({apex_height, start.y, end.y});
  return flight;
}

BallisticFit fit_ballistic(double y0, double y1, double apex_height, double flight_time, double gravity_min,
                           double gravity_max) {
  BallisticFit fit;
  const double low = std::max(y0, y1);
  const double time = std::max(flight_time, 1e-9);
  // Time to fall from the apex to a height under gravity g is sqrt(2 dh / g): the two halves sum
  // to the flight time, so sqrt(g) = (sqrt(2 (H - y0)) + sqrt(2 (H - y1))) / T.
  auto root_g = [&](double apex) { return (std::sqrt(2 * (apex - y0)) + std::sqrt(2 * (apex - y1))) / time; };
  fit.apex_height = std::max(apex_height, low);
  fit.implied_gravity = root_g(fit.apex_height) * root_g(fit.apex_height);
  fit.gravity = std::clamp(fit.implied_gravity, gravity_min, std::max(gravity_min, gravity_max));
  if (fit.gravity != fit.implied_gravity) {
    // The apex that gravity reaches in the flight time: root_g grows with the apex, so bisect.
    double below = low, above = low + 0.5 * fit.gravity * time * time + 1;
    for (int i = 0; i < 100; ++i) {
      double mid = 0.5 * (below + above);
      (root_g(mid) * root_g(mid) < fit.gravity ? below : above) = mid;
    }
    fit.apex_height = 0.5 * (below + above);
  }
  fit.t_apex = fit.gravity > 0 ? std::clamp(std::sqrt(2 * (fit.apex_height - y0) / fit.gravity), 0.0, time) : 0.5 * time;
  return fit;
}

}  // namespace synthesis

Vec2 synthesis::center_of_mass(const Rig& rig, const Pose& pose) {
  BoneAngles angles{};
  for (size_t i = 0; i < rig.bone_count && i < pose.world_angles.size(); ++i) angles[i] = pose.world_angles[i];
  return pose.hip + com_offset(rig, angles);
}

Vec2 center_of_mass(const Skeleton& skeleton, const Pose& pose) {
  auto rig = synthesis::build_rig(skeleton);
  if (!rig) return pose.hip;
  return synthesis::center_of_mass(*rig, pose);
}

}  // namespace doodle
