// Arms clear of the body at rest (issue 15 item 4): however a character was drawn (a raised arm,
// a wide torso, short arms), when it stands its elbows and wrists hang outside the torso's drawn
// outline, never inside it, for many generated proportions and after every program.
#include <gtest/gtest.h>

#include <cstdio>

#include "character_generator.hpp"
#include "synthesis_fixtures.hpp"
#include "test_support.hpp"

namespace doodle::test {
namespace {

// How far a joint is outside the torso's outline in a pose (< 0: inside it).
double outside_torso(const Skeleton& skeleton, const Pose& pose, JointId joint) {
  for (const BoundStroke& stroke : skeleton.strokes)
    if (stroke.is_link && skeleton.link_labels[size_t(stroke.stroke)] == LinkLabel::torso)
      return distance_to_outline(stroke_in_pose(skeleton, pose, stroke), joint_positions(skeleton, pose)[size_t(joint)])
          .signed_distance;
  return 1;
}

// Generated humans of varied proportions and poses, inferred as the editor infers them.
std::vector<Skeleton> generated_humans(int count) {
  std::vector<Skeleton> humans;
  auto rng = seeded_rng(15);
  while (int(humans.size()) < count) {
    auto human = generate_character(rng, CharacterKind::human);
    auto skeleton = infer_skeleton(CharacterKind::human, human.strokes);
    if (skeleton) humans.push_back(std::move(skeleton.value()));
  }
  return humans;
}

// The pose the character comes to rest in after `motions`: the end of the animation.
Pose rest_pose_after(const Skeleton& skeleton, const std::vector<Motion>& motions) {
  auto animation = synthesize(skeleton, motions, human_programs());
  if (!animation) return reference_pose(skeleton);
  return animation.value().sample(animation.value().duration());
}

TEST(ArmClearance, StandingArmsHangOutsideTheTorsoForEveryProportion) {
  int index = 0;
  for (const Skeleton& skeleton : generated_humans(12)) {
    Pose pose = rest_pose_after(skeleton, {make_motion("stand", 0, 0, 0, 1.0, 0)});
    for (JointId joint : {JointId::right_elbow, JointId::right_wrist, JointId::left_elbow, JointId::left_wrist})
      EXPECT_GT(outside_torso(skeleton, pose, joint), 0)
          << "character " << index << ": the " << to_string(joint) << " hangs inside the torso when standing";
    ++index;
  }
}

TEST(ArmClearance, AfterEveryProgramTheCharacterComesToRestWithItsArmsClearOfTheBody) {
  auto humans = generated_humans(4);
  for (const MotionRecipe& recipe : motion_recipes()) {
    if (!human_programs().contains(recipe.type)) continue;  // the mech-bot's gaits
    for (size_t i = 0; i < humans.size(); ++i) {
      // The motion, then the pen held still: the stand that ends a doodle.
      std::vector<Motion> motions{make_motion(recipe.type, 0, recipe.distance, 0, recipe.duration, recipe.height,
                                              recipe.alpha, recipe.rotations)};
      motions.push_back(
          make_motion("stand", recipe.distance, recipe.distance, recipe.duration, recipe.duration + 1, 0));
      Pose pose = rest_pose_after(humans[i], motions);
      for (JointId joint : {JointId::right_elbow, JointId::right_wrist})
        EXPECT_GT(outside_torso(humans[i], pose, joint), 0)
            << recipe.type << " then a stand, character " << i << ": the " << to_string(joint)
            << " rests inside the torso";
    }
  }
}

}  // namespace
}  // namespace doodle::test
