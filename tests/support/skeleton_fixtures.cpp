// Hand-built skeletons: the reference pose has bones vertical and feet horizontal, the ankle
// ankle_height above the ground, the hip at x = 0.
#include "skeleton_fixtures.hpp"

namespace doodle::test {

Skeleton make_skeleton(CharacterKind kind, const BodyProportions& p) {
  Skeleton s;
  s.kind = kind;
  const double up = kPi / 2, down = -kPi / 2, forward = 0;
  auto add = [&](JointId end, int parent, double length, double attach, double reference) {
    Bone bone;
    bone.end = end;
    bone.parent = parent;
    bone.length = length;
    bone.attach_fraction = attach;
    bone.reference_angle = bone.sketched_angle = reference;
    s.bones.push_back(bone);
    s.has_joint[size_t(end)] = true;
    return int(s.bones.size()) - 1;
  };
  int waist = add(JointId::waist, -1, 0.33 * p.torso, 1, up);
  int upper_back = add(JointId::upper_back, waist, 0.33 * p.torso, 1, up);
  int neck = add(JointId::neck, upper_back, 0.34 * p.torso, 1, up);
  add(JointId::head_top, neck, p.head, 1, up);
  const bool human = kind == CharacterKind::human;
  const double attach = (p.shoulder_fraction - 0.66) / 0.34;
  for (int side = 0; side < 2; ++side) {
    const bool right = side == 0;
    if (human) {
      int upper = add(right ? JointId::right_elbow : JointId::left_elbow, neck, p.upper_arm, attach, down);
      add(right ? JointId::right_wrist : JointId::left_wrist, upper, p.forearm, 1, down);
      s.has_joint[size_t(right ? JointId::right_shoulder : JointId::left_shoulder)] = true;
    }
    int thigh = add(right ? JointId::right_knee : JointId::left_knee, -1, p.thigh, 1, down);
    int shin = add(right ? JointId::right_ankle : JointId::left_ankle, thigh, p.shin, 1, down);
    int ball = add(right ? JointId::right_ball : JointId::left_ball, shin, p.ball_fraction * p.foot, 1, forward);
    add(right ? JointId::right_toe : JointId::left_toe, ball, (1 - p.ball_fraction) * p.foot, 1, forward);
  }
  s.has_joint[size_t(JointId::hip)] = true;
  s.leg_length = p.thigh + p.shin;
  s.hip_height = p.ankle_height + s.leg_length;
  s.height = s.hip_height + p.torso + p.head;
  // Sketched joints: the reference pose itself.
  Pose pose = reference_pose(s);
  s.sketched_joints = joint_positions(s, pose);
  return s;
}

Skeleton make_preset_human() { return make_skeleton(CharacterKind::human, {}); }

Skeleton make_preset_mechbot() {
  BodyProportions p;
  p.thigh = 0.36, p.shin = 0.34, p.ankle_height = 0.05, p.foot = 0.22, p.torso = 0.40, p.head = 0.25;
  return make_skeleton(CharacterKind::mechbot, p);
}

Skeleton make_short_legged_human() {
  BodyProportions p;
  p.thigh = 0.26, p.shin = 0.24, p.ankle_height = 0.05, p.foot = 0.2, p.torso = 0.85, p.head = 0.3;
  p.upper_arm = 0.36, p.forearm = 0.32;
  return make_skeleton(CharacterKind::human, p);
}

Skeleton make_long_legged_human() {
  BodyProportions p;
  p.thigh = 0.57, p.shin = 0.53, p.ankle_height = 0.07, p.foot = 0.28, p.torso = 0.40, p.head = 0.22;
  return make_skeleton(CharacterKind::human, p);
}

std::vector<NamedSkeleton> all_test_skeletons() {
  return {{"human", make_preset_human()},
          {"mechbot", make_preset_mechbot()},
          {"short_legs", make_short_legged_human()},
          {"long_legs", make_long_legged_human()}};
}

}  // namespace doodle::test
