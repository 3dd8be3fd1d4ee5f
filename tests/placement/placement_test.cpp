// The Figure 1(c) example animated over its scene, and gestures drawn in perspective read as
// they would be side-on: what a user sees of the 3D slice (docs/scene.md).
#include <doodle/placement.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scene_doodles.hpp"
#include "test_support.hpp"

namespace doodle {
namespace {

constexpr double kFps = 60;

struct Example {
  SketchFile sketch;
  AnimatedInScene animated;
  std::vector<PlacedFrame> frames;
};

const Example& figure1c() {
  static const Example example = [] {
    Example out;
    std::string path = test::source_path("examples/figure1c.json");
    auto sketch = read_sketch_file(path);
    EXPECT_TRUE(sketch) << sketch.error().text();
    out.sketch = sketch.value();
    auto scene_path = resolve_scene_path(path, out.sketch.scene);
    EXPECT_TRUE(scene_path) << scene_path.error().text();
    auto scene = read_scene_file(scene_path.value());
    EXPECT_TRUE(scene) << scene.error().text();
    auto animated = animate_in_scene(out.sketch, scene.value());
    EXPECT_TRUE(animated) << animated.error().text();
    out.animated = std::move(animated.value());
    out.frames = out.animated.frames(kFps);
    return out;
  }();
  return example;
}

const std::vector<Motion>& motions_of(const Example& example) { return example.animated.animated.recognition.motions; }

double highest_corner(const ProxySolid& solid) {
  double top = -INFINITY;
  for (const Vec3& c : solid.corners) top = std::max(top, c.y);
  return top;
}

TEST(Figure1c, IsRecognizedAsDrawn) {
  std::vector<std::string> types;
  for (const Motion& m : motions_of(figure1c())) types.push_back(m.type);
  const std::vector<std::string> drawn = {"walk", "walk", "walk", "walk", "front_flip", "walk", "walk", "walk", "leap",
                                          "walk", "walk", "walk", "walk", "leap", "stand"};
  EXPECT_EQ(types, drawn);
}

TEST(Figure1c, LandsOnTheRoofWhereItWasDrawn) {
  const Example& example = figure1c();
  const auto& motions = motions_of(example);
  auto leap = std::find_if(motions.begin(), motions.end(), [](const Motion& m) { return m.type == "leap"; });
  ASSERT_NE(leap, motions.end());
  size_t index = size_t(leap - motions.begin());
  // The gesture's drawn end: where the ray through the last point of its plane meets the scene.
  const Scene& scene = example.animated.scene;
  const auto& planes = example.animated.doodle.planes;
  auto plane = std::min_element(planes.begin(), planes.end(), [&](const ScenePlane& p, const ScenePlane& q) {
    return std::abs(p.route_start + p.length() - leap->end.x) < std::abs(q.route_start + q.length() - leap->end.x);
  });
  ASSERT_NE(plane, planes.end());
  const TimedPoint drawn_end = flatten_motion(example.sketch.motion).points[plane->last];
  auto hit = cast_ray(scene, scene.camera.position, scene.camera.ray_direction(drawn_end.position()));
  ASSERT_TRUE(hit);
  const double roof = highest_corner(scene.solids[hit->solid]);
  ASSERT_GE(roof, 1.5) << "the example's roof is at least 1.5 m up";
  EXPECT_NEAR(hit->point.y, roof, 0.01);
  // The first frame after the leap with both feet on the roof.
  const Animation& animation = example.animated.animated.animation;
  auto landed = std::find_if(example.frames.begin(), example.frames.end(), [&](const PlacedFrame& f) {
    return f.motion > int(index) || (f.motion == int(index) && f.t > leap->t_apex - animation.start_time() &&
                                     animation.foot_state(f.t, 0) == FootState::planted &&
                                     animation.foot_state(f.t, 1) == FootState::planted);
  });
  ASSERT_NE(landed, example.frames.end());
  // The feet stand on the roof as they stood on the street at the start (the joints are above
  // the soles), at the end the gesture was drawn to.
  auto ankles = [](const PlacedFrame& f) {
    return (f.joints[size_t(JointId::right_ankle)] + f.joints[size_t(JointId::left_ankle)]) / 2.0;
  };
  const Vec2 first_point = example.sketch.motion.front().front().position();
  auto start = cast_ray(scene, scene.camera.position, scene.camera.ray_direction(first_point));
  ASSERT_TRUE(start);
  const double street = start->point.y;
  const double standing = ankles(example.frames.front()).y - street;
  Vec3 feet = ankles(*landed);
  EXPECT_NEAR(feet.y - roof, standing, 0.02) << "the feet stand on the roof";
  EXPECT_LT(std::hypot(feet.x - hit->point.x, feet.z - hit->point.z), 0.02)
      << "the feet land where the gesture was drawn to end";
}

TEST(Figure1c, NoBodyPointInsideTheProxyGeometry) {
  const Example& example = figure1c();
  const Scene& scene = example.animated.scene;
  const auto ids = baked_joint_ids(example.animated.animated.animation.skeleton());
  double deepest = 0;
  std::string where;
  for (const PlacedFrame& frame : example.frames) {
    for (JointId id : ids) {
      Penetration p = deepest_penetration(scene, frame.joints[size_t(id)]);
      if (p.depth > deepest) deepest = p.depth, where = std::string(to_string(id)) + " at t = " + std::to_string(frame.t) +
                                                       " in " + scene.solids[p.solid].name;
    }
  }
  EXPECT_LE(deepest, 0.005) << where;
}

TEST(Figure1c, FlipsThroughTheWindow) {
  // While the body is in the wall's thickness, it is in the window's opening: no joint inside.
  const Example& example = figure1c();
  const auto& motions = motions_of(example);
  auto flip = std::find_if(motions.begin(), motions.end(), [](const Motion& m) { return m.type == "front_flip"; });
  ASSERT_NE(flip, motions.end());
  const Scene& scene = example.animated.scene;
  int crossing = 0;
  for (const PlacedFrame& frame : example.frames) {
    if (frame.motion != int(flip - motions.begin())) continue;
    const Vec3& hip = frame.joints[size_t(JointId::hip)];
    bool in_wall_span = false;
    for (const ProxySolid& solid : scene.solids) {
      if (solid.name != "wall") continue;
      Vec3 lo{INFINITY}, hi{-INFINITY};
      for (const Vec3& c : solid.corners) lo = glm::min(lo, c), hi = glm::max(hi, c);
      in_wall_span |= hip.x >= lo.x && hip.x <= hi.x;
    }
    crossing += in_wall_span;
  }
  EXPECT_GT(crossing, 0) << "the flip passes the wall";
}

TEST(Figure1c, HeadingTurnsSmoothlyAndFollowsTheTravel) {
  const Example& example = figure1c();
  auto lateral_angle = [](const PlacedFrame& f) {
    Vec3 across = f.joints[size_t(JointId::right_shoulder)] - f.joints[size_t(JointId::left_shoulder)];
    return std::atan2(across.z, across.x);
  };
  double largest = 0;
  for (size_t k = 1; k < example.frames.size(); ++k) {
    double turn = std::remainder(lateral_angle(example.frames[k]) - lateral_angle(example.frames[k - 1]), 2 * kPi);
    largest = std::max(largest, std::abs(turn) * 180 / kPi);
  }
  EXPECT_LE(largest, 15.0) << "degrees between two frames at 60 fps";
  // At the end of each travelling motion, the body faces the way that gesture went.
  const auto& motions = motions_of(example);
  const SceneDoodle& doodle = example.animated.doodle;
  const double start = example.animated.animated.animation.start_time();
  for (const Motion& m : motions) {
    if (std::abs(m.end.x - m.start.x) < 0.3) continue;
    double t = m.t1 - start;
    Vec3 way = doodle.route_direction((m.start.x + m.end.x) / 2);
    Vec3 facing{std::cos(example.animated.placement.heading(t)), 0, -std::sin(example.animated.placement.heading(t))};
    EXPECT_GT(glm::dot(way, facing), std::cos(5 * kPi / 180)) << m.type << " ending at t = " << t;
  }
}

TEST(Figure1c, FeetAreLeftAndRightOfThePlane) {
  const Example& example = figure1c();
  const PlacedFrame& standing = example.frames.back();
  Vec3 apart = standing.joints[size_t(JointId::right_ankle)] - standing.joints[size_t(JointId::left_ankle)];
  double offset = example.animated.animated.scene.vocabulary->scene_thresholds.foot_offset;
  EXPECT_NEAR(std::hypot(apart.x, apart.z), 2 * offset, 0.05);
}

using test::SceneGesture;

// The same gestures read over a street seen from 12 m and drawn side-on in a 2D sketch.
struct ReadBothWays {
  std::vector<Motion> perspective, side_on;
};
ReadBothWays read_both_ways(const std::vector<SceneGesture>& gestures) {
  ReadBothWays out;
  auto scene = parse_scene(test::scene_text({0, 3, 12}, {0, 1, 0}, ""));
  EXPECT_TRUE(scene) << scene.error().text();
  if (!scene) return out;
  SketchFile in_scene, side_on;
  in_scene.character.preset = side_on.character.preset = "human";
  in_scene.motion = {test::draw_over_scene(scene->camera, gestures)};
  side_on.motion = {test::draw_side_on(gestures)};
  auto perspective = animate_in_scene(in_scene, *scene);
  EXPECT_TRUE(perspective) << perspective.error().text();
  auto flat = animate_scene(side_on);
  EXPECT_TRUE(flat) << flat.error().text();
  if (perspective) out.perspective = perspective->animated.recognition.motions;
  if (flat) out.side_on = flat->recognition.motions;
  return out;
}

TEST(SceneRecognition, HeightsDrawnInPerspectiveMatchThoseDrawnSideOn) {
  // Two steps and a jump, travelling diagonally away from the camera.
  Vec3 a{-4, 0, 2}, b{-3, 0, 1}, c{-2, 0, 0}, d{0.5, 0, -2.5};
  ReadBothWays read = read_both_ways({{a, b, 0.2, 0.5}, {b, c, 0.2, 0.5}, {c, d, 1.2, 1.0}});
  ASSERT_EQ(read.perspective.size(), read.side_on.size());
  ASSERT_FALSE(read.side_on.empty());
  for (size_t k = 0; k < read.side_on.size(); ++k) {
    EXPECT_EQ(read.perspective[k].type, read.side_on[k].type) << "motion " << k;
    EXPECT_NEAR(read.perspective[k].height, read.side_on[k].height, 0.02) << "motion " << k << " (" << read.side_on[k].type << ")";
  }
}

TEST(SceneRecognition, UpAndDownInPlaceIsAStomp) {
  // Figure 10a: straight up and down at one place, which seen in 3D could also be two slides
  // towards and away from the camera, is the stomp it is side-on.
  ReadBothWays read = read_both_ways({{{-1, 0, 0}, {-1, 0, 0}, 0.3, 0.6}});
  ASSERT_FALSE(read.side_on.empty());
  ASSERT_EQ(read.side_on.front().type, "stomp_in_place");
  ASSERT_FALSE(read.perspective.empty());
  EXPECT_EQ(read.perspective.front().type, "stomp_in_place");
}

}  // namespace
}  // namespace doodle
