// Evaluation of a compiled animation at time t (paper 4.3): interpolate the keys, place the root
// (stance: between the feet; flight: COM on its parabolas), apply the stage modifiers, IK the legs
// on ground contact, blend the feet in and out of flight, IK the arms on planted hands, keep the
// body above the ground.
#include "synthesis/timeline.hpp"

#include <algorithm>
#include <cmath>

namespace doodle::synthesis {
namespace {

double smoothstep(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3 - 2 * u);
}

double wrap_angle(double a) { return std::remainder(a, 2 * kPi); }

// The share of a steady spin's turn made by u (0..1 of the flight), its rate rising linearly from
// 0 over [0, a] and falling to 0 over [1 - b, 1]: the whole, at u = 1, is 1 - (a + b) / 2.
double eased_turn(double u, double a, double b) {
  return u < a       ? 0.5 * u * u / a
         : u > 1 - b ? 1 - 0.5 * (a + b) - 0.5 * (1 - u) * (1 - u) / b
                     : 0.5 * a + (u - a);
}

// Of a spin over [0, span] whose rate rises linearly from 0 over [0, a] and then holds: the
// share made by u.
double ramped_share(double u, double a, double span) {
  if (span <= 1e-12) return 1;
  a = std::min(a, span);
  auto made = [a](double v) { return v < a ? 0.5 * v * v / a : v - 0.5 * a; };
  return made(std::clamp(u, 0.0, span)) / made(span);
}

// Smooth minimum (never above either): keeps the knees off the singular straight-leg point,
// where IK would whip them round.
double smooth_min(double a, double b, double width) {
  return std::min(a, b) - width * std::log1p(std::exp(-std::abs(a - b) / width));
}

constexpr double kStanceReach = 0.99;   // of the leg length: the straightest a supporting leg gets
constexpr double kFlightReach = 0.97;   // of the leg length: feet reaching for the ground in flight
constexpr double kReachSoftness = 0.01; // metres

// Pulls a flight foot target that the leg cannot comfortably reach back towards the hip.
Vec2 soft_reach(Vec2 hip, Vec2 target, double leg) {
  Vec2 d = target - hip;
  double distance = std::hypot(d.x, d.y), limit = kFlightReach * leg, knee = 0.9 * leg;
  if (distance <= knee) return target;
  double soft = knee + (limit - knee) * std::tanh((distance - knee) / (limit - knee));
  return hip + d * (soft / distance);
}

// Places one leg's bones so the ball of its foot is at `ball` with the given foot and toe angles.
// soft in [0, 1]: how much of the comfortable-reach limit applies (0 at the ground contacts).
void solve_leg(const Rig& rig, int leg, Vec2 hip, Vec2 ball, double foot_angle, double toe_angle, BoneAngles& angles,
               double soft = 0) {
  const LegBones& bones = rig.legs[size_t(leg)];
  Vec2 ankle = ball - direction(foot_angle) * bones.foot_length;
  if (soft > 0) ankle += (soft_reach(hip, ankle, bones.upper + bones.lower) - ankle) * soft;
  auto ik = solve_two_link_ik(hip, ankle, bones.upper, bones.lower, rig.knee_side);
  angles[size_t(bones.thigh)] = ik.upper_angle;
  angles[size_t(bones.shin)] = ik.lower_angle;
  angles[size_t(bones.foot)] = foot_angle;
  if (bones.toe >= 0) angles[size_t(bones.toe)] = toe_angle;
}

Vec2 modifier_offset(const Segment& segment, double t) {
  double length = segment.t1 - segment.t0;
  if (length <= 1e-9) return {0, 0};
  double tau = std::clamp(t - segment.t0, 0.0, length), u = tau / length;
  // Take-off: zero offset and slope at the stage start, zero offset and slope dv at its end.
  Vec2 offset = segment.takeoff_dv * (length * u * u * (u - 1));
  // Landing: zero offset and slope dv at the stage start, zero offset and slope at its end.
  offset += segment.landing_dv * (tau * (1 - u) * (1 - u));
  return offset;
}

// The elbow bends the way a positive `elbow` channel turns the forearm (counter-clockwise from
// the upper arm: keyframe_angles), whichever way the body is turned.
constexpr int kElbowSide = -1;

// Hands on their contact points (weight 0..1: 1 on the ground). In flight the body is first moved
// (by the weight of the way) so that the shoulders are the supporting arms' reach from the points:
// it turns over straight arms, the wrists stay exactly on their points. On the ground the feet
// carry it.
Vec2 shift_to_hands(const Rig& rig, const HandContact& contact, double weight, Vec2 hip, const BoneAngles& angles) {
  std::array<Vec2, kMaxBones> starts, ends;
  forward_kinematics(rig, hip, angles, starts, ends);
  Vec2 shift{0, 0};
  for (int side = 0; side < 2; ++side) {
    const ArmBones& arm = rig.arms[size_t(side)];
    const double reach = kHandReach * (rig.length[size_t(arm.upper)] + rig.length[size_t(arm.lower)]);
    const Vec2 from_point = starts[size_t(arm.upper)] + shift - contact.point[size_t(side)];
    const double distance = glm::length(from_point);
    if (distance > 1e-9) shift -= from_point * (1 - reach / distance);
  }
  return shift * weight;
}

// The arms solved by IK onto the points, blended with their keyframed (free) angles by the weight,
// in bone angles (the wrist never passes through the shoulder). The IK angles are counted from
// the keyframed arms at the contact's start (reaching for the ground) or end (leaving it), so that
// they never jump a turn while they count.
void solve_arms(const Rig& rig, const HandContact& contact, double t, double weight, Vec2 hip,
                const std::array<double, 4>& free, BoneAngles& angles) {
  std::array<Vec2, kMaxBones> starts, ends;
  forward_kinematics(rig, hip, angles, starts, ends);
  const std::array<double, 4>& reference = t <= 0.5 * (contact.t0 + contact.t1) ? contact.arms_at_t0 : contact.arms_at_t1;
  for (int side = 0; side < 2; ++side) {
    const ArmBones& arm = rig.arms[size_t(side)];
    auto ik = solve_two_link_ik(starts[size_t(arm.upper)], contact.point[size_t(side)], rig.length[size_t(arm.upper)],
                                rig.length[size_t(arm.lower)], kElbowSide);
    const size_t u = size_t(2 * side), l = u + 1;
    const double upper = reference[u] + wrap_angle(ik.upper_angle - reference[u]);
    const double lower = reference[l] + wrap_angle(ik.lower_angle - reference[l]);
    angles[size_t(arm.upper)] = free[u] + (upper - free[u]) * weight;
    angles[size_t(arm.lower)] = free[l] + (lower - free[l]) * weight;
  }
}

// The arms letting go of the ground at the end of a vault: as they left it, turned on with the
// body since (turned, radians clockwise), blended into the keyframed (free) arms by the weight.
void let_go(const Rig& rig, const HandContact& contact, double turned, double weight, const std::array<double, 4>& free,
            BoneAngles& angles) {
  for (int side = 0; side < 2; ++side) {
    const ArmBones& arm = rig.arms[size_t(side)];
    const size_t u = size_t(2 * side), l = u + 1;
    angles[size_t(arm.upper)] = free[u] + wrap_angle(contact.arms_leaving[u] - turned - free[u]) * weight;
    angles[size_t(arm.lower)] = free[l] + wrap_angle(contact.arms_leaving[l] - turned - free[l]) * weight;
  }
}

// A point on the straight line from a to b, u in [0, 1].
Vec2 lerp(Vec2 a, Vec2 b, double u) { return a + (b - a) * std::clamp(u, 0.0, 1.0); }

std::array<double, 4> arm_angles(const Rig& rig, const BoneAngles& angles) {
  return {angles[size_t(rig.arms[0].upper)], angles[size_t(rig.arms[0].lower)], angles[size_t(rig.arms[1].upper)],
          angles[size_t(rig.arms[1].lower)]};
}

}  // namespace

Vec2 vault_shift(const Rig& rig, const HandContact& contact, Vec2 hip, const BoneAngles& angles) {
  std::array<Vec2, kMaxBones> starts, ends;
  forward_kinematics(rig, hip, angles, starts, ends);
  const ArmBones& arm = rig.arms[0];
  const Vec2 shoulder = starts[size_t(arm.upper)], along = ends[size_t(arm.lower)] - shoulder;
  const double length = glm::length(along);
  if (length <= 1e-9) return {0, 0};
  const double reach = kHandReach * (rig.length[size_t(arm.upper)] + rig.length[size_t(arm.lower)]);
  return contact.point[0] - along * (reach / length) - shoulder;
}

Vec2 flight_com(const FlightSpan& flight, double t) {
  if (!flight.vaults) return flight.com.position(t);
  if (t <= flight.to_hands.t1) return flight.to_hands.position(t);
  if (t >= flight.from_hands.t0) return flight.from_hands.position(t);
  const double span = flight.from_hands.t0 - flight.to_hands.t1;
  return lerp(flight.to_hands.end, flight.from_hands.start, span > 1e-9 ? (t - flight.to_hands.t1) / span : 1.0);
}

const HandContact* hand_contact(const Data& data, double t, double& weight) {
  weight = 0;
  for (const HandContact& contact : data.hands) {
    if (t < contact.blend_from || t > contact.blend_to) continue;
    weight = t < contact.t0   ? smoothstep((t - contact.blend_from) / std::max(contact.t0 - contact.blend_from, 1e-9))
             : t > contact.t1 ? smoothstep((contact.blend_to - t) / std::max(contact.blend_to - contact.t1, 1e-9))
                              : 1.0;
    return &contact;
  }
  return nullptr;
}

size_t segment_index(const Data& data, double t) {
  const auto& segments = data.segments;
  auto it = std::upper_bound(segments.begin(), segments.end(), t, [](double v, const Segment& s) { return v < s.t0; });
  size_t index = it == segments.begin() ? 0 : size_t(it - segments.begin()) - 1;
  return std::min(index, segments.size() - 1);
}

void sample_channels(const Data& data, double t, Channels& out) {
  const auto& times = data.key_times;
  const auto& keys = data.keys;
  const size_t n = keys.size();
  if (n == 1 || t <= times[0]) return void(out = keys[0].channels);
  if (t >= times[n - 1]) return void(out = keys[n - 1].channels);
  size_t i = size_t(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
  double h = times[i + 1] - times[i];
  if (h <= 1e-12) return void(out = keys[i + 1].channels);
  // Catmull-Rom with non-uniform knots (the same as synthesis::catmull_rom, all channels at once).
  double s = (t - times[i]) / h, s2 = s * s, s3 = s2 * s;
  double h00 = 2 * s3 - 3 * s2 + 1, h10 = (s3 - 2 * s2 + s) * h, h01 = -2 * s3 + 3 * s2, h11 = (s3 - s2) * h;
  double span0 = i > 0 ? times[i + 1] - times[i - 1] : 0, span1 = i + 2 < n ? times[i + 2] - times[i] : 0;
  const Channels& p1 = keys[i].channels;
  const Channels& p2 = keys[i + 1].channels;
  for (int c = 0; c < kChannelCount; ++c) {
    double m1 = span0 > 1e-12 ? (p2[c] - keys[i - 1].channels[c]) / span0 : 0;
    double m2 = span1 > 1e-12 ? (keys[i + 2].channels[c] - p1[c]) / span1 : 0;
    out[c] = h00 * p1[c] + h10 * m1 + h01 * p2[c] + h11 * m2;
  }
}

FootSample sample_foot(const Data& data, int leg, double t, const Channels& ch) {
  const auto& intervals = data.feet[size_t(leg)];
  auto it = std::upper_bound(intervals.begin(), intervals.end(), t, [](double v, const FootInterval& f) { return v < f.t0; });
  const FootInterval& f = it == intervals.begin() ? intervals.front() : *(it - 1);
  const Rig& rig = data.rig;
  const LegBones& bones = rig.legs[size_t(leg)];
  FootSample sample;
  sample.state = f.state;
  double heel = ch[limb_channel(leg, kHeel)];
  if (f.state != FootState::air) heel = std::max(heel, 0.0);  // on the ground the foot pivots on its ball
  sample.foot_angle = -heel * kDeg;
  sample.toe_angle = std::max(sample.foot_angle + ch[limb_channel(leg, kToe)] * kDeg, 0.0);
  double length = f.t1 - f.t0;
  double u = f.state == FootState::planted || length <= 1e-9 ? (f.state == FootState::planted ? 0.0 : 1.0)
                                                               : smoothstep((t - f.t0) / length);
  double x = f.from_x + (f.to_x - f.from_x) * u;
  sample.ball = {x + bones.foot_length, rig.sole};
  if (f.state == FootState::air && length > 1e-9) {
    double bump = t <= f.t_apex ? smoothstep((t - f.t0) / std::max(f.t_apex - f.t0, 1e-9))
                                : smoothstep((f.t1 - t) / std::max(f.t1 - f.t_apex, 1e-9));
    sample.ball.y += f.lift * bump;
    // Toes up put the ankle below the ball: keep the heel off the ground.
    sample.ball.y = std::max(sample.ball.y, rig.sole + bones.foot_length * std::sin(sample.foot_angle));
  }
  return sample;
}

double flight_turn(const FlightSpan& flight, double t) {
  // A steady spin (angular momentum is conserved in flight) between the feet leaving and
  // reaching the ground, eased in and out over those blends: at full spin, feet reaching for a
  // fixed landing spot would whip round (measured, a double flip drawn at normal speed: an ankle
  // 0.49 m a frame with the spin steady to touch-down, 0.33 m eased).
  double length = flight.t1 - flight.t0;
  if (length <= 1e-9) return flight.turn_base + flight.turn_delta;
  double a = std::clamp(flight.blend_out / length, 1e-6, 0.5), b = std::clamp(flight.blend_in / length, 1e-6, 0.5);
  double u = std::clamp((t - flight.t0) / length, 0.0, 1.0);
  if (flight.hands_t1 > flight.hands_t0) {
    // Steadily over the hands, [h0, h1]; before and after, it spins up from take-off to the
    // hands and down from them to touch-down.
    const double h0 = std::clamp((flight.hands_t0 - flight.t0) / length, 0.0, 1.0);
    const double h1 = std::clamp((flight.hands_t1 - flight.t0) / length, h0, 1.0);
    const double before = flight.share_at_hands, after = flight.share_off_hands;
    const double share = u <= h0   ? before * ramped_share(u, a, h0)
                         : u >= h1 ? 1 - (1 - after) * ramped_share(1 - u, b, 1 - h1)
                                   : before + (after - before) * (u - h0) / std::max(h1 - h0, 1e-12);
    return flight.turn_base + flight.turn_delta * share;
  }
  return flight.turn_base + flight.turn_delta * eased_turn(u, a, b) / eased_turn(1, a, b);
}

Vec2 stance_root(const Data& data, const Segment& segment, double t, const Channels& ch, const FootSample (&feet)[2],
                 bool with_modifiers) {
  const Rig& rig = data.rig;
  double mid = 0;
  for (int leg = 0; leg < 2; ++leg) mid += 0.5 * (feet[leg].ball.x - rig.legs[size_t(leg)].foot_length);
  Vec2 hip{mid + segment.travel * ch[kHipForward] * rig.leg_length, ch[kHipHeight] * rig.hip_height};
  if (with_modifiers) hip += modifier_offset(segment, t);
  for (int leg = 0; leg < 2; ++leg) {
    const LegBones& bones = rig.legs[size_t(leg)];
    Vec2 ankle = feet[leg].ball - direction(feet[leg].foot_angle) * bones.foot_length;
    double reach = kStanceReach * (bones.upper + bones.lower), dx = hip.x - ankle.x;
    hip.y = smooth_min(hip.y, std::abs(dx) < reach ? ankle.y + std::sqrt(reach * reach - dx * dx) : ankle.y, kReachSoftness);
  }
  return hip;
}

Vec2 free_com_offset(const Data& data, double t, double turn_deg) {
  Channels ch;
  sample_channels(data, t, ch);
  BoneAngles angles;
  keyframe_angles(data.rig, ch, ch[kPitch] + turn_deg, angles);
  return com_offset(data.rig, angles);
}

Vec2 flight_root(const Data& data, const FlightSpan& flight, double t) {
  return flight_com(flight, t) - free_com_offset(data, t, flight_turn(flight, t));
}

void evaluate(const Data& data, double t, Vec2& hip, BoneAngles& angles) {
  const Rig& rig = data.rig;
  t = std::clamp(t, 0.0, data.duration);
  const Segment& segment = data.segments[segment_index(data, t)];
  Channels ch;
  sample_channels(data, t, ch);
  const FlightSpan* flight = segment.flight >= 0 ? &data.flights[size_t(segment.flight)] : nullptr;
  double turn = flight ? flight_turn(*flight, t) : segment.turn_base;
  keyframe_angles(rig, ch, ch[kPitch] + turn, angles);
  FootSample feet[2] = {sample_foot(data, 0, t, ch), sample_foot(data, 1, t, ch)};
  double hands_weight = 0;
  const HandContact* hands = rig.arms[0].upper >= 0 && rig.arms[1].upper >= 0 ? hand_contact(data, t, hands_weight) : nullptr;
  if (!flight) {
    hip = stance_root(data, segment, t, ch, feet, true);
    for (int leg = 0; leg < 2; ++leg) solve_leg(rig, leg, hip, feet[leg].ball, feet[leg].foot_angle, feet[leg].toe_angle, angles);
    if (hands && hands_weight > 0) solve_arms(rig, *hands, t, hands_weight, hip, arm_angles(rig, angles), angles);
    return;
  }
  hip = flight_com(*flight, t) - com_offset(rig, angles);
  // Feet leave their take-off spots and reach their landing spots: blend the keyframed (free) feet
  // with their ground paths near both ends of the flight.
  double free = smoothstep((t - flight->t0) / std::max(flight->blend_out, 1e-9)) *
                smoothstep((flight->t1 - t) / std::max(flight->blend_in, 1e-9));
  if (free < 1) {
    // Angles of the free legs turn with the body in a flip: blend them unwrapped, counting the
    // turn made since take-off (first half) or still to make before touch-down (second half), so
    // the blend never jumps a whole turn.
    const double turned = (turn - flight->turn_base) * kDeg;  // clockwise
    const double shift = t < 0.5 * (flight->t0 + flight->t1) ? -turned : flight->turn_delta * kDeg - turned;
    auto blend_angle = [&](double path, double free_angle) {
      return path + (wrap_angle(free_angle + turned - path) + shift) * free;
    };
    for (int leg = 0; leg < 2; ++leg) {
      const LegBones& bones = rig.legs[size_t(leg)];
      double free_foot = angles[size_t(bones.foot)];
      double free_toe = bones.toe >= 0 ? angles[size_t(bones.toe)] : free_foot;
      double foot = blend_angle(feet[leg].foot_angle, free_foot);
      double toe = blend_angle(feet[leg].toe_angle, free_toe);
      // Blend the ankle around the hip (distance and direction), so that it never passes through
      // the hip when the body is turned over.
      Vec2 free_ankle = free_ankle_offset(rig, leg, angles);
      Vec2 path_ankle = feet[leg].ball - direction(feet[leg].foot_angle) * bones.foot_length - hip;
      double heading = blend_angle(std::atan2(path_ankle.y, path_ankle.x), std::atan2(free_ankle.y, free_ankle.x));
      double distance = glm::length(path_ankle) + (glm::length(free_ankle) - glm::length(path_ankle)) * free;
      Vec2 ball = hip + direction(heading) * distance + direction(foot) * bones.foot_length;
      solve_leg(rig, leg, hip, ball, foot, toe, angles, smoothstep(4 * free) * smoothstep(4 * (1 - free)));
    }
  }
  std::array<double, 4> free_arms{};
  const bool letting_go = hands && hands->vault && t > hands->t1;
  if (hands && hands_weight > 0) {
    free_arms = arm_angles(rig, angles);
    // A vaulting flight's arcs lead to and from the support on their own; on the hands the body
    // turns over them. Otherwise the body dips from its one arc to its hands.
    if (!flight->vaults) hip += shift_to_hands(rig, *hands, hands_weight, hip, angles);
    else if (hands_weight >= 1) hip += vault_shift(rig, *hands, hip, angles);
    if (letting_go) let_go(rig, *hands, (turn - hands->turn_at_t1) * kDeg, hands_weight, free_arms, angles);
    else solve_arms(rig, *hands, t, hands_weight, hip, free_arms, angles);
  }
  // Ground guard: whatever reaches below the ground lifts the body (short legs, long torsos),
  // except on the hands of a vault, which hold it (a head longer than the arms touches the ground).
  const bool on_hands = hands && flight->vaults && hands_weight >= 1;
  double clearance = on_hands ? 0 : lowest_clearance(rig, hip, angles);
  if (clearance < 0) hip.y -= clearance;
  // Lifted off the ground by the feet still leaving it, the arms reach down the rest of the way.
  if (hands && hands_weight > 0 && clearance < 0 && !letting_go)
    solve_arms(rig, *hands, t, hands_weight, hip, free_arms, angles);
}

}  // namespace doodle::synthesis
