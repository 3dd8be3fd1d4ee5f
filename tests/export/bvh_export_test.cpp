// BVH export, read back with a reader written from the BVH format itself: hierarchy, channels,
// frame count and time, and forward kinematics of the motion reproducing the joints.
#include "bvh_reader.hpp"
#include "export_test_support.hpp"

namespace doodle::test {
namespace {

TEST(BvhExport, HierarchyChannelsFramesAndFrameTime) {
  const Skeleton skeleton = make_preset_human();
  const ExportClip clip = moving_clip(skeleton, 30, 1.53);
  auto text = build_bvh(skeleton, clip);
  ASSERT_TRUE(text.ok()) << text.error().text();
  BvhFile bvh = parse_bvh(*text);
  ASSERT_FALSE(bvh.joints.empty());
  EXPECT_EQ(bvh.roots, 1);
  EXPECT_EQ(bvh.joints[0].name, "hip");
  EXPECT_EQ(bvh.joints[0].channels,
            (std::vector<std::string>{"Xposition", "Yposition", "Zposition", "Zrotation", "Xrotation", "Yrotation"}));
  for (size_t j = 1; j < bvh.joints.size(); ++j)
    EXPECT_EQ(bvh.joints[j].channels, (std::vector<std::string>{"Zrotation", "Xrotation", "Yrotation"}))
        << bvh.joints[j].name;
  for (JointId id : baked_joint_ids(skeleton)) EXPECT_GE(find_joint(bvh, to_string(id)), 0) << to_string(id);
  // The hierarchy follows the bones.
  auto parent_name = [&](const std::string& name) {
    int j = find_joint(bvh, name);
    return j < 0 || bvh.joints[size_t(j)].parent < 0 ? std::string()
                                                     : bvh.joints[size_t(bvh.joints[size_t(j)].parent)].name;
  };
  EXPECT_EQ(parent_name("right_ankle"), "right_knee");
  EXPECT_EQ(parent_name("right_knee"), "right_hip");
  EXPECT_EQ(parent_name("right_hip"), "hip");
  EXPECT_EQ(parent_name("head_top"), "neck");
  EXPECT_EQ(parent_name("right_wrist"), "right_elbow");
  // Leaves end in an End Site.
  for (const char* leaf : {"head_top", "right_toe", "left_toe", "right_wrist", "left_wrist"}) {
    int j = find_joint(bvh, leaf);
    ASSERT_GE(j, 0);
    EXPECT_TRUE(bvh.joints[size_t(j)].has_end_site) << leaf;
  }
  EXPECT_EQ(bvh.frames, clip.frame_count);
  EXPECT_EQ(bvh.frames, size_t(std::floor(1.53 * 30 + 1e-6)) + 1);
  EXPECT_NEAR(bvh.frame_time, 1.0 / 30, 1e-8);
}

TEST(BvhExport, ForwardKinematicsReproducesTheJointsAtEveryFrame) {
  for (const auto& [name, skeleton] : all_test_skeletons()) {
    SCOPED_TRACE(name);
    const ExportClip clip = moving_clip(skeleton);
    BvhFile bvh = parse_bvh(build_bvh(skeleton, clip).value());
    ASSERT_EQ(bvh.frames, clip.frame_count);
    double worst = 0;
    for (size_t k = 0; k < bvh.frames; ++k) {
      auto positions = bvh_positions(bvh, k);
      auto expected = joint_positions(skeleton, clip.poses[k]);
      for (JointId id : baked_joint_ids(skeleton)) {
        const glm::dvec3 p = positions[size_t(find_joint(bvh, to_string(id)))];
        worst = std::max(worst, glm::length(Vec2{p.x, p.y} - expected[size_t(id)]));
        EXPECT_NEAR(p.z, is_far_joint(to_string(id)) ? -0.05 : 0.0, 1e-6);
      }
    }
    EXPECT_LT(worst, 1e-3);
  }
}

TEST(BvhExport, OffsetsAreThoseOfTheReferencePose) {
  const Skeleton skeleton = make_preset_human();
  BvhFile bvh = parse_bvh(build_bvh(skeleton, moving_clip(skeleton)).value());
  // Root offset zero (its channels are absolute), the shin's offset the shin straight down.
  EXPECT_EQ(bvh.joints[0].offset, glm::dvec3(0));
  const int ankle = find_joint(bvh, "right_ankle");
  ASSERT_GE(ankle, 0);
  const double shin = skeleton.bones[size_t(skeleton.bone_of(JointId::right_ankle))].length;
  EXPECT_NEAR(bvh.joints[size_t(ankle)].offset.x, 0, 1e-6);
  EXPECT_NEAR(bvh.joints[size_t(ankle)].offset.y, -shin, 1e-6);
}

TEST(BvhExport, RefusesAnEmptyClip) {
  auto text = build_bvh(make_preset_human(), ExportClip{});
  EXPECT_FALSE(text.ok());
}

}  // namespace
}  // namespace doodle::test
