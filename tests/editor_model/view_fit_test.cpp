// What the canvas shows (issue 15, item 5): a document opens with its doodle and its character,
// start and end, in view; Fit does the same later; a resize keeps the ground in view.
#include "app/model/view_fit.hpp"

#include "app/model/document.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace doodle::editor {
namespace {

constexpr double kW = 880, kH = 512;  // the canvas of the default 1280 x 720 window

bool inside(const Bounds& inner, const Bounds& outer) {
  return inner.min.x >= outer.min.x && inner.max.x <= outer.max.x && inner.min.y >= outer.min.y &&
         inner.max.y <= outer.max.y;
}

// `count` walking steps of `step` metres, one stroke.
TimedStroke steps(int count, double step) {
  TimedStroke stroke;
  for (int i = 0; i < count; ++i)
    for (int k = (i == 0 ? 0 : 1); k <= 20; ++k)
      stroke.push_back({(i + k / 20.0) * step, 0.15 * std::sin(kPi * k / 20.0), (i + k / 20.0) * 0.5});
  return stroke;
}

TEST(ViewFit, ANewDocumentOpensWithTheDefaultView) {
  Document document;
  Camera2D fitted = fit_view(content_bounds(document.scene()), kW, kH);
  Camera2D home = default_view(kW, kH);
  EXPECT_DOUBLE_EQ(fitted.pixels_per_metre, home.pixels_per_metre);
  EXPECT_DOUBLE_EQ(fitted.center.x, home.center.x);
  EXPECT_DOUBLE_EQ(fitted.center.y, home.center.y);
  // The character at x = 0 and the ground are in it.
  Bounds shown = home.visible(int(kW), int(kH));
  EXPECT_LT(shown.min.x, -0.5);
  EXPECT_TRUE(ground_in_view(home, kW, kH));
}

TEST(ViewFit, ALongDoodleAndTheCharactersEndAreInView) {
  Document document;
  document.apply(edit::AddMotionStroke{steps(12, 0.7)});  // 8.4 m: beyond the default view's 5.8 m
  ASSERT_FALSE(document.scene().recognition.motions.empty());
  Bounds content = content_bounds(document.scene());
  EXPECT_GT(content.max.x, 8.3) << "the doodle's end is content";
  EXPECT_GT(content.max.y, 1.6) << "the character's height is content";
  EXPECT_FALSE(inside(content, default_view(kW, kH).visible(int(kW), int(kH))))
      << "the default view does not show it all (the test would pass without Fit)";
  Camera2D fitted = fit_view(content, kW, kH);
  EXPECT_TRUE(inside(content, fitted.visible(int(kW), int(kH))));
  EXPECT_TRUE(ground_in_view(fitted, kW, kH));
}

TEST(ViewFit, ShrinkingTheWindowKeepsTheGroundInView) {
  Camera2D home = default_view(kW, kH);
  for (auto [w, h] : {std::pair{500.0, 240.0}, {880.0, 120.0}, {300.0, 512.0}, {1600.0, 900.0}}) {
    Camera2D resized = resized_view(home, kW, kH, w, h);
    EXPECT_TRUE(ground_in_view(resized, w, h)) << w << " x " << h;
    // The same height of the world in view, so the character stays whole.
    EXPECT_NEAR(h / resized.pixels_per_metre, kH / home.pixels_per_metre, 1e-9) << w << " x " << h;
    // The character at x = 0 stays in view.
    Bounds shown = resized.visible(int(w), int(h));
    EXPECT_LT(shown.min.x, 0) << w << " x " << h;
    EXPECT_GT(shown.max.x, 0.3) << w << " x " << h;
  }
  // Without the resize rule the ground goes: the same camera in a shorter canvas.
  EXPECT_FALSE(ground_in_view(home, kW, 240));
}

TEST(ViewFit, AGroundPannedAwayComesBackOnResize) {
  Camera2D up = default_view(kW, kH);
  up.center.y += 10;
  ASSERT_FALSE(ground_in_view(up, kW, kH));
  EXPECT_TRUE(ground_in_view(resized_view(up, kW, kH, 600, 300), 600, 300));
}

// Playing the long doodle with Follow on: the character stays in view to its end, and the view
// does not move while the character is in its middle.
TEST(ViewFit, FollowingKeepsThePlayingCharacterInView) {
  Document document;
  document.apply(edit::AddMotionStroke{steps(12, 0.7)});
  ASSERT_TRUE(document.scene().animation);
  Camera2D camera = default_view(kW, kH);
  const Camera2D start = camera;
  document.replay();
  Pose pose;
  bool left_the_start_view = false;
  while (document.tick(1.0 / 60, 0)) {
    ASSERT_TRUE(document.current_pose(pose));
    camera = followed_view(camera, pose.hip.x, kW);
    Bounds shown = camera.visible(int(kW), int(kH));
    EXPECT_GT(pose.hip.x, shown.min.x + 0.5) << "t " << document.playback.time;
    EXPECT_LT(pose.hip.x, shown.max.x - 0.5) << "t " << document.playback.time;
    if (pose.hip.x > start.visible(int(kW), int(kH)).max.x) left_the_start_view = true;
  }
  EXPECT_TRUE(left_the_start_view) << "the test needs a character that walks out of the first view";
  Camera2D still = followed_view(start, start.center.x + 0.1, kW);
  EXPECT_EQ(still.center.x, start.center.x) << "no jitter while the character is near the middle";
}

}  // namespace
}  // namespace doodle::editor
