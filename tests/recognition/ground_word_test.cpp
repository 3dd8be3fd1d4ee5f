// A stroke along the ground goes on as one word while the next token stays flat on the ground
// (the tokenizer may cut a shuffle in two where it sags or levels off), but a step, however low,
// is no ground stroke: it ends its own word.
#include <doodle/recognizer.hpp>
#include <doodle/vocabulary.hpp>
#include <gtest/gtest.h>

#include "test_support.hpp"

#include <algorithm>
#include <cmath>

namespace doodle {
namespace {

class GroundWords : public test::WithHumanVocabulary {
 protected:
  // The pen at 120 Hz along `path` (s in 0..1) for `seconds`, continuing the drawing.
  void draw(const std::function<Vec2(double)>& path, double seconds) {
    int n = int(seconds * 120);
    for (int i = motion.points.empty() ? 0 : 1; i <= n; ++i) {
      Vec2 p = path(double(i) / n);
      motion.points.push_back({p.x, p.y, t});
      t += 1.0 / 120;
    }
    t -= 1.0 / 120;
  }
  MotionPoints motion;
  double t = 0;
};

TEST_F(GroundWords, AVeryLowStepBeforeAShuffleIsStillAStep) {
  motion.stroke_starts = {0};
  // A step only 6.5 cm high (within ground_tolerance, but rising more than step_min_height)...
  draw([](double s) { return Vec2(0.5 * s, 0.065 * 4 * s * (1 - s)); }, 0.5);
  // ... drawn straight on into a shuffle along the ground.
  draw([](double s) { return Vec2(0.5 + 0.5 * s, 0.0); }, 0.6);
  Recognition r = recognize(motion, *vocabulary, vocabulary->thresholds);
  ASSERT_GE(r.motions.size(), 2u);
  EXPECT_EQ(r.motions.front().type, "walk");
  EXPECT_EQ(r.motions.back().type, "shuffle");
}

}  // namespace
}  // namespace doodle
