// Program data: every shipped program loads, and broken data is refused with a located message.
#include <doodle/synthesis.hpp>
#include <gtest/gtest.h>

#include "skeleton_fixtures.hpp"
#include "synthesis_fixtures.hpp"

namespace doodle::test {
namespace {

using nlohmann::json;

const char* kMotionTypes[] = {"walk", "tiptoe", "stomp_walk", "stiff_walk", "moonwalk", "shuffle", "slide",
                              "stomp_in_place", "tuck_jump", "hop", "jump", "leap", "front_flip", "back_flip",
                              "flip_twist", "butterfly", "front_handspring", "stand", "unknown"};

TEST(Programs, EveryMotionTypeHasAValidProgram) {
  json programs = human_programs();
  for (const char* type : kMotionTypes) EXPECT_TRUE(programs.contains(type)) << type;
  EXPECT_TRUE(programs.contains("hold"));
  for (const Diagnostic& problem : validate_programs(programs)) ADD_FAILURE() << problem.text();
}

TEST(Programs, TheMechbotsGaitsHaveValidProgramsOfTheirOwn) {
  json programs = vocabulary_programs("mechbot");
  for (const char* gait : {"march", "skitter", "quake_stomp", "thruster_hop", "spring_jump"}) {
    ASSERT_TRUE(programs.contains(gait)) << gait;
    for (const Diagnostic& problem : validate_programs(json{{gait, programs[gait]}})) ADD_FAILURE() << problem.text();
    EXPECT_EQ(programs[gait].dump().find("shoulder"), std::string::npos) << gait << ": the mech-bot has no arms";
    EXPECT_EQ(programs[gait].dump().find("elbow"), std::string::npos) << gait << ": the mech-bot has no arms";
  }
  for (const char* borrowed : {"walk", "jump", "front_flip", "stand", "hold"})
    EXPECT_TRUE(programs.contains(borrowed)) << borrowed << " comes from the human's programs";
}

std::string first_problem(json program, const std::string& name = "walk") {
  auto problems = validate_programs(json{{name, std::move(program)}});
  return problems.empty() ? "" : problems.front().text();
}

TEST(Programs, StageTimingFieldsAreCheckedWithTheirPlace) {
  json jump = human_programs()["jump"];
  json last_optional = jump;
  last_optional["stages"][2]["optional"] = true;  // "rise", the last ascent stage
  EXPECT_EQ(first_problem(last_optional, "jump"),
            "programs.jump.stages[2].optional: the last stage of its time group cannot be optional (no later key to go on to)");
  json not_boolean = jump;
  not_boolean["stages"][0]["optional"] = "yes";
  EXPECT_EQ(first_problem(not_boolean, "jump"), "programs.jump.stages[0].optional: expected true or false");
  json bad_shrink = jump;
  bad_shrink["stages"][4]["shrink"] = -1;
  EXPECT_NE(first_problem(bad_shrink, "jump").find("programs.jump.stages[4].shrink: -1 is outside"), std::string::npos)
      << first_problem(bad_shrink, "jump");
  json absorbing_flight = jump;
  absorbing_flight["stages"][3]["absorb"] = 0.8;  // "fall"
  EXPECT_EQ(first_problem(absorbing_flight, "jump"), "programs.jump.stages[3].absorb: a flight stage absorbs no landing");
  json no_such_stage = jump;
  no_such_stage["backward"] = {{"hover", {{"pitch", -5}}}};
  EXPECT_EQ(first_problem(no_such_stage, "jump"), "programs.jump.backward.hover: no stage of that name");
  json bad_backward_key = jump;
  bad_backward_key["backward"] = {{"rise", {{"pitch", "back"}}}};
  EXPECT_NE(first_problem(bad_backward_key, "jump").find("programs.jump.backward.rise"), std::string::npos)
      << first_problem(bad_backward_key, "jump");
  json bad_hands = jump;
  bad_hands["stages"][2]["hands"] = "down";
  EXPECT_EQ(first_problem(bad_hands, "jump"), "programs.jump.stages[2].hands: expected \"planted\" or \"air\"");
  json hands_at_the_end = jump;
  hands_at_the_end["stages"][5]["hands"] = "planted";  // "recover", the last stage
  EXPECT_NE(first_problem(hands_at_the_end, "jump").find("programs.jump.stages[5].hands: the first and the last stage"),
            std::string::npos)
      << first_problem(hands_at_the_end, "jump");
  json bad_absorb = jump;
  bad_absorb["stages"][4]["absorb"] = -0.5;
  EXPECT_NE(first_problem(bad_absorb, "jump").find("programs.jump.stages[4].absorb: -0.5 is outside"), std::string::npos)
      << first_problem(bad_absorb, "jump");
}

TEST(Programs, BrokenDataIsReportedWithItsPlace) {
  json walk = human_programs()["walk"];
  json no_duration = walk;
  no_duration["stages"][2].erase("duration");
  EXPECT_EQ(first_problem(no_duration), "programs.walk.stages[2]: missing duration");
  json bad_channel = walk;
  bad_channel["stages"][1]["key"]["kneee"] = 3;
  EXPECT_EQ(first_problem(bad_channel), "programs.walk.stages[1].key.kneee: unknown channel (see docs/synthesis.md)");
  json not_number = walk;
  not_number["stages"][0]["key"]["pitch"] = "a lot";
  EXPECT_EQ(first_problem(not_number), "programs.walk.stages[0].key.pitch: not a number");
  json bad_sum = walk;
  bad_sum["stages"][0]["duration"] = 0.9;
  EXPECT_NE(first_problem(bad_sum).find("programs.walk.stages: ascent durations sum to"), std::string::npos);
  json grounded_flight = walk;
  grounded_flight["stages"][1]["root"] = "flight";
  EXPECT_EQ(first_problem(grounded_flight), "programs.walk.stages[1].contact: a flight stage needs both feet in the air");
  json bad_target = walk;
  bad_target["feet"]["swing"]["to"] = "moon";
  EXPECT_NE(first_problem(bad_target).find("programs.walk.feet.swing.to"), std::string::npos);
  EXPECT_NE(first_problem(json::array()).find("programs.walk: not an object"), std::string::npos);
  EXPECT_NE(first_problem(json::object()).find("programs.walk: missing stages"), std::string::npos);
}

TEST(Programs, NumbersOutsideTheirRangesAreRefusedWithTheValueAndTheRange) {
  json walk = human_programs()["walk"];
  auto with = [&](const json::json_pointer& place, json value) {
    json program = walk;
    program[place] = std::move(value);
    return first_problem(program);
  };
  EXPECT_EQ(with(json::json_pointer("/stages/1/key/knee"), 1e300),
            "programs.walk.stages[1].key.knee: 1e+300 is outside [-360, 360] degrees");
  EXPECT_EQ(with(json::json_pointer("/stages/0/key/hip_height"), -0.5),
            "programs.walk.stages[0].key.hip_height: -0.5 is outside [0.1, 2] of the standing hip height");
  EXPECT_EQ(with(json::json_pointer("/base/hip_forward"), 1e300),
            "programs.walk.base.hip_forward: 1e+300 is outside [-2, 2] leg lengths");
  EXPECT_EQ(with(json::json_pointer("/stages/0/duration"), 1e-320),
            "programs.walk.stages[0].duration: 1e-320 is outside [0.001, 1] of the time named by \"of\"");
  EXPECT_EQ(with(json::json_pointer("/flight/min_apex_rise"), 1e300),
            "programs.walk.flight.min_apex_rise: 1e+300 is outside [0, 10] leg lengths");
  EXPECT_EQ(with(json::json_pointer("/flight/blend"), 0), "programs.walk.flight.blend: 0 is outside (0, 0.5] of the flight");
  EXPECT_NE(with(json::json_pointer("/feet/swing/lift"), -1).find("programs.walk.feet.swing.lift: expected \"motion\" or a number in [0, 1] leg lengths (-1)"),
            std::string::npos);
  EXPECT_NE(with(json::json_pointer("/rotation/turns"), 1e300).find("programs.walk.rotation.turns: expected \"motion\" or a whole number in [0, 8] whole turns (1e+300)"),
            std::string::npos);
}

TEST(Programs, SynthesisRefusesMissingOrBrokenPrograms) {
  Skeleton human = make_preset_human();
  std::vector<Motion> motions = {make_motion("walk", 0, 0.6, 0, 0.5, 0.15)};
  auto missing = synthesize(human, motions, json::object());
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().where, "motions[0]");
  EXPECT_NE(missing.error().message.find("no program \"walk\""), std::string::npos);
  json programs = human_programs();
  programs["walk"]["stages"][2].erase("duration");
  auto broken = synthesize(human, motions, programs);
  ASSERT_FALSE(broken.ok());
  EXPECT_EQ(broken.error().text(), "programs.walk.stages[2]: missing duration");
  // A motion may name a shared program.
  motions[0].type = "custom_step";
  motions[0].program = "walk";
  EXPECT_TRUE(synthesize(human, motions, human_programs()).ok());
}

TEST(Programs, NonFiniteOrBackwardsMotionsAreRefused) {
  Skeleton human = make_preset_human();
  std::vector<Motion> motions = {make_motion("walk", 0, 0.6, 0, 0.5, 0.15)};
  motions[0].t1 = -1;
  EXPECT_FALSE(synthesize(human, motions, human_programs()).ok());
  motions[0].t1 = 0.5;
  motions[0].height = std::nan("");
  EXPECT_FALSE(synthesize(human, motions, human_programs()).ok());
}

}  // namespace
}  // namespace doodle::test
