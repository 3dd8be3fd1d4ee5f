// When a rest between two gestures is a stand: the pen held for more than stand_pause. A slowly
// ended stroke and a slowly started one are not part of the hold, and a coarse mouse that jitters
// by one whole pixel, or a trembling hand, while held is still holding.
#include <doodle/recognizer.hpp>
#include <doodle/vocabulary.hpp>
#include <gtest/gtest.h>

#include "test_support.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace doodle {
namespace {

// Minimum-jerk progress 0..1: a hand starts and stops slowly.
double min_jerk(double u) { return u * u * u * (10 - 15 * u + 6 * u * u); }

struct Drawing {
  MotionPoints motion;
  double t = 0;
  double rate = 120;
  double pixel = 0;  // > 0: positions snap to this grid and repeated positions send no event

  void add(Vec2 p) {
    if (pixel > 0) {
      p = {std::round(p.x / pixel) * pixel, std::round(p.y / pixel) * pixel};
      if (!motion.points.empty() && motion.points.back().x == p.x && motion.points.back().y == p.y) return;
    }
    motion.points.push_back({p.x, p.y, t});
  }
  // A shuffle along the ground from x0 to x1, slow at both ends.
  void shuffle(double x0, double x1, double seconds) {
    int n = int(seconds * rate);
    for (int i = 0; i <= n; ++i, t += 1 / rate) add({x0 + (x1 - x0) * min_jerk(double(i) / n), 0.0});
    t -= 1 / rate;
  }
  // The pen held at p with a tremor of `tremor` metres.
  void hold(Vec2 p, double seconds, double tremor, std::mt19937& rng) {
    std::uniform_real_distribution<double> jitter(-tremor, tremor);
    int n = int(seconds * rate);
    for (int i = 1; i <= n; ++i) {
      t += 1 / rate;
      add({p.x + jitter(rng), p.y + jitter(rng)});
    }
  }
  // The pen held at p by a hand with a tremor: a circling of `amplitude` metres at `hz`.
  void tremble(Vec2 p, double seconds, double amplitude, double hz) {
    int n = int(seconds * rate);
    for (int i = 1; i <= n; ++i) {
      t += 1 / rate;
      double phase = 2 * kPi * hz * i / rate;
      add({p.x + amplitude * std::sin(phase), p.y + amplitude * (1 - std::cos(phase))});
    }
  }
  // A stroke along the ground from x0 to x1 at a steady speed: it starts fast, at full speed
  // from its first event.
  void slide(double x0, double x1, double seconds) {
    int n = int(seconds * rate);
    for (int i = 1; i <= n; ++i) {
      t += 1 / rate;
      add({x0 + (x1 - x0) * i / n, 0.0});
    }
  }
  // A walking step from x0 to x1 (an arc of the given height), slow at both ends.
  void step(double x0, double x1, double height, double seconds) {
    int n = int(seconds * rate);
    for (int i = 1; i <= n; ++i) {
      t += 1 / rate;
      double s = min_jerk(double(i) / n);
      add({x0 + (x1 - x0) * s, height * 4 * s * (1 - s)});
    }
  }
};

class Stands : public test::WithHumanVocabulary {
 protected:
  // The motions recognized for: a slow shuffle, the pen held `held` seconds, a slow step.
  std::vector<std::string> shuffle_hold_step(double held, double pixel, double tremor) {
    std::mt19937 rng(7);
    Drawing d;
    d.pixel = pixel;
    d.rate = pixel > 0 ? 60 : 120;
    d.shuffle(0.0, 0.3, 1.0);
    d.hold({0.3, 0.0}, held, tremor, rng);
    d.step(0.3, 0.8, 0.15, 1.2);
    return types_of(d);
  }
  // The same, held by a hand trembling `amplitude` metres at `hz`.
  std::vector<std::string> shuffle_tremble_step(double held, double amplitude, double hz) {
    Drawing d;
    d.rate = 150;
    d.shuffle(0.0, 0.3, 1.0);
    d.tremble({0.3, 0.0}, held, amplitude, hz);
    d.step(0.3, 0.8, 0.15, 1.2);
    return types_of(d);
  }
  std::vector<std::string> types_of(const Drawing& d) {
    std::vector<std::string> types;
    for (const Motion& m : recognize(d.motion, *vocabulary, vocabulary->thresholds).motions) types.push_back(m.type);
    return types;
  }
};

std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : " ") + s;
  return out;
}

TEST_F(Stands, AShortPauseBetweenSlowStrokesIsNoStand) {
  // 0.25 s held; with the slow end of the shuffle and the slow start of the step the pen stays
  // within pause_radius for over stand_pause, but it is held for less.
  EXPECT_EQ(joined(shuffle_hold_step(0.25, 0, 0.001)), "shuffle walk");
}

TEST_F(Stands, APenHeldLongerThanStandPauseIsAStand) {
  EXPECT_EQ(joined(shuffle_hold_step(0.8, 0, 0.001)), "shuffle stand walk");
  // A shaky hand: 3 mm of tremor while holding.
  EXPECT_EQ(joined(shuffle_hold_step(0.8, 0, 0.003)), "shuffle stand walk");
}

TEST_F(Stands, ACoarseMouseJitteringByAPixelIsHolding) {
  // A zoomed-out canvas: 5 mm pixels, events only when the pointer moves, one pixel of jitter.
  EXPECT_EQ(joined(shuffle_hold_step(0.8, 0.005, 0.003)), "shuffle stand walk");
  EXPECT_EQ(joined(shuffle_hold_step(0.25, 0.005, 0.003)), "shuffle walk");
}

TEST_F(Stands, APenHeldByATremblingHandIsHolding) {
  // Essential tremor: the held pen circles 5-7 mm at 4.5-8 Hz, moving a centimetre within
  // hold_window, which a steady hand's hold never does.
  for (double amplitude : {0.005, 0.007})
    for (double hz : {4.5, 8.0}) {
      SCOPED_TRACE(testing::Message() << amplitude << " m at " << hz << " Hz");
      EXPECT_EQ(joined(shuffle_tremble_step(0.8, amplitude, hz)), "shuffle stand walk");
      EXPECT_EQ(joined(shuffle_tremble_step(0.25, amplitude, hz)), "shuffle walk");
    }
}

// A 60 Hz mouse on a zoomed-out canvas (5 mm pixels), and the motions a recognition names.
Drawing coarse_mouse() {
  Drawing d;
  d.pixel = 0.005;
  d.rate = 60;
  return d;
}
std::string motions_of(const Recognition& r) {
  std::vector<std::string> types;
  for (const Motion& m : r.motions) types.push_back(m.type);
  return joined(types);
}

}  // namespace
// A mouse held perfectly still sends no events at all: the rest is only a time gap before the
// next point, a pixel away (corpus C: 75 stands missed, and ground strokes merged across such
// rests). It is a stand when the gap is longer than stand_pause, and the step after it starts
// where the pen moved, not where it stopped. Tokens still index the points as given.
TEST_F(Stands, AMouseThatSendsNothingWhileHeldIsHolding) {
  for (double held : {0.8, 0.25}) {
    SCOPED_TRACE(testing::Message() << held << " s held");
    Drawing d = coarse_mouse();
    d.step(0.0, 0.5, 0.15, 0.6);
    double rest_from = d.t;
    d.t += held;  // nothing at all while the mouse rests
    d.step(0.5, 1.0, 0.15, 0.6);
    Recognition r = recognize(d.motion, *vocabulary, vocabulary->thresholds);
    if (held < 0.5) {
      EXPECT_EQ(motions_of(r), "walk walk");
      continue;
    }
    ASSERT_EQ(motions_of(r), "walk stand walk");
    EXPECT_GT(r.motions[2].t0, rest_from + held - 0.1) << "the step starts when the mouse moves";
    for (const Token& token : r.tokens) EXPECT_LT(token.last, d.motion.points.size());
    EXPECT_EQ(r.tokens.back().last, d.motion.points.size() - 1);
  }
}

// ... and so it is when the mouse sets off fast: its first event after the rest is 2.5 cm away
// (a slide at 1.5 m/s on a 60 Hz mouse), beyond pause_radius, and the rest is still the gap
// before it (corpus C: stands after landings, and a shuffle and a slide merged into one).
TEST_F(Stands, AMouseThatSetsOffFastAfterARestWasHolding) {
  for (double held : {0.8, 0.3}) {
    SCOPED_TRACE(testing::Message() << held << " s held");
    Drawing d = coarse_mouse();
    d.shuffle(0.0, 0.3, 0.6);
    double rest_from = d.t;
    d.t += held;
    d.slide(0.3, 1.8, 1.0);
    Recognition r = recognize(d.motion, *vocabulary, vocabulary->thresholds);
    EXPECT_EQ(motions_of(r), held > 0.5 ? "shuffle stand slide" : "shuffle slide");
    EXPECT_GT(r.motions.back().t0, rest_from + held - 0.1) << "the slide starts when the mouse moves";
    EXPECT_EQ(r.tokens.back().last, d.motion.points.size() - 1);
  }
  // A mouse that crept a pixel at a time before the rest (events 0.1 s apart), and one whose
  // first step after the rest came 7 ms after its first move (timestamp jitter), rested too.
  for (bool creeping : {true, false}) {
    SCOPED_TRACE(creeping ? "crept before the rest" : "jittered after it");
    Drawing d = coarse_mouse();
    d.shuffle(0.0, 0.3, 0.6);
    if (creeping)
      for (int i = 1; i <= 8; ++i) {
        d.t += 0.1;
        d.add({0.3 + 0.005 * i, 0.0});
      }
    double rest_from = d.t;
    d.t += 0.8;
    Vec2 at = d.motion.points.back().position();
    d.add({at.x + 0.025, 0.0});
    d.t += (creeping ? 1.0 / 60 : 0.007) - 1.0 / 60;  // slide() steps on by a frame first
    d.slide(at.x + 0.025, at.x + 1.5, 1.0);
    Recognition r = recognize(d.motion, *vocabulary, vocabulary->thresholds);
    EXPECT_EQ(motions_of(r), "shuffle stand slide");
    EXPECT_GT(r.motions.back().t0, rest_from + 0.7) << "the slide starts when the mouse moves";
  }
}

// A gap is no rest where the pen went on moving through it: a pen whose samples dropped out
// for 0.8 s at 1.5 m/s, and events held up and then delivered together (a busy machine).
TEST_F(Stands, AGapThePenMovedThroughIsNoRest) {
  {
    Drawing dropout;
    dropout.rate = 120;
    dropout.slide(0.0, 1.5, 1.0);
    dropout.t += 0.8;
    dropout.slide(2.7, 4.2, 1.0);
    EXPECT_EQ(joined(types_of(dropout)), "slide");
  }
  {
    Drawing burst;
    burst.rate = 60;
    burst.slide(0.0, 1.5, 1.0);
    double held_up = burst.t;
    burst.slide(1.5, 3.0, 1.0);
    // The events of the 0.8 s after held_up arrive at its end, a microsecond apart.
    size_t k = 0;
    for (TimedPoint& p : burst.motion.points)
      if (p.t > held_up && p.t <= held_up + 0.8) p.t = held_up + 0.8 + 1e-6 * double(k++);
    EXPECT_EQ(joined(types_of(burst)), "slide");
  }
}

// A hand-written or sparsely logged file: a point every 0.15 s, longer than pause_min_time. Time
// between two points that are far apart is the pen moving, not resting at the first.
TEST_F(Stands, APenSampledMoreSparselyThanAPauseIsNoStringOfPauses) {
  for (double rate : {1 / 0.15, 1 / 0.13}) {
    SCOPED_TRACE(rate);
    Drawing walk;
    walk.rate = rate;
    walk.motion.points.push_back({0.0, 0.0, 0.0});
    for (int i = 0; i < 3; ++i) walk.step(0.8 * i, 0.8 * (i + 1), 0.25, 0.6);
    EXPECT_EQ(joined(types_of(walk)), "walk walk walk");
    Drawing slide;
    slide.rate = rate;
    slide.motion.points.push_back({0.0, 0.0, 0.0});
    slide.slide(0.0, 1.5, 1.5);
    EXPECT_EQ(joined(types_of(slide)), "slide");
  }
}

}  // namespace doodle
