// Loading and validation of staged keyframe programs: every problem is reported with its JSON
// place; a program that loads is guaranteed to be playable (timing sums, stance at both ends).
#include "synthesis/program.hpp"

#include <doodle/json_text.hpp>
#include <doodle/number_range.hpp>
#include <doodle/printable_text.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

namespace doodle::synthesis {
namespace {

using nlohmann::json;

constexpr const char* kBodyNames[kBodyChannelCount] = {"pitch", "waist", "upper_back", "neck", "hip_height", "hip_forward"};
constexpr const char* kLimbNames[kLimbChannelCount] = {"hip", "knee", "ankle", "toe", "heel", "shoulder", "elbow"};
constexpr const char* kRoleNames[2] = {"swing", "stance"};

// The ranges of a program's numbers (docs/contract.md, "Ranges"). Angles stay within a turn either
// way (whole turns in flight come from "rotation"); the stance root stays where legs can carry it;
// a stage lasts at least a thousandth of its time, so no stage divides by nearly nothing.
constexpr NumberRange kAngleRange{-360, 360, "degrees"};
constexpr NumberRange kHipHeightRange{0.1, 2, "of the standing hip height"};
constexpr NumberRange kHipForwardRange{-2, 2, "leg lengths"};
constexpr NumberRange kStageDurationRange{0.001, 1, "of the time named by \"of\""};
constexpr NumberRange kLiftRange{0, 1, "leg lengths"};
constexpr NumberRange kMinApexRiseRange{0, 10, "leg lengths"};
constexpr NumberRange kFlightBlendRange{0, 0.5, "of the flight", true};
constexpr NumberRange kTurnsRange{0, 8, "whole turns"};
constexpr NumberRange kShrinkRange{0, 10, "(priority: highest gives its time first)"};
constexpr NumberRange kAbsorbRange{0, 10, "(metres: the fall its key is written for; 0: the key as written)"};

const NumberRange& channel_range(const std::string& name) {
  if (name == "hip_height") return kHipHeightRange;
  if (name == "hip_forward") return kHipForwardRange;
  return kAngleRange;
}

// Sets channel `name` in `key` (role-indexed); unprefixed limb names set both roles.
bool set_channel(Channels& key, const std::string& name, double value) {
  for (int c = 0; c < kBodyChannelCount; ++c)
    if (name == kBodyNames[c]) return key[c] = value, true;
  for (int c = 0; c < kLimbChannelCount; ++c) {
    if (name == kLimbNames[c]) {
      key[limb_channel(kSwing, LimbChannel(c))] = value;
      key[limb_channel(kStance, LimbChannel(c))] = value;
      return true;
    }
    for (int role = 0; role < 2; ++role)
      if (name == std::string(kRoleNames[role]) + "_" + kLimbNames[c]) return key[limb_channel(role, LimbChannel(c))] = value, true;
  }
  return false;
}

// Applies a key object in two passes so that "stance_knee" wins over "knee" whatever the order.
std::optional<Diagnostic> apply_key(Channels& key, const json& data, const std::string& where) {
  if (!data.is_object()) return make_error(where, "not an object of channel values");
  for (int pass = 0; pass < 2; ++pass) {
    for (const auto& [name, value] : data.items()) {
      bool prefixed = name.rfind("swing_", 0) == 0 || name.rfind("stance_", 0) == 0;
      if (prefixed != (pass == 1)) continue;
      if (!set_channel(key, name, 0)) return make_error(where + "." + name, "unknown channel (see docs/synthesis.md)");
      auto v = read_number(value, channel_range(name), where + "." + name);
      if (!v) return v.error();
      set_channel(key, name, *v);
    }
  }
  return std::nullopt;
}

std::optional<FootState> parse_foot_state(const json& value) {
  if (!value.is_string()) return std::nullopt;
  auto s = value.get<std::string>();
  if (s == "planted") return FootState::planted;
  if (s == "slide") return FootState::slide;
  if (s == "air") return FootState::air;
  return std::nullopt;
}

std::optional<FootTarget> parse_target(const std::string& s) {
  if (s == "end") return FootTarget::end;
  if (s == "start") return FootTarget::start;
  if (s == "stay") return FootTarget::stay;
  if (s == "translate") return FootTarget::translate;
  if (s == "other") return FootTarget::other;
  return std::nullopt;
}

std::optional<Diagnostic> parse_feet(ProgramSpec& program, const json& feet, const std::string& where) {
  if (!feet.is_object()) return make_error(where, "not an object");
  for (int role = 0; role < 2; ++role) {
    if (!feet.contains(kRoleNames[role])) continue;
    const json& spec = feet[kRoleNames[role]];
    std::string at = where + "." + kRoleNames[role];
    if (!spec.is_object()) return make_error(at, "not an object");
    FootSpec& foot = program.feet[role];
    if (spec.contains("to")) {
      auto target = spec["to"].is_string() ? parse_target(spec["to"].get<std::string>()) : std::nullopt;
      if (!target) return make_error(at + ".to", "expected \"end\", \"start\", \"stay\", \"translate\" or \"other\"");
      foot.to = *target;
    }
    if (spec.contains("lift")) {
      const json& lift = spec["lift"];
      if (lift.is_string() && lift.get<std::string>() == "motion") foot.lift_from_motion = true;
      else if (auto fraction = read_number(lift, kLiftRange, at + ".lift")) foot.lift_fraction = *fraction;
      else return make_error(at + ".lift", "expected \"motion\" or a number in " + kLiftRange.text() + " (" +
                                               dump_json(lift) + ")");
    }
  }
  return std::nullopt;
}

std::optional<Diagnostic> parse_stage(StageSpec& stage, const json& data, const Channels& base, const std::string& where) {
  if (!data.is_object()) return make_error(where, "not an object");
  stage.name = data.value("name", std::string());
  if (!data.contains("duration")) return make_error(where, "missing duration");
  auto duration = read_number(data["duration"], kStageDurationRange, where + ".duration");
  if (!duration) return duration.error();
  stage.fraction = *duration;
  std::string of = data.contains("of") && data["of"].is_string() ? data["of"].get<std::string>() : "motion";
  if (data.contains("of") && !data["of"].is_string()) return make_error(where + ".of", "not a string");
  if (of == "motion") stage.basis = TimeBasis::motion;
  else if (of == "ascent") stage.basis = TimeBasis::ascent;
  else if (of == "descent") stage.basis = TimeBasis::descent;
  else return make_error(where + ".of", "expected \"motion\", \"ascent\" or \"descent\"");
  std::string root = data.contains("root") && data["root"].is_string() ? data["root"].get<std::string>() : "stance";
  if (data.contains("root") && !data["root"].is_string()) return make_error(where + ".root", "not a string");
  if (root == "stance") stage.root = RootMode::stance;
  else if (root == "flight") stage.root = RootMode::flight;
  else return make_error(where + ".root", "expected \"stance\" or \"flight\"");
  if (data.contains("contact")) {
    const json& contact = data["contact"];
    if (contact.is_string()) {
      auto state = parse_foot_state(contact);
      if (!state) return make_error(where + ".contact", "expected \"planted\", \"slide\" or \"air\"");
      stage.contact = {*state, *state};
    } else if (contact.is_object()) {
      for (int role = 0; role < 2; ++role) {
        if (!contact.contains(kRoleNames[role])) continue;
        auto state = parse_foot_state(contact[kRoleNames[role]]);
        if (!state) return make_error(where + ".contact." + kRoleNames[role], "expected \"planted\", \"slide\" or \"air\"");
        stage.contact[role] = *state;
      }
    } else {
      return make_error(where + ".contact", "expected a state or {\"swing\": state, \"stance\": state}");
    }
  }
  stage.shrink = stage.root == RootMode::flight ? 0 : 1;
  if (data.contains("shrink")) {
    auto shrink = read_number(data["shrink"], kShrinkRange, where + ".shrink");
    if (!shrink) return shrink.error();
    stage.shrink = *shrink;
  }
  if (data.contains("absorb")) {
    auto absorb = read_number(data["absorb"], kAbsorbRange, where + ".absorb");
    if (!absorb) return absorb.error();
    if (stage.root == RootMode::flight && *absorb > 0) return make_error(where + ".absorb", "a flight stage absorbs no landing");
    stage.absorb = *absorb;
  }
  if (data.contains("optional")) {
    if (!data["optional"].is_boolean()) return make_error(where + ".optional", "expected true or false");
    stage.optional = data["optional"].get<bool>();
  }
  if (data.contains("hands")) {
    const json& hands = data["hands"];
    if (!hands.is_string() || (hands.get<std::string>() != "planted" && hands.get<std::string>() != "air"))
      return make_error(where + ".hands", "expected \"planted\" or \"air\"");
    stage.hands_planted = hands.get<std::string>() == "planted";
  }
  if (stage.root == RootMode::flight && (stage.contact[0] != FootState::air || stage.contact[1] != FootState::air))
    return make_error(where + ".contact", "a flight stage needs both feet in the air");
  stage.key = base;
  if (data.contains("key"))
    if (auto error = apply_key(stage.key, data["key"], where + ".key")) return error;
  return std::nullopt;
}

}  // namespace

const char* body_channel_name(int channel) { return channel >= 0 && channel < kBodyChannelCount ? kBodyNames[channel] : "?"; }
const char* limb_channel_name(int channel) { return channel >= 0 && channel < kLimbChannelCount ? kLimbNames[channel] : "?"; }

Channels rest_channels() {
  Channels rest{};
  rest[kHipHeight] = 0.98;
  for (int limb = 0; limb < 2; ++limb) {
    rest[limb_channel(limb, kKnee)] = 4;
    rest[limb_channel(limb, kElbow)] = 12;
  }
  return rest;
}

Result<ProgramSpec> parse_program(const json& data, const std::string& name, const std::string& where) {
  ProgramSpec program;
  program.name = name;
  if (!data.is_object()) return make_error(where, "not an object");
  Channels base = rest_channels();
  if (data.contains("base"))
    if (auto error = apply_key(base, data["base"], where + ".base")) return *error;
  if (data.contains("feet"))
    if (auto error = parse_feet(program, data["feet"], where + ".feet")) return *error;
  if (data.contains("flight")) {
    const json& flight = data["flight"];
    if (!flight.is_object()) return make_error(where + ".flight", "not an object");
    if (flight.contains("min_apex_rise")) {
      auto rise = read_number(flight["min_apex_rise"], kMinApexRiseRange, where + ".flight.min_apex_rise");
      if (!rise) return rise.error();
      program.min_apex_rise = *rise;
    }
    if (flight.contains("blend")) {
      auto blend = read_number(flight["blend"], kFlightBlendRange, where + ".flight.blend");
      if (!blend) return blend.error();
      program.flight_blend = *blend;
    }
  }
  if (data.contains("rotation")) {
    const json& rotation = data["rotation"];
    if (!rotation.is_object()) return make_error(where + ".rotation", "not an object");
    const json turns = rotation.value("turns", json("motion"));
    if (turns.is_string() && turns.get<std::string>() == "motion") program.turns_from_motion = true;
    else if (auto count = read_number(turns, kTurnsRange, where + ".rotation.turns"); count && turns.is_number_integer())
      program.turns = int(*count);
    else return make_error(where + ".rotation.turns", "expected \"motion\" or a whole number in " + kTurnsRange.text() +
                                                          " (" + dump_json(turns) + ")");
    std::string direction = rotation.value("direction", std::string("front"));
    if (direction == "front") program.turn_sign = 1;
    else if (direction == "back") program.turn_sign = -1;
    else return make_error(where + ".rotation.direction", "expected \"front\" or \"back\"");
  }
  if (!data.contains("stages")) return make_error(where, "missing stages");
  const json& stages = data["stages"];
  if (!stages.is_array() || stages.empty()) return make_error(where + ".stages", "expected a non-empty array");
  double sums[3] = {0, 0, 0};
  bool seen_descent = false;
  for (size_t i = 0; i < stages.size(); ++i) {
    std::string at = where + ".stages[" + std::to_string(i) + "]";
    StageSpec stage;
    if (auto error = parse_stage(stage, stages[i], base, at)) return *error;
    if (stage.basis == TimeBasis::descent) seen_descent = true;
    if (stage.basis == TimeBasis::ascent && seen_descent) return make_error(at + ".of", "an ascent stage after a descent stage");
    sums[int(stage.basis)] += stage.fraction;
    program.stages.push_back(std::move(stage));
  }
  // "backward": {stage name: key}: what the backward variant changes of those stages' keys.
  if (data.contains("backward")) {
    const json& backward = data["backward"];
    if (!backward.is_object()) return make_error(where + ".backward", "expected {\"stage name\": key, ...}");
    for (const auto& [stage_name, key] : backward.items()) {
      auto stage = std::find_if(program.stages.begin(), program.stages.end(),
                                [&](const StageSpec& s) { return s.name == stage_name; });
      std::string at = where + ".backward." + printable_line(stage_name);
      if (stage == program.stages.end()) return make_error(at, "no stage of that name");
      Channels leaned = stage->key;
      if (auto error = apply_key(leaned, key, at)) return *error;
      stage->backward_key = leaned;
    }
  }
  bool split = sums[1] > 0 || sums[2] > 0;
  if (split && sums[0] > 0) return make_error(where + ".stages", "mixes \"motion\" stages with \"ascent\"/\"descent\" ones");
  auto near_one = [](double s) { return std::abs(s - 1) < 1e-3; };
  if (!split && !near_one(sums[0])) return make_error(where + ".stages", "durations sum to " + std::to_string(sums[0]) + ", not 1");
  if (split && !(near_one(sums[1]) && near_one(sums[2])))
    return make_error(where + ".stages", "ascent durations sum to " + std::to_string(sums[1]) + " and descent ones to " +
                                             std::to_string(sums[2]) + "; each must sum to 1");
  if (program.stages.front().root != RootMode::stance || program.stages.back().root != RootMode::stance)
    return make_error(where + ".stages", "the first and the last stage must have root \"stance\"");
  // Hands blend onto the ground in the stage before a contact and off it in the stage after.
  if (program.stages.front().hands_planted || program.stages.back().hands_planted)
    return make_error(where + ".stages[" + std::to_string(program.stages.front().hands_planted ? 0 : program.stages.size() - 1) +
                          "].hands",
                      "the first and the last stage must have the hands in the air (they blend onto the ground and off it)");
  // A dropped key hands its move to the next stage of its time group: the last of a group has none.
  for (size_t i = 0; i < program.stages.size(); ++i)
    if (program.stages[i].optional &&
        (i + 1 == program.stages.size() || program.stages[i + 1].basis != program.stages[i].basis))
      return make_error(where + ".stages[" + std::to_string(i) + "].optional",
                        "the last stage of its time group cannot be optional (no later key to go on to)");
  return program;
}

}  // namespace doodle::synthesis

namespace doodle {

std::vector<Diagnostic> validate_programs(const nlohmann::json& programs) {
  std::vector<Diagnostic> problems;
  if (!programs.is_object()) return {make_error("programs", "not an object")};
  for (const auto& [name, program] : programs.items()) {
    auto parsed = synthesis::parse_program(program, name, "programs." + name);
    if (!parsed) problems.push_back(parsed.error());
  }
  return problems;
}

const char* to_string(FootState state) {
  switch (state) {
    case FootState::planted: return "planted";
    case FootState::slide: return "slide";
    case FootState::air: return "air";
  }
  return "?";
}

}  // namespace doodle
