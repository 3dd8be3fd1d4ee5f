// The Figure 1(c) example animated over its scene, and gestures drawn in perspective read as
// they would be side-on: what a user sees of the 3D slice (docs/scene.md).
#include <doodle/placement.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "scene_doodles.hpp"
#include "test_support.hpp"

namespace doodle {
namespace {

constexpr double kFps = 60;

using Example = test::SceneExample;

Example animate(SketchFile sketch, const Scene& scene) {
  Example out;
  out.sketch = std::move(sketch);
  auto animated = animate_in_scene(out.sketch, scene);
  EXPECT_TRUE(animated) << animated.error().text();
  if (!animated) return out;
  out.animated = std::move(animated.value());
  out.frames = out.animated.frames(kFps);
  return out;
}

const Example& figure1c() {
  static const Example example = test::animate_sketch_in_scene(test::source_path("examples/figure1c.json"), kFps);
  EXPECT_EQ(example.error, "");
  return example;
}

const std::vector<Motion>& motions_of(const Example& example) { return example.animated.animated.recognition.motions; }

// Checks that the motion at `index`, a flight, lands on the surface its gesture was drawn to end
// on: the feet stand there as they stood at the start (the joints are above the soles), within
// 2 cm of the drawn end. Returns the height of that surface.
double expect_lands_where_drawn(const Example& example, size_t index) {
  const Motion& flight = motions_of(example)[index];
  // The gesture's drawn end: where the ray through the last point of its plane meets the scene.
  const Scene& scene = example.animated.scene;
  const auto& planes = example.animated.doodle.planes;
  auto plane = std::min_element(planes.begin(), planes.end(), [&](const ScenePlane& p, const ScenePlane& q) {
    return std::abs(p.route_start + p.length() - flight.end.x) < std::abs(q.route_start + q.length() - flight.end.x);
  });
  if (plane == planes.end()) return NAN;
  const MotionPoints drawn = flatten_motion(example.sketch.motion);
  auto hit = cast_ray(scene, scene.camera.position, scene.camera.ray_direction(drawn.points[plane->last].position()));
  auto start = cast_ray(scene, scene.camera.position, scene.camera.ray_direction(drawn.points.front().position()));
  EXPECT_TRUE(hit && start);
  if (!hit || !start) return NAN;
  // The first frame after the apex with both feet on the ground.
  const Animation& animation = example.animated.animated.animation;
  auto landed = std::find_if(example.frames.begin(), example.frames.end(), [&](const PlacedFrame& f) {
    return f.motion > int(index) || (f.motion == int(index) && f.t > flight.t_apex - animation.start_time() &&
                                     animation.foot_state(f.t, 0) == FootState::planted &&
                                     animation.foot_state(f.t, 1) == FootState::planted);
  });
  EXPECT_NE(landed, example.frames.end());
  if (landed == example.frames.end()) return NAN;
  auto ankles = [](const PlacedFrame& f) {
    return (f.joints[size_t(JointId::right_ankle)] + f.joints[size_t(JointId::left_ankle)]) / 2.0;
  };
  const double standing = ankles(example.frames.front()).y - start->point.y;
  Vec3 feet = ankles(*landed);
  EXPECT_NEAR(feet.y - hit->point.y, standing, 0.02) << flight.type << " " << index << ": the feet stand where it landed";
  EXPECT_LT(std::hypot(feet.x - hit->point.x, feet.z - hit->point.z), 0.02)
      << flight.type << " " << index << ": the feet land where the gesture was drawn to end";
  return hit->point.y;
}

// The deepest any baked joint goes inside the proxies over the whole animation, and where.
double deepest_joint(const Example& example, std::string& where) {
  const Scene& scene = example.animated.scene;
  const auto ids = baked_joint_ids(example.animated.animated.animation.skeleton());
  double deepest = 0;
  for (const PlacedFrame& frame : example.frames)
    for (JointId id : ids) {
      Penetration p = deepest_penetration(scene, frame.joints[size_t(id)]);
      if (p.depth > deepest)
        deepest = p.depth, where = std::string(to_string(id)) + " at t = " + std::to_string(frame.t) + " in " +
                                   scene.solids[p.solid].name;
    }
  return deepest;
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
  double roof = expect_lands_where_drawn(example, size_t(leap - motions.begin()));
  EXPECT_GE(roof, 1.5) << "the example's roof is at least 1.5 m up";
}

TEST(Figure1c, NoBodyPointInsideTheProxyGeometry) {
  std::string where;
  EXPECT_LE(deepest_joint(figure1c(), where), 0.005) << where;
}

// Generated streets: a box of random size and height, a route that turns towards it, a leap onto
// it and one off, each drawn clearing the edge it passes by a metre.
TEST(GeneratedScenes, LeapsLandOnTheirRoofsAndNothingGoesInside) {
  auto rng = test::seeded_rng(2004);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int trial = 0; trial < 6; ++trial) {
    const double front = 6 + 2 * unit(rng), width = 3 + 2 * unit(rng), height = 0.5 + 1.3 * unit(rng);
    const double lane = -1.5 + unit(rng), start_z = lane + 1.5 * (unit(rng) - 0.5);
    std::string box = "{\"type\": \"box\", \"name\": \"block\", \"min\": [" + std::to_string(front) + ", 0, -3], \"max\": [" +
                      std::to_string(front + width) + ", " + std::to_string(height) + ", 0.5]}";
    auto scene = parse_scene(test::scene_text({front - 2, 4.5 + unit(rng), 15}, {front, 1, 0}, box));
    ASSERT_TRUE(scene) << scene.error().text();
    std::vector<test::SceneGesture> gestures;
    Vec3 at{0, 0, start_z};
    auto step_to = [&](Vec3 to) {  // walking steps of at most 0.8 m
      const int steps = int(std::ceil(std::hypot(to.x - at.x, to.z - at.z) / 0.8));
      for (int k = 0; k < steps; ++k) {
        Vec3 next = at + (to - at) * (1.0 / (steps - k));
        gestures.push_back({at, next, 0.25, 0.5});
        at = next;
      }
    };
    auto leap_to = [&](Vec3 to, double bump) {
      gestures.push_back({at, to, bump, 1.1});
      at = to;
    };
    step_to({front - 1.0, 0, lane});
    leap_to({front + 1.2, height, lane}, height / 2 + 1.6);
    step_to({front + width - 0.6, height, lane});
    leap_to({front + width + 2.2, 0, lane}, height / 2 + 1.4);
    gestures.push_back({at, at, 0, 0.8});  // the pen held still: a stand, the landing played out
    SketchFile sketch;
    sketch.character.preset = "human";
    sketch.motion = {test::draw_over_scene(scene->camera, gestures)};
    Example example = animate(sketch, *scene);
    const auto& motions = motions_of(example);
    std::vector<size_t> leaps;
    for (size_t k = 0; k < motions.size(); ++k)
      if (motions[k].type == "leap") leaps.push_back(k);
    ASSERT_EQ(leaps.size(), 2u) << "trial " << trial;
    EXPECT_NEAR(expect_lands_where_drawn(example, leaps[0]), height, 0.01) << "trial " << trial;
    EXPECT_NEAR(expect_lands_where_drawn(example, leaps[1]), 0, 0.01) << "trial " << trial;
    std::string where;
    EXPECT_LE(deepest_joint(example, where), 0.005) << "trial " << trial << ": " << where;
  }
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

TEST(PlacedFrames, TheExamplesFramesPassAndAFarOffOrNotANumberJointIsRefusedWithItsTime) {
  std::vector<PlacedFrame> frames = figure1c().frames;
  ASSERT_GT(frames.size(), 10u);
  auto example = check_placed_frames(frames);
  EXPECT_TRUE(example.ok()) << example.error().text();
  for (double wrong : {2 * kFarthestPosition, double(NAN), double(INFINITY)}) {
    std::vector<PlacedFrame> broken = frames;
    broken[10].joints[size_t(JointId::left_wrist)].z = wrong;
    auto checked = check_placed_frames(broken);
    ASSERT_FALSE(checked) << wrong;
    std::ostringstream t;
    t << "t = " << broken[10].t << " s (motion " << broken[10].motion << ")";
    EXPECT_NE(checked.error().text().find(t.str()), std::string::npos) << checked.error().text();
  }
}

TEST(PlacedFrames, BakeJsonTextIsTheDocumentsDumpWithXyz) {
  const Example& example = figure1c();
  const Animation& animation = example.animated.animated.animation;
  std::string text;
  write_bake_json(animation, example.frames, kFps, [&](std::string_view piece) { text += piece; });
  EXPECT_EQ(text, dump_json(placed_bake_to_json(animation, example.frames, kFps)));
  EXPECT_NE(text.find("\"hip\":["), std::string::npos);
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
