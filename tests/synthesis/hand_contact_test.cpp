// Planted hands (a program's "hands": "planted" stages), on the bundled handspring, which plants
// them at the dip of the drawn m: the hands are on the ground and do not slip while the body turns
// over them, at every drawing speed, and reach the ground and leave it again; a character without
// arms plays the same program.
#include <doodle/synthesis.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "skeleton_fixtures.hpp"
#include "synthesis_fixtures.hpp"

namespace doodle::test {
namespace {

constexpr double kStep = 1.0 / 500;
constexpr double kHandOnGround = 0.01;  // metres: a planted wrist's distance from the ground
constexpr double kHandSlip = 0.01;      // metres: how far a planted wrist may move along it

MotionRecipe handspring_recipe() {
  for (const MotionRecipe& recipe : motion_recipes())
    if (recipe.type == "front_handspring") return recipe;
  ADD_FAILURE() << "no front_handspring recipe";
  return {};
}

struct HandFigures {
  int planted_samples = 0;
  double highest = 0;      // metres above the ground, either wrist, while planted
  double lowest = 1e9;     // the same, lowest (below the ground is negative)
  double slip = 0;         // metres, the largest x spread of a wrist while planted
  double turn_in_contact = 0;  // degrees the body turns while the hands are planted
};

HandFigures measure_hands(const Animation& animation) {
  HandFigures figures;
  Pose scratch;
  std::array<Vec2, size_t(JointId::count)> joints;
  const JointId wrists[2] = {JointId::right_wrist, JointId::left_wrist};
  double first_x[2] = {0, 0}, first_turn = 0;
  for (double t = 0; t <= animation.duration(); t += kStep) {
    if (!animation.hands_planted(t)) continue;
    animation.joints_into(t, scratch, joints);
    for (int side = 0; side < 2; ++side) {
      const Vec2 wrist = joints[size_t(wrists[side])];
      if (figures.planted_samples == 0) first_x[side] = wrist.x;
      figures.highest = std::max(figures.highest, wrist.y);
      figures.lowest = std::min(figures.lowest, wrist.y);
      figures.slip = std::max(figures.slip, std::abs(wrist.x - first_x[side]));
    }
    if (figures.planted_samples == 0) first_turn = animation.body_turn(t);
    figures.turn_in_contact = std::abs(animation.body_turn(t) - first_turn);
    ++figures.planted_samples;
  }
  return figures;
}

// The largest move of any joint between two 60 fps frames (as `bake` gives them), metres.
double largest_frame_move(const Animation& animation) {
  const auto frames = bake(animation, 60);
  double largest = 0;
  for (size_t i = 1; i < frames.size(); ++i)
    for (size_t j = 0; j < frames[i].joints.size(); ++j)
      largest = std::max(largest, glm::length(frames[i].joints[j] - frames[i - 1].joints[j]));
  return largest;
}

// Drawn quick, normal and slow (the motion quality suite's speeds), forward and backward.
TEST(HandContact, AHandspringPlantsItsHandsOnTheGroundWithoutSlipAtEverySpeed) {
  const Skeleton human = make_preset_human();
  for (double factor : {0.55, 1.0, 1.8})
    for (bool backward : {false, true}) {
      MotionRecipe recipe = handspring_recipe();
      recipe.duration *= factor;
      const Motion handspring = motion_from(recipe, 0.2, 1.0, 1.0, backward);
      SCOPED_TRACE(std::to_string(recipe.duration) + " s" + (backward ? " backward" : ""));
      auto animation = synthesize(human, std::vector<Motion>{handspring}, human_programs());
      ASSERT_TRUE(animation.ok()) << animation.error().text();
      const HandFigures f = measure_hands(*animation);
      std::printf("handspring %.2f s %-8s: largest joint move a frame %.2f m\n", recipe.duration,
                  backward ? "backward" : "forward", largest_frame_move(*animation));
      std::printf("handspring %.2f s %-8s: hands planted %.3f s, wrist height %.1f..%.1f mm, slip %.1f mm, body turns %.0f deg over them\n",
                  recipe.duration, backward ? "backward" : "forward", f.planted_samples * kStep, f.lowest * 1000,
                  f.highest * 1000, f.slip * 1000, f.turn_in_contact);
      ASSERT_GT(f.planted_samples, 5) << "the hands are never planted";
      EXPECT_LT(f.highest, kHandOnGround) << "a planted hand is off the ground";
      EXPECT_GT(f.lowest, -kHandOnGround) << "a planted hand is in the ground";
      EXPECT_LT(f.slip, kHandSlip) << "a planted hand slips";
      EXPECT_GT(f.turn_in_contact, 30.0) << "the body turns over its hands";
      // The dip to the hands is the drawn m's: its humps still reach the drawn height.
      double top = 0;
      for (double t = 0; t <= animation->duration(); t += kStep) top = std::max(top, center_of_mass(human, animation->sample(t)).y);
      const MotionPlayback& playback = animation->playback()[0];
      const double wanted = playback.gravity == playback.implied_gravity ? handspring.height : playback.apex_height;
      EXPECT_NEAR(top, wanted, 0.1 * wanted) << "the COM's highest point misses the drawn height";
    }
}

// Before the contact the hands are off the ground, and after it they leave it again.
TEST(HandContact, TheHandsReachTheGroundAndLeaveItAgain) {
  const Skeleton human = make_preset_human();
  const Motion handspring = motion_from(handspring_recipe(), 0.2, 1.0, 1.0);
  auto animation = synthesize(human, std::vector<Motion>{handspring}, human_programs());
  ASSERT_TRUE(animation.ok()) << animation.error().text();
  double first = -1, last = -1;
  for (double t = 0; t <= animation->duration(); t += kStep)
    if (animation->hands_planted(t)) last = t, first = first < 0 ? t : first;
  ASSERT_GT(first, 0);
  Pose scratch;
  std::array<Vec2, size_t(JointId::count)> joints;
  animation->joints_into(0, scratch, joints);
  EXPECT_GT(joints[size_t(JointId::right_wrist)].y, 0.3) << "standing, the hands are not on the ground";
  animation->joints_into(animation->duration(), scratch, joints);
  EXPECT_GT(joints[size_t(JointId::right_wrist)].y, 0.3) << "landed, the hands are off the ground again";
  EXPECT_FALSE(animation->hands_planted(0.5 * first));
  EXPECT_FALSE(animation->hands_planted(last + 0.5 * (animation->duration() - last)));
}

// The mech-bot has no arms: a program with planted hands plays on it, with no hands to plant.
TEST(HandContact, ACharacterWithoutArmsPlaysTheProgramWithNoHandsPlanted) {
  const Skeleton mechbot = make_preset_mechbot();
  const Motion handspring = motion_from(handspring_recipe(), 0.2, 1.0, mechbot.leg_length / 0.84);
  auto animation = synthesize(mechbot, std::vector<Motion>{handspring}, human_programs());
  ASSERT_TRUE(animation.ok()) << animation.error().text();
  for (double t = 0; t <= animation->duration(); t += 0.01) EXPECT_FALSE(animation->hands_planted(t));
  const auto frames = bake(*animation, 60);
  EXPECT_TRUE(check_frames_finite(frames).ok());
}

}  // namespace
}  // namespace doodle::test
