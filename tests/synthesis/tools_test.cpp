// The pure tools of synthesis alone: two-link IK, Catmull-Rom interpolation, COM flight parabolas.
#include <doodle/synthesis.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace doodle::synthesis {
namespace {

TEST(TwoLinkIk, ReachesReachableTargetsWithBothBendSides) {
  const Vec2 hip{0, 0.9};
  for (int side : {1, -1}) {
    for (Vec2 target : {Vec2{0.3, 0.2}, Vec2{-0.2, 0.2}, Vec2{0.0, 0.3}, Vec2{0.5, 0.5}}) {
      auto ik = solve_two_link_ik(hip, target, 0.43, 0.41, side);
      EXPECT_TRUE(ik.reached);
      EXPECT_NEAR(glm::length(ik.end - target), 0, 1e-9);
      EXPECT_NEAR(glm::length(ik.middle - hip), 0.43, 1e-9);
      EXPECT_NEAR(glm::length(ik.end - ik.middle), 0.41, 1e-9);
      Vec2 to_target = target - hip, to_knee = ik.middle - hip;
      double cross = to_target.x * to_knee.y - to_target.y * to_knee.x;
      EXPECT_GT(cross * side, 0) << "the knee is on the asked side";
    }
  }
}

TEST(TwoLinkIk, HumanKneesGoForwardMechbotKneesBackward) {
  auto human = solve_two_link_ik({0, 0.9}, {0, 0.2}, 0.43, 0.41, 1);
  auto mech = solve_two_link_ik({0, 0.9}, {0, 0.2}, 0.43, 0.41, -1);
  EXPECT_GT(human.middle.x, 0.05);
  EXPECT_LT(mech.middle.x, -0.05);
}

TEST(TwoLinkIk, OutOfReachStretchesTowardsTheTarget) {
  auto ik = solve_two_link_ik({0, 0}, {2, 0}, 0.5, 0.4, 1);
  EXPECT_FALSE(ik.reached);
  EXPECT_NEAR(ik.end.x, 0.9, 1e-9);
  EXPECT_NEAR(ik.end.y, 0, 1e-9);
  auto folded = solve_two_link_ik({0, 0}, {0, 0}, 0.5, 0.4, 1);
  EXPECT_FALSE(folded.reached);
  EXPECT_NEAR(glm::length(folded.end), 0.1, 1e-9);
  EXPECT_TRUE(std::isfinite(folded.upper_angle) && std::isfinite(folded.lower_angle));
}

TEST(CatmullRom, PassesThroughKeysWithContinuousSlope) {
  std::vector<double> times = {0, 0.1, 0.5, 0.6, 1.4}, values = {0, 1, -2, 3, 3};
  for (size_t i = 0; i < times.size(); ++i) EXPECT_NEAR(catmull_rom(times, values, times[i]), values[i], 1e-12);
  EXPECT_EQ(catmull_rom(times, values, -1), 0);
  EXPECT_EQ(catmull_rom(times, values, 9), 3);
  for (size_t i = 1; i + 1 < times.size(); ++i) {
    double h = 1e-6, t = times[i];
    double left = (catmull_rom(times, values, t) - catmull_rom(times, values, t - h)) / h;
    double right = (catmull_rom(times, values, t + h) - catmull_rom(times, values, t)) / h;
    EXPECT_NEAR(left, right, 1e-3 * (1 + std::abs(left))) << "slope jumps at key " << i;
    EXPECT_NEAR(right, (values[i + 1] - values[i - 1]) / (times[i + 1] - times[i - 1]), 1e-3 * (1 + std::abs(right)));
  }
}

TEST(CatmullRom, DuplicateKeyTimesDoNotDivideByZero) {
  std::vector<double> times = {0, 0.5, 0.5, 1}, values = {0, 1, 2, 3};
  for (double t = 0; t <= 1; t += 0.05) EXPECT_TRUE(std::isfinite(catmull_rom(times, values, t)));
}

TEST(ComFlight, ThroughTakeoffApexTouchdownWithZeroVerticalSpeedAtApex) {
  auto flight = fit_com_flight({0.1, 1.0}, 0.2, 1.6, 0.5, {1.4, 0.95}, 0.75);
  EXPECT_NEAR(flight.position(0.2).y, 1.0, 1e-12);
  EXPECT_NEAR(flight.position(0.2).x, 0.1, 1e-12);
  EXPECT_NEAR(flight.position(0.5).y, 1.6, 1e-12);
  EXPECT_NEAR(flight.position(0.75).y, 0.95, 1e-12);
  EXPECT_NEAR(flight.position(0.75).x, 1.4, 1e-12);
  EXPECT_NEAR(flight.velocity(0.5).y, 0, 1e-12);
  for (double t = 0.2; t <= 0.75; t += 0.01) EXPECT_LE(flight.position(t).y, 1.6 + 1e-12);
  double h = 1e-6;
  EXPECT_NEAR((flight.position(0.3 + h).y - flight.position(0.3).y) / h, flight.velocity(0.3).y, 1e-4);
  EXPECT_NEAR((flight.position(0.7 + h).y - flight.position(0.7).y) / h, flight.velocity(0.7).y, 1e-4);
}

TEST(Ballistic, OneGravityCarriesTheFlightThroughItsApexInTheDrawnTime) {
  // From 1.0 m up to 1.5 m and down to 0.9 m in 0.6 s: the two halves fall under one gravity.
  auto fit = fit_ballistic(1.0, 0.9, 1.5, 0.6, 2, 1000);
  EXPECT_DOUBLE_EQ(fit.gravity, fit.implied_gravity);
  EXPECT_NEAR(fit.apex_height, 1.5, 1e-12);
  EXPECT_NEAR(0.5 * fit.gravity * fit.t_apex * fit.t_apex, 0.5, 1e-9);
  EXPECT_NEAR(0.5 * fit.gravity * (0.6 - fit.t_apex) * (0.6 - fit.t_apex), 0.6, 1e-9);
}

TEST(Ballistic, AGravityOutsideTheRangeIsClampedAndTheApexFollows) {
  auto drawn = fit_ballistic(1.0, 1.0, 1.5, 0.3, 2, 1000);  // 0.5 m up and down in 0.3 s: about 44 m/s^2
  auto capped = fit_ballistic(1.0, 1.0, 1.5, 0.3, 2, 20);
  EXPECT_GT(drawn.implied_gravity, 20);
  EXPECT_DOUBLE_EQ(capped.gravity, 20);
  EXPECT_LT(capped.apex_height, 1.5);
  EXPECT_NEAR(capped.apex_height - 1.0, 0.5 * 20 * 0.15 * 0.15, 1e-6);  // symmetric: half the time up
  EXPECT_NEAR(capped.t_apex, 0.15, 1e-6);
}

}  // namespace
}  // namespace doodle::synthesis
