// The compiled (runtime) form of an animation: keys, foot intervals, stage segments and flights
// laid out on one timeline (t = 0 at the first motion point), and the evaluation stages over it.
#pragma once
#include "synthesis/program.hpp"
#include "synthesis/rig.hpp"

#include <doodle/synthesis.hpp>

#include <array>
#include <vector>

namespace doodle::synthesis {

struct Key {
  double t = 0;
  Channels channels{};  // by side (0 right, 1 left)
};

// One foot over [t0, t1]: planted at from_x, or sliding / flying from from_x to to_x. x is where
// the ankle is when the foot is flat (the ball is foot_length ahead of it).
struct FootInterval {
  double t0 = 0, t1 = 0;
  FootState state = FootState::planted;
  double from_x = 0, to_x = 0;
  double lift = 0;    // air: rise of the ball of the foot at its apex
  double t_apex = 0;  // air: when it is highest
};

struct Segment {
  double t0 = 0, t1 = 0;
  int motion = -1;
  int stage = -1;
  RootMode root = RootMode::stance;
  int flight = -1;        // index into flights for flight segments
  double travel = 1;      // +1 travelling +x, -1 travelling -x
  double turn_base = 0;   // whole-body rotation accumulated by earlier flips (degrees)
  Vec2 takeoff_dv{0, 0};  // velocity continuity modifiers (stance segments next to a flight)
  Vec2 landing_dv{0, 0};
};

struct FlightSpan {
  double t0 = 0, t1 = 0, t_apex = 0;
  double wanted_apex = 0, min_rise = 0;
  ComFlight com;
  double top = 0;  // the COM's highest point it is fitted for (hands on the ground dip below its arc)
  double turn_base = 0, turn_delta = 0;  // degrees, clockwise positive
  double blend = 0.3;                      // the program's flight.blend, a fraction of the flight
  double blend_out = 0, blend_in = 0;      // seconds over which the feet leave / reach the ground
  int motion = -1;
  // Hands planted in mid-flight (a handspring's vault): the COM flies two arcs, the drawn m's
  // humps, from take-off to the hands' support and from it to touch-down; in between the body
  // turns over its straight arms (evaluate). com is then the single arc it was first fitted to.
  bool vaults = false;
  ComFlight to_hands, from_hands;
  // The hands planted in it over [hands_t0, hands_t1]: the share of turn_delta made by then
  // (flight_turn turns steadily over the hands, and spins up to and down from them in the air).
  double hands_t0 = 0, hands_t1 = 0, share_at_hands = 0, share_off_hands = 0;
};

// Both hands on the ground over [t0, t1] (stages with "hands": "planted"), each wrist at its
// contact point; the arms reach for them from blend_from on and let go by blend_to.
struct HandContact {
  double blend_from = 0, t0 = 0, t1 = 0, blend_to = 0;
  std::array<Vec2, 2> point{};  // wrist positions on the ground, by side
  // The keyframed arms' world angles (upper and lower, right then left) at t0 and at t1: the arms
  // blend onto and off their IK solutions the way nearest to these, the same way all through.
  std::array<double, 4> arms_at_t0{}, arms_at_t1{};
  // In a vaulting flight (FlightSpan::vaults): the arms as they leave the ground at t1 and the
  // body's turn then. They let go with the body, turning with it, rather than point back at the
  // points while it springs away (evaluate).
  bool vault = false;
  std::array<double, 4> arms_leaving{};
  double turn_at_t1 = 0;
};
// Of the stage before and the stage after a hand contact: how much the hands take to reach the
// ground and to leave it.
constexpr double kHandsBlend = 0.8;
// Of the arm's length: the straightest a supporting arm gets (kept off the singular straight arm).
constexpr double kHandReach = 0.97;
// Degrees: how far from straight down the arms point, in the sense of the turn, when the hands
// reach the ground in a flight and when they leave it (flight_turn times the turn to suit). The
// body then turns about twice this over its hands, a vault, not a handstand: pivoting on them its
// COM moves at the turn rate times its distance from them (about 0.9 m), so the air's turn rate
// on the hands would throw a quickly drawn handspring's body half a metre a frame.
constexpr double kHandsArmAngle = 30;

struct FootSample {
  Vec2 ball{0, 0};
  double foot_angle = 0, toe_angle = 0;  // world, radians
  FootState state = FootState::planted;
};

// A following annotation's lag (follow.cpp): its turn about its pivot, beyond its bone, every
// 1 / kFollowRate seconds from t = 0 to the end, integrated once when the animation is built.
constexpr double kFollowRate = 240;
struct FollowTrack {
  size_t stroke = 0;         // index into Skeleton::strokes
  std::vector<float> turns;  // radians, counter-clockwise, at t = i / kFollowRate
};

}  // namespace doodle::synthesis

namespace doodle {

struct Animation::Data {
  Skeleton skeleton;
  synthesis::Rig rig;
  double duration = 0, start_time = 0;
  std::vector<double> key_times;
  std::vector<synthesis::Key> keys;
  std::array<std::vector<synthesis::FootInterval>, 2> feet;
  std::vector<synthesis::Segment> segments;
  std::vector<synthesis::FlightSpan> flights;
  std::vector<synthesis::HandContact> hands;  // in time order; their points set once the flights are fitted
  std::vector<MotionPlayback> playback;  // one per motion
  std::vector<synthesis::FollowTrack> follow;  // the lagging annotations; empty: all rigid
};

}  // namespace doodle

namespace doodle::synthesis {

using Data = Animation::Data;

size_t segment_index(const Data& data, double t);
void sample_channels(const Data& data, double t, Channels& channels);
FootSample sample_foot(const Data& data, int leg, double t, const Channels& channels);
double flight_turn(const FlightSpan& flight, double t);

// Stance root: the hip halfway between the feet (plus the hip_forward channel), at the
// hip_height channel, lowered where a foot on the ground would be out of reach.
Vec2 stance_root(const Data& data, const Segment& segment, double t, const Channels& channels,
                 const FootSample (&feet)[2], bool with_modifiers);
// Hip of a flight segment before the ground guard: COM on its parabolas minus the offset of the
// keyframed pose's COM.
Vec2 flight_root(const Data& data, const FlightSpan& flight, double t);
// The COM of a flight at t: its arc, or the arc to or from the hands of one that vaults (between
// them, the straight line from one to the other: the body's place there is set by its hands).
Vec2 flight_com(const FlightSpan& flight, double t);
// The hip's move that puts the shoulder the supporting arm's reach from its hand's point, along
// the arm as the pose holds it: the body turns over its hands as one piece.
Vec2 vault_shift(const Rig& rig, const HandContact& contact, Vec2 hip, const BoneAngles& angles);
Vec2 free_com_offset(const Data& data, double t, double turn_deg);

// Hands on the ground at t (the contact whose blend covers t, its weight 0..1: 1 in contact), or
// nullptr.
const HandContact* hand_contact(const Data& data, double t, double& weight);

// The whole evaluation: root placement, IK on contacts, feet blending in flight, ground guard.
void evaluate(const Data& data, double t, Vec2& hip, BoneAngles& angles);

// The lag of every following annotation of the skeleton over the whole animation (follow.cpp),
// from a finished animation's data: a pure function of it, the same whatever is sampled later.
std::vector<FollowTrack> simulate_follow(const Data& data);
// Pose::stroke_turns at t from the tracks (left as they are when there are none).
void sample_follow(const Data& data, double t, std::vector<double>& stroke_turns);

}  // namespace doodle::synthesis
