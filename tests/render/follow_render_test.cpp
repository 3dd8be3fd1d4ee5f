// Annotations that follow with a lag as drawn (build_scene) and rendered (`doodle render`): the
// lagging ponytail of examples/ponytail.json is drawn turned about its pivot, the eye as before,
// and a bad "follow" is refused with the file and the place.
#include <doodle/pipeline.hpp>
#include <doodle/render.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "test_support.hpp"

namespace doodle {
namespace {

constexpr int kPonytail = 7, kEye = 9;

const DrawPath* annotation_path(const DrawList& list, int stroke) {
  for (const auto& path : list.paths)
    if (path.role == DrawRole::annotation && path.source == stroke) return &path;
  return nullptr;
}

double farthest_apart(std::span<const Vec2> a, std::span<const Vec2> b) {
  double farthest = 0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) farthest = std::max(farthest, glm::distance(a[i], b[i]));
  return a.size() == b.size() ? farthest : INFINITY;
}

TEST(FollowRender, TheLaggingAnnotationIsDrawnTurnedAndTheStillOneAsBefore) {
  auto sketch = read_sketch_file(test::source_path("examples/ponytail.json"));
  ASSERT_TRUE(sketch) << sketch.error().text();
  auto animated = animate_scene(*sketch);
  ASSERT_TRUE(animated) << animated.error().text();
  const Animation& animation = animated->animation;
  const Skeleton& skeleton = animation.skeleton();
  // The moment the ponytail lags most.
  double when = 0, most = 0;
  for (double t = 0; t <= animation.duration(); t += 1.0 / 60)
    if (double turn = std::abs(stroke_turn(animation.sample(t), kPonytail)); turn > most) {
      most = turn;
      when = t;
    }
  ASSERT_GT(most, 0.1);
  Pose pose = animation.sample(when), rigid = pose;
  rigid.stroke_turns.clear();
  auto draw = [&](const Pose& drawn_pose) {
    SceneInput input;
    input.skeleton = &skeleton;
    input.pose = &drawn_pose;
    return build_scene(input);
  };
  const DrawList lagging = draw(pose), still = draw(rigid);
  ASSERT_NE(annotation_path(lagging, kPonytail), nullptr);
  auto drawn = lagging.path_points(*annotation_path(lagging, kPonytail));
  Polyline expected = stroke_in_pose(skeleton, pose, skeleton.strokes[kPonytail]);
  EXPECT_LT(farthest_apart(drawn, expected), 1e-9);
  EXPECT_GT(farthest_apart(drawn, still.path_points(*annotation_path(still, kPonytail))), 0.03)
      << "metres: the ponytail is drawn where its lag puts it";
  EXPECT_EQ(farthest_apart(lagging.path_points(*annotation_path(lagging, kEye)),
                           still.path_points(*annotation_path(still, kEye))),
            0.0);
  // The pivot stays where the rigid ponytail hangs from the head.
  const Vec2 pivot_drawn = drawn.front(), pivot_still = still.path_points(*annotation_path(still, kPonytail)).front();
  EXPECT_LT(glm::distance(pivot_drawn, pivot_still), 0.03);
}

TEST(FollowRender, ABadFollowIsRefusedWithTheFileAndThePlace) {
  auto folder = test::scratch_folder("follow_render");
  std::string text = test::read_text(test::source_path("examples/ponytail.json"));
  const std::string key = "\"stroke\": 7";
  ASSERT_NE(text.find(key), std::string::npos);
  text.replace(text.find(key), key.size(), "\"stroke\": 2");
  const std::string file = (folder / "link_follows.json").string();
  std::ofstream(file) << text;
  std::string output;
  EXPECT_EQ(
      test::run_argv({test::doodle_executable(), "render", file, "-o", (folder / "out.png").string(), "--onion", "4"},
                     &output, true),
      1);
  EXPECT_NE(output.find("link_follows.json: character.follow[0].stroke: stroke 2 is a link"), std::string::npos)
      << output;
  EXPECT_FALSE(std::filesystem::exists(folder / "out.png"));
}

}  // namespace
}  // namespace doodle
