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
// A hand that hesitates low in a step's fall (0.13 s, 10 cm up) and then goes on down has drawn
// one step, not a step ending in mid-air and an unknown stroke after it (corpus C); two steps
// with the pen kept that low between them are still two.
TEST_F(GroundWords, AHesitationLowInAFallIsNoDip) {
  for (bool rises_again : {false, true}) {
    SCOPED_TRACE(rises_again ? "a dip between two steps" : "a hesitation in the fall");
    motion = {};
    t = 0;
    motion.stroke_starts = {0};
    draw([](double s) { return Vec2(0.5 * s, 0.25 * std::sin(kPi * s) + 0.1 * s); }, 0.5);
    Vec2 held = motion.points.back().position();
    draw([=](double) { return held; }, 0.13);
    if (rises_again)
      draw([=](double s) { return Vec2(held.x + 0.5 * s, held.y * (1 - s) + 0.25 * std::sin(kPi * s)); }, 0.5);
    else
      draw([=](double s) { return Vec2(held.x + 0.2 * s, held.y * (1 - s)); }, 0.25);
    Recognition r = recognize(motion, *vocabulary, vocabulary->thresholds);
    std::string types;
    for (const Motion& m : r.motions) types += (types.empty() ? "" : " ") + m.type;
    EXPECT_EQ(types, rises_again ? "walk walk" : "walk");
  }
}

// A touch of the pen after a lift (a 2 cm slide along the ground in 50 ms, as a hook at pen-down
// makes: 0.5 to 2 cm in corpus C) is a tick, not a shuffle; a short real shuffle drawn the same
// way is one.
TEST_F(GroundWords, ATouchOfThePenIsATickAndAShortShuffleIsAShuffle) {
  for (double length : {0.02, 0.25}) {
    motion = {};
    t = 0;
    motion.stroke_starts = {0};
    draw([](double s) { return Vec2(0.5 * s, 0.2 * 4 * s * (1 - s)); }, 0.5);
    t += 0.3;  // the pen lifted
    motion.stroke_starts.push_back(motion.points.size());
    motion.points.push_back({0.8, 0.01, t});
    t += 1.0 / 120;
    draw([=](double s) { return Vec2(0.8 + length * s, 0.01 * (1 - s)); }, length < 0.1 ? 0.05 : 0.4);
    Recognition r = recognize(motion, *vocabulary, vocabulary->thresholds);
    ASSERT_FALSE(r.motions.empty());
    EXPECT_EQ(r.motions.front().type, "walk");
    if (length < 0.1)
      EXPECT_EQ(r.motions.size(), 1u) << "a tick read as " << r.motions.back().type;
    else
      EXPECT_EQ(r.motions.back().type, "shuffle");
  }
}

// A tip-toe's long low landing drawn in two strokes (the hand hesitates 4 cm up, then draws the
// last 30 cm down to the ground, quickly or slowly) is one tip-toe, not a tip-toe and a shuffle;
// a steep landing that runs on into a slide along the band is a landing, then the slide.
TEST_F(GroundWords, ATipToesLowLandingInTwoStrokesIsOneTipToe) {
  struct Case {
    bool steep;
    double seconds;  // to draw the stroke after the hesitation
  };
  for (Case c : {Case{false, 0.25}, Case{false, 1.5}, Case{true, 0.6}}) {
    SCOPED_TRACE(c.steep ? "a jump landing into a slide"
                         : "a tip-toe's low landing, its end in " + std::to_string(c.seconds) + " s");
    motion = {};
    t = 0;
    motion.stroke_starts = {0};
    if (c.steep) {
      draw([](double s) { return Vec2(1.5 * s, 1.2 * 4 * s * (1 - s) + 0.045 * s); }, 0.7);
    } else {
      // Up to 16 cm early, then a long low fall (tiptoe's apex ratio) to 4.5 cm.
      draw(
          [](double s) {
            return Vec2(0.5 * s, s < 0.2 ? 0.16 * std::sin(kPi / 2 * s / 0.2) : 0.16 - 0.115 * (s - 0.2) / 0.8);
          },
          0.6);
    }
    Vec2 held = motion.points.back().position();
    draw([=](double) { return held; }, 0.12);
    // The last of the fall, or a slide drawn from there, 30 cm at most down to the ground.
    const double run = c.steep ? 1.2 : 0.3, drop = c.steep ? 0.03 : held.y, steepness = c.steep ? 4.0 : 1.0;
    draw([=](double s) { return Vec2(held.x + run * s, held.y - drop * std::min(1.0, s * steepness)); }, c.seconds);
    Recognition r = recognize(motion, *vocabulary, vocabulary->thresholds);
    std::string types;
    for (const Motion& m : r.motions) types += (types.empty() ? "" : " ") + m.type;
    EXPECT_EQ(types, c.steep ? "jump slide" : "tiptoe");
    if (!c.steep && !r.motions.empty()) {
      EXPECT_NEAR(r.motions.back().end.x, held.x + run, 0.02) << "it lands where the fall ends";
    }
  }
}

}  // namespace doodle
