// Building an animation (paper 4.3): schedule the motions (replay or live timing), run each
// motion's staged program (stage timing from the sketch's ascent/descent times, keys at stage
// ends, foot intervals from the contact states), then fit the COM flights to the stance poses
// around them and set the velocity-continuity modifiers of take-off and landing stages.
#include "synthesis/stage_timing.hpp"
#include "synthesis/timeline.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace doodle {
namespace synthesis {
namespace {

using nlohmann::json;

constexpr double kShortGap = 0.3;  // gaps shorter than this get no standing key of their own
constexpr double kLongestFeetBlend = 0.4;  // of a flight: the most either feet blend may take

ProgramSpec builtin_hold() {
  ProgramSpec hold;
  hold.name = "hold";
  StageSpec stage;
  stage.name = "stand";
  stage.key = rest_channels();
  hold.stages.push_back(stage);
  return hold;
}

// A landing key (StageSpec::absorb) bends from the rest pose by between these times its
// written departure, and its hip drops no lower than kLowestAbsorbedHip (of the standing hip
// height): a 2 cm hop still shows the landing, a fall from 3 m a deep squat, not a collapse.
constexpr double kLeastAbsorb = 0.4, kMostAbsorb = 1.3;
constexpr double kLowestAbsorbedHip = 0.5;

Channels absorbed(const Channels& key, double written_for, double fall) {
  double scale = std::clamp(std::max(0.0, fall) / written_for, kLeastAbsorb, kMostAbsorb);
  Channels rest = rest_channels(), out = key;
  for (int c = 0; c < kChannelCount; ++c) out[c] = rest[c] + (key[c] - rest[c]) * scale;
  out[kHipHeight] = std::max(out[kHipHeight], std::min(key[kHipHeight], kLowestAbsorbedHip));
  return out;
}

// A role-indexed program key as a side-indexed key.
Channels to_sides(const Channels& by_role, int swing_side) {
  Channels by_side = by_role;
  for (int role = 0; role < 2; ++role) {
    int side = role == kSwing ? swing_side : 1 - swing_side;
    for (int c = 0; c < kLimbChannelCount; ++c)
      by_side[limb_channel(side, LimbChannel(c))] = by_role[limb_channel(role, LimbChannel(c))];
  }
  return by_side;
}

struct Scheduled {
  size_t motion = 0;
  double start = 0;  // animation time
};

class Builder {
 public:
  Builder(Data& data, const ProgramSpec& hold, const MotionLimits& limits) : data_(data), hold_(hold), limits_(limits) {}

  void begin(double foot_x) {
    foot_x_ = {foot_x, foot_x};
    add_key(0, to_sides(hold_.stages.back().key, 0));
  }

  void fill(double t_end) {
    if (t_end - cursor_ <= 1e-9) return;
    Segment segment;
    segment.t0 = cursor_;
    segment.t1 = t_end;
    segment.travel = travel_;
    segment.turn_base = turn_;
    data_.segments.push_back(segment);
    for (int leg = 0; leg < 2; ++leg) add_foot(leg, {cursor_, t_end, FootState::planted, foot_x_[leg], foot_x_[leg], 0, 0});
    if (t_end - cursor_ >= kShortGap) add_key(t_end, to_sides(hold_.stages.back().key, 1 - last_swing_));
    cursor_ = t_end;
  }

  void play(size_t index, const Motion& motion, const ProgramSpec& program, double start) {
    const Rig& rig = data_.rig;
    double travel = motion.end.x - motion.start.x;
    double dir = std::abs(travel) > 1e-6 ? (travel > 0 ? 1.0 : -1.0) : travel_;
    int swing = 1 - last_swing_;
    if (std::abs(foot_x_[0] - foot_x_[1]) >= 0.01) swing = (foot_x_[0] - foot_x_[1]) * dir < 0 ? 0 : 1;  // trailing foot
    const int side_of[2] = {swing, 1 - swing};

    // Stage timing: fractions of the drawn ascent, descent or whole duration, adapted to the
    // speed limits (stage_timing.hpp).
    double length = std::max(0.0, motion.t1 - motion.t0);
    double apex = length > 0 ? std::clamp(motion.t_apex, motion.t0 + 0.1 * length, motion.t1 - 0.1 * length) : motion.t0;
    double ascent = apex - motion.t0, descent = length - ascent;
    std::vector<Channels> keys;
    const double fall = motion.height;  // the apex above the ground it lands on
    const bool backward = motion.direction == Direction::backward;
    for (const StageSpec& stage : program.stages) {
      const Channels& key = backward && stage.backward_key ? *stage.backward_key : stage.key;
      keys.push_back(to_sides(stage.absorb > 0 ? absorbed(key, stage.absorb, fall) : key, swing));
    }
    const StagePlan plan = plan_stages(rig, program, keys, data_.keys.back().channels, start, ascent, descent, dir, limits_);
    const std::vector<double>& ends = plan.ends;
    data_.playback[index].compressed = plan.compressed;
    data_.playback[index].dropped_keys = plan.dropped;
    const double apex_time = start + ascent;

    // Where each foot ends up.
    std::array<double, 2> final_x{};
    for (int role = 0; role < 2; ++role) {
      double x = foot_x_[side_of[role]];
      switch (program.feet[role].to) {
        case FootTarget::end: x = motion.end.x; break;
        case FootTarget::start: x = motion.start.x; break;
        case FootTarget::stay: case FootTarget::other: break;
        case FootTarget::translate: x += travel; break;
      }
      final_x[role] = x;
    }
    for (int role = 0; role < 2; ++role)
      if (program.feet[role].to == FootTarget::other) final_x[role] = final_x[1 - role];

    // Foot intervals: consecutive stages with the same contact state make one interval.
    for (int role = 0; role < 2; ++role) {
      const int leg = side_of[role];
      const FootSpec& spec = program.feet[role];
      double lift = spec.lift_from_motion ? std::clamp(motion.height, 0.0, 0.8 * rig.leg_length)
                                          : spec.lift_fraction * rig.leg_length;
      double x = foot_x_[leg];
      size_t first = 0;
      for (size_t s = 0; s < program.stages.size(); ++s) {
        bool last = s + 1 == program.stages.size() || program.stages[s + 1].contact[role] != program.stages[s].contact[role];
        if (!last) continue;
        FootInterval f;
        f.t0 = first == 0 ? start : ends[first - 1];
        f.t1 = ends[s];
        f.state = program.stages[s].contact[role];
        f.from_x = x;
        f.to_x = f.state == FootState::planted ? x : final_x[role];
        f.lift = lift;
        if (spec.to == FootTarget::other) f.lift *= std::clamp(std::abs(f.to_x - f.from_x) / (0.25 * rig.leg_length), 0.0, 1.0);
        f.t_apex = apex_time > f.t0 && apex_time < f.t1 ? apex_time : 0.5 * (f.t0 + f.t1);
        add_foot(leg, f);
        x = f.to_x;
        first = s + 1;
      }
      foot_x_[leg] = x;
    }

    // Segments, flights and keys.
    int turns = program.turns_from_motion ? std::max(1, motion.rotations) : program.turns;
    for (size_t s = 0; s < program.stages.size(); ++s) {
      const StageSpec& stage = program.stages[s];
      Segment segment;
      segment.t0 = s == 0 ? start : ends[s - 1];
      segment.t1 = ends[s];
      segment.motion = int(index);
      segment.stage = int(s);
      segment.root = stage.root;
      segment.travel = dir;
      segment.turn_base = turn_;
      if (stage.root == RootMode::flight) {
        bool opens = s == 0 || program.stages[s - 1].root != RootMode::flight;
        if (opens) {
          FlightSpan flight;
          flight.t0 = segment.t0;
          size_t e = s;
          while (e + 1 < program.stages.size() && program.stages[e + 1].root == RootMode::flight) ++e;
          flight.t1 = ends[e];
          double span = flight.t1 - flight.t0;
          flight.t_apex = std::clamp(apex_time, flight.t0 + 0.1 * span, flight.t1 - 0.1 * span);
          flight.wanted_apex = motion.height;
          flight.min_rise = program.min_apex_rise * rig.leg_length;
          flight.turn_base = turn_;
          flight.turn_delta = program.turn_sign * 360.0 * turns;
          flight.blend = program.flight_blend;
          flight.motion = int(index);
          data_.flights.push_back(flight);
          turn_ += flight.turn_delta;
        }
        segment.flight = int(data_.flights.size()) - 1;
        segment.turn_base = data_.flights.back().turn_base;
      }
      data_.segments.push_back(segment);
      if (plan.kept[s]) add_key(ends[s], plan.keys[s]);
    }
    // Hand contacts: consecutive stages with the hands planted make one (never the first or the
    // last stage: parse_program), blended into over the stage before and out of over the one after.
    const size_t count = program.stages.size();
    for (size_t s = 1; s + 1 < count; ++s) {
      if (!program.stages[s].hands_planted || program.stages[s - 1].hands_planted) continue;
      size_t e = s;
      while (program.stages[e + 1].hands_planted) ++e;
      HandContact contact;
      contact.t0 = ends[s - 1];
      contact.t1 = ends[e];
      contact.blend_from = contact.t0 - kHandsBlend * (ends[s - 1] - (s >= 2 ? ends[s - 2] : start));
      contact.blend_to = contact.t1 + kHandsBlend * (ends[e + 1] - ends[e]);
      data_.hands.push_back(contact);
    }
    last_swing_ = swing;
    travel_ = dir;
    cursor_ = start + length;
  }

  double cursor() const { return cursor_; }

 private:
  void add_key(double t, const Channels& channels) {
    data_.key_times.push_back(t);
    data_.keys.push_back({t, channels});
  }
  void add_foot(int leg, const FootInterval& f) { data_.feet[size_t(leg)].push_back(f); }

  Data& data_;
  const ProgramSpec& hold_;
  const MotionLimits& limits_;
  std::array<double, 2> foot_x_{0, 0};
  int last_swing_ = 1;  // the first step swings the right (sketched) leg
  double travel_ = 1;
  double turn_ = 0;
  double cursor_ = 0;
};


Vec2 raw_stance_root(const Data& data, const Segment& segment, double t) {
  Channels ch;
  sample_channels(data, t, ch);
  FootSample feet[2] = {sample_foot(data, 0, t, ch), sample_foot(data, 1, t, ch)};
  return stance_root(data, segment, t, ch, feet, false);
}

// The COM's highest point a flight is fitted for, and what its motion's playback says of it.
void set_flight_fit(Data& data, FlightSpan& flight, const BallisticFit& fit) {
  flight.top = fit.apex_height;
  if (flight.motion < 0) return;
  MotionPlayback& playback = data.playback[size_t(flight.motion)];
  playback.implied_gravity = fit.implied_gravity;
  playback.gravity = fit.gravity;
  playback.apex_height = fit.apex_height;
}

// The flight a hand contact lies wholly inside, or nullptr.
FlightSpan* flight_around(Data& data, const HandContact& contact) {
  for (FlightSpan& flight : data.flights)
    if (contact.t0 > flight.t0 && contact.t1 < flight.t1) return &flight;
  return nullptr;
}

// Records each hand contact's keyframed arms at its start and end, and fixes the points of those
// not in a vaulting flight on the ground below the wrists of the pose at its start, as it would
// be without the contact (needs the flights fitted: the pose in flight depends on them).
void fix_hand_points(Data& data) {
  const Rig& rig = data.rig;
  std::vector<HandContact> contacts = std::move(data.hands);
  data.hands.clear();
  if (rig.arms[0].upper < 0 || rig.arms[1].upper < 0) return;  // no arms: no hands to plant
  for (HandContact& contact : contacts) {
    Vec2 hip;
    BoneAngles angles;
    auto arms = [&](std::array<double, 4>& out) {
      for (int side = 0; side < 2; ++side) {
        out[size_t(2 * side)] = angles[size_t(rig.arms[size_t(side)].upper)];
        out[size_t(2 * side + 1)] = angles[size_t(rig.arms[size_t(side)].lower)];
      }
    };
    evaluate(data, contact.t1, hip, angles);
    arms(contact.arms_at_t1);
    evaluate(data, contact.t0, hip, angles);
    arms(contact.arms_at_t0);
    const FlightSpan* flight = flight_around(data, contact);
    if (flight && flight->vaults) continue;
    std::array<Vec2, kMaxBones> starts, ends;
    forward_kinematics(rig, hip, angles, starts, ends);
    for (int side = 0; side < 2; ++side) contact.point[size_t(side)] = {ends[size_t(rig.arms[size_t(side)].lower)].x, 0};
  }
  data.hands = std::move(contacts);
}

// Of a unit vector: how far down an arm must point at the start and the end of a vault for the
// body to turn over it (sin 30 degrees below the horizontal); an arm reaching out sideways would
// put the body on the ground, and such a contact dips from the one arc instead.
constexpr double kVaultArmDrop = 0.5;

// The right shoulder and the unit direction from it to the wrist in a pose, or false where that
// arm does not point down at the ground (both hands go down at one point: the 2D rig).
bool arm_down(const Rig& rig, Vec2 hip, const BoneAngles& angles, Vec2& shoulder, Vec2& along) {
  std::array<Vec2, kMaxBones> starts, ends;
  forward_kinematics(rig, hip, angles, starts, ends);
  const ArmBones& arm = rig.arms[0];
  shoulder = starts[size_t(arm.upper)];
  const Vec2 d = ends[size_t(arm.lower)] - shoulder;
  const double length = glm::length(d);
  along = length > 1e-9 ? d / length : Vec2{0, -1};
  return along.y <= -kVaultArmDrop;
}

// Splits a flight at a hand contact inside it (data.hands empty meanwhile) into two arcs meeting
// at the hands' support, the drawn m's humps: the first from take-off to where the body, posed as
// at the contact's start, has its COM at the arc's x then and its arms at their supporting reach
// from the ground (the hands' points), the second from where it is, posed as at the contact's
// end and turned over those points, to touch-down. Each hump reaches the flight's height as far
// as the gravity range allows; the higher one's figures are the motion's playback. False, and
// the flight left as it was, where the arms do not point down at both ends of the contact.
bool split_at_hands(Data& data, FlightSpan& flight, HandContact& contact, const MotionLimits& limits) {
  const Rig& rig = data.rig;
  const double reach = kHandReach * (rig.length[size_t(rig.arms[0].upper)] + rig.length[size_t(rig.arms[0].lower)]);
  Vec2 hip;
  BoneAngles angles;
  Vec2 shoulder, along;
  evaluate(data, contact.t0, hip, angles);
  if (!arm_down(rig, hip, angles, shoulder, along)) return false;
  const Vec2 com = hip + com_offset(rig, angles);
  const Vec2 shift{flight.com.position(contact.t0).x - com.x, -(shoulder.y + reach * along.y)};
  HandContact placed = contact;
  placed.point[0] = placed.point[1] = {shoulder.x + shift.x + reach * along.x, 0};
  const Vec2 support_in = com + shift;
  evaluate(data, contact.t1, hip, angles);
  if (!arm_down(rig, hip, angles, shoulder, along)) return false;
  const Vec2 support_out = hip + com_offset(rig, angles) + vault_shift(rig, placed, hip, angles);
  const ComFlight& whole = flight.com;
  const double apex = std::max(flight.wanted_apex, std::max(whole.start.y, whole.end.y) + flight.min_rise);
  auto hump = [&](Vec2 from, double t0, Vec2 to, double t1, BallisticFit& fit) {
    fit = fit_ballistic(from.y, to.y, apex, t1 - t0, limits.gravity_min, limits.gravity_max);
    return fit_com_flight(from, t0, fit.apex_height, t0 + fit.t_apex, to, t1);
  };
  BallisticFit first, second;
  flight.to_hands = hump(whole.start, flight.t0, support_in, contact.t0, first);
  flight.from_hands = hump(support_out, contact.t1, whole.end, flight.t1, second);
  flight.vaults = true;
  contact.vault = true;
  contact.point = placed.point;
  set_flight_fit(data, flight, first.apex_height >= second.apex_height ? first : second);
  return true;
}

// Hands planted in mid-flight: the flight is split at them (split_at_hands). Where it cannot be,
// the hands pull the body down from its one arc (the dip of the drawn m): such a flight's arc is
// raised until the COM's highest point, on the humps either side, is the height it was fitted
// for. Each pass closes most of what is left (the dip deepens as the arc rises); the COM is
// sampled finely enough to find the humps' tops within a millimetre or so.
constexpr int kHandDipPasses = 8;
constexpr int kHandDipSamples = 96;
void place_hands(Data& data, const MotionLimits& limits) {
  const Rig& rig = data.rig;
  std::vector<HandContact> contacts = std::move(data.hands);
  data.hands.clear();
  if (rig.arms[0].upper < 0 || rig.arms[1].upper < 0) return;  // no arms: no hands to plant
  for (HandContact& contact : contacts)
    if (FlightSpan* flight = flight_around(data, contact); flight && !flight->vaults)
      split_at_hands(data, *flight, contact, limits);
  data.hands = std::move(contacts);
  fix_hand_points(data);
  for (HandContact& contact : data.hands) {
    if (!contact.vault) continue;
    Vec2 hip;
    BoneAngles angles;
    evaluate(data, contact.t1, hip, angles);
    for (int side = 0; side < 2; ++side) {
      contact.arms_leaving[size_t(2 * side)] = angles[size_t(rig.arms[size_t(side)].upper)];
      contact.arms_leaving[size_t(2 * side + 1)] = angles[size_t(rig.arms[size_t(side)].lower)];
    }
    contact.turn_at_t1 = flight_turn(*flight_around(data, contact), contact.t1);
  }
  for (int pass = 0; pass < kHandDipPasses && !data.hands.empty(); ++pass) {
    bool refitted = false;
    for (FlightSpan& flight : data.flights) {
      bool dips = false;
      for (const HandContact& contact : data.hands) dips |= contact.t0 < flight.t1 && contact.t1 > flight.t0;
      if (!dips || flight.vaults) continue;
      double top = -1e9;
      for (int i = 0; i <= kHandDipSamples; ++i) {
        Vec2 hip;
        BoneAngles angles;
        evaluate(data, flight.t0 + (flight.t1 - flight.t0) * i / kHandDipSamples, hip, angles);
        top = std::max(top, (hip + com_offset(data.rig, angles)).y);
      }
      const ComFlight& com = flight.com;
      flight.com = fit_com_flight(com.start, com.t0, com.apex_height + (flight.top - top), com.t_apex, com.end, com.t1);
      refitted = true;
    }
    if (!refitted) break;
    fix_hand_points(data);
  }
}

// The world angle (radians) from the right shoulder to the wrist of the keyframed pose at t,
// the body not turned.
double arm_heading(const Data& data, double t) {
  const Rig& rig = data.rig;
  Channels ch;
  sample_channels(data, t, ch);
  BoneAngles angles;
  keyframe_angles(rig, ch, ch[kPitch], angles);
  std::array<Vec2, kMaxBones> starts, ends;
  forward_kinematics(rig, {0, 0}, angles, starts, ends);
  const Vec2 arm = ends[size_t(rig.arms[0].lower)] - starts[size_t(rig.arms[0].upper)];
  return std::atan2(arm.y, arm.x);
}

// Of a flight's turn: the least made before the hands reach the ground and the most by the time
// they leave it, whatever the arms' keys (a turn that a program's keys would put mostly on the
// hands pivots the body too fast over them).
constexpr double kLeastShareAtHands = 0.25, kMostShareOffHands = 0.75;

// Times a flight's turn to a hand contact inside it: the body turned so that its arms point
// kHandsArmAngle from straight down, ahead in the sense of the turn as the hands reach the
// ground and behind as they leave it.
void time_turn_to_hands(const Data& data, FlightSpan& flight, const HandContact& contact) {
  if (std::abs(flight.turn_delta) < 1e-9) return;
  const double sense = flight.turn_delta > 0 ? 1 : -1;  // clockwise: the world angle falls
  auto share_at = [&](double t, double arm_deg) {
    // Turned by turn (clockwise degrees) the arm points at heading - turn: solve for the turn
    // nearest half the flight's, as a share of the flight's turn.
    const double wanted = -90 + sense * arm_deg;
    const double turn = arm_heading(data, t) / kDeg - wanted;
    const double half = 0.5 * flight.turn_delta;
    return (half + std::remainder(turn - half, 360.0)) / flight.turn_delta;
  };
  flight.hands_t0 = contact.t0;
  flight.hands_t1 = contact.t1;
  flight.share_at_hands = std::clamp(share_at(contact.t0, kHandsArmAngle), kLeastShareAtHands, 0.5);
  flight.share_off_hands = std::clamp(share_at(contact.t1, -kHandsArmAngle), 0.5, kMostShareOffHands);
}

// Seconds the feet need at the limb speed limit to go between their ground spots at ground_t and
// the free (keyframed) legs at free_t, both relative to the hip.
double feet_blend_time(const Data& data, const FlightSpan& flight, double ground_t, double free_t,
                       const MotionLimits& limits) {
  const Rig& rig = data.rig;
  Channels ground, free;
  sample_channels(data, ground_t, ground);
  sample_channels(data, free_t, free);
  BoneAngles angles;
  keyframe_angles(rig, free, free[kPitch] + flight_turn(flight, free_t), angles);
  const Vec2 hip = flight_root(data, flight, ground_t);
  double longest = 0;
  for (int leg = 0; leg < 2; ++leg) {
    const LegBones& bones = rig.legs[size_t(leg)];
    FootSample foot = sample_foot(data, leg, ground_t, ground);
    Vec2 path_ball = foot.ball - hip, path_ankle = path_ball - direction(foot.foot_angle) * bones.foot_length;
    Vec2 free_ankle = free_ankle_offset(rig, leg, angles);
    Vec2 free_ball = free_ankle + direction(angles[size_t(bones.foot)]) * bones.foot_length;
    longest = std::max({longest, glm::length(free_ankle - path_ankle), glm::length(free_ball - path_ball)});
  }
  return kPeakToMean * longest / limits.limb_speed;
}

// Fits each flight to the stance poses it leaves and lands in, then sets the take-off and landing
// modifiers that make the hip's velocity continuous across both ends.
void fit_flights(Data& data, const MotionLimits& limits) {
  if (data.rig.arms[0].upper >= 0 && data.rig.arms[1].upper >= 0)
    for (const HandContact& contact : data.hands)
      if (FlightSpan* flight = flight_around(data, contact)) time_turn_to_hands(data, *flight, contact);
  for (size_t f = 0; f < data.flights.size(); ++f) {
    FlightSpan& flight = data.flights[f];
    size_t before = segment_index(data, flight.t0 - 1e-9), after = segment_index(data, flight.t1 + 1e-9);
    const Segment& takeoff = data.segments[before];
    const Segment& landing = data.segments[after];
    Vec2 start = raw_stance_root(data, takeoff, flight.t0) + free_com_offset(data, flight.t0, flight.turn_base);
    Vec2 end = raw_stance_root(data, landing, flight.t1) +
               free_com_offset(data, flight.t1, flight.turn_base + flight.turn_delta);
    // One gravity for the whole flight (a ballistic arc through take-off, apex and touch-down):
    // the drawing's when it lies within the vocabulary's range, else the nearer bound, the apex
    // height following from it.
    double apex = std::max(flight.wanted_apex, std::max(start.y, end.y) + flight.min_rise);
    const BallisticFit fit = fit_ballistic(start.y, end.y, apex, flight.t1 - flight.t0, limits.gravity_min, limits.gravity_max);
    flight.t_apex = flight.t0 + fit.t_apex;
    flight.com = fit_com_flight(start, flight.t0, fit.apex_height, flight.t_apex, end, flight.t1);
    set_flight_fit(data, flight, fit);
    // The feet leave and reach the ground over the program's share of the flight, longer where
    // that is too short for them at the speed limit, but never so long that the legs do not reach
    // their keyframed pose in mid-flight.
    const double length = flight.t1 - flight.t0, nominal = flight.blend * length, longest = kLongestFeetBlend * length;
    flight.blend_out = std::clamp(feet_blend_time(data, flight, flight.t0, flight.t0 + nominal, limits), nominal, std::max(nominal, longest));
    flight.blend_in = std::clamp(feet_blend_time(data, flight, flight.t1, flight.t1 - nominal, limits), nominal, std::max(nominal, longest));
    if (flight.hands_t1 > flight.hands_t0) {  // the feet are free while the hands are planted
      flight.blend_out = std::min(flight.blend_out, flight.hands_t0 - flight.t0);
      flight.blend_in = std::min(flight.blend_in, flight.t1 - flight.hands_t1);
    }
  }
  place_hands(data, limits);
  for (const FlightSpan& flight : data.flights) {
    size_t before = segment_index(data, flight.t0 - 1e-9), after = segment_index(data, flight.t1 + 1e-9);
    Segment& takeoff = data.segments[before];
    Segment& landing = data.segments[after];
    double h = std::min(1e-4, 0.25 * (flight.t1 - flight.t0));
    if (takeoff.root == RootMode::stance && takeoff.t1 - takeoff.t0 > 4 * h) {
      Vec2 v_stance = (raw_stance_root(data, takeoff, flight.t0) - raw_stance_root(data, takeoff, flight.t0 - h)) / h;
      Vec2 v_flight = (flight_root(data, flight, flight.t0 + h) - flight_root(data, flight, flight.t0)) / h;
      takeoff.takeoff_dv = v_flight - v_stance;
    }
    if (landing.root == RootMode::stance && landing.t1 - landing.t0 > 4 * h) {
      Vec2 v_flight = (flight_root(data, flight, flight.t1) - flight_root(data, flight, flight.t1 - h)) / h;
      Vec2 v_stance = (raw_stance_root(data, landing, flight.t1 + h) - raw_stance_root(data, landing, flight.t1)) / h;
      landing.landing_dv = v_flight - v_stance;
    }
  }
}

}  // namespace
}  // namespace synthesis

Result<Animation> synthesize(const Skeleton& skeleton, std::span<const Motion> motions, const nlohmann::json& programs,
                             const SynthesisOptions& options) {
  using namespace synthesis;
  double first = std::isnan(options.start_time) ? (motions.empty() ? 0.0 : motions.front().t0) : options.start_time;
  double last = std::max(options.end_time, motions.empty() ? first : motions.back().t1);
  if (last - first > kMaxAnimationSeconds) {
    std::ostringstream message;
    message << "the doodle spans " << last - first << " s (from t = " << first << " to " << last
            << "), more than the " << kMaxAnimationSeconds << " s doodle animates: is a point far later than the rest?";
    return make_error("motion", message.str());
  }
  auto rig = build_rig(skeleton);
  if (!rig) return rig.error();
  if (!programs.is_object()) return make_error("programs", "not an object");

  std::map<std::string, ProgramSpec> specs;
  auto program_of = [&](const std::string& name) -> Result<const ProgramSpec*> {
    if (auto it = specs.find(name); it != specs.end()) return &it->second;
    auto parsed = parse_program(programs[name], name, "programs." + name);
    if (!parsed) return parsed.error();
    return &(specs[name] = std::move(parsed.value()));
  };
  ProgramSpec hold = builtin_hold();
  if (programs.contains("hold")) {
    auto parsed = program_of("hold");
    if (!parsed) return parsed.error();
    hold = **parsed;
  }

  // Schedule: replay starts each motion at its drawn time, live at its commit time when later.
  const double start_time = std::isfinite(options.start_time) ? options.start_time : motions.empty() ? 0 : motions[0].t0;
  std::vector<Scheduled> schedule;
  std::vector<const ProgramSpec*> chosen;
  double previous_end = 0;
  for (size_t i = 0; i < motions.size(); ++i) {
    const Motion& m = motions[i];
    std::string where = "motions[" + std::to_string(i) + "]";
    for (double v : {m.t0, m.t1, m.t_apex, m.start.x, m.end.x, m.height})
      if (!std::isfinite(v)) return make_error(where, "a time, position or height is not finite");
    if (m.t1 < m.t0) return make_error(where, "ends before it starts");
    std::string name = m.program.empty() ? m.type : m.program;
    if (!programs.contains(name))
      return make_error(where, "no program \"" + name + "\" for motion " + m.type + " in the vocabulary's programs");
    auto program = program_of(name);
    if (!program) return program.error();
    chosen.push_back(*program);
    double start = m.t0 - start_time;
    if (options.timing == Timing::live && i < options.commit_times.size() && std::isfinite(options.commit_times[i]))
      start = std::max(start, options.commit_times[i] - start_time);
    start = std::max(start, previous_end);
    schedule.push_back({i, start});
    previous_end = start + (m.t1 - m.t0);
  }
  double duration = previous_end;
  if (options.end_time >= 0 && std::isfinite(options.end_time)) duration = std::max(duration, options.end_time - start_time);

  auto data = std::make_shared<Animation::Data>();
  data->skeleton = skeleton;
  data->rig = *rig;
  data->start_time = start_time;
  data->duration = duration;
  data->playback.resize(motions.size());
  Builder builder(*data, hold, options.limits);
  builder.begin(motions.empty() ? 0.0 : motions[0].start.x);
  for (size_t k = 0; k < schedule.size(); ++k) {
    builder.fill(schedule[k].start);
    builder.play(schedule[k].motion, motions[schedule[k].motion], *chosen[k], schedule[k].start);
  }
  builder.fill(duration);
  if (data->segments.empty()) {  // nothing at all to play: one standing instant
    data->segments.push_back({});
    for (int leg = 0; leg < 2; ++leg) data->feet[size_t(leg)].push_back({});
  }
  fit_flights(*data, options.limits);
  data->follow = synthesis::simulate_follow(*data);
  Animation animation;
  animation.data = std::move(data);
  return animation;
}

}  // namespace doodle
