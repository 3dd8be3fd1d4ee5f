// Timing (replay and live), the standing start, knee directions, flips, `bake` frames and their
// JSON, and allocation-free pose evaluation.
#include <doodle/synthesis.hpp>
#include <gtest/gtest.h>

#include <atomic>
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#include <cmath>
#include <cstdlib>
#include <new>

#include "skeleton_fixtures.hpp"
#include "synthesis_fixtures.hpp"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

void* operator new(size_t size) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, size_t) noexcept { std::free(p); }

namespace doodle::test {
namespace {

Animation make(const Skeleton& skeleton, const std::vector<Motion>& motions, SynthesisOptions options = {}) {
  auto animation = synthesize(skeleton, motions, human_programs(), options);
  EXPECT_TRUE(animation.ok()) << (animation.ok() ? "" : animation.error().text());
  return animation.ok() ? *animation : Animation();
}

std::array<Vec2, size_t(JointId::count)> joints_at(const Animation& animation, double t) {
  Pose scratch;
  std::array<Vec2, size_t(JointId::count)> joints;
  animation.joints_into(t, scratch, joints);
  return joints;
}

TEST(Animation, StartsStandingWithFeetAtTheFirstMotionPoint) {
  Skeleton human = make_preset_human();
  auto animation = make(human, {make_motion("walk", 2.5, 3.1, 4.0, 4.5, 0.15)});
  EXPECT_DOUBLE_EQ(animation.start_time(), 4.0);
  EXPECT_NEAR(animation.duration(), 0.5, 1e-12);
  auto joints = joints_at(animation, 0);
  for (JointId ankle : {JointId::right_ankle, JointId::left_ankle}) {
    EXPECT_NEAR(joints[size_t(ankle)].x, 2.5, 1e-6);
    EXPECT_NEAR(joints[size_t(ankle)].y, human.hip_height - human.leg_length, 1e-6);
  }
  EXPECT_NEAR(joints[size_t(JointId::hip)].x, 2.5, 1e-6);
  EXPECT_GT(joints[size_t(JointId::head_top)].y, 0.95 * human.height);
}

TEST(Animation, TimeZeroCanBeTheFirstMotionPointBeforeTheFirstMotion) {
  SynthesisOptions options;
  options.start_time = 3.5;
  options.end_time = 5.0;
  auto animation = make(make_preset_human(), {make_motion("walk", 1.0, 1.6, 4.0, 4.5, 0.15)}, options);
  EXPECT_DOUBLE_EQ(animation.start_time(), 3.5);
  EXPECT_NEAR(animation.duration(), 1.5, 1e-12);
  EXPECT_EQ(animation.motion_at(0.25), -1);
  EXPECT_EQ(animation.motion_at(0.75), 0);
  EXPECT_NEAR(joints_at(animation, 0.1)[size_t(JointId::left_ankle)].x, 1.0, 1e-6);
}

TEST(Animation, ReplayTimingFollowsTheDrawingAndPausesBetweenMotions) {
  Skeleton human = make_preset_human();
  std::vector<Motion> motions = {make_motion("walk", 0, 0.6, 1.0, 1.5, 0.15), make_motion("walk", 0.6, 1.2, 2.0, 2.5, 0.15)};
  SynthesisOptions options;
  options.end_time = 3.0;
  auto animation = make(human, motions, options);
  EXPECT_NEAR(animation.duration(), 2.0, 1e-12);
  EXPECT_EQ(animation.motion_at(0.25), 0);
  EXPECT_EQ(animation.motion_at(0.75), -1);
  EXPECT_EQ(animation.motion_at(1.25), 1);
  EXPECT_EQ(animation.motion_at(1.9), -1);
}

TEST(Animation, LiveTimingStartsMotionsAtTheirCommitTime) {
  Skeleton human = make_preset_human();
  std::vector<Motion> motions = {make_motion("walk", 0, 0.6, 0.0, 0.5, 0.15), make_motion("jump", 0.6, 1.8, 0.5, 1.3, 1.4),
                                 make_motion("walk", 1.8, 2.4, 1.3, 1.8, 0.15)};
  SynthesisOptions live;
  live.timing = Timing::live;
  live.commit_times = {0.3, 1.5, 1.6};  // each commits after it was drawn
  auto animation = make(human, motions, live);
  EXPECT_EQ(animation.motion_at(0.1), -1) << "nothing committed yet: the character stands";
  EXPECT_EQ(animation.motion_at(0.35), 0);
  EXPECT_EQ(animation.motion_at(1.0), -1) << "the queue ran dry: the character holds";
  EXPECT_EQ(animation.motion_at(1.55), 1);
  EXPECT_EQ(animation.motion_at(2.25), 1);
  EXPECT_EQ(animation.motion_at(2.35), 2);
  EXPECT_NEAR(animation.duration(), 1.5 + 0.8 + 0.5, 1e-9);
  // The jump still lands at its end point, and replay of the same motions has no hold.
  EXPECT_NEAR(joints_at(animation, 2.3)[size_t(JointId::right_ankle)].x, 1.8, 0.03);
  auto replay = make(human, motions);
  EXPECT_NEAR(replay.duration(), 1.8, 1e-9);
  EXPECT_EQ(replay.motion_at(1.0), 1);
}

TEST(Animation, HumanKneesBendForwardMechbotKneesBackward) {
  for (auto [skeleton, sign] : {std::pair{make_preset_human(), 1.0}, std::pair{make_preset_mechbot(), -1.0}}) {
    auto animation = make(skeleton, {make_motion("jump", 0, 1.2, 0, 0.9, 1.4 * skeleton.leg_length / 0.84)});
    auto joints = joints_at(animation, 0.1);  // crouching
    for (auto [knee, ankle] : {std::pair{JointId::right_knee, JointId::right_ankle}, std::pair{JointId::left_knee, JointId::left_ankle}}) {
      Vec2 hip = joints[size_t(JointId::hip)], k = joints[size_t(knee)], a = joints[size_t(ankle)];
      double side = (a - hip).x * (k - hip).y - (a - hip).y * (k - hip).x;
      EXPECT_GT(side * sign, 0) << to_string(skeleton.kind);
    }
  }
}

TEST(Animation, FlipsTurnTheWholeBodyTheDrawnNumberOfTimes) {
  Skeleton human = make_preset_human();
  for (auto [type, rotations, sign] : {std::tuple{"front_flip", 1, -1.0}, std::tuple{"front_flip", 2, -1.0}, std::tuple{"back_flip", 1, 1.0}}) {
    auto animation = make(human, {make_motion(type, 0, 1.2, 0, 1.3, 2.1, 0.5, rotations)});
    int neck = human.bone_of(JointId::neck);
    double previous = animation.sample(0).world_angles[size_t(neck)], turned = 0;
    for (double t = 0.005; t <= animation.duration(); t += 0.005) {
      double angle = animation.sample(t).world_angles[size_t(neck)];
      turned += std::remainder(angle - previous, 2 * kPi);
      previous = angle;
    }
    EXPECT_NEAR(turned, sign * 2 * kPi * rotations, 0.2) << type << " x" << rotations;
    // Upright at the end: the neck bone points up again.
    EXPECT_NEAR(std::cos(previous), 0, 0.2);
  }
}

TEST(Animation, LowJumpArcsAreRaisedToAFeasibleApexAndClearTheGround) {
  Skeleton human = make_preset_human();
  auto animation = make(human, {make_motion("jump", 0, 1.0, 0, 0.8, 0.5)});
  double top = 0;
  for (double t = 0.3; t < 0.6; t += 0.005) top = std::max(top, center_of_mass(human, animation.sample(t)).y);
  EXPECT_GT(top, 1.05);
  auto joints = joints_at(animation, 0.4);  // the apex
  for (JointId foot : {JointId::right_toe, JointId::right_ankle, JointId::left_toe, JointId::left_ankle})
    EXPECT_GT(joints[size_t(foot)].y, human.hip_height - human.leg_length + 0.05) << "the feet leave the ground";
}

// The landing absorbs the fall (the land stage's `absorb`): the higher the jump was drawn, the
// lower the hip drops after touch-down, and it comes back up before the motion ends.
TEST(Animation, ALandingBendsDeeperTheHigherTheFall) {
  Skeleton human = make_preset_human();
  double previous_low = 10;
  for (double height : {0.45, 0.8, 1.05}) {
    SCOPED_TRACE(height);
    Motion jump = make_motion("jump", 0, 1.2, 0, 1.4, height);
    Animation animation = make(human, {jump});
    double low = 10, landed_at = jump.t_apex + 0.5 * jump.descent_time();
    for (double t = landed_at; t <= jump.t1; t += 0.005) low = std::min(low, joints_at(animation, t)[size_t(JointId::hip)].y);
    EXPECT_LT(low, previous_low - 0.04) << "a higher fall bends deeper";
    EXPECT_GT(joints_at(animation, jump.t1)[size_t(JointId::hip)].y, low + 0.05) << "and recovers";
    previous_low = low;
  }
}

// How far the neck is ahead of the hip at t: the body's lean, forward positive.
double lean_at(const Skeleton& skeleton, const Motion& m, double t) {
  auto joints = joints_at(make(skeleton, {m}), t);
  return joints[size_t(JointId::neck)].x - joints[size_t(JointId::hip)].x;
}

// A backward variant plays its program's "backward" keys: the body leans the other way (into
// its travel), and a backward walk swings the arms the other way round.
TEST(Animation, BackwardVariantsLeanTheOtherWay) {
  Skeleton human = make_preset_human();
  // The jump in mid-rise, the walk at its push off.
  Motion jump = make_motion("jump", 0, 1.2, 0, 1.4, 0.9), back_jump = make_motion("jump", 0, -1.2, 0, 1.4, 0.9);
  double rise = 0.5 * jump.t_apex;
  EXPECT_GT(lean_at(human, jump, rise), 0.02) << "a jump forward leans forward";
  EXPECT_LT(lean_at(human, back_jump, rise), -0.02) << "a jump backward leans backward";
  Motion walk = make_motion("walk", 0, 0.7, 0, 0.8, 0.15), back_walk = make_motion("walk", 0, -0.7, 0, 0.8, 0.15);
  EXPECT_GT(lean_at(human, walk, 0.1), 0.0);
  EXPECT_LT(lean_at(human, back_walk, 0.1), 0.0);
  auto wrist_ahead = [&](const Motion& m) {
    Animation animation = make(human, {m});
    auto joints = joints_at(animation, 0.1);
    return joints[size_t(JointId::right_wrist)].x - joints[size_t(JointId::right_shoulder)].x;
  };
  EXPECT_LT(wrist_ahead(walk) * wrist_ahead(back_walk), 0) << "the arms swing the other way round";
}

// The flips and the handspring drawn backward push off leaning into their travel (towards -x)
// while they still turn the way their loop says; a moonwalk leans against its travel, the
// illusion of walking the other way, so its two directions lean opposite ways.
TEST(Animation, FlipsHandspringsAndMoonwalksDrawnBackwardLeanTheOtherWay) {
  Skeleton human = make_preset_human();
  for (const char* type : {"front_flip", "back_flip", "front_handspring"}) {
    SCOPED_TRACE(type);
    Motion forward = make_motion(type, 0, 1.2, 0, 1.6, 1.8, 0.5, 1), backward = make_motion(type, 0, -1.2, 0, 1.6, 1.8, 0.5, 1);
    const double push = 0.45 * forward.t_apex;  // in the push, before take-off
    const double ahead = lean_at(human, forward, push), behind = lean_at(human, backward, push);
    EXPECT_LT(behind, ahead - 0.05) << "the backward variant leans further towards its travel";
    if (std::string(type) != "front_handspring") {
      EXPECT_LT(behind, -0.02) << "a flip drawn backward leans back";
    }
    auto turn_at_end = [&](const Motion& m) { return make(human, {m}).body_turn(m.t1); };
    EXPECT_DOUBLE_EQ(turn_at_end(forward), turn_at_end(backward)) << "and turns the same way";
  }
  Motion glide_back = make_motion("moonwalk", 0, -0.4, 0, 0.8, 0.1), glide_on = make_motion("moonwalk", 0, 0.4, 0, 0.8, 0.1);
  EXPECT_GT(lean_at(human, glide_back, 0.5), 0.01) << "a moonwalk gliding back leans forward";
  EXPECT_LT(lean_at(human, glide_on, 0.5), -0.01) << "one gliding forward leans back";
}

TEST(StageTiming, AJumpDrawnTooFastIsCompressedAndSaysSoOneDrawnSlowlyIsNot) {
  Skeleton human = make_preset_human();
  Animation quick = make(human, {make_motion("jump", 0, 1.4, 0, 0.45, 1.5)});
  Animation slow = make(human, {make_motion("jump", 0, 1.4, 0, 1.6, 1.5)});
  ASSERT_EQ(quick.playback().size(), 1u);
  EXPECT_TRUE(quick.playback()[0].compressed);
  EXPECT_EQ(quick.playback()[0].dropped_keys, std::vector<std::string>{"crouch"});
  EXPECT_FALSE(slow.playback()[0].compressed);
  EXPECT_TRUE(slow.playback()[0].dropped_keys.empty());
  EXPECT_NEAR(quick.duration(), 0.45, 1e-9);  // timing wins
  EXPECT_NEAR(slow.duration(), 1.6, 1e-9);
}

TEST(StageTiming, TheSpeedLimitsAreTheVocabularysData) {
  // The same quick drawing for a body allowed to move much faster plays its program in full.
  SynthesisOptions fast;
  fast.limits.joint_speed = 5000;
  fast.limits.limb_speed = 50;
  Animation quick = make(make_preset_human(), {make_motion("jump", 0, 1.4, 0, 0.45, 1.5)}, fast);
  EXPECT_FALSE(quick.playback()[0].compressed);
}

TEST(Flight, ADrawingImplyingTooMuchGravityJumpsLowerAndSaysSo) {
  Skeleton human = make_preset_human();
  std::vector<Motion> jump = {make_motion("jump", 0, 1.4, 0, 0.5, 1.6)};
  SynthesisOptions cartoon;
  cartoon.limits.gravity_max = 1000;
  const MotionPlayback drawn = make(human, jump, cartoon).playback()[0];
  const MotionPlayback capped = make(human, jump).playback()[0];  // the default range
  EXPECT_GT(drawn.implied_gravity, MotionLimits{}.gravity_max);
  EXPECT_DOUBLE_EQ(drawn.gravity, drawn.implied_gravity);
  EXPECT_NEAR(drawn.apex_height, 1.6, 1e-9);
  EXPECT_DOUBLE_EQ(capped.gravity, MotionLimits{}.gravity_max);
  EXPECT_LT(capped.apex_height, 1.6 - 0.1);
}

TEST(Flight, ADoubleFlipTurnsAtASteadyRateInMidAir) {
  Animation flip = make(make_preset_human(), {make_motion("back_flip", 0, 1.0, 0, 1.5, 2.2, 0.5, 2)});
  // Mid-flight (around the drawn apex, 0.75 s) every 60 fps frame turns the body by the same angle.
  std::vector<double> per_frame;
  for (double t = 0.65; t < 0.85; t += 1.0 / 60) per_frame.push_back(flip.body_turn(t + 1.0 / 60) - flip.body_turn(t));
  ASSERT_FALSE(per_frame.empty());
  EXPECT_LT(per_frame.front(), -5.0);  // a back flip turns counter-clockwise
  for (double turn : per_frame) EXPECT_NEAR(turn, per_frame.front(), 1e-6);
  EXPECT_NEAR(flip.body_turn(1.5), -720, 1e-9);
}

TEST(Bake, FramesSpanTheDoodleAtTheAskedRate) {
  Skeleton human = make_preset_human();
  SynthesisOptions options;
  options.end_time = 1.2;
  auto animation = make(human, {make_motion("walk", 0, 0.6, 0.2, 0.7, 0.15)}, options);
  auto frames = bake(animation, 60);
  ASSERT_EQ(frames.size(), 61u);
  EXPECT_DOUBLE_EQ(frames[30].t, 0.5);
  EXPECT_EQ(frames[10].motion, 0);
  EXPECT_EQ(frames[40].motion, -1);
  EXPECT_EQ(bake(animation, 24).size(), 25u);
  EXPECT_TRUE(bake(animation, 0).empty());
}

TEST(Bake, JsonHasContractSchemaAndJoints) {
  for (const Skeleton& skeleton : {make_preset_human(), make_preset_mechbot()}) {
    auto animation = make(skeleton, {make_motion("walk", 0, 0.5, 0, 0.5, 0.12)});
    auto frames = bake(animation, 30);
    nlohmann::json out = bake_to_json(animation, frames, 30);
    EXPECT_EQ(out["fps"], 30);
    EXPECT_TRUE(out["fps"].is_number_integer());
    EXPECT_DOUBLE_EQ(out["duration"].get<double>(), 0.5);
    ASSERT_EQ(out["frames"].size(), frames.size());
    const auto& frame = out["frames"][3];
    EXPECT_DOUBLE_EQ(frame["t"].get<double>(), 0.1);
    EXPECT_EQ(frame["motion"], 0);
    for (const char* name : {"hip", "neck", "head_top", "right_knee", "right_ankle", "right_toe", "left_knee",
                             "left_ankle", "left_toe"}) {
      ASSERT_TRUE(frame["joints"].contains(name)) << name;
      EXPECT_EQ(frame["joints"][name].size(), 2u);
    }
    bool human = skeleton.kind == CharacterKind::human;
    EXPECT_EQ(frame["joints"].contains("right_wrist"), human);
    EXPECT_EQ(frame["joints"].contains("left_wrist"), human);
    auto ids = baked_joint_ids(skeleton);
    EXPECT_EQ(ids[0], JointId::hip);
    EXPECT_EQ(ids[1], JointId::neck);
    Vec2 hip = frames[3].joints[size_t(JointId::hip)];
    EXPECT_DOUBLE_EQ(frame["joints"]["hip"][0].get<double>(), hip.x);
  }
}

TEST(Bake, JsonTextIsTheDocumentsDumpWrittenAsItGoes) {
  for (const Skeleton& skeleton : {make_preset_human(), make_preset_mechbot()}) {
    auto animation = make(skeleton, {make_motion("walk", 0, 0.5, 0, 0.5, 0.12), make_motion("jump", 0.5, 1.4, 0.5, 1.6, 0.9)});
    for (double fps : {60.0, 24.0, 29.97}) {
      auto frames = bake(animation, fps);
      size_t pieces = 0;
      std::string text;
      write_bake_json(animation, frames, fps, [&](std::string_view piece) {
        ++pieces;
        text += piece;
      });
      EXPECT_EQ(text, dump_json(bake_to_json(animation, frames, fps))) << fps;
      EXPECT_GE(pieces, 1u);
    }
  }
}

TEST(Bake, JointsAgreeWithTheCharacterForwardKinematics) {
  Skeleton human = make_preset_human();
  auto animation = make(human, {make_motion("front_flip", 0, 1.2, 0, 1.2, 1.9, 0.5, 1)});
  for (double t : {0.0, 0.3, 0.6, 0.9}) {
    auto ours = joints_at(animation, t);
    auto theirs = joint_positions(human, animation.sample(t));
    for (JointId id : baked_joint_ids(human)) EXPECT_NEAR(glm::length(ours[size_t(id)] - theirs[size_t(id)]), 0, 1e-9) << to_string(id);
  }
}

TEST(Animation, SampleIntoDoesNotAllocate) {
  Skeleton human = make_preset_human();
  auto animation = make(human, {make_motion("walk", 0, 0.6, 0, 0.5, 0.15), make_motion("front_flip", 0.6, 1.8, 0.5, 1.7, 1.9, 0.5, 1)});
  Pose pose = animation.sample(0);
  std::array<Vec2, size_t(JointId::count)> joints;
  g_allocations = 0;
  g_counting = true;
  for (double t = 0; t < animation.duration(); t += 0.01) {
    animation.sample_into(t, pose);
    animation.joints_into(t, pose, joints);
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
}

TEST(Animation, EmptyMotionListGivesAStandingInstant) {
  auto animation = synthesize(make_preset_human(), {}, human_programs());
  ASSERT_TRUE(animation.ok());
  EXPECT_EQ(animation->duration(), 0);
  EXPECT_EQ(bake(*animation, 60).size(), 1u);
  EXPECT_EQ(animation->motion_at(0), -1);
}

}  // namespace
}  // namespace doodle::test
