// An inverted V drawn quickly with a 60 Hz pen: its corner falls anywhere between two samples,
// 2-5 cm apart, so the turn at the corner is split over two of them, and a small hook at the
// landing bows the falling side. It is still a stiff walk, whatever the samples' phase; a round
// step's top drawn the same way is still a walk. Through the real tokenizer and recognizer.
#include <doodle/recognizer.hpp>
#include <doodle/vocabulary.hpp>
#include <gtest/gtest.h>

#include "test_support.hpp"

#include <cmath>
#include <functional>
#include <string>

namespace doodle {
namespace {

// `path` (x along, y up) from x = 0 to x = length, drawn at `speed` m/s (along x) sampled at 60 Hz,
// the first sample `phase` of a sample step along; the last point exactly at the end.
MotionPoints sampled(const std::function<double(double)>& path, double length, double speed, double phase) {
  MotionPoints motion;
  const double step = speed / 60.0;
  motion.points.push_back({0.0, path(0.0), 0.0});
  for (double x = phase * step; x < length; x += step) {
    if (x <= 0) continue;
    motion.points.push_back({x, path(x), x / speed});
  }
  motion.points.push_back({length, path(length), length / speed});
  return motion;
}

// Sides at about 32 degrees meeting at a sharp corner half-way, and a landing that overshoots the
// ground by 1.4 cm over its last 5 cm before coming back up to it.
double hooked_vee(double x) {
  const double length = 0.7, top = 0.35, height = 0.22, hook = 0.05;
  double y = x < top ? height * x / top : height * (length - x) / (length - top);
  if (x > length - hook) y -= 0.014 * std::sin(kPi * (x - (length - hook)) / hook);
  return y;
}

double round_step(double x) {
  const double length = 0.7, height = 0.22;
  const double u = 2 * x / length - 1;
  return height * (1 - u * u);
}

class CoarseCorners : public test::WithHumanVocabulary {
 protected:
  std::string read(const MotionPoints& motion) {
    Recognition r = recognize(motion, *vocabulary, vocabulary->thresholds);
    std::string types;
    for (const Motion& m : r.motions)
      if (m.type != "stand") types += (types.empty() ? "" : " ") + m.type;
    return types;
  }
};

TEST_F(CoarseCorners, AQuickInvertedVIsAStiffWalkWhereverItsCornerFallsBetweenSamples) {
  for (double speed : {2.0, 2.8})
    for (double phase : {0.0, 0.25, 0.5, 0.75})
      EXPECT_EQ(read(sampled(hooked_vee, 0.7, speed, phase)), "stiff_walk") << speed << " m/s, phase " << phase;
}

TEST_F(CoarseCorners, ARoundStepDrawnAsQuicklyIsStillAWalk) {
  for (double speed : {2.0, 2.8})
    for (double phase : {0.0, 0.25, 0.5, 0.75})
      EXPECT_EQ(read(sampled(round_step, 0.7, speed, phase)), "walk") << speed << " m/s, phase " << phase;
}

}  // namespace
}  // namespace doodle
