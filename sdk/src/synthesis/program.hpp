// Staged keyframe programs (paper 4.3) as loaded from vocabularies/<name>/programs/*.json: the
// editable form, validated with located messages. docs/synthesis.md describes the schema.
#pragma once
#include <doodle/diagnostics.hpp>
#include <doodle/synthesis.hpp>

#include <array>
#include <optional>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace doodle::synthesis {

// Keyframe channels. Body channels first, then per limb (leg + same-side arm) channels. In program
// data limb channels are named by role ("swing_knee", "stance_heel"); at run time by side.
enum BodyChannel : int { kPitch, kWaist, kUpperBack, kNeck, kHipHeight, kHipForward, kBodyChannelCount };
enum LimbChannel : int { kHip, kKnee, kAnkle, kToe, kHeel, kShoulder, kElbow, kLimbChannelCount };
constexpr int kChannelCount = kBodyChannelCount + 2 * kLimbChannelCount;
constexpr int limb_channel(int limb, LimbChannel channel) { return kBodyChannelCount + limb * kLimbChannelCount + channel; }
using Channels = std::array<double, kChannelCount>;

const char* body_channel_name(int channel);  // "pitch", "waist", ...
const char* limb_channel_name(int channel);  // "hip", "knee", ...

// Roles of the two legs in a program: the swing leg is the trailing one (it moves), the stance
// leg the other. Limb channels of a program key are indexed by role (0 swing, 1 stance).
enum Role : int { kSwing = 0, kStance = 1 };

enum class TimeBasis { motion, ascent, descent };  // which sketch time a stage's fraction is of
enum class RootMode { stance, flight };
enum class FootTarget { end, start, stay, translate, other };

struct FootSpec {
  FootTarget to = FootTarget::end;
  bool lift_from_motion = false;  // lift = Motion::height (steps) instead of lift_fraction
  double lift_fraction = 0.12;    // swing height of the ball of the foot, x leg length
};

struct StageSpec {
  std::string name;
  TimeBasis basis = TimeBasis::motion;
  double fraction = 1;
  RootMode root = RootMode::stance;
  std::array<FootState, 2> contact{FootState::planted, FootState::planted};  // by role
  Channels key{};  // by role: values in data units (degrees, fractions)
  // When the drawn time is too short for the program at the vocabulary's speed limits: stages
  // with the highest `shrink` give their spare time first (0: never; flights default to 0, their
  // time is the flight's), and an `optional` key may be dropped, the move going straight on to
  // the next key of the same time group.
  double shrink = 1;
  bool optional = false;
  // > 0: a landing that absorbs the fall. The key is written for a fall of `absorb` metres; its
  // departure from the rest pose scales with the drawn fall (a hop barely bends, a big leap
  // drops the hip and bends the knees deep), and the next key recovers from it.
  double absorb = 0;
  // Both hands planted on the ground (the handspring): the contact point is fixed where the
  // hands are when the first such stage starts, the arms are solved by IK to it, and the body is
  // brought within their reach; the neighbouring stages blend into and out of it.
  bool hands_planted = false;
  // The key of the motion's backward variant (the program's "backward", by stage name), where
  // it leans the other way; else the backward variant plays `key` too.
  std::optional<Channels> backward_key;
};

struct ProgramSpec {
  std::string name;
  std::vector<StageSpec> stages;
  std::array<FootSpec, 2> feet;  // by role
  double min_apex_rise = 0.15;   // x leg length: lowest COM rise over take-off/landing in flight
  bool turns_from_motion = false;
  int turns = 0;                 // whole-body rotations over the flight (when not from the motion)
  double turn_sign = 1;          // +1 front (clockwise when facing +x), -1 back
  double flight_blend = 0.3;     // fraction of a flight over which the feet leave / reach the ground
};

// The standing pose every key starts from (a program's "base" overrides it).
Channels rest_channels();

// Parses one program; `where` prefixes messages ("programs.walk").
Result<ProgramSpec> parse_program(const nlohmann::json& data, const std::string& name, const std::string& where);

}  // namespace doodle::synthesis
