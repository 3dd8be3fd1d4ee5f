// Annotations that follow with a lag, exported: each gets a joint of its own at its pivot
// ("follow_N"), turned by its lag, so that its stroke moves in a glTF player as `render` draws it;
// a sketch without "follow" has no such joint.
#include <doodle/export.hpp>
#include <doodle/pipeline.hpp>
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"

namespace doodle {
namespace {

AnimatedScene ponytail(bool follow) {
  auto sketch = read_sketch_file(test::source_path("examples/ponytail.json"));
  EXPECT_TRUE(sketch) << sketch.error().text();
  if (!follow) sketch->character.follow.clear();
  auto animated = animate_scene(*sketch);
  EXPECT_TRUE(animated) << animated.error().text();
  return std::move(animated.value());
}

// The world angle of a rig joint at one sample: its rotations and its parents'.
double world_angle(const ExportRig& rig, const std::vector<double>& local, int joint) {
  double angle = 0;
  for (; joint >= 0; joint = rig.joints[size_t(joint)].parent) angle += local[size_t(joint)];
  return angle;
}

TEST(FollowExport, AFollowingAnnotationMovesOnItsOwnJointAsItIsDrawn) {
  const AnimatedScene scene = ponytail(true);
  const Skeleton& skeleton = scene.animation.skeleton();
  auto rig = build_export_rig(skeleton);
  ASSERT_TRUE(rig) << rig.error().text();
  const int joint = rig->find("follow_7");
  ASSERT_GE(joint, 0);
  EXPECT_GE(rig->find("follow_8"), 0);
  EXPECT_LT(rig->find("follow_9"), 0) << "the eye is still";
  const size_t stroke = 7;
  EXPECT_EQ(rig->carrier_of_stroke(stroke, skeleton.strokes[stroke].bone), joint);
  EXPECT_EQ(rig->carrier_of_stroke(9, skeleton.strokes[9].bone),
            rig->carrier_of_bone[size_t(skeleton.strokes[9].bone)]);

  const ExportClip clip = sample_clip(scene.animation, 30);
  const RigMotion motion = rig_motion(*rig, skeleton, clip);
  // The stroke in the reference pose, as the glTF ribbon holds it, about the joint's origin.
  const Pose reference = reference_pose(skeleton);
  const Polyline at_rest = stroke_in_pose(skeleton, reference, skeleton.strokes[stroke]);
  const Vec3 origin = rig->joints[size_t(joint)].reference;
  double most_turn = 0;
  for (size_t k = 0; k < clip.poses.size(); ++k) {
    most_turn = std::max(most_turn, std::abs(motion.local_angles[k][size_t(joint)]));
    const std::vector<Vec3> positions = rig_world_positions(*rig, motion.root_translation[k], motion.local_angles[k]);
    const double angle = world_angle(*rig, motion.local_angles[k], joint);
    const double c = std::cos(angle), s = std::sin(angle);
    const Polyline drawn = stroke_in_pose(skeleton, clip.poses[k], skeleton.strokes[stroke]);
    for (size_t i = 0; i < drawn.size(); ++i) {
      const Vec2 d{at_rest[i].x - origin.x, at_rest[i].y - origin.y};
      const Vec2 exported =
          Vec2{positions[size_t(joint)].x, positions[size_t(joint)].y} + Vec2{c * d.x - s * d.y, s * d.x + c * d.y};
      ASSERT_LT(glm::distance(exported, drawn[i]), 1e-6) << "sample " << k << ", point " << i;
    }
  }
  EXPECT_GT(most_turn, 0.1) << "radians: the joint turns with the lag";
}

TEST(FollowExport, WithoutFollowTheRigIsAsBefore) {
  const AnimatedScene scene = ponytail(false);
  auto rig = build_export_rig(scene.animation.skeleton());
  ASSERT_TRUE(rig) << rig.error().text();
  for (const RigJoint& joint : rig->joints) {
    EXPECT_EQ(joint.stroke, -1) << joint.name;
    EXPECT_NE(joint.name.rfind("follow_", 0), 0u) << joint.name;
  }
}

}  // namespace
}  // namespace doodle
