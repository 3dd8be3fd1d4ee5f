// Word parsing and identification on hand-made paths and tokens, independent of the tokenizer:
// where words end, what is measured on them (apex ratio, loops and their turning, dips), and
// which motion the bundled plugins pick.
#include <doodle/recognizer.hpp>
#include <doodle/thresholds.hpp>
#include <doodle/vocabulary.hpp>
#include <gtest/gtest.h>

#include "identification_fixture.hpp"
#include "test_support.hpp"

#include <cmath>
#include <functional>

namespace doodle {
namespace {

// Samples a path s in [0, 1] at n points over `duration` seconds.
std::vector<TimedPoint> sample(const std::function<Vec2(double)>& path, int n = 200, double duration = 1.0) {
  std::vector<TimedPoint> points;
  for (int i = 0; i < n; ++i) {
    double s = double(i) / (n - 1);
    Vec2 p = path(s);
    points.push_back({p.x, p.y, s * duration});
  }
  return points;
}

// Tokens cut at the local extrema of y (rising 'a', falling 'b'), as the tokenizer would.
// A curved token of points[a..b]: rising 'a' or falling 'b'.
Token curved_token(const std::vector<TimedPoint>& points, size_t a, size_t b) {
  Token t;
  t.first = a;
  t.last = b;
  t.start = points[a].position();
  t.end = points[b].position();
  t.t0 = points[a].t;
  t.t1 = points[b].t;
  t.symbol = t.end.y >= t.start.y ? 'a' : 'b';
  t.max_y = -INFINITY;
  for (size_t i = a; i <= b; ++i) t.max_y = std::max(t.max_y, points[i].y);
  return t;
}

std::vector<Token> curved_tokens(const std::vector<TimedPoint>& points) {
  std::vector<Token> tokens;
  size_t start = 0;
  auto close = [&](size_t end) {
    tokens.push_back(curved_token(points, start, end));
    start = end;
  };
  for (size_t i = 1; i + 1 < points.size(); ++i) {
    bool peak = points[i].y > points[i - 1].y && points[i].y >= points[i + 1].y;
    bool valley = points[i].y < points[i - 1].y && points[i].y <= points[i + 1].y;
    if ((peak || valley) && i - start > 2) close(i);
  }
  close(points.size() - 1);
  return tokens;
}

Vec2 arc(double s, double length, double height, double apex = 0.5) {
  double u = s < apex ? s / apex : (1 - s) / (1 - apex);
  return {length * s, height * (1 - (1 - u) * (1 - u))};
}

// An arc with loops at its top; clockwise loops go top -> forward -> under -> back.
Vec2 looped_arc(double s, double length, double height, int loops, const std::vector<bool>& clockwise, double r = 0.2) {
  Vec2 p = arc(s, length, height);
  double s1 = 0.3, s2 = 0.7;
  if (s > s1 && s < s2) {
    double phase = loops * (s - s1) / (s2 - s1);
    int k = std::min(loops - 1, int(phase));
    double phi = 2 * kPi * (phase - k);
    if (clockwise[k]) p += Vec2(r * std::sin(phi), r * (std::cos(phi) - 1));
    else p += Vec2(r * std::sin(phi), -r * (std::cos(phi) - 1));  // bottom -> forward -> over -> back
  }
  return p;
}

Word whole_word(const std::vector<Token>& tokens) {
  Word w;
  w.first_token = 0;
  w.last_token = tokens.size() - 1;
  for (auto& t : tokens) w.symbols.push_back(t.symbol);
  return w;
}

TEST(MeasureWord, ApexRatioAndHeightOfAnArc) {
  RecognitionThresholds th;
  auto points = sample([](double s) { return arc(s, 0.6, 0.2, 0.25); });
  auto tokens = curved_tokens(points);
  ASSERT_EQ(tokens.size(), 2u);
  doodle_gesture g = measure_word(whole_word(tokens), tokens, points, th);
  EXPECT_NEAR(g.alpha, 0.25, 0.02);
  EXPECT_NEAR(g.height, 0.2, 0.005);
  EXPECT_NEAR(g.length, 0.6, 1e-9);
  EXPECT_EQ(g.direction, 1);
  EXPECT_EQ(g.loops, 0);
  EXPECT_EQ(g.dips, 0);
}

TEST(MeasureWord, BackwardArcsHaveTheirApexRatioAlongTheirTravel) {
  RecognitionThresholds th;
  auto points = sample([](double s) { Vec2 p = arc(s, 0.6, 0.2, 0.8); return Vec2(-p.x, p.y); });
  auto tokens = curved_tokens(points);
  doodle_gesture g = measure_word(whole_word(tokens), tokens, points, th);
  EXPECT_EQ(g.direction, -1);
  EXPECT_NEAR(g.alpha, 0.8, 0.02);
}

// A low flat arc drawn with a mouse on a zoomed-out canvas (4 mm pixels) tops out in a plateau of
// equal rows many centimetres wide; the apex is in the plateau where the arc's shape puts it, not
// at its first point (which made late-apex stomps read as walks).
TEST(MeasureWord, TheApexOfALowArcOnCoarsePixelsIsWhereTheArcPeaks) {
  RecognitionThresholds th;
  const double pixel = 0.004;
  for (double apex : {0.2, 0.5, 0.78}) {
    auto points = sample([&](double s) {
      Vec2 p = arc(s, 0.7, 0.065, apex);
      return Vec2(std::round(p.x / pixel) * pixel, std::round(p.y / pixel) * pixel);
    });
    auto tokens = curved_tokens(points);
    doodle_gesture g = measure_word(whole_word(tokens), tokens, points, th);
    EXPECT_NEAR(g.alpha, apex, 0.05) << "apex at " << apex;
    EXPECT_NEAR(g.height, 0.065, pixel) << "apex at " << apex;
  }
}

TEST(MeasureWord, LoopsAndTheirDirection) {
  RecognitionThresholds th;
  struct Case {
    int loops;
    std::vector<bool> clockwise;
    int expected_clockwise;
  } cases[] = {{1, {true}, 1}, {1, {false}, 0}, {2, {true, true}, 2}, {2, {false, false}, 0},
               {2, {true, false}, 1}, {3, {true, true, true}, 3}};
  for (const auto& c : cases) {
    for (int direction : {1, -1}) {
      auto points = sample([&](double s) {
        Vec2 p = looped_arc(s, 1.6, 1.2, c.loops, c.clockwise);
        // Mirroring x turns a clockwise loop counter-clockwise; draw the mirror with the opposite sense.
        return direction > 0 ? p : Vec2(-p.x, p.y);
      }, 600, 1.5);
      auto tokens = curved_tokens(points);
      doodle_gesture g = measure_word(whole_word(tokens), tokens, points, th);
      EXPECT_EQ(g.loops, c.loops) << c.loops << " loops, direction " << direction;
      int expected = direction > 0 ? c.expected_clockwise : c.loops - c.expected_clockwise;
      EXPECT_EQ(g.clockwise_loops, expected) << c.loops << " loops, direction " << direction;
    }
  }
}

// A jump arc drawn steep at both ends, leaning back a little as it leaves and lands (the pen
// starts up and slightly backwards, comes down slightly backwards): its own turning is a little
// over half a turn, so its end tangents differ by nearly +-180 degrees. The loop's sense must come
// from the loop, not from which side of the half turn the ends' difference wraps to.
TEST(MeasureWord, TheLoopSenseOfAnArcSteepAtBothEnds) {
  RecognitionThresholds th;
  const double lean = 5 * kPi / 180;
  for (bool clockwise : {false, true}) {
    for (int direction : {1, -1}) {
      auto points = sample([&](double s) {
        double theta = -lean + s * (kPi + 2 * lean);  // half an ellipse, a little past each end
        Vec2 p{0.8 - 0.8 * std::cos(theta), 1.2 * std::sin(theta)};
        if (s > 0.4 && s < 0.6) {
          double phi = 2 * kPi * (s - 0.4) / 0.2, r = 0.2;
          p += clockwise ? Vec2(r * std::sin(phi), r * (std::cos(phi) - 1)) : Vec2(r * std::sin(phi), -r * (std::cos(phi) - 1));
        }
        // Mirroring x turns the loop's sense; draw the mirror with the opposite sense.
        return direction > 0 ? p : Vec2(-p.x, p.y);
      }, 800, 1.5);
      auto tokens = curved_tokens(points);
      doodle_gesture g = measure_word(whole_word(tokens), tokens, points, th);
      ASSERT_EQ(g.loops, 1) << clockwise << " " << direction;
      bool seen_clockwise = direction > 0 ? clockwise : !clockwise;
      EXPECT_EQ(g.clockwise_loops, seen_clockwise ? 1 : 0) << "clockwise " << clockwise << ", direction " << direction;
      EXPECT_NEAR(g.clockwise_measure, seen_clockwise ? 1.0 : 0.0, 0.2) << "clockwise " << clockwise << ", direction " << direction;
    }
  }
}

// A butterfly's flat top covers at least flat_top_fraction of its length, levelled or tilted; a
// round top is not flat, however broad (a half-ellipse 2 m wide stays near its top for 31 % of
// its length), nor is a short flat between two round shoulders (a leap's top drawn level).
TEST(MeasureWord, AFlatTopCoversMuchOfTheGestureAndABroadRoundTopIsNotFlat) {
  RecognitionThresholds th;
  // Rise (a quarter sine), a straight top of `flat` metres tilted by `tilt`, fall; 1.6 m long.
  auto butterfly = [](double flat, double tilt) {
    double r = (1.6 - flat) / 2, h = 1.0;
    return sample([=](double s) -> Vec2 {
      double x = s * 1.6;
      if (x < r) return {x, h * std::sin(kPi / 2 * x / r)};
      if (x < r + flat) return {x, h + tilt * (x - r) / flat};
      double u = (x - r - flat) / r;
      return {x, (h + tilt) * std::cos(kPi / 2 * u)};
    }, 400, 2.0);
  };
  auto flat_top = [&](const std::vector<TimedPoint>& points) {
    auto tokens = curved_tokens(points);
    return measure_word(whole_word(tokens), tokens, points, th).flat_top;
  };
  for (auto [flat, tilt] : {std::pair{0.7, 0.0}, std::pair{0.75, 0.06}, std::pair{0.9, -0.1}})
    EXPECT_EQ(flat_top(butterfly(flat, tilt)), 1) << flat << " m top, tilt " << tilt;
  EXPECT_EQ(flat_top(butterfly(0.3, 0.0)), 0) << "a 0.3 m flat in 1.6 m";
  // Plain jump arcs, even long low ones, and broad half-ellipses.
  for (double height : {1.0, 0.6}) {
    EXPECT_EQ(flat_top(sample([=](double s) -> Vec2 { return arc(s, 2.2, height); }, 400, 2.0)), 0) << height << " m high";
    auto ellipse = sample([=](double s) -> Vec2 { return {2.0 * s, height * std::sin(kPi * s)}; }, 400, 2.0);
    EXPECT_EQ(flat_top(sample([=](double s) -> Vec2 {
                double u = 2 * s - 1;
                return {1.0 + u, height * std::sqrt(std::max(0.0, 1 - u * u))};
              }, 400, 2.0)), 0) << "a half-ellipse " << height << " m high";
    EXPECT_EQ(flat_top(ellipse), 0) << "a sine arch " << height << " m high";
  }
}

// A flat top tokenized as its own 'h' strokes is flat when the run of them is flat_top_fraction
// of the length; the top pixel row of a round leap drawn with a mouse (6.6 mm pixels, the
// editor's default zoom) comes out as a short 'h' of its own and is no flat top: such leaps read
// as butterflies in the recorded corpus.
TEST(MeasureWord, OnlyALongRunOfFlatTokensAtTheTopIsAFlatTop) {
  RecognitionThresholds th;
  const double pixel = 3.4 / 512;
  auto snapped = [&](double v) { return std::round(v / pixel) * pixel; };
  // Rise to the first point of the top row, along the row, fall: three tokens a h b.
  auto tokens_at_top_row = [](const std::vector<TimedPoint>& points) {
    size_t top_first = 0, top_last = 0;
    for (size_t i = 0; i < points.size(); ++i)
      if (points[i].y > points[top_first].y) top_first = top_last = i;
      else if (points[i].y == points[top_first].y && top_last + 1 == i) top_last = i;
    std::vector<Token> tokens{curved_token(points, 0, top_first), curved_token(points, top_first, top_last),
                              curved_token(points, top_last, points.size() - 1)};
    tokens[1].symbol = 'h';
    return tokens;
  };
  auto leap = sample([&](double s) -> Vec2 {
    Vec2 p = arc(s, 1.31, 0.75);
    return {snapped(p.x), snapped(p.y)};
  }, 40, 0.75);
  auto leap_tokens = tokens_at_top_row(leap);
  ASSERT_GE(leap_tokens[1].last, leap_tokens[1].first + 1) << "the top row has two points or more";
  EXPECT_EQ(measure_word(whole_word(leap_tokens), leap_tokens, leap, th).flat_top, 0)
      << "a round leap whose top pixel row is a token of its own";
  // A butterfly's top, 0.7 m of 1.6 m, drawn as its own straight stroke.
  auto butterfly = sample([](double s) -> Vec2 {
    double x = s * 1.6;
    if (x < 0.45) return {x, std::sin(kPi / 2 * x / 0.45)};
    if (x < 1.15) return {x, 1.0};
    return {x, std::cos(kPi / 2 * (x - 1.15) / 0.45)};
  }, 160, 1.5);
  auto butterfly_tokens = tokens_at_top_row(butterfly);
  EXPECT_EQ(measure_word(whole_word(butterfly_tokens), butterfly_tokens, butterfly, th).flat_top, 1);
}

TEST(MeasureWord, ADipIsNotALoop) {
  RecognitionThresholds th;
  auto points = sample([](double s) {
    Vec2 p = arc(s, 1.6, 1.2);
    p.y -= 0.35 * std::exp(-std::pow((s - 0.5) / 0.07, 2));  // an "m" top
    return p;
  }, 400);
  auto tokens = curved_tokens(points);
  ASSERT_EQ(tokens.size(), 4u);
  doodle_gesture g = measure_word(whole_word(tokens), tokens, points, th);
  EXPECT_EQ(g.loops, 0);
  EXPECT_EQ(g.dips, 1);
}

TEST(MeasureWord, ALoopDrawnAboveThePathIsALoopAndARetracedStrokeIsNot) {
  RecognitionThresholds th;
  // A jump arc with a counter-clockwise loop standing on its top (a cursive "l"): tokens "ab".
  auto above = sample([](double s) {
    const double r = 0.2;
    if (s < 0.4) return arc(s / 0.4 * 0.5, 1.6, 1.2);
    if (s > 0.6) return arc(0.5 + (s - 0.6) / 0.4 * 0.5, 1.6, 1.2);
    double a = -kPi / 2 + 2 * kPi * (s - 0.4) / 0.2;  // from the bottom of the circle, anticlockwise
    return Vec2{0.8 + r * std::cos(a), 1.2 + r + r * std::sin(a)};
  }, 600);
  auto tokens = curved_tokens(above);
  doodle_gesture g = measure_word(whole_word(tokens), tokens, above, th);
  EXPECT_EQ(g.loops, 1);
  EXPECT_EQ(g.clockwise_loops, 0);
  // Straight up and back down, drifting 4 cm back on the way down: no loop, and the word ends
  // on the ground so that the next gesture is a word of its own.
  auto retrace = sample([](double s) {
    return s < 0.5 ? Vec2{0.0, 0.3 * s / 0.5} : Vec2{-0.04 * (s - 0.5) / 0.5, 0.3 * (1 - s) / 0.5};
  }, 200);
  auto up_down = curved_tokens(retrace);
  ASSERT_EQ(up_down.size(), 2u);
  EXPECT_EQ(measure_word(whole_word(up_down), up_down, retrace, th).loops, 0);
  EXPECT_TRUE(word_ends_after(up_down, 1, 0, retrace, th));
}

TEST(MeasureWord, AStrokeUpAndDownInPlaceDriftingSidewaysIsNoLoopAndEndsOnTheGround) {
  RecognitionThresholds th;
  // Stomps in place as a shaky hand draws them (corpus B's stomp_in_place read as unknown): the
  // pen first slips 3 cm forward on the ground, goes straight up and comes down 4 cm behind its
  // start, slanting sideways over the last centimetres, and goes straight up again (a tuck jump).
  auto stomps = sample([](double s) {
    if (s < 0.1) return Vec2{0.03 * s / 0.1, 0.0};
    if (s < 0.3) return Vec2{0.03, 0.3 * (s - 0.1) / 0.2};
    if (s < 0.5) {
      double u = (s - 0.3) / 0.2;  // down, then slanting towards -x near the ground
      return Vec2{0.03 - 0.07 * u * u * u, 0.3 * (1 - u)};
    }
    return Vec2{-0.04, 0.8 * (s - 0.5) / 0.5};
  }, 500);
  auto tokens = curved_tokens(stomps);
  ASSERT_EQ(tokens.size(), 3u);  // along and up, down, up again
  EXPECT_TRUE(word_ends_after(tokens, 1, 0, stomps, th));
  Word up_down = whole_word(tokens);
  up_down.last_token = 1;
  up_down.symbols = "ab";
  doodle_gesture g = measure_word(up_down, tokens, stomps, th);
  EXPECT_EQ(g.loops, 0);
  EXPECT_EQ(g.dips, 0);
  EXPECT_LT(g.length, th.in_place_max);
  // Drifting 4 cm towards -x on the way up, and slanting 5 cm back towards +x over the fall's
  // last centimetres: the pen heads "back" at the ground, yet the word ends there.
  auto slanted = sample([](double s) {
    if (s < 0.25) return Vec2{-0.04 * s / 0.25, 0.3 * s / 0.25};
    if (s < 0.5) {
      double u = (s - 0.25) / 0.25;
      return Vec2{-0.04 + 0.05 * std::pow(u, 6), 0.3 * (1 - u)};
    }
    return Vec2{0.01, 0.8 * (s - 0.5) / 0.5};
  }, 500);
  auto slanted_tokens = curved_tokens(slanted);
  ASSERT_EQ(slanted_tokens.size(), 3u);
  EXPECT_TRUE(word_ends_after(slanted_tokens, 1, 0, slanted, th));
}

TEST(MeasureWord, ABacktrackThatDoesNotTurnThePenRoundIsNoLoop) {
  RecognitionThresholds th;
  // A walking step whose hand hesitates at the top and slips 3.5 cm back (and 1 cm down) before
  // going on: a "Z" at the apex, turning one way and then back, nothing like a loop's whole turn.
  auto slipped = sample([](double s) {
    if (s < 0.45) return arc(s / 0.45 * 0.5, 0.6, 0.2);
    if (s < 0.55) return arc(0.5, 0.6, 0.2) + Vec2{-0.035, -0.01} * ((s - 0.45) / 0.1);
    return arc(0.5 + (s - 0.55) / 0.45 * 0.5, 0.6, 0.2) + Vec2{-0.035, -0.01} * ((1 - s) / 0.45);
  }, 400);
  auto tokens = curved_tokens(slipped);
  doodle_gesture g = measure_word(whole_word(tokens), tokens, slipped, th);
  EXPECT_EQ(g.loops, 0);
  // A loop as small as a moonwalk's (14 cm across) on the same step is one.
  auto looped = sample([](double s) { return looped_arc(s, 0.6, 0.2, 1, {true}, 0.07); }, 400);
  auto looped_tokens = curved_tokens(looped);
  EXPECT_EQ(measure_word(whole_word(looped_tokens), looped_tokens, looped, th).loops, 1);
}

TEST(WordEnds, AtTheGroundButNotAtTheBottomOfALoop) {
  RecognitionThresholds th;
  // Two walking arcs: the first ends on the ground.
  auto points = sample([](double s) { return s < 0.5 ? arc(2 * s, 0.6, 0.2) : arc(2 * s - 1, 0.6, 0.2) + Vec2(0.6, 0); }, 400);
  auto tokens = curved_tokens(points);
  ASSERT_EQ(tokens.size(), 4u);
  EXPECT_FALSE(word_ends_after(tokens, 0, 0, points, th));
  EXPECT_TRUE(word_ends_after(tokens, 1, 0, points, th));
  // A low loop whose bottom nearly touches the ground does not end the word.
  auto looped = sample([](double s) { return looped_arc(s, 0.8, 0.35, 1, {true}, 0.16); }, 400);
  auto loop_tokens = curved_tokens(looped);
  ASSERT_EQ(loop_tokens.size(), 4u);
  EXPECT_LT(loop_tokens[1].end.y, th.ground_tolerance);
  EXPECT_FALSE(word_ends_after(loop_tokens, 1, 0, looped, th));
  EXPECT_TRUE(word_ends_after(loop_tokens, 3, 0, looped, th));
}

// A shuffle drawn by a trembling hand comes out curved and rising ('a') rather than flat ('h'),
// but it stays along the ground: its word ends there, and the jump after it is a word of its own
// (before, the two were one word, read as a jump or as unknown).
TEST(WordEnds, AfterAStrokeAlongTheGroundThatATremorCurved) {
  RecognitionThresholds th;
  auto points = sample([](double s) {
    if (s < 0.4) return Vec2{0.3 * s / 0.4, 0.012 * s / 0.4 + 0.004 * std::sin(2 * kPi * 3 * s / 0.4)};  // the shuffle
    return arc((s - 0.4) / 0.6, 0.8, 0.7) + Vec2{0.3, 0.012 * (1 - (s - 0.4) / 0.6)};                 // a jump
  }, 600, 2.0);
  std::vector<Token> tokens{curved_token(points, 0, 240), curved_token(points, 240, 420), curved_token(points, 420, 599)};
  ASSERT_EQ(tokens[0].symbol, 'a');
  ASSERT_LT(tokens[0].max_y, th.ground_tolerance);
  EXPECT_TRUE(word_ends_after(tokens, 0, 0, points, th));
  // The jump's rise, starting on the ground, is no stroke along it.
  EXPECT_FALSE(word_ends_after(tokens, 1, 1, points, th));
  EXPECT_TRUE(word_ends_after(tokens, 2, 1, points, th));

  // But the bottom of a low loop, where a token may lie wholly in the ground band, is still
  // inside the loop: the flip's word goes on.
  auto looped = sample([](double s) { return looped_arc(s, 0.8, 0.35, 1, {true}, 0.17); }, 400);
  size_t a = 0, b = 0;
  for (size_t i = 130; i < 270; ++i)  // the loop: s in 0.3..0.7
    if (looped[i].y < 0.05) (a == 0 ? a : b) = i;
  ASSERT_GT(a, 100u);
  ASSERT_GT(b, a + 2);
  std::vector<Token> loop_tokens{curved_token(looped, 0, a), curved_token(looped, a, b), curved_token(looped, b, 399)};
  ASSERT_LT(loop_tokens[1].max_y, th.ground_tolerance);
  EXPECT_FALSE(word_ends_after(loop_tokens, 1, 0, looped, th));
}

// A loop drawn larger than its jump reaches forward past the landing: the pen is back on the
// ground behind the loop's farthest point, but it has crossed its own way in, so the flip's word
// ends there and the step after it is a word of its own.
TEST(WordEnds, AtTheLandingOfALoopThatReachesPastIt) {
  RecognitionThresholds th;
  const Vec2 centre{0.6, 0.8};
  const double theta0 = std::atan2(-0.2, -0.3), turn = 2 * kPi + 0.3;
  auto points = sample([&](double s) {
    if (s < 0.15) return Vec2{0.3, 0.6} * (s / 0.15);  // up towards the loop
    if (s < 0.7) {  // once round, counter-clockwise, widening so that it crosses the way in
      double u = (s - 0.15) / 0.55, theta = theta0 + turn * u, r = 0.36 + 0.05 * u;
      return centre + r * Vec2{std::cos(theta), std::sin(theta)};
    }
    double end_theta = theta0 + turn, end_r = 0.41;
    Vec2 loop_end = centre + end_r * Vec2{std::cos(end_theta), std::sin(end_theta)};
    if (s < 0.8) return glm::mix(loop_end, Vec2{0.35, 0.0}, (s - 0.7) / 0.1);  // down to the ground
    return arc((s - 0.8) / 0.2, 0.6, 0.2) + Vec2{0.35, 0.0};  // a walking step
  }, 800, 3.0);
  auto tokens = curved_tokens(points);
  size_t landing = tokens.size();
  for (size_t i = 0; i < tokens.size(); ++i)
    if (tokens[i].end.y < th.ground_tolerance && std::abs(tokens[i].end.x - 0.35) < 0.02) landing = i;
  ASSERT_LT(landing, tokens.size());
  ASSERT_GT(landing + 1, 1u);
  EXPECT_TRUE(word_ends_after(tokens, landing, 0, points, th)) << "the flip lands before the step";
  Word flip{0, landing, "", 0};
  EXPECT_EQ(measure_word(flip, tokens, points, th).loops, 1);
  // Where the loop has not crossed its way in yet (its bottom), the word goes on.
  for (size_t i = 0; i < landing; ++i)
    if (tokens[i].end.y < tokens[i].start.y) {
      EXPECT_FALSE(word_ends_after(tokens, i, 0, points, th)) << i;
    }
}

// One flat token ('h') over all of `points`.
Token flat_token(const std::vector<TimedPoint>& points) {
  Token flat;
  flat.symbol = 'h';
  flat.first = 0;
  flat.last = points.size() - 1;
  flat.start = points.front().position();
  flat.end = points.back().position();
  return flat;
}

// A flat stroke on the ground ends the word (a shuffle), but the rising half of an arc so low
// and long that it tokenized straight ('h') does not: the word goes on to its falling half.
TEST(WordEnds, AtAFlatGroundStrokeButNotAtTheNearlyFlatRiseOfALowArc) {
  RecognitionThresholds th;
  auto low_arc = sample([](double s) { return arc(s, 0.7, 0.065, 0.8); });
  auto tokens = curved_tokens(low_arc);
  ASSERT_EQ(tokens.size(), 2u);
  tokens[0].symbol = 'h';  // as the tokenizer gives it: 6.5 cm of rise over 56 cm is straight
  ASSERT_LT(tokens[0].end.y, th.ground_tolerance);
  EXPECT_FALSE(word_ends_after(tokens, 0, 0, low_arc, th));
  EXPECT_TRUE(word_ends_after(tokens, 1, 0, low_arc, th));
  auto shuffle = sample([](double s) { return Vec2(0.5 * s, 0.01 + 0.01 * s); });
  std::vector<Token> ground{flat_token(shuffle)};
  EXPECT_TRUE(word_ends_after(ground, 0, 0, shuffle, th));
}

// A long slide drawn a little uphill (3 cm over 1.8 m: the rise of a step, by drift) still ends
// its word: it is not the flat first half of a very low arc, which rises at 3 degrees or more.
TEST(WordEnds, AtASlideDrawnSlightlyUphill) {
  RecognitionThresholds th;
  auto slide = sample([](double s) { return Vec2(1.8 * s, -0.005 + 0.036 * s); });
  std::vector<Token> ground{flat_token(slide)};
  ASSERT_GE(ground[0].end.y - ground[0].start.y, th.step_min_height);
  EXPECT_TRUE(word_ends_after(ground, 0, 0, slide, th));
}

TEST(WordEnds, AtALowJunctionBetweenArcsButNotAtAHighDip) {
  RecognitionThresholds th;
  auto hovering = sample([](double s) {  // the pen does not come back down to the ground between steps
    Vec2 p = s < 0.5 ? arc(2 * s, 0.6, 0.25) : arc(2 * s - 1, 0.6, 0.25) + Vec2(0.6, 0);
    return p + Vec2(0, 0.1 * std::exp(-std::pow((s - 0.5) / 0.1, 2)));
  }, 400);
  auto tokens = curved_tokens(hovering);
  ASSERT_EQ(tokens.size(), 4u);
  EXPECT_GT(tokens[1].end.y, th.ground_tolerance);
  EXPECT_TRUE(word_ends_after(tokens, 1, 0, hovering, th));
  auto handspring = sample([](double s) {
    Vec2 p = arc(s, 1.6, 1.2);
    p.y -= 0.35 * std::exp(-std::pow((s - 0.5) / 0.07, 2));
    return p;
  }, 400);
  auto high = curved_tokens(handspring);
  EXPECT_FALSE(word_ends_after(high, 1, 0, handspring, th));
}

using test::Identification;

TEST_F(Identification, StepsByApexRatio) {
  EXPECT_EQ(identify("ab", arc_gesture(0.6, 0.2, 0.5)), "walk");
  EXPECT_EQ(identify("ab", arc_gesture(0.6, 0.2, 0.2)), "tiptoe");
  EXPECT_EQ(identify("ab", arc_gesture(0.6, 0.2, 0.8)), "stomp_walk");
}

TEST_F(Identification, JumpsByHeightOrLengthAndLeapsByFeetApart) {
  EXPECT_EQ(identify("ab", arc_gesture(1.2, 0.8, 0.5, true)), "jump");
  EXPECT_EQ(identify("ab", arc_gesture(1.2, 0.8, 0.5, false)), "leap");
  EXPECT_EQ(identify("ab", arc_gesture(1.4, 0.3, 0.5, true)), "jump") << "longer than d_maxstep";
}

TEST_F(Identification, FlipsByLoopDirection) {
  doodle_gesture g = arc_gesture(1.6, 1.2, 0.5);
  g.loops = 2;
  g.clockwise_loops = 2;
  WordTrace trace;
  EXPECT_EQ(identify("ababab", g, &trace), "front_flip");
  EXPECT_EQ(trace.chosen, "front_flip");
  EXPECT_FALSE(trace.matched.empty());
  g.clockwise_loops = 0;
  EXPECT_EQ(identify("ababab", g), "back_flip");
  g.clockwise_loops = 1;
  EXPECT_EQ(identify("ababab", g), "flip_twist");
  g.loops = 0;
  g.dips = 1;
  EXPECT_EQ(identify("abab", g), "front_handspring");
  doodle_gesture low = arc_gesture(0.6, 0.3, 0.5);
  low.loops = 1;
  EXPECT_EQ(identify("abab", low), "moonwalk");
  // A stroke along the ground that turns back on itself by a wobble (a shaky hand, a mouse's
  // pixel rows) is still a shuffle: a loop needs room above the ground.
  doodle_gesture wobble = arc_gesture(0.55, 0.016, 0.5);
  wobble.loops = 1;
  EXPECT_EQ(identify("hh", wobble), "shuffle");
  EXPECT_EQ(identify("hahbb", wobble), "shuffle");
}

TEST_F(Identification, StraightGestures) {
  doodle_gesture vee = arc_gesture(0.5, 0.2, 0.5);
  vee.corners = 1;
  EXPECT_EQ(identify("ef", vee), "stiff_walk");
  doodle_gesture tall = arc_gesture(0.8, 0.7, 0.5);
  EXPECT_EQ(identify("ef", tall), "hop");
  doodle_gesture up_down = arc_gesture(0.02, 0.25, 0.5);
  EXPECT_EQ(identify("gg", up_down), "stomp_in_place");
  up_down.height = 0.8;
  EXPECT_EQ(identify("gg", up_down), "tuck_jump");
  EXPECT_EQ(identify("h", arc_gesture(0.5, 0.0, 0.5)), "shuffle");
  EXPECT_EQ(identify("h", arc_gesture(1.5, 0.0, 0.5)), "slide");
}

// An inverted V flatter than angle_rule_deg (sides at 27 degrees: 0.6 m long, 0.15 m high) has
// horizontal sides ('hh'), and the recorded corpus drew it so: with its corner at the top it is a
// stiff walk, not a shuffle 15 cm above the ground. A tip-toe whose long low fall came out
// horizontal ('eh') has a round top: no V. Two horizontal strokes that stay near the ground are
// still a shuffle; a V whose rising side a hesitation split in two ('eef') is a V.
TEST_F(Identification, FlatAndSplitInvertedVsAreStiffWalksAndAFlatStrokeAlongTheGroundIsAShuffle) {
  doodle_gesture flat_vee = arc_gesture(0.6, 0.15, 0.5);
  flat_vee.corners = 1;
  EXPECT_EQ(identify("hh", flat_vee), "stiff_walk");
  EXPECT_EQ(identify("hf", flat_vee), "stiff_walk");
  EXPECT_NE(identify("eh", arc_gesture(0.75, 0.1, 0.17)), "stiff_walk") << "a tip-toe's round top";
  EXPECT_EQ(identify("hh", arc_gesture(0.6, 0.02, 0.5)), "shuffle");
  EXPECT_EQ(identify("hh", arc_gesture(1.4, 0.03, 0.5)), "slide");
  doodle_gesture split_vee = arc_gesture(0.55, 0.25, 0.5);
  split_vee.corners = 1;
  EXPECT_EQ(identify("eef", split_vee), "stiff_walk");
  EXPECT_EQ(identify("eff", split_vee), "stiff_walk");
  split_vee.corners = 0;
  EXPECT_NE(identify("eef", split_vee), "stiff_walk") << "no corner at the top";
}

// A V whose landing hooks down in a short curve ("efb"), or whose rising side a hesitation split
// while a shaky hand bowed the falling one ("eeb"), still has its corner at the top: a stiff walk
// (corpus C: 8 of 34 failed doodles were such V's read as walks). A round step split the same way
// has no corner, and one with two curved strokes ("aab") is an arc, whatever its corner.
TEST_F(Identification, AVeeWithOneCurvedStrokeAmongStraightOnesIsAStiffWalk) {
  doodle_gesture vee = arc_gesture(0.6, 0.23, 0.47);
  vee.corners = 1;
  for (const char* word : {"efb", "eeb", "aef"}) EXPECT_EQ(identify(word, vee), "stiff_walk") << word;
  EXPECT_NE(identify("aab", vee), "stiff_walk") << "mostly curved: a pointed arc, not a V";
  vee.corners = 0;
  EXPECT_NE(identify("efb", vee), "stiff_walk") << "no corner at the top";
  vee.corners = 1;
  vee.dips = 1;
  EXPECT_NE(identify("efb", vee), "stiff_walk") << "a dip: a zigzag";
}

// A landing often leaves the pen a couple of centimetres up: a ground stroke drawn on from there
// ("ah", "bh": a wobble, then flat) whose highest point is just over step_min_height rises
// less than that above its start, and is a shuffle, not a stomp or nothing (corpus C: 11 of 35
// failed doodles). A step rising over step_min_height above a raised start is still a step.
TEST_F(Identification, AGroundStrokeFromARaisedStartIsAShuffleAndAStepFromThereIsAStep) {
  doodle_gesture shuffle = arc_gesture(0.3, 0.033, 0.1);
  shuffle.start_y = 0.022;
  for (const char* word : {"ah", "bh", "ab"}) EXPECT_EQ(identify(word, shuffle), "shuffle") << word;
  doodle_gesture step = arc_gesture(0.5, 0.08, 0.5);
  step.start_y = 0.05;  // rising 5 cm over step_min_height above a start counted at most that high
  EXPECT_EQ(identify("ab", step), "walk");
  EXPECT_EQ(identify("ab", arc_gesture(0.5, 0.04, 0.5)), "walk") << "a low step from the ground";
  doodle_gesture landing_high = arc_gesture(0.5, 0.06, 0.5);
  landing_high.end_y = 0.03;  // from the ground, 6 cm high, landing 3 cm up
  EXPECT_EQ(identify("ab", landing_high), "walk");
}

// An inverted V whose sides both bow (a shaky hand, a coarse mouse), so that both tokens come out
// curved: the top's shape, a sharp turn within a short stretch, makes it a corner and the word a
// stiff walk. A rounded step of the same size (its apex in the middle or early) stays a walk or
// a tiptoe.
TEST_F(Identification, ABowedInvertedVIsAStiffWalkAndARoundStepIsNot) {
  const RecognitionThresholds& th = vocabulary->thresholds;
  auto bowed_side = [](Vec2 a, Vec2 b, double u, double bow) {
    Vec2 d = b - a, normal = Vec2(-d.y, d.x) / glm::length(d);
    return a + d * u + normal * (bow * glm::length(d) * 4 * u * (1 - u));
  };
  for (int direction : {1, -1}) {
    auto vee = sample([&](double s) {
      Vec2 bottom0{0, 0}, top{0.12, 0.2}, bottom1{0.25, 0};
      // Both sides bulge outwards by 8 % of their length (|area| / chord^2 = 0.053, over
      // nearly_straight_bow), with a tremor of 2 mm.
      Vec2 p = s < 0.5 ? bowed_side(bottom0, top, s / 0.5, 0.08) : bowed_side(top, bottom1, (s - 0.5) / 0.5, 0.08);
      p.y += 0.002 * std::sin(2 * kPi * 9 * s);
      return direction > 0 ? p : Vec2(-p.x, p.y);
    }, 300, 0.6);
    auto tokens = curved_tokens(vee);
    ASSERT_EQ(tokens.size(), 2u);
    std::string word{tokens[0].symbol, tokens[1].symbol};
    EXPECT_EQ(word, "ab");
    doodle_gesture g = measure_word(whole_word(tokens), tokens, vee, th);
    EXPECT_EQ(g.corners, 1) << "direction " << direction;
    EXPECT_EQ(identify(word.c_str(), g), "stiff_walk") << "direction " << direction;
    for (double apex : {0.5, 0.3}) {
      auto round = sample([&](double s) {
        Vec2 p = arc(s, 0.25, 0.2, apex);  // (no tremor: curved_tokens would cut it at every wobble)
        return direction > 0 ? p : Vec2(-p.x, p.y);
      }, 300, 0.6);
      auto round_tokens = curved_tokens(round);
      doodle_gesture r = measure_word(whole_word(round_tokens), round_tokens, round, th);
      EXPECT_EQ(r.corners, 0) << "apex " << apex << ", direction " << direction;
      std::string round_word;
      for (auto& t : round_tokens) round_word += t.symbol;
      EXPECT_EQ(identify(round_word.c_str(), r), apex == 0.5 ? "walk" : "tiptoe") << "apex " << apex << ", direction " << direction;
    }
  }
}

// A shaky hand's inverted V: tremor bows both sides and moves the turn of the vertical direction,
// where the tokens split, 4 cm down one side from the corner. The sharp corner at its top (found
// by the structure pass) still makes it a stiff walk. Split the same way, a round step has no
// corner, nor has a step whose foot turns sharply off a lead-in near the ground.
TEST_F(Identification, AShakyInvertedVTurnsSharplyAtItsTopWhereverItsTokensSplit) {
  const RecognitionThresholds& th = vocabulary->thresholds;
  const int n = 300;
  const size_t split = 171;  // s = 0.57: 4 cm past the top along the falling side
  auto tremor = [](double s) { return 0.004 * std::sin(2 * kPi * 7 * s); };
  auto two_tokens = [&](const std::vector<TimedPoint>& points) {
    return std::vector<Token>{curved_token(points, 0, split), curved_token(points, split, points.size() - 1)};
  };
  for (int direction : {1, -1}) {
    auto mirrored = [&](Vec2 p) { return direction > 0 ? p : Vec2(-p.x, p.y); };
    auto vee = sample([&](double s) {
      Vec2 bottom0{0, 0}, top{0.15, 0.25}, bottom1{0.3, 0};
      double u = s < 0.5 ? s / 0.5 : (s - 0.5) / 0.5;
      Vec2 a = s < 0.5 ? bottom0 : top, b = s < 0.5 ? top : bottom1, d = b - a;
      Vec2 p = a + d * u + Vec2(-d.y, d.x) * (0.06 * 4 * u * (1 - u));  // bowed outwards
      return mirrored(p + Vec2(0, tremor(s)));
    }, n, 0.8);
    auto tokens = two_tokens(vee);
    doodle_gesture g = measure_word(whole_word(tokens), tokens, vee, th);
    EXPECT_EQ(g.sharp_corners, 1) << "direction " << direction;
    EXPECT_EQ(g.corners, 1) << "direction " << direction;
    EXPECT_EQ(identify("ab", g), "stiff_walk") << "direction " << direction;

    auto round = sample([&](double s) { return mirrored(arc(s, 0.3, 0.25) + Vec2(0, tremor(s))); }, n, 0.8);
    auto round_tokens = two_tokens(round);
    doodle_gesture r = measure_word(whole_word(round_tokens), round_tokens, round, th);
    EXPECT_EQ(r.corners, 0) << "direction " << direction;
    EXPECT_EQ(identify("ab", r), "walk") << "direction " << direction;

    // A level lead-in 5 cm long, then straight up at 80 degrees (a sharp corner at the foot), then
    // a round top and fall.
    auto hooked = sample([&](double s) {
      Vec2 foot{0, 0.001}, knee{0.02, 0.12};
      if (s < 0.1) return mirrored(Vec2(-0.05, 0) + (foot - Vec2(-0.05, 0)) * (s / 0.1));
      if (s < 0.3) return mirrored(foot + (knee - foot) * ((s - 0.1) / 0.2));
      double u = (s - 0.3) / 0.7, v = 1 - u;  // a cubic Bezier over the top to the landing
      Vec2 p1{0.05, 0.3}, p2{0.25, 0.3}, land{0.3, 0};
      return mirrored(knee * (v * v * v) + p1 * (3 * v * v * u) + p2 * (3 * v * u * u) + land * (u * u * u));
    }, n, 0.8);
    auto hooked_tokens = curved_tokens(hooked);
    doodle_gesture h = measure_word(whole_word(hooked_tokens), hooked_tokens, hooked, th);
    EXPECT_GE(h.sharp_corners, 1) << "direction " << direction << ": the foot turns sharply";
    EXPECT_EQ(h.corners, 0) << "direction " << direction << ": but far below the top";
  }
}

// The structure thresholds are in the threshold table like the others: a vocabulary (or the
// inspector) that allows an arc two sharp corners has a step drawn with two kinks read as a walk.
TEST_F(Identification, AStructureThresholdSetByTheVocabularyReachesThePlugins) {
  doodle_gesture kinked = arc_gesture(0.6, 0.2, 0.5);
  kinked.sharp_corners = 2;
  EXPECT_EQ(identify("ab", kinked), "unknown");
  auto values = threshold_values(*vocabulary);
  ASSERT_EQ(values.count("arc_max_sharp_corners"), 1u);
  EXPECT_DOUBLE_EQ(values.at("arc_max_sharp_corners"), 1.0);
  RecognitionThresholds lenient = vocabulary->thresholds;
  lenient.arc_max_sharp_corners = 2;
  Word w;
  w.symbols = "ab";
  kinked.word = "ab";
  EXPECT_EQ(identify_word(w, kinked, *vocabulary, lenient, nullptr).type, "walk");
}

// A backward gesture is its forward drawing mirrored: a pointed "m" drawn right to left rises
// along "\" (f) and falls along "/" (e), the mirror of the forward "efef", and is a handspring too.
TEST_F(Identification, ABackwardDrawingIsMatchedAsItsMirror) {
  doodle_gesture m = arc_gesture(1.4, 0.8, 0.5);
  m.dips = 1;
  m.sharp_corners = 3;
  EXPECT_EQ(identify("efef", m), "front_handspring");
  m.direction = -1;
  m.end_x = -m.end_x;
  m.apex_x = -m.apex_x;
  Motion backward = identify_motion("fefe", m);
  EXPECT_EQ(backward.type, "front_handspring");
  EXPECT_EQ(backward.direction, Direction::backward);
}

// A front handspring is one "m" travelling over its dip. A zigzag scribbled from the ground
// comes out with the same tokens: with two dips, or its highest point behind the take-off
// (the pen went back and forth), it is not one.
TEST_F(Identification, AHandspringIsOneMTravellingOverItsDip) {
  auto m = [](int dips, double alpha) {
    doodle_gesture g = arc_gesture(1.0, 0.8, alpha);
    g.dips = dips, g.sharp_corners = 3;
    return g;
  };
  EXPECT_EQ(identify("efef", m(1, 0.3)), "front_handspring");
  EXPECT_EQ(identify("ghefeg", m(2, 0.8)), "unknown");
  EXPECT_EQ(identify("afgg", m(1, -0.13)), "unknown");
  EXPECT_EQ(identify("gafgg", m(1, 1.77)), "unknown");
}

TEST_F(Identification, InPlaceUpDownsAndGroundStrokesWhateverTheirTokensCameOutAs) {
  // Straight up and back down with a curved fall (or rise) is still a stomp or a tuck jump.
  EXPECT_EQ(identify("gb", arc_gesture(0.02, 0.28, 0.5)), "stomp_in_place");
  EXPECT_EQ(identify("ag", arc_gesture(0.03, 0.9, 0.5)), "tuck_jump");
  // A trembling hand splits the rise or the fall in two: still up and down in place, and a tuck
  // jump's wobbling top is no butterfly's flat top (in place there is no length to fly along).
  EXPECT_EQ(identify("agb", arc_gesture(0.03, 0.25, 0.5)), "stomp_in_place");
  doodle_gesture shaky_tuck = arc_gesture(0.02, 0.8, 0.5);
  shaky_tuck.flat_top = 1;
  EXPECT_EQ(identify("gag", shaky_tuck), "tuck_jump");
  EXPECT_EQ(identify("ggg", shaky_tuck), "tuck_jump");
  // A slow shaky stroke straight up and down wobbles into runs of turning either way (nine on
  // corpus B's): its sides turn no way of their own, so that is tremor, not a tangle.
  doodle_gesture wobbling_stomp = arc_gesture(0.05, 0.23, 0.1);
  wobbling_stomp.turning_runs = 9, wobbling_stomp.sharp_corners = 2;
  EXPECT_EQ(identify("gb", wobbling_stomp), "stomp_in_place");
  // ... but what curls or dips on the way is not: a star drawn from one point, a zigzag in place.
  auto in_place = [](double height, int loops, int dips, int sharp_corners) {
    doodle_gesture g = arc_gesture(0.06, height, 0.5);
    g.loops = loops, g.dips = dips, g.sharp_corners = sharp_corners;
    return g;
  };
  EXPECT_EQ(identify("afgg", in_place(1.4, 2, 0, 5)), "unknown");
  EXPECT_EQ(identify("agbg", in_place(0.3, 0, 1, 0)), "unknown");
  // A stroke along the ground that came out as a lone falling curve, or wobbles lower than a step.
  EXPECT_EQ(identify("b", arc_gesture(0.5, 0.02, 0.0)), "shuffle");
  EXPECT_EQ(identify("abab", arc_gesture(1.6, 0.02, 0.5)), "slide");
  // ... but an arc as high as a step is a step, not a shuffle.
  EXPECT_EQ(identify("ab", arc_gesture(0.5, 0.07, 0.5)), "walk");
}

TEST_F(Identification, WhatFitsNothingIsUnknown) {
  EXPECT_EQ(identify("ba", arc_gesture(0.6, 0.2, 0.5)), "unknown");
  EXPECT_EQ(identify("g", arc_gesture(0.0, 0.3, 0.5)), "unknown");
}

}  // namespace
}  // namespace doodle
