// Skeletons built by hand (every Skeleton field filled directly) for the synthesis tests: the
// preset human and mech-bot proportions and characters of unusual proportions.
#pragma once
#include <doodle/character.hpp>

#include <string>
#include <vector>

namespace doodle::test {

// Link lengths in metres; the foot's ball sits at ball_fraction from the ankle to the toe.
struct BodyProportions {
  double thigh = 0.43, shin = 0.41;  // leg length 0.84
  double ankle_height = 0.06;        // ankle above the ground standing: hip height 0.90
  double foot = 0.25, ball_fraction = 0.70;
  double torso = 0.55, head = 0.30;  // height 1.75
  double upper_arm = 0.30, forearm = 0.27;
  double shoulder_fraction = 0.90;  // along the torso from the hip
};

// A human (arms) or mech-bot (no arms, knees bending backwards) in docs/contract.md's conventions: bones
// waist, upper_back, neck, head_top, right arm, right leg, then the left duplicates.
Skeleton make_skeleton(CharacterKind kind, const BodyProportions& proportions);

Skeleton make_preset_human();        // hip 0.90, leg 0.84, height 1.75
Skeleton make_preset_mechbot();      // hip 0.75, leg 0.70, height 1.40
Skeleton make_short_legged_human();  // legs 0.50, torso 0.85
Skeleton make_long_legged_human();   // legs 1.10, torso 0.40

struct NamedSkeleton {
  std::string name;
  Skeleton skeleton;
};
// All of the above, named.
std::vector<NamedSkeleton> all_test_skeletons();

}  // namespace doodle::test
