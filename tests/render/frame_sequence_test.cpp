// Frames of an animation: how many, which camera, and that the character stays in the picture.
#include <doodle/render.hpp>
#include <gtest/gtest.h>

#include "render_fixture.hpp"

namespace doodle {
namespace {

using test::arc_doodle;
using test::standing_pose;
using test::stick_human;

// A character gliding from x0 to x1 over `duration` seconds, its feet on the ground.
AnimatedSceneView gliding(const Skeleton& skeleton, std::span<const TimedPoint> doodle, double x0, double x1,
                          double duration) {
  AnimatedSceneView view;
  view.skeleton = &skeleton;
  view.duration = duration;
  view.start_time = doodle.empty() ? 0 : doodle.front().t;
  view.doodle = doodle;
  view.sample_pose = [&skeleton, x0, x1, duration](double t, Pose& pose) {
    pose = standing_pose(skeleton, {x0 + (x1 - x0) * t / duration, 0.9});
  };
  return view;
}

TEST(FrameSequence, HasAFrameEveryOneOverFpsIncludingBothEnds) {
  EXPECT_EQ(frame_count(2.0, 30), 61);
  EXPECT_EQ(frame_count(1.0 / 3.0, 30), 11);  // 10/30 lands on the end despite rounding
  EXPECT_EQ(frame_count(0.0, 30), 1);
  EXPECT_EQ(frame_count(-1, 30), 1);
  EXPECT_EQ(frame_count(1, 0), 1);
  Skeleton skeleton = stick_human();
  auto doodle = arc_doodle(0, 2, 0.3, 0, 1.5);
  FrameSequence frames(gliding(skeleton, doodle, 0, 2, 1.5), FrameSettings{});
  EXPECT_EQ(frames.count(), 46);
  EXPECT_DOUBLE_EQ(frames.time(45), 1.5);
}

TEST(FrameSequence, AShortDoodleGetsOneStillCameraThatHoldsEveryPose) {
  Skeleton skeleton = stick_human();
  auto doodle = arc_doodle(0, 2, 0.3, 0, 1.0);
  FrameSettings settings;
  FrameSequence frames(gliding(skeleton, doodle, 0, 2, 1.0), settings);
  EXPECT_FALSE(frames.follows());
  DrawList list;
  for (int i = 0; i < frames.count(); i += 5) {
    EXPECT_EQ(frames.camera(i).center, frames.camera(0).center);
    frames.build(i, list);
    for (const auto& path : list.paths) {
      if (path.role != DrawRole::character && path.role != DrawRole::doodle) continue;
      for (Vec2 p : list.path_points(path)) {
        Vec2 px = frames.camera(i).world_to_pixel(p, settings.width, settings.height);
        EXPECT_GE(px.x, 0);
        EXPECT_LE(px.x, settings.width);
        EXPECT_GE(px.y, 0);
        EXPECT_LE(px.y, settings.height);
      }
    }
  }
}

TEST(FrameSequence, ALongDoodleIsFollowedAndTheDoodleIsPlayedAlong) {
  Skeleton skeleton = stick_human();
  auto doodle = arc_doodle(0, 40, 0.3, 0, 8.0);
  FrameSettings settings;
  settings.fps = 10;
  FrameSequence frames(gliding(skeleton, doodle, 0, 40, 8.0), settings);
  EXPECT_TRUE(frames.follows());
  DrawList list;
  for (int i = 0; i < frames.count(); ++i) {
    frames.build(i, list);
    Bounds body;
    for (const DrawPath* path : list.paths_with(DrawRole::character))
      for (Vec2 p : list.path_points(*path)) body.add(p);
    Bounds view = frames.camera(i).visible(settings.width, settings.height);
    EXPECT_GE(body.min.x, view.min.x) << "frame " << i;
    EXPECT_LE(body.max.x, view.max.x) << "frame " << i;
    EXPECT_GE(body.min.y, view.min.y);
    EXPECT_LE(body.max.y, view.max.y);
    EXPECT_GT(body.size().y * frames.camera(i).pixels_per_metre, 0.3 * settings.height);
    if (i > 0 && i + 1 < frames.count()) {
      EXPECT_FALSE(list.paths_with(DrawRole::doodle_played).empty());
      EXPECT_FALSE(list.paths_with(DrawRole::doodle).empty());
    }
  }
  FrameSettings still = settings;
  still.camera = CameraMode::fit;
  EXPECT_FALSE(FrameSequence(gliding(skeleton, doodle, 0, 40, 8.0), still).follows());
}

TEST(FrameSequence, CameraModesParse) {
  EXPECT_EQ(*parse_camera_mode("auto"), CameraMode::automatic);
  EXPECT_EQ(*parse_camera_mode("fit"), CameraMode::fit);
  EXPECT_EQ(*parse_camera_mode("follow"), CameraMode::follow);
  EXPECT_FALSE(parse_camera_mode("zoom").ok());
}

TEST(FrameSequence, NoCharacterStillRendersTheDoodle) {
  auto doodle = arc_doodle(0, 2, 0.3, 0, 1.0);
  AnimatedSceneView view;
  view.duration = 1;
  view.doodle = doodle;
  FrameSequence frames(view, FrameSettings{});
  DrawList list;
  frames.build(frames.count() - 1, list);
  EXPECT_FALSE(list.paths_with(DrawRole::doodle_played).empty());
  frames.build(1000, list);  // clamped
}

}  // namespace
}  // namespace doodle
