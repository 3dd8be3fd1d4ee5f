// Secondary motion: annotations that follow their link with a lag (docs/synthesis.md, "Annotations
// that follow"). Each is a damped angular spring about its pivot, integrated at a fixed step from
// t = 0 over the finished animation, so that a pose at any time or frame rate is the same.
#include "synthesis/timeline.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace doodle::synthesis {
namespace {

// The farthest a following annotation swings from its rigid pose, radians: beyond it the swing
// stops, as a scarf held by its knot would, rather than whirl round its link.
constexpr double kMostFollowTurn = 1.5;

double wrapped(double angle) { return std::remainder(angle, 2 * std::numbers::pi); }

// Where a bone starts for a pose, from its parents (the skeleton lists parents first).
Vec2 bone_start(const Skeleton& skeleton, Vec2 hip, const BoneAngles& angles, int bone) {
  const int parent = skeleton.bones[size_t(bone)].parent;
  if (parent < 0) return hip;
  const Bone& up = skeleton.bones[size_t(parent)];
  const double reach = skeleton.bones[size_t(bone)].attach_fraction * up.length;
  const double angle = angles[size_t(parent)];
  return bone_start(skeleton, hip, angles, parent) + reach * Vec2{std::cos(angle), std::sin(angle)};
}

// One following annotation while it is integrated: its spring, its shape about the pivot, and its
// bone's angle and pivot position at the last three steps (for the accelerations it feels).
struct Follower {
  const BoundStroke* stroke = nullptr;
  Vec2 centroid{0, 0};  // of its points about the pivot, in the bone's frame
  double gyration = 0;  // mean squared distance of its points from the pivot (m^2)
  double angle[3] = {0, 0, 0};
  Vec2 pivot[3] = {};
  double turn = 0, spin = 0;  // its lag (rad) and the lag's rate (rad/s)
};

}  // namespace

std::vector<FollowTrack> simulate_follow(const Data& data) {
  const Skeleton& skeleton = data.skeleton;
  std::vector<FollowTrack> tracks;
  std::vector<Follower> followers;
  for (size_t i = 0; i < skeleton.strokes.size(); ++i) {
    const BoundStroke& stroke = skeleton.strokes[i];
    if (!stroke.follows || stroke.bone < 0 || size_t(stroke.bone) >= data.rig.bone_count) continue;
    Follower follower;
    follower.stroke = &stroke;
    for (Vec2 p : stroke.local_points) {
      follower.centroid += p - stroke.pivot;
      follower.gyration += glm::dot(p - stroke.pivot, p - stroke.pivot);
    }
    const double count = double(std::max<size_t>(1, stroke.local_points.size()));
    follower.centroid /= count;
    follower.gyration /= count;
    followers.push_back(follower);
    tracks.push_back({i, {}});
  }
  if (tracks.empty()) return tracks;

  const double step = 1 / kFollowRate;
  const size_t steps = size_t(std::ceil(data.duration * kFollowRate)) + 1;
  for (FollowTrack& track : tracks) track.turns.resize(steps);
  Vec2 hip{0, 0};
  BoneAngles angles{};
  // The rigid pose at step i goes into slot 2, the two before it move down: step i is integrated
  // with steps i - 1, i and i + 1 in the slots (central differences).
  auto take_pose = [&](size_t i) {
    evaluate(data, std::min(double(i) * step, data.duration), hip, angles);
    for (Follower& f : followers) {
      const int bone = f.stroke->bone;
      std::copy(f.angle + 1, f.angle + 3, f.angle);
      std::copy(f.pivot + 1, f.pivot + 3, f.pivot);
      const double angle = angles[size_t(bone)];
      const double c = std::cos(angle), s = std::sin(angle);
      const Vec2 pivot = f.stroke->pivot;
      f.angle[2] = i == 0 ? angle : f.angle[1] + wrapped(angle - f.angle[1]);  // unwrapped, for differences
      f.pivot[2] = bone_start(skeleton, hip, angles, bone) + Vec2{c * pivot.x - s * pivot.y, s * pivot.x + c * pivot.y};
      if (i == 0) {  // at rest before the start: no acceleration into the first step
        std::fill(f.angle, f.angle + 2, f.angle[2]);
        std::fill(f.pivot, f.pivot + 2, f.pivot[2]);
      }
    }
  };
  take_pose(0);
  take_pose(1);
  for (size_t i = 0; i < steps; ++i) {
    for (size_t k = 0; k < followers.size(); ++k) {
      Follower& f = followers[k];
      tracks[k].turns[i] = float(f.turn);
      // The link's angular acceleration and the pivot's linear acceleration at step i, the
      // latter as the torque of the inertial force on the stroke's mass about the pivot.
      const double spin_up = (f.angle[2] - 2 * f.angle[1] + f.angle[0]) / (step * step);
      const Vec2 push = (f.pivot[2] - 2.0 * f.pivot[1] + f.pivot[0]) / (step * step);
      const double world = f.angle[1] + f.turn, c = std::cos(world), s = std::sin(world);
      const Vec2 arm{c * f.centroid.x - s * f.centroid.y, s * f.centroid.x + c * f.centroid.y};
      const double swing = f.gyration > 1e-12 ? (arm.x * push.y - arm.y * push.x) / f.gyration : 0.0;
      const BoundStroke& spring = *f.stroke;
      f.spin += step * (-spring.stiffness * f.turn - spring.damping * f.spin - spin_up - swing);
      f.turn += step * f.spin;
      if (std::abs(f.turn) > kMostFollowTurn) {
        f.turn = std::copysign(kMostFollowTurn, f.turn);
        f.spin = 0;
      }
    }
    take_pose(i + 2);
  }
  return tracks;
}

void sample_follow(const Data& data, double t, std::vector<double>& stroke_turns) {
  if (data.follow.empty()) {
    stroke_turns.clear();
    return;
  }
  stroke_turns.assign(data.skeleton.strokes.size(), 0.0);
  // A time that is not a number samples the start, as no size_t can come of it.
  const double at = (t >= 0 ? std::min(t, data.duration) : 0.0) * kFollowRate;
  for (const FollowTrack& track : data.follow) {
    const size_t last = track.turns.size() - 1;
    const size_t i = std::min(size_t(at), last);
    const double u = std::min(at - double(i), 1.0);
    const double a = track.turns[i], b = track.turns[std::min(i + 1, last)];
    stroke_turns[track.stroke] = a + (b - a) * u;
  }
}

}  // namespace doodle::synthesis
