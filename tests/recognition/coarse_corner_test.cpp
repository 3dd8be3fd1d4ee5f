// Corners a pen blurs, and corners it seems to make, through the real tokenizer and recognizer.
// An inverted V drawn quickly with a 60 Hz pen: its corner falls anywhere between two samples,
// 2-5 cm apart, so the turn at the corner is split over two of them, and a small hook at the
// landing bows the falling side. It is still a stiff walk, whatever the samples' phase; a round
// step's top drawn the same way is still a walk.
// Steps drawn by a trembling hand (a 4-5 mm wobble at 6 Hz, sampled at 150 Hz): a tip-toe's steep
// rise and long low fall meet at a pointed top, yet it is a tip-toe (and a stomp, drawn the other
// way round, a stomp walk), not a stiff walk; an inverted V whose top the wobble rounded over
// several centimetres is still a stiff walk, and a round step with the same wobble still a walk.
// Where that hand hesitates in mid-air, the wobble draws a knot; the step, jump or flip is still one.
#include <doodle/recognizer.hpp>
#include <doodle/vocabulary.hpp>
#include <gtest/gtest.h>

#include "test_support.hpp"

#include <algorithm>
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

// `path` (x along, y up) from x = 0 to x = length, drawn at 0.9 m/s along x, sampled at 150 Hz,
// with a wobble of `wobble` metres at `hertz` across both axes (its phase `phase` of a turn). A
// hesitating hand stops at x = `stop_at` for `stop_for` seconds while the wobble goes on, drawing
// a knot a centimetre or two across.
MotionPoints trembling(const std::function<double(double)>& path, double length, double wobble, double phase,
                       double hertz = 6, double stop_at = 0, double stop_for = 0) {
  MotionPoints motion;
  const double speed = 0.9, rate = 150, stopped_from = stop_at / speed;
  for (double t = 0;; t += 1 / rate) {
    const double moving = t < stopped_from ? t : std::max(stopped_from, t - stop_for);
    const double x = moving * speed, a = 2 * kPi * (hertz * t + phase);
    if (x > length) break;
    const double fade = std::sin(kPi * x / length);  // the ends stay on the ground
    motion.points.push_back({x + wobble * fade * std::cos(a), path(x) + wobble * fade * std::sin(1.3 * a), t});
  }
  motion.points.push_back({length, path(length), length / speed + stop_for});
  return motion;
}

// A jump: 1.2 m long and 0.55 m high, over the jump line.
double round_jump(double x) {
  const double u = 2 * x / 1.2 - 1;
  return 0.55 * (1 - u * u);
}

// A back flip drawn forwards: an arc 1.6 m long and 1.2 m high with a counter-clockwise loop of
// 13 cm radius past its apex, drawn at 2 m/s by a hand trembling 2 mm at 7 Hz that stops at the
// top of the loop for `stop_for` seconds, where the tremor grows to 7 mm at 9 Hz (its phase
// `phase` of a turn).
MotionPoints hesitating_back_flip(double stop_for, double phase) {
  std::vector<Vec2> line;  // the drawing, finely
  auto arc = [](double u) { return Vec2(1.6 * u, 1.2 * 4 * u * (1 - u)); };
  const double u0 = 0.62, radius = 0.13;
  for (int i = 0; i <= 620; ++i) line.push_back(arc(u0 * i / 620));
  Vec2 tangent = glm::normalize(arc(u0 + 1e-4) - arc(u0)), normal(-tangent.y, tangent.x);
  Vec2 centre = arc(u0) + normal * radius;
  const double start = std::atan2(-normal.y, -normal.x);
  for (int i = 1; i <= 400; ++i) {
    double a = start + 2 * kPi * i / 400;
    line.push_back(centre + Vec2(std::cos(a), std::sin(a)) * radius);
  }
  for (int i = 1; i <= 380; ++i) line.push_back(arc(u0 + (1 - u0) * i / 380));
  std::vector<double> along{0};
  for (size_t i = 1; i < line.size(); ++i) along.push_back(along.back() + glm::length(line[i] - line[i - 1]));
  const double loop_top = along[620] + kPi * radius;  // half-way round the loop
  const double speed = 2.0, rate = 150, duration = along.back() / speed + stop_for;
  MotionPoints motion;
  size_t k = 0;
  for (double t = 0; t <= duration; t += 1 / rate) {
    double d = std::min(t < loop_top / speed ? t * speed : std::max(loop_top, (t - stop_for) * speed), along.back());
    while (k + 1 < along.size() && along[k + 1] < d) ++k;
    size_t next = std::min(k + 1, line.size() - 1);
    double f = along[next] > along[k] ? (d - along[k]) / (along[next] - along[k]) : 0;
    Vec2 p = line[k] + (line[next] - line[k]) * std::clamp(f, 0.0, 1.0);
    bool stopped = d == loop_top;
    double wobble = stopped ? 0.007 : 0.002, a = 2 * kPi * ((stopped ? 9 : 7) * t + phase);
    double fade = std::min(1.0, std::min(d, along.back() - d) / 0.1);  // the ends stay on the ground
    motion.points.push_back({p.x + wobble * fade * std::cos(a), p.y + wobble * fade * std::sin(1.3 * a), t});
  }
  motion.points.push_back({line.back().x, line.back().y, duration});
  return motion;
}

// Rises straight and steeply to 0.2 m within the first 0.12 m, then falls slowly to the ground at
// 0.85 m (16 degrees), bowing a little: the top is pointed, the apex early (alpha 0.14).
double pointed_tiptoe(double x) {
  const double length = 0.85, top = 0.12, height = 0.2;
  if (x < top) return height * x / top;
  const double u = (x - top) / (length - top);
  return height * (1 - u) * (1 + 0.3 * u);
}
double pointed_stomp(double x) { return pointed_tiptoe(0.85 - x); }

// Sides at 38 degrees, meeting in a top rounded over 3 cm either side of it (a parabola there).
double rounded_vee(double x) {
  const double length = 0.6, round = 0.03, slope = 0.78;
  const double d = std::abs(x - length / 2);
  return d >= round ? slope * (length / 2 - d) : slope * (length / 2 - round / 2 - d * d / (2 * round));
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

TEST_F(CoarseCorners, APointedTipToeIsATipToeAndAPointedStompAStompWalk) {
  for (double phase : {0.0, 0.25, 0.5, 0.75}) {
    EXPECT_EQ(read(trembling(pointed_tiptoe, 0.85, 0.004, phase)), "tiptoe") << "phase " << phase;
    EXPECT_EQ(read(trembling(pointed_stomp, 0.85, 0.004, phase)), "stomp_walk") << "phase " << phase;
  }
}

TEST_F(CoarseCorners, AnInvertedVWithATopRoundedByTremorIsAStiffWalk) {
  for (double phase : {0.0, 0.25, 0.5, 0.75})
    EXPECT_EQ(read(trembling(rounded_vee, 0.6, 0.004, phase)), "stiff_walk") << "phase " << phase;
}

TEST_F(CoarseCorners, ARoundStepWithTheSameTremorIsAWalk) {
  for (double phase : {0.0, 0.25, 0.5, 0.75})
    EXPECT_EQ(read(trembling(round_step, 0.7, 0.005, phase)), "walk") << "phase " << phase;
}

// A 7 mm wobble while the pen stops for 80-140 ms, a third or nearly half-way along a step or a
// jump: each knot's chords turn sharply two or three times. Counted as so many corners (as before
// knot_max_path), they left the step or the jump `unknown` in 17 of these 48 drawings.
TEST_F(CoarseCorners, AStepOrAJumpWhereTheTremblingHandHesitatedIsStillOne) {
  RecognitionThresholds no_knots = vocabulary->thresholds;
  no_knots.knot_max_path = 0;
  int broken_without = 0;
  for (double stop_for : {0.08, 0.11, 0.14})
    for (double at : {0.3, 0.45})
      for (double phase : {0.0, 0.25, 0.5, 0.75}) {
        MotionPoints step = trembling(round_step, 0.7, 0.007, phase, 9, at * 0.7, stop_for);
        MotionPoints jump = trembling(round_jump, 1.2, 0.007, phase, 9, at * 1.2, stop_for);
        EXPECT_EQ(read(step), "walk") << "stopped " << stop_for << " s at " << at << ", phase " << phase;
        EXPECT_EQ(read(jump), "jump") << "stopped " << stop_for << " s at " << at << ", phase " << phase;
        for (const MotionPoints* drawn : {&step, &jump}) {
          Recognition without = recognize(*drawn, *vocabulary, no_knots);
          broken_without += without.motions.empty() || without.motions[0].type == "unknown";
        }
      }
  EXPECT_GE(broken_without, 8) << "the knots should break readings when counted as corners";
}

// The knot drawn where the hand stops on the loop turns the pen a whole turn either way at the
// scale of a few centimetres: the loop's sense, from the pen's total turning, is measured on a
// path coarse enough to pass over it (a back flip whose loop was cancelled by its knot was read as
// a handspring, its arc's dip with no loop).
TEST_F(CoarseCorners, ABackFlipWhoseLoopHasAKnotIsStillABackFlip) {
  for (double stop_for : {0.1, 0.14})
    for (double phase : {0.0, 0.25, 0.5, 0.75})
      EXPECT_EQ(read(hesitating_back_flip(stop_for, phase)), "back_flip")
          << "stopped " << stop_for << " s, phase " << phase;
}

}  // namespace
}  // namespace doodle
