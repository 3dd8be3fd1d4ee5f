// Annotations that follow their link with a lag (sdk/src/synthesis/follow.cpp): they swing behind
// the link's turns and the body's pushes, settle back at the rigid pose, the stiffer the sooner,
// and a pose is the same whatever the frame rate; still annotations and the body stay as they were.
#include <doodle/pipeline.hpp>
#include <doodle/synthesis.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "skeleton_fixtures.hpp"
#include "synthesis_fixtures.hpp"

namespace doodle::test {
namespace {

// examples/ponytail.json: the preset human's drawing with a ponytail (stroke 7, follows), a tail
// (stroke 8, follows) and an eye (stroke 9, still).
constexpr size_t kPonytail = 7, kEye = 9;

LoadedScene ponytail_scene(double stiffness = 40, double damping = 4, bool follow = true) {
  auto sketch = read_sketch_file(source_path("examples/ponytail.json"));
  EXPECT_TRUE(sketch) << sketch.error().text();
  if (!follow) sketch->character.follow.clear();
  for (StrokeFollow& one : sketch->character.follow) {
    one.stiffness = stiffness;
    one.damping = damping;
  }
  auto scene = load_scene(*sketch);
  EXPECT_TRUE(scene) << scene.error().text();
  return std::move(scene.value());
}

// The motions given, then standing until `end` seconds.
Animation animate(const Skeleton& skeleton, const std::vector<Motion>& motions, double end) {
  SynthesisOptions options;
  options.start_time = 0;
  options.end_time = end;
  auto animation = synthesize(skeleton, motions, human_programs(), options);
  EXPECT_TRUE(animation) << animation.error().text();
  return animation ? *animation : Animation();
}

Animation jump_then_stand(const Skeleton& skeleton) {
  return animate(skeleton, {make_motion("jump", 0, 1.5, 0.0, 0.9, 1.5)}, 4.0);
}

double turn_at(const Animation& animation, double t, size_t stroke) { return stroke_turn(animation.sample(t), stroke); }

// The farthest a stroke as drawn in `pose` is from the same stroke drawn rigidly.
double distance_from_rigid(const Skeleton& skeleton, const Pose& pose, size_t stroke) {
  Pose rigid = pose;
  rigid.stroke_turns.clear();
  Polyline drawn = stroke_in_pose(skeleton, pose, skeleton.strokes[stroke]);
  Polyline still = stroke_in_pose(skeleton, rigid, skeleton.strokes[stroke]);
  double farthest = 0;
  for (size_t i = 0; i < drawn.size(); ++i) farthest = std::max(farthest, glm::distance(drawn[i], still[i]));
  return farthest;
}

// The last time (sampled at 240 Hz) the stroke's lag is over `tolerance` radians.
double settle_time(const Animation& animation, size_t stroke, double tolerance) {
  double last = 0;
  for (double t = 0; t <= animation.duration(); t += 1.0 / 240)
    if (std::abs(turn_at(animation, t, stroke)) > tolerance) last = t;
  return last;
}

TEST(Follow, AFollowingAnnotationSwingsThenSettlesAtTheRigidPose) {
  LoadedScene scene = ponytail_scene();
  ASSERT_TRUE(scene.skeleton.strokes[kPonytail].follows);
  Animation animation = jump_then_stand(scene.skeleton);
  double most_turn = 0, most_away = 0;
  for (double t = 0; t <= 1.5; t += 1.0 / 60) {
    Pose pose = animation.sample(t);
    most_turn = std::max(most_turn, std::abs(stroke_turn(pose, kPonytail)));
    most_away = std::max(most_away, distance_from_rigid(scene.skeleton, pose, kPonytail));
  }
  EXPECT_GT(most_turn, 0.1) << "radians: the ponytail should swing in a jump";
  EXPECT_GT(most_away, 0.03) << "metres";
  const Pose end = animation.sample(animation.duration());
  EXPECT_LT(std::abs(stroke_turn(end, kPonytail)), 0.005);
  EXPECT_LT(distance_from_rigid(scene.skeleton, end, kPonytail), 0.002);
}

TEST(Follow, AStillAnnotationAndTheBodyStayExactlyAsTheyWere) {
  LoadedScene following = ponytail_scene(), still = ponytail_scene(40, 4, false);
  EXPECT_FALSE(following.skeleton.strokes[kEye].follows);
  Animation lagging = jump_then_stand(following.skeleton), rigid = jump_then_stand(still.skeleton);
  for (double t = 0; t <= lagging.duration(); t += 1.0 / 60) {
    const Pose a = lagging.sample(t), b = rigid.sample(t);
    EXPECT_TRUE(b.stroke_turns.empty()) << "nothing follows: no turns at all";
    ASSERT_EQ(a.world_angles, b.world_angles) << t;
    ASSERT_EQ(a.hip, b.hip) << t;
    for (size_t i = 0; i < following.skeleton.strokes.size(); ++i) {
      if (following.skeleton.strokes[i].follows) continue;
      ASSERT_EQ(stroke_turn(a, i), 0.0) << "stroke " << i << " at t = " << t;
      ASSERT_EQ(stroke_in_pose(following.skeleton, a, following.skeleton.strokes[i]),
                stroke_in_pose(still.skeleton, b, still.skeleton.strokes[i]))
          << "stroke " << i << " at t = " << t;
    }
  }
}

TEST(Follow, ItsAngleLagsTheLinksRotation) {
  // An annotation balanced on its pivot feels no push, only the head's turns: a front flip
  // (clockwise) leaves it turned counter-clockwise, behind the head, while the spin builds up.
  Skeleton skeleton = make_preset_human();
  BoundStroke antenna;
  antenna.stroke = int(skeleton.strokes.size());
  antenna.bone = skeleton.bone_of(JointId::head_top);
  antenna.is_link = false;
  antenna.pivot = {0.3, 0};
  antenna.local_points = {{0.3, -0.1}, {0.3, 0.1}};
  antenna.follows = true;
  antenna.stiffness = 40;
  antenna.damping = 4;
  skeleton.strokes.push_back(antenna);
  const size_t index = skeleton.strokes.size() - 1;
  Animation animation = animate(skeleton, {make_motion("front_flip", 0, 1.2, 0, 1.2, 1.9, 0.5, 1)}, 4.0);
  const size_t head = size_t(antenna.bone);
  const double dt = 1.0 / 240;
  double fastest = 0;
  for (double t = dt; t <= 1.2; t += dt)
    fastest = std::max(fastest, std::abs(std::remainder(animation.sample(t).world_angles[head] -
                                                            animation.sample(t - dt).world_angles[head],
                                                        2 * std::numbers::pi)) /
                                    dt);
  ASSERT_GT(fastest, 5.0) << "rad/s: the flip should spin the head";
  bool checked = false;
  for (double t = dt; t <= 1.2 && !checked; t += dt) {
    const double spin =
        std::remainder(animation.sample(t).world_angles[head] - animation.sample(t - dt).world_angles[head],
                       2 * std::numbers::pi) /
        dt;
    if (std::abs(spin) < fastest / 2) continue;
    checked = true;
    EXPECT_LT(spin, 0) << "a front flip turns clockwise";
    EXPECT_GT(turn_at(animation, t, index), 0.05) << "t = " << t << ": the antenna lags behind the head";
  }
  EXPECT_TRUE(checked);
  EXPECT_LT(std::abs(turn_at(animation, animation.duration(), index)), 0.005);
}

TEST(Follow, AStifferSpringSettlesSooner) {
  // The same damping ratio (damping / (2 sqrt(stiffness))): a swing dies out at that ratio times
  // its natural frequency, sqrt(stiffness).
  Animation soft = jump_then_stand(ponytail_scene(40, 4).skeleton);
  Animation stiff = jump_then_stand(ponytail_scene(400, 4 * std::sqrt(10.0)).skeleton);
  const double soft_settle = settle_time(soft, kPonytail, 0.01), stiff_settle = settle_time(stiff, kPonytail, 0.01);
  EXPECT_GT(soft_settle, 0.9) << "the soft ponytail still swings after the landing";
  EXPECT_LT(stiff_settle, soft_settle - 0.2);
}

TEST(Follow, APoseIsTheSameAtAnyFrameRateAndInAnyOrder) {
  Animation animation = jump_then_stand(ponytail_scene().skeleton);
  std::vector<double> at30, at60;
  for (int frame = 0; frame / 30.0 <= animation.duration(); ++frame)
    at30.push_back(turn_at(animation, frame / 30.0, kPonytail));
  for (int frame = 0; frame / 60.0 <= animation.duration(); ++frame)
    at60.push_back(turn_at(animation, frame / 60.0, kPonytail));
  ASSERT_GE(at60.size(), 2 * at30.size() - 1);
  for (size_t k = 0; k < at30.size(); ++k) ASSERT_EQ(at30[k], at60[2 * k]) << "frame " << k << " at 30 fps";
  // Backwards, and from another animation built from the same data: the same numbers.
  Animation again = jump_then_stand(ponytail_scene().skeleton);
  for (size_t k = at30.size(); k-- > 0;) ASSERT_EQ(turn_at(again, double(k) / 30.0, kPonytail), at30[k]);
}

// A time that is not a number, or before the start, samples the start; a pose reused for an empty
// animation keeps no lag of the one before.
TEST(Follow, ATimeOutsideTheAnimationAndAReusedPoseAreSafe) {
  Animation animation = jump_then_stand(ponytail_scene().skeleton);
  EXPECT_EQ(turn_at(animation, std::nan(""), kPonytail), turn_at(animation, 0, kPonytail));
  EXPECT_EQ(turn_at(animation, -5, kPonytail), turn_at(animation, 0, kPonytail));
  EXPECT_EQ(turn_at(animation, 1e9, kPonytail), turn_at(animation, animation.duration(), kPonytail));
  Pose pose;
  animation.sample_into(0.6, pose);
  ASSERT_FALSE(pose.stroke_turns.empty());
  Animation().sample_into(0.6, pose);
  EXPECT_TRUE(pose.stroke_turns.empty());
}

TEST(Follow, CharacterJsonSaysWhichAnnotationsFollow) {
  const nlohmann::json annotations = skeleton_to_json(ponytail_scene(55, 3).skeleton)["annotations"];
  ASSERT_EQ(annotations.size(), 3u);
  EXPECT_EQ(annotations[0]["stroke"], 7);
  EXPECT_EQ(annotations[0]["follow"], (nlohmann::json{{"stiffness", 55.0}, {"damping", 3.0}}));
  EXPECT_FALSE(annotations[2].contains("follow")) << "the eye is still, and says nothing new";
  EXPECT_FALSE(skeleton_to_json(ponytail_scene(40, 4, false).skeleton)["annotations"][0].contains("follow"));
}

TEST(Follow, ALinkStrokeCannotFollow) {
  auto sketch = read_sketch_file(source_path("examples/ponytail.json"));
  ASSERT_TRUE(sketch) << sketch.error().text();
  sketch->character.follow.push_back({3, 40, 6});
  auto scene = load_scene(*sketch);
  ASSERT_FALSE(scene);
  EXPECT_EQ(scene.error().text(),
            "character.follow[2].stroke: stroke 3 is a link (the first 7 strokes of a human "
            "are its links): only an annotation follows with a lag");
}

}  // namespace
}  // namespace doodle::test
