// Back-projection (paper 4.4): gestures drawn over the camera's view are cut where they were
// drawn, land on the proxy surfaces they were drawn on, and lie in their vertical planes; what
// cannot be read (the sky, a wall's face, a gesture towards the camera) is refused with its place.
#include <doodle/scene.hpp>
#include <gtest/gtest.h>

#include <cmath>

#include "scene_doodles.hpp"

namespace doodle {
namespace {

using test::SceneGesture;

// A street seen from 12 m with a building whose roof is 1.6 m up at x 2..5.
constexpr double kRoof = 1.6;
Scene street() {
  auto scene = parse_scene(test::scene_text({0, 3, 12}, {0, 1, 0},
                                            R"({"type": "box", "name": "building", "min": [2, 0, -3], "max": [5, 1.6, 1]})"));
  EXPECT_TRUE(scene) << scene.error().text();
  return scene ? scene.value() : Scene{};
}

// Distance from p to the nearest surface of the street, computed here on its own: the ground
// outside the building's footprint, the building's box anywhere.
double distance_to_surfaces(const Vec3& p) {
  const Vec3 lo{2, 0, -3}, hi{5, kRoof, 1};
  Vec3 outside = glm::max(glm::max(lo - p, p - hi), Vec3{0});
  double inside = std::min({p.x - lo.x, hi.x - p.x, p.y - lo.y, hi.y - p.y, p.z - lo.z, hi.z - p.z});
  double box = glm::length(outside) > 0 ? glm::length(outside) : std::abs(inside);
  bool over_footprint = p.x > lo.x && p.x < hi.x && p.z > lo.z && p.z < hi.z;
  return over_footprint ? box : std::min(box, std::abs(p.y));
}

std::vector<SceneGesture> steps(Vec3 from, Vec3 to, int count) {
  std::vector<SceneGesture> out;
  for (int k = 0; k < count; ++k)
    out.push_back({from + (to - from) * (double(k) / count), from + (to - from) * (double(k + 1) / count), 0.25, 0.5});
  return out;
}

Result<SceneDoodle> project(const Scene& scene, const std::vector<SceneGesture>& gestures) {
  return back_project(scene, {test::draw_over_scene(scene.camera, gestures)}, SceneThresholds{}, 0.1);
}

TEST(SceneCamera, RaysAndProjectionAreInverse) {
  Scene scene = street();
  for (double x = -1.5; x <= 1.5; x += 0.25)
    for (double y = -0.9; y <= 0.9; y += 0.3) {
      Vec3 along = scene.camera.position + 7.0 * scene.camera.ray_direction({x, y});
      Vec2 image = scene.camera.project(along);
      EXPECT_NEAR(image.x, x, 1e-9);
      EXPECT_NEAR(image.y, y, 1e-9);
    }
}

TEST(BackProjection, GestureEndsLandOnTheSurfacesTheyWereDrawnOn) {
  Scene scene = street();
  std::vector<SceneGesture> gestures = steps({-4, 0, 0}, {-1.6, 0, 0}, 3);
  gestures.push_back({{-1.6, 0, 0}, {3.2, kRoof, 0}, 1.8, 1.0});  // a leap onto the roof
  for (auto g : steps({3.2, kRoof, 0}, {4.6, kRoof, 0}, 2)) gestures.push_back(g);
  auto doodle = project(scene, gestures);
  ASSERT_TRUE(doodle) << doodle.error().text();
  ASSERT_EQ(doodle->planes.size(), gestures.size()) << "one plane per gesture drawn";
  for (size_t k = 0; k < gestures.size(); ++k) {
    const ScenePlane& plane = doodle->planes[k];
    EXPECT_LT(distance_to_surfaces(plane.start), 0.01) << "gesture " << k;
    EXPECT_LT(distance_to_surfaces(plane.end), 0.01) << "gesture " << k;
    EXPECT_LT(glm::length(plane.start - gestures[k].start), 0.01) << "gesture " << k;
    EXPECT_LT(glm::length(plane.end - gestures[k].end), 0.01) << "gesture " << k;
  }
  // The roof landing is on the roof, and the recognizer sees it at ground level there.
  EXPECT_NEAR(doodle->planes[3].end.y, kRoof, 0.01);
  EXPECT_NEAR(doodle->unrolled.points.back().y, 0, 0.01);
}

TEST(BackProjection, PointsBetweenLieInTheGesturesPlane) {
  Scene scene = street();
  // A jump along a diagonal, 1 m high at its middle: in the plane, the apex is 1 m above the line.
  std::vector<SceneGesture> gestures = {{{-3, 0, 2}, {0, 0, -1}, 1.0, 1.0}};
  auto doodle = project(scene, gestures);
  ASSERT_TRUE(doodle) << doodle.error().text();
  double apex = 0;
  for (const auto& p : doodle->unrolled.points) apex = std::max(apex, p.y);
  EXPECT_NEAR(apex, 1.0, 0.01);
  EXPECT_NEAR(doodle->unrolled.points.back().x - doodle->unrolled.points.front().x, std::hypot(3.0, 3.0), 0.01);
}

TEST(BackProjection, ALoopAtTheTopIsNoGroundContact) {
  Scene scene = street();
  std::vector<SceneGesture> gestures = steps({-5, 0, 0}, {-3.8, 0, 0}, 2);
  gestures.push_back({{-3.8, 0, 0}, {-1, 0, 0}, 1.6, 1.4, 1});  // a front flip
  for (auto g : steps({-1, 0, 0}, {0.2, 0, 0}, 2)) gestures.push_back(g);
  auto doodle = project(scene, gestures);
  ASSERT_TRUE(doodle) << doodle.error().text();
  EXPECT_EQ(doodle->planes.size(), gestures.size());
}

TEST(BackProjection, EveryGestureTravelsForwardInItsPlane) {
  // Figure 10b: a walk drawn leftwards is a walk forwards, facing left.
  Scene scene = street();
  auto doodle = project(scene, steps({-1, 0, 0}, {-3, 0, 0}, 2));
  ASSERT_TRUE(doodle) << doodle.error().text();
  EXPECT_NEAR(doodle->unrolled.points.back().x - doodle->unrolled.points.front().x, 2.0, 0.01);
  EXPECT_NEAR(doodle->route_direction(1.0).x, -1, 1e-6);
}

TEST(BackProjection, AStrokeUpAndDownInPlaceFacesTheCamera) {
  // Figure 10a: up and down at one place is a stomp in place, not two slides towards the camera.
  Scene scene = street();
  auto doodle = project(scene, {{{-1, 0, 0}, {-1, 0, 0}, 0.5, 0.6}});
  ASSERT_TRUE(doodle) << doodle.error().text();
  ASSERT_EQ(doodle->planes.size(), 1u);
  EXPECT_TRUE(doodle->planes[0].in_place);
  Vec3 right = scene.camera.right();
  EXPECT_NEAR(glm::dot(doodle->planes[0].direction, glm::normalize(Vec3{right.x, 0, right.z})), 1, 1e-9);
}

TEST(BackProjection, PenLiftsContinueTheRoute) {
  Scene scene = street();
  TimedStroke first = test::draw_over_scene(scene.camera, steps({-4, 0, 0}, {-3, 0, 0}, 1));
  TimedStroke second = test::draw_over_scene(scene.camera, steps({-2.5, 0, 0}, {-1.5, 0, 0}, 1));
  for (auto& p : second) p.t += first.back().t + 0.3;
  auto doodle = back_project(scene, {first, second}, SceneThresholds{}, 0.1);
  ASSERT_TRUE(doodle) << doodle.error().text();
  ASSERT_EQ(doodle->planes.size(), 2u);
  EXPECT_NEAR(doodle->planes[1].route_start, 1.5, 0.01) << "1 m walked, then 0.5 m to where the pen went down";
}

TEST(BackProjection, WhatCannotBeReadIsRefusedWithItsPlace) {
  Scene scene = street();
  auto towards = project(scene, {{{-2, 0, 0}, {-2, 0, 3}, 0.4, 0.5}});
  ASSERT_FALSE(towards);
  EXPECT_NE(towards.error().text().find("motion[0][0]: this gesture travels straight towards or away from the camera"),
            std::string::npos) << towards.error().text();

  TimedStroke sky = test::draw_over_scene(scene.camera, steps({-2, 0, 0}, {-1, 0, 0}, 1));
  sky.insert(sky.begin(), TimedPoint{0, 0.95, 0});
  auto over_sky = back_project(scene, {sky}, SceneThresholds{}, 0.1);
  ASSERT_FALSE(over_sky);
  EXPECT_NE(over_sky.error().text().find("motion[0][0]: is over the sky"), std::string::npos) << over_sky.error().text();

  // Ending on the building's front face (z = 1), not on its roof.
  auto face = project(scene, {{{0.5, 0, 2}, {3, 0.8, 1}, 0.3, 0.5}});
  ASSERT_FALSE(face);
  EXPECT_NE(face.error().text().find("lands on a steep face of building (proxies[1])"), std::string::npos)
      << face.error().text();
}

TEST(BackProjection, AHostileZigzagIsRefusedNotGroundThrough) {
  // 30000 teeth, each a gesture end: more rays than any doodle needs against every solid.
  Scene scene = street();
  TimedStroke zigzag;
  for (int i = 0; i < 60000; ++i) zigzag.push_back({-0.5 + i * 1e-5, -0.5 + (i % 2) * 0.05, i * 0.001});
  auto refused = back_project(scene, {zigzag}, SceneThresholds{}, 0.1);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().text().find("motion[0][0]: more than"), std::string::npos) << refused.error().text();
}

}  // namespace
}  // namespace doodle
