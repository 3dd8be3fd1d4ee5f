// Stage 1 of character inference: principal axes, projection intervals and the oriented box of a
// link, and the signed outline distance the later stages measure contact with.
#include <doodle/character.hpp>

#include <gtest/gtest.h>

#include <cmath>

#include "character_generator.hpp"

namespace doodle {
namespace {

double angle_between_lines(Vec2 a, Vec2 b) { return std::acos(std::min(1.0, std::abs(glm::dot(a, b)))) * 180 / kPi; }

TEST(LinkAxes, EllipseGivesItsCentreAxesAndExtents) {
  const double angle = 30 * kPi / 180;
  Polyline ellipse = test::ellipse_points({1.0, 2.0}, 0.4, 0.1, angle, 72, 0.3);
  LinkAxes axes = fit_link_axes(ellipse);
  EXPECT_NEAR(axes.mean.x, 1.0, 1e-9);
  EXPECT_NEAR(axes.mean.y, 2.0, 1e-9);
  EXPECT_LT(angle_between_lines(axes.major, {std::cos(angle), std::sin(angle)}), 0.01);
  EXPECT_NEAR(glm::dot(axes.major, axes.minor), 0.0, 1e-12);
  EXPECT_NEAR(axes.major.x * axes.minor.y - axes.major.y * axes.minor.x, 1.0, 1e-12) << "minor is major turned left";
  EXPECT_NEAR(axes.length(), 0.8, 1e-3);
  EXPECT_NEAR(axes.width(), 0.2, 1e-3);
  EXPECT_NEAR(axes.major_min, -0.4, 1e-3);
  EXPECT_NEAR(axes.major_max, 0.4, 1e-3);
  EXPECT_NEAR(glm::length(axes.major_end_a() - axes.major_end_b()), 0.8, 1e-3);
}

TEST(LinkAxes, UnevenPenSpeedDoesNotTiltTheAxes) {
  // A vertical ellipse drawn with many points crowded on one side: weighting by arc length keeps
  // the axis vertical where a plain point average would lean towards the crowded side.
  Polyline outline;
  for (int i = 0; i < 200; ++i) {
    double t = kPi * (0.1 + 0.3 * i / 199.0);  // dense on an upper-left arc
    outline.push_back({0.1 * std::cos(t), 0.5 * std::sin(t)});
  }
  for (int i = 1; i < 40; ++i) {
    double t = kPi * (0.4 + 1.7 * i / 39.0);
    outline.push_back({0.1 * std::cos(t), 0.5 * std::sin(t)});
  }
  LinkAxes axes = fit_link_axes(outline);
  EXPECT_LT(angle_between_lines(axes.major, {0, 1}), 3.0);
}

TEST(LinkAxes, BoxCornersRunCounterClockwiseAroundTheOutline) {
  Polyline rectangle = {{0, 0}, {2, 0}, {2, 0.5}, {0, 0.5}};
  LinkAxes axes = fit_link_axes(rectangle);
  auto box = axes.box();
  double area = 0;
  for (size_t k = 0; k < 4; ++k) {
    Vec2 a = box[k], b = box[(k + 1) % 4];
    area += a.x * b.y - a.y * b.x;
  }
  EXPECT_NEAR(0.5 * area, 1.0, 1e-9) << "positive area: counter-clockwise";
  for (Vec2 corner : box) {
    bool near_a_corner = false;
    for (Vec2 p : rectangle) near_a_corner |= glm::length(corner - p) < 1e-9;
    EXPECT_TRUE(near_a_corner) << corner.x << ", " << corner.y;
  }
}

TEST(LinkAxes, DegenerateInputGivesAZeroLengthNotANaN) {
  LinkAxes none = fit_link_axes({});
  EXPECT_EQ(none.length(), 0);
  Polyline dot = {{1, 1}, {1, 1}, {1, 1}};
  LinkAxes point = fit_link_axes(dot);
  EXPECT_EQ(point.length(), 0);
  EXPECT_TRUE(std::isfinite(point.major.x) && std::isfinite(point.major.y));
  EXPECT_NEAR(point.mean.x, 1, 1e-12);
}

TEST(OutlineDistance, IsNegativeInsideAndPositiveOutside) {
  Polyline square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};  // not closed: the last edge is implied
  OutlineDistance inside = distance_to_outline(square, {0.5, 0.2});
  EXPECT_NEAR(inside.signed_distance, -0.2, 1e-12);
  EXPECT_NEAR(inside.closest.y, 0.0, 1e-12);
  OutlineDistance outside = distance_to_outline(square, {2, 0.5});
  EXPECT_NEAR(outside.signed_distance, 1.0, 1e-12);
  EXPECT_NEAR(outside.closest.x, 1.0, 1e-12);
  // The implied closing edge bounds the region but is not ink: the nearest ink is a corner away.
  OutlineDistance by_the_gap = distance_to_outline(square, {-0.5, 0.5});
  EXPECT_NEAR(by_the_gap.signed_distance, std::sqrt(0.5), 1e-12);
}

}  // namespace
}  // namespace doodle
