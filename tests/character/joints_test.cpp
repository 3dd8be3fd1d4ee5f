// Stage 2 of character inference: joints at the crossing of the major axes, at the midpoint for
// near-parallel links, one per pair of links, none at free ends.
#include <doodle/character.hpp>

#include <gtest/gtest.h>

#include <vector>

#include "character_generator.hpp"

namespace doodle {
namespace {

// An exact ellipse outline around the segment a-b, reaching `past` beyond each end.
Polyline link_around(Vec2 a, Vec2 b, double half_width, double past = 0) {
  Vec2 d = glm::normalize(b - a);
  Vec2 from = a - past * d, to = b + past * d;
  double angle = std::atan2(d.y, d.x);
  return test::ellipse_points(0.5 * (from + to), 0.5 * glm::length(to - from), half_width, angle, 64, 0.1);
}

std::vector<LinkJoint> joints_of(const std::vector<Polyline>& links, const CharacterThresholds& t = {}) {
  std::vector<LinkAxes> axes;
  for (const Polyline& link : links) axes.push_back(fit_link_axes(link));
  return find_joints(links, axes, t);
}

TEST(FindJoints, CrossingLinksJoinWhereTheirAxesIntersect) {
  // A shin and a foot at right angles, overlapping at the ankle (0, 0).
  std::vector<Polyline> links = {link_around({0, 0.45}, {0, 0}, 0.05, 0.02),
                                 link_around({-0.06, 0}, {0.2, 0}, 0.04)};
  auto joints = joints_of(links);
  ASSERT_EQ(joints.size(), 1u);
  EXPECT_EQ(joints[0].link_a, 0);
  EXPECT_EQ(joints[0].link_b, 1);
  EXPECT_NEAR(joints[0].position.x, 0.0, 1e-3);
  EXPECT_NEAR(joints[0].position.y, 0.0, 1e-3);
}

TEST(FindJoints, NearParallelLinksJoinAtTheMidpointOfTheirEnds) {
  // A straight leg: thigh above the knee at y = 0.5, shin below it, 10 degrees apart. Their axes
  // cross far from the knee; the midpoint of the facing ends is the knee.
  Vec2 knee{0, 0.5};
  Vec2 hip = knee + 0.45 * Vec2{std::sin(0.0), 1.0};
  Vec2 ankle = knee + 0.42 * Vec2{std::sin(10 * kPi / 180), -std::cos(10 * kPi / 180)};
  std::vector<Polyline> links = {link_around(knee, hip, 0.06, 0.0), link_around(knee, ankle, 0.05, 0.0)};
  auto joints = joints_of(links);
  ASSERT_EQ(joints.size(), 1u);
  EXPECT_NEAR(glm::length(joints[0].position - knee), 0.0, 5e-3);
  // With the midpoint rule switched off (parallel under 0 degrees) the crossing is used, which
  // for a slight offset lands far away: that is why the rule exists.
  CharacterThresholds crossing_only;
  crossing_only.parallel_axes_deg = 0;
  crossing_only.blend_axes_deg = 0;
  links[1] = link_around(knee + Vec2{0.02, 0}, ankle + Vec2{0.02, 0}, 0.05, 0.0);
  auto crossed = joints_of(links, crossing_only);
  auto blended = joints_of(links);
  ASSERT_EQ(crossed.size(), 1u);
  ASSERT_EQ(blended.size(), 1u);
  EXPECT_LT(glm::length(blended[0].position - knee), 0.03);
  EXPECT_LT(glm::length(blended[0].position - knee), glm::length(crossed[0].position - knee));
}

TEST(FindJoints, DuplicatesOfOnePairAreMergedAndFreeEndsMakeNone) {
  // Upper and lower arm bent 90 degrees at the elbow (0, 0): both facing ends find each other
  // (two candidates, one joint); the shoulder end and the hand find nothing near.
  std::vector<Polyline> links = {link_around({-0.3, 0}, {0, 0}, 0.04, 0.02),
                                 link_around({0, 0}, {0, 0.28}, 0.035, 0.02)};
  auto joints = joints_of(links);
  ASSERT_EQ(joints.size(), 1u);
  EXPECT_NEAR(glm::length(joints[0].position), 0.0, 2e-3);
}

TEST(FindJoints, AGapSmallerThanTheFreeEndDistanceStillJoins) {
  // An arm that stops 3 cm short of a 0.75 m torso still joins it; 30 cm away it does not.
  std::vector<Polyline> near = {link_around({0, 0}, {0, 0.75}, 0.08), link_around({0.11, 0.5}, {0.45, 0.5}, 0.04)};
  auto joints = joints_of(near);
  ASSERT_EQ(joints.size(), 1u);
  EXPECT_NEAR(joints[0].position.x, 0.0, 0.01) << "on the torso axis";
  EXPECT_NEAR(joints[0].position.y, 0.5, 0.01);
  std::vector<Polyline> far = {link_around({0, 0}, {0, 0.75}, 0.08), link_around({0.38, 0.5}, {0.72, 0.5}, 0.04)};
  EXPECT_TRUE(joints_of(far).empty());
}

TEST(FindJoints, ATJunctionJoinsOnTheAxisOfTheLinkItMeets) {
  // An arm leaving the side of a torso at 60 degrees; its axis meets the torso axis at (0, 1.4).
  Vec2 shoulder{0, 1.4};
  Vec2 elbow = shoulder + 0.3 * Vec2{std::cos(-30 * kPi / 180), std::sin(-30 * kPi / 180)};
  std::vector<Polyline> links = {link_around({0, 0.9}, {0, 1.5}, 0.12, 0.03), link_around(shoulder, elbow, 0.04, 0.03)};
  auto joints = joints_of(links);
  ASSERT_EQ(joints.size(), 1u);
  EXPECT_NEAR(glm::length(joints[0].position - shoulder), 0.0, 5e-3);
}

TEST(FindJoints, AnEndTouchingTwoLinksJoinsTheOneThatTouchesItBack) {
  // A head sitting on the torso's end with the upper arm passing just under it: the head's lower
  // end is as near the arm as the torso, but only the torso has an end near the head. The arm
  // is only a secondary contact of the head, which labelling may leave out.
  std::vector<Polyline> links = {
      link_around({0, 1.5}, {0, 1.75}, 0.08, 0.0),     // head, its lower end at y = 1.5
      link_around({0, 0.9}, {0, 1.49}, 0.12, 0.0),     // torso, its top at 1.49
      link_around({-0.05, 1.45}, {0.3, 1.45}, 0.04, 0.0),  // upper arm, 2 cm under the head
  };
  auto joints = joints_of(links);
  bool head_torso = false, head_arm = false;
  for (const LinkJoint& j : joints) {
    head_torso |= j.link_a == 0 && j.link_b == 1;
    head_arm |= j.link_a == 0 && j.link_b == 2 && !j.secondary;
  }
  EXPECT_TRUE(head_torso);
  EXPECT_FALSE(head_arm);
}

}  // namespace
}  // namespace doodle
