// The export rig: joints named like bake's, parents first, constant offsets, and forward
// kinematics of its rotations reproducing the skeleton's joints in any pose.
#include "export_test_support.hpp"

#include <set>

namespace doodle::test {
namespace {

TEST(ExportRig, HasEveryBakedJointByNameWithTheHipAsRoot) {
  for (const auto& [name, skeleton] : all_test_skeletons()) {
    SCOPED_TRACE(name);
    auto rig = build_export_rig(skeleton);
    ASSERT_TRUE(rig.ok()) << rig.error().text();
    EXPECT_EQ(rig->joints[0].name, "hip");
    EXPECT_EQ(rig->joints[0].parent, -1);
    for (JointId id : baked_joint_ids(skeleton)) EXPECT_GE(rig->find(to_string(id)), 0) << to_string(id);
    std::set<std::string> names;
    for (size_t j = 0; j < rig->joints.size(); ++j) {
      EXPECT_TRUE(names.insert(rig->joints[j].name).second) << "two joints named " << rig->joints[j].name;
      if (j > 0) {
        EXPECT_LT(rig->joints[j].parent, int(j)) << "parents come first";
      }
    }
    // Three bones leave the hip: the hip carries the torso, the sockets the thighs.
    EXPECT_GE(rig->find("right_hip"), 0);
    EXPECT_GE(rig->find("left_hip"), 0);
    for (size_t b = 0; b < skeleton.bones.size(); ++b) EXPECT_GE(rig->carrier_of_bone[b], 0);
  }
}

TEST(ExportRig, MechbotHasNoArms) {
  auto rig = build_export_rig(make_preset_mechbot());
  ASSERT_TRUE(rig.ok());
  EXPECT_LT(rig->find("right_shoulder"), 0);
  EXPECT_LT(rig->find("left_wrist"), 0);
  EXPECT_GE(rig->find("left_toe"), 0);
}

TEST(ExportRig, FarLimbsSitBehind) {
  auto rig = build_export_rig(make_preset_human());
  ASSERT_TRUE(rig.ok());
  for (const RigJoint& joint : rig->joints)
    EXPECT_DOUBLE_EQ(joint.reference.z, is_far_joint(joint.name) ? -0.05 : 0.0) << joint.name;
}

TEST(ExportRig, ForwardKinematicsReproducesEveryPose) {
  for (const auto& [name, skeleton] : all_test_skeletons()) {
    SCOPED_TRACE(name);
    auto rig = build_export_rig(skeleton);
    ASSERT_TRUE(rig.ok());
    const ExportClip clip = moving_clip(skeleton);
    const RigMotion motion = rig_motion(*rig, skeleton, clip);
    ASSERT_EQ(motion.local_angles.size(), clip.times.size());
    double worst = 0;
    for (size_t k = 0; k < clip.times.size(); ++k) {
      auto expected = joint_positions(skeleton, clip.poses[k]);
      auto got = rig_world_positions(*rig, motion.root_translation[k], motion.local_angles[k]);
      for (JointId id : baked_joint_ids(skeleton)) {
        const Vec3 p = got[size_t(rig->find(to_string(id)))];
        worst = std::max(worst, glm::length(Vec2{p.x, p.y} - expected[size_t(id)]));
      }
    }
    EXPECT_LT(worst, 1e-9);
  }
}

TEST(ExportRig, ReferencePoseHasEveryRotationAtZero) {
  const Skeleton skeleton = make_preset_human();
  auto rig = build_export_rig(skeleton);
  ASSERT_TRUE(rig.ok());
  ExportClip clip;
  clip.times = {0};
  clip.poses = {reference_pose(skeleton)};
  clip.frame_count = 1;
  const RigMotion motion = rig_motion(*rig, skeleton, clip);
  for (double angle : motion.local_angles[0]) EXPECT_NEAR(angle, 0, 1e-12);
  auto positions = rig_world_positions(*rig, motion.root_translation[0], motion.local_angles[0]);
  for (size_t j = 0; j < rig->joints.size(); ++j)
    EXPECT_LT(glm::length(positions[j] - rig->joints[j].reference), 1e-12) << rig->joints[j].name;
}

TEST(ExportRig, RotationsAreUnwrappedOverTime) {
  const Skeleton skeleton = make_preset_human();
  auto rig = build_export_rig(skeleton);
  ASSERT_TRUE(rig.ok());
  ExportClip clip = moving_clip(skeleton);
  // Hand the angles over wrapped into [-pi, pi): the rig must still turn smoothly.
  for (Pose& pose : clip.poses)
    for (double& a : pose.world_angles) a = std::remainder(a, 2 * kPi);
  const RigMotion motion = rig_motion(*rig, skeleton, clip);
  double root_total = 0;
  for (size_t k = 1; k < motion.local_angles.size(); ++k) {
    for (size_t j = 0; j < rig->joints.size(); ++j)
      EXPECT_LT(std::abs(motion.local_angles[k][j] - motion.local_angles[k - 1][j]), 0.5) << rig->joints[j].name;
    root_total += motion.local_angles[k][0] - motion.local_angles[k - 1][0];
  }
  // The hip carries the torso: over the clip it turns the whole -1.5 turns plus its own swing.
  EXPECT_NEAR(root_total, -3 * kPi + 0.6 * std::sin(2.1 * clip.duration), 1e-9);
}

TEST(ExportRig, RefusesASkeletonWithoutBones) {
  Skeleton empty;
  auto rig = build_export_rig(empty);
  ASSERT_FALSE(rig.ok());
  EXPECT_NE(rig.error().text().find("no bones"), std::string::npos);
}

TEST(ExportClip, SamplesAtBakesFrameTimesAndEndsAtTheDuration) {
  // An animation without data has duration 0: one frame at t = 0.
  Animation still;
  ExportClip clip = sample_clip(still, 60);
  EXPECT_EQ(clip.frame_count, bake(still, 60).size());
  ASSERT_EQ(clip.times.size(), 1u);
  EXPECT_EQ(clip.times[0], 0);
}

TEST(ExportFormat, ByExtension) {
  EXPECT_EQ(export_format_for_path("a/b.glb"), ExportFormat::glb);
  EXPECT_EQ(export_format_for_path("B.GLTF"), ExportFormat::gltf);
  EXPECT_EQ(export_format_for_path("walk.Bvh"), ExportFormat::bvh);
  EXPECT_FALSE(export_format_for_path("walk.fbx").has_value());
  EXPECT_FALSE(export_format_for_path("dir.glb/walk").has_value());
  EXPECT_FALSE(export_format_for_path("walk").has_value());
}

}  // namespace
}  // namespace doodle::test
