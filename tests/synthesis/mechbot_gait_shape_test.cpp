// What makes each of the mech-bot's gaits the gait it is named for, as a viewer sees it, measured on
// the preset mech-bot with its own programs (vocabularies/mechbot/programs) beside the human program
// whose drawing the gait took, played by the same body: the spring jump crouches deep before it
// springs, the quake stomp shakes the frame after the slam, the march settles into each step, the
// skitter stays low, the thruster hop leaves and lands on both feet at once; drawn backward, the
// gaits that travel lean back.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "skeleton_fixtures.hpp"
#include "synthesis_fixtures.hpp"

namespace doodle::test {
namespace {

constexpr double kStep = 1.0 / 500;

// The mech-bot's joints and feet over one motion drawn as its recipe, played by `program`.
struct Track {
  Skeleton skeleton = make_preset_mechbot();
  Motion motion;
  std::vector<double> t;
  std::vector<std::array<Vec2, size_t(JointId::count)>> joints;
  std::vector<std::array<FootState, 2>> feet;
  double hip(size_t i) const { return joints[i][size_t(JointId::hip)].y; }
};

Track play(const std::string& recipe_type, const std::string& program, bool backward = false) {
  Track track;
  const double scale = track.skeleton.leg_length / 0.84;
  const double com = center_of_mass(track.skeleton, reference_pose(track.skeleton)).y;
  for (const MotionRecipe& recipe : motion_recipes())
    if (recipe.type == recipe_type) track.motion = motion_from(recipe, 0.2, 1.0, scale, backward, com);
  EXPECT_EQ(track.motion.type, recipe_type) << "no recipe";
  track.motion.type = track.motion.program = program;
  SynthesisOptions options;
  options.end_time = track.motion.t1 + 0.3;
  const std::vector<Motion> motions = {track.motion};
  auto animation = synthesize(track.skeleton, motions, vocabulary_programs("mechbot"), options);
  EXPECT_TRUE(animation.ok()) << (animation.ok() ? "" : animation.error().text());
  if (!animation.ok()) return track;
  Pose pose;
  std::array<Vec2, size_t(JointId::count)> joints;
  for (double t = 0; t <= track.motion.duration(); t += kStep) {
    animation->joints_into(t, pose, joints);
    track.t.push_back(t);
    track.joints.push_back(joints);
    track.feet.push_back({animation->foot_state(t, 0), animation->foot_state(t, 1)});
  }
  return track;
}

bool both(const std::array<FootState, 2>& feet, FootState state) { return feet[0] == state && feet[1] == state; }

// The lowest hip while both feet are still planted, before the feet first leave the ground together.
double lowest_hip_before_take_off(const Track& track) {
  double lowest = 1e9;
  for (size_t i = 0; i < track.t.size() && !both(track.feet[i], FootState::air); ++i)
    if (both(track.feet[i], FootState::planted)) lowest = std::min(lowest, track.hip(i));
  return lowest;
}

// How often the head turns from rising to falling or back (moves under a millimetre ignored) once
// both feet are on the ground again after the last foot in the air came down.
int head_reversals_after_landing(const Track& track) {
  size_t landed = 0;
  for (size_t i = 1; i < track.t.size(); ++i)
    if (!both(track.feet[i - 1], FootState::planted) && both(track.feet[i], FootState::planted)) landed = i;
  int reversals = 0, direction = 0;
  double anchor = track.joints[landed][size_t(JointId::head_top)].y;
  for (size_t i = landed; i < track.t.size(); ++i) {
    const double y = track.joints[i][size_t(JointId::head_top)].y;
    if (std::abs(y - anchor) < 0.001) continue;
    const int now = y > anchor ? 1 : -1;
    if (direction != 0 && now != direction) ++reversals;
    direction = now, anchor = y;
  }
  return reversals;
}

// When each foot last came down (seconds into the motion), or -1 for a foot still in the air.
std::array<double, 2> last_touchdowns(const Track& track) {
  std::array<double, 2> at = {-1, -1};
  for (size_t i = 1; i < track.t.size(); ++i)
    for (int leg = 0; leg < 2; ++leg)
      if (track.feet[i - 1][size_t(leg)] == FootState::air && track.feet[i][size_t(leg)] == FootState::planted)
        at[size_t(leg)] = track.t[i];
  for (int leg = 0; leg < 2; ++leg)
    if (track.feet.back()[size_t(leg)] == FootState::air) at[size_t(leg)] = -1;
  return at;
}

TEST(MechbotGaitShapes, TheSpringJumpCrouchesDeepBeforeItSprings) {
  const Track spring = play("spring_jump", "spring_jump"), tuck = play("spring_jump", "tuck_jump");
  ASSERT_FALSE(spring.t.empty() || tuck.t.empty());
  const double standing = spring.skeleton.hip_height;
  std::printf("lowest hip before take-off: spring_jump %.3f m, tuck_jump %.3f m (standing %.2f m)\n",
              lowest_hip_before_take_off(spring), lowest_hip_before_take_off(tuck), standing);
  EXPECT_LT(lowest_hip_before_take_off(spring), 0.7 * standing);
  EXPECT_LT(lowest_hip_before_take_off(spring), lowest_hip_before_take_off(tuck) - 0.03);
  EXPECT_TRUE(std::any_of(spring.feet.begin(), spring.feet.end(), [](auto& f) { return both(f, FootState::air); }))
      << "it leaves the ground";
}

TEST(MechbotGaitShapes, TheQuakeStompShakesTheFrameAfterTheSlam) {
  const Track quake = play("quake_stomp", "quake_stomp"), stomp = play("quake_stomp", "stomp_in_place");
  ASSERT_FALSE(quake.t.empty() || stomp.t.empty());
  std::printf("head reversals after the slam: quake_stomp %d, stomp_in_place %d\n", head_reversals_after_landing(quake),
              head_reversals_after_landing(stomp));
  EXPECT_GE(head_reversals_after_landing(quake), 3);
  EXPECT_GT(head_reversals_after_landing(quake), head_reversals_after_landing(stomp));
}

TEST(MechbotGaitShapes, TheMarchSettlesIntoEachStep) {
  const Track march = play("march", "march");
  ASSERT_FALSE(march.t.empty());
  const auto touchdowns = last_touchdowns(march);
  const double landed = std::max(touchdowns[0], touchdowns[1]);
  ASSERT_GT(landed, 0) << "the swing foot comes down";
  double at_landing = 0, lowest = 1e9, last = march.hip(march.t.size() - 1);
  for (size_t i = 0; i < march.t.size(); ++i) {
    if (march.t[i] <= landed)
      at_landing = march.hip(i);
    else
      lowest = std::min(lowest, march.hip(i));
  }
  const double standing = march.skeleton.hip_height;
  std::printf("march: foot down %.2f s of %.2f s, hip %.3f m there, settles to %.3f m, ends at %.3f m\n", landed,
              march.motion.duration(), at_landing, lowest, last);
  EXPECT_LT(landed, march.motion.duration() - 0.05) << "the foot is down before the end, with time to settle";
  EXPECT_LT(lowest, at_landing - 0.05 * standing) << "the frame sinks into the step";
  EXPECT_GT(last, lowest + 0.025 * standing) << "and straightens again";
}

TEST(MechbotGaitShapes, TheSkitterStaysLow) {
  const Track skitter = play("skitter", "skitter"), tiptoe = play("skitter", "tiptoe");
  ASSERT_FALSE(skitter.t.empty() || tiptoe.t.empty());
  double highest = 0, tiptoe_lowest = 1e9;
  for (size_t i = 0; i < skitter.t.size(); ++i) highest = std::max(highest, skitter.hip(i));
  for (size_t i = 0; i < tiptoe.t.size(); ++i) tiptoe_lowest = std::min(tiptoe_lowest, tiptoe.hip(i));
  const double standing = skitter.skeleton.hip_height;
  // From 0.1 s on: the motion starts from the standing pose.
  double highest_after_start = 0;
  for (size_t i = size_t(0.1 / kStep); i < skitter.t.size(); ++i)
    highest_after_start = std::max(highest_after_start, skitter.hip(i));
  std::printf("skitter's highest hip %.3f m (from 0.1 s on: %.3f m), tiptoe's lowest %.3f m (standing %.2f m)\n",
              highest, highest_after_start, tiptoe_lowest, standing);
  EXPECT_LT(highest_after_start, 0.9 * standing);
  EXPECT_LT(highest_after_start, tiptoe_lowest);
}

TEST(MechbotGaitShapes, TheThrusterHopLeavesAndLandsOnBothFeet) {
  const Track thruster = play("thruster_hop", "thruster_hop"), hop = play("thruster_hop", "hop");
  ASSERT_FALSE(thruster.t.empty() || hop.t.empty());
  const auto down = last_touchdowns(thruster), hop_down = last_touchdowns(hop);
  std::printf("touchdowns: thruster_hop %.3f / %.3f s, hop %.3f / %.3f s\n", down[0], down[1], hop_down[0],
              hop_down[1]);
  ASSERT_GT(down[0], 0);
  ASSERT_GT(down[1], 0);
  EXPECT_LE(std::abs(down[0] - down[1]), 1.0 / 60) << "both feet land together";
  EXPECT_TRUE(hop_down[0] < 0 || hop_down[1] < 0 || std::abs(hop_down[0] - hop_down[1]) > 0.1)
      << "the human's hop lands on one foot first";
}

// The body's lean at sample i: the neck ahead of the hip (towards +x), in metres.
double lean(const Track& track, size_t i) {
  return track.joints[i][size_t(JointId::neck)].x - track.joints[i][size_t(JointId::hip)].x;
}

// The gaits that travel lean into their travel (the character still faces +x): drawn backward they
// play their programs' `backward` keys and lean back, as the human's walks and jumps do, instead of
// stepping or taking off backwards bent forwards. Compared where the forward gait leans most before
// the drawn apex (in its push, dip or flick; a landing keeps its nod whichever way it travels).
TEST(MechbotGaitShapes, TheTravellingGaitsDrawnBackwardLeanBack) {
  for (const char* gait : {"march", "skitter", "thruster_hop"}) {
    const Track forward = play(gait, gait), backward = play(gait, gait, true);
    ASSERT_FALSE(forward.t.empty() || backward.t.empty()) << gait;
    ASSERT_LT(backward.motion.end.x, backward.motion.start.x) << gait << " travels backward";
    size_t most = 0;
    for (size_t i = 0; i < forward.t.size() && forward.t[i] <= forward.motion.t_apex - forward.motion.t0; ++i)
      if (lean(forward, i) > lean(forward, most)) most = i;
    std::printf("%s at %.2f s: lean forward %.3f m, backward %.3f m\n", gait, forward.t[most], lean(forward, most),
                lean(backward, most));
    EXPECT_GT(lean(forward, most), 0.02) << gait;
    EXPECT_LT(lean(backward, most), -0.02) << gait;
  }
}

}  // namespace
}  // namespace doodle::test
