// The tokenizer (paper 4.2, figure 8): each step alone, streaming against batch, and generated corpora.
#include "doodle_generator.hpp"
#include "test_support.hpp"

#include <doodle/recognizer.hpp>
#include <doodle/sketch.hpp>
#include <doodle/tokenizer.hpp>

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <map>

namespace doodle::test {
namespace {

std::vector<Token> tokens_of(const GeneratedDoodle& d, const TokenizerThresholds& th = {}) {
  MotionPoints m = flatten_motion(d.motion);
  return tokenize(m.points, m.stroke_starts, th);
}

// A pen drawing the vertices' polyline at `speed` m/s, sampled at `rate` Hz; with slow_corners
// the pen slows to a tenth of its speed within 4 cm of each inner vertex, as people do.
TimedStroke draw(const std::vector<Vec2>& vertices, double speed = 1.0, double rate = 200, bool slow_corners = true,
                 double t0 = 0) {
  std::vector<Vec2> dense{vertices.front()};
  std::vector<double> arc{0};
  std::vector<double> corners;
  for (size_t i = 1; i < vertices.size(); ++i) {
    Vec2 a = vertices[i - 1], b = vertices[i];
    int n = std::max(1, int(glm::length(b - a) / 0.001));
    for (int k = 1; k <= n; ++k) {
      dense.push_back(a + (b - a) * (double(k) / n));
      arc.push_back(arc.back() + glm::length(b - a) / n);
    }
    if (i + 1 < vertices.size()) corners.push_back(arc.back());
  }
  std::vector<double> time{t0};
  for (size_t i = 1; i < dense.size(); ++i) {
    double v = speed;
    if (slow_corners)
      for (double c : corners) v = std::min(v, speed * (0.1 + 0.9 * std::clamp(std::abs(arc[i] - c) / 0.04, 0.0, 1.0)));
    time.push_back(time.back() + (arc[i] - arc[i - 1]) / v);
  }
  TimedStroke out;
  size_t j = 0;
  for (double t = t0;; t += 1.0 / rate) {
    bool last = t >= time.back();
    if (last) t = time.back();
    while (j + 1 < time.size() && time[j + 1] <= t) ++j;
    Vec2 p = dense[j];
    if (j + 1 < time.size()) p += (dense[j + 1] - dense[j]) * ((t - time[j]) / (time[j + 1] - time[j]));
    out.push_back({p.x, p.y, t});
    if (last) break;
  }
  return out;
}

// A curve y = f(x) for x from x0 to x1, as vertices 2 mm apart.
template <class F>
std::vector<Vec2> graph(double x0, double x1, F f) {
  std::vector<Vec2> v;
  int n = std::max(2, int(std::abs(x1 - x0) / 0.002));
  for (int i = 0; i <= n; ++i) {
    double x = x0 + (x1 - x0) * i / n;
    v.push_back({x, f(x)});
  }
  return v;
}

std::string word(const std::vector<Token>& tokens) {
  std::string w;
  for (const auto& t : tokens) w += t.symbol;
  return w;
}

std::vector<Token> tokens_of(const std::vector<TimedStroke>& strokes, const TokenizerThresholds& th = {}) {
  MotionPoints m = flatten_motion(strokes);
  return tokenize(m.points, m.stroke_starts, th);
}

// A smooth curve without corners: the pen slows only by its own curvature, not at vertices.
TimedStroke draw_curve(const std::vector<Vec2>& v, double speed = 1.0, double rate = 200) {
  return draw(v, speed, rate, false);
}

// ---- step 1: vertical direction --------------------------------------------------------------
TEST(TokenizerVertical, RisingAndFallingArcsAlternate) {
  auto humps = graph(0, 1.2, [](double x) { return 0.075 * (1 - std::cos(2 * kPi * x / 0.6)); });
  auto tokens = tokens_of({draw_curve(humps)});
  EXPECT_EQ(word(tokens), "abab");
  // The splits are at the tops and the valley (x = 0.3, 0.6, 0.9).
  ASSERT_EQ(tokens.size(), 4u);
  EXPECT_NEAR(tokens[0].end.x, 0.3, 0.015);
  EXPECT_NEAR(tokens[1].end.x, 0.6, 0.015);
  EXPECT_NEAR(tokens[2].end.x, 0.9, 0.015);
  EXPECT_NEAR(tokens[0].max_y, 0.15, 0.005);
}

TEST(TokenizerVertical, HysteresisKeepsNoiseAndWobbleFromSplitting) {
  // +-5 mm of wobble on a horizontal stroke: below the 15 mm hysteresis.
  auto wobbly = graph(0, 1.0, [](double x) { return 0.005 * std::sin(2 * kPi * x / 0.08); });
  EXPECT_EQ(word(tokens_of({draw_curve(wobbly)})), "h");
  // 2.5 cm waves are real rises and falls: split at each top and valley.
  auto waves = graph(0, 0.6, [](double x) { return 0.0125 * (1 - std::cos(2 * kPi * x / 0.3)); });
  auto tokens = tokens_of({draw_curve(waves)});
  ASSERT_EQ(tokens.size(), 4u);
  EXPECT_NEAR(tokens[0].end.y, 0.025, 0.002);
  EXPECT_NEAR(tokens[1].end.y, 0.0, 0.002);
  EXPECT_NEAR(tokens[2].end.y, 0.025, 0.002);
  // Raise the hysteresis above them and they are one stroke.
  TokenizerThresholds stiff;
  stiff.vertical_hysteresis = 0.03;
  EXPECT_EQ(tokens_of({draw_curve(waves)}, stiff).size(), 1u);
}

// ---- step 2, 3: corners -----------------------------------------------------------------------
TEST(TokenizerCorners, FindsTheCornerOfAPolyline) {
  // Along the ground, then up at 45 degrees: no vertical turn, only the corner separates them.
  std::vector<Vec2> v{{0, 0}, {0.4, 0}, {0.4 + 0.3 * std::cos(kPi / 4), 0.3 * std::sin(kPi / 4)}};
  auto stroke = draw(v);
  auto tokens = tokens_of({stroke});
  ASSERT_EQ(word(tokens), "he");
  EXPECT_TRUE(tokens[0].corner_after);
  EXPECT_NEAR(tokens[0].end.x, 0.4, 0.01);
  EXPECT_NEAR(tokens[0].end.y, 0.0, 0.01);
  EXPECT_EQ(tokens[0].last, tokens[1].first);
}

TEST(TokenizerCorners, NonMaximumSuppressionKeepsOneCornerPerTurn) {
  // A rounded corner (2 cm radius) still gives one corner, not several.
  std::vector<Vec2> v{{0, 0}};
  for (int i = 0; i <= 20; ++i) v.push_back(Vec2{0.4, 0.02} + 0.02 * Vec2{std::sin(kPi / 4 * i / 20), -std::cos(kPi / 4 * i / 20)});
  v.push_back(v.back() + 0.3 * Vec2{std::cos(kPi / 4), std::sin(kPi / 4)});
  auto tokens = tokens_of({draw(v)});
  EXPECT_EQ(word(tokens), "he");
}

TEST(TokenizerCorners, CornersPassedQuicklyAreDropped) {
  // The same polyline drawn at an even speed: the pen is as fast at the vertex as anywhere, so it
  // is no corner (step 3) and the bent stroke is one curved token. (Drawn in the air: on the
  // ground, the level run would be split off as a ground stroke.)
  std::vector<Vec2> v{{0, 0.3}, {0.4, 0.3}, {0.4 + 0.3 * std::cos(kPi / 4), 0.3 + 0.3 * std::sin(kPi / 4)}};
  auto tokens = tokens_of({draw(v, 1.0, 200, /*slow_corners=*/false)});
  EXPECT_EQ(word(tokens), "a");
  // With the fraction at 100 %, every corner candidate is kept.
  TokenizerThresholds th;
  th.corner_speed_fraction = 1.0;
  EXPECT_EQ(word(tokens_of({draw(v, 1.0, 200, false)}, th)), "he");
}

TEST(TokenizerCorners, SparseFastArcOnAMouseIsNotCut) {
  // A 0.6 m arc drawn in 0.3 s at 60 Hz: 18 points, each a sharp-looking vertex, all fast.
  auto arc = graph(0, 0.6, [](double x) { return 0.25 * std::sin(kPi * x / 0.6); });
  EXPECT_EQ(word(tokens_of({draw_curve(arc, 2.5, 60)})), "ab");
}

// ---- step 4: straight or curved, colinear merge ------------------------------------------------
TEST(TokenizerStraightness, ArcsAreCurvedLinesAreStraight) {
  EXPECT_EQ(word(tokens_of({draw_curve(graph(0, 0.5, [](double x) { return x; }))})), "e");
  // A quarter circle rises curved even though arc/chord is only 1.11.
  std::vector<Vec2> quarter;
  for (int i = 0; i <= 100; ++i) quarter.push_back(0.3 * Vec2{1 - std::cos(kPi / 2 * i / 100), std::sin(kPi / 2 * i / 100)});
  EXPECT_EQ(word(tokens_of({draw_curve(quarter)})), "a");
  // A low flat arc (0.9 m long, 8 cm high) is still an arc.
  EXPECT_EQ(word(tokens_of({draw_curve(graph(0, 0.9, [](double x) { return 0.08 * std::sin(kPi * x / 0.9); }))})), "ab");
  // An inverted V of straight strokes is e f, not a b.
  EXPECT_EQ(word(tokens_of({draw({{0, 0}, {0.2, 0.2}, {0.4, 0}})})), "ef");
  // A semicircle as one segment (ratio pi/2) is curved.
  std::vector<Vec2> half;
  for (int i = 0; i <= 100; ++i) half.push_back(0.2 * Vec2{std::sin(kPi * i / 100), -std::cos(kPi * i / 100)});
  EXPECT_EQ(word(tokens_of({draw_curve(half)})), "a");  // rises from bottom to top on the right
}

TEST(TokenizerStraightness, ColinearStraightNeighboursMerge) {
  // A ground stroke with a shallow 2.5 cm dip: the vertical turn at the bottom splits it into two
  // straight pieces 5 degrees apart, which merge into one h.
  std::vector<Vec2> v{{0, 0.025}, {0.6, 0}, {1.2, 0.03}};
  EXPECT_EQ(word(tokens_of({draw(v, 1.0, 200, false)})), "h");
  TokenizerThresholds no_merge;
  no_merge.colinear_angle_deg = 1;
  no_merge.ground_run_length = 2.0;  // and no ground-run splits either
  EXPECT_EQ(word(tokens_of({draw(v, 1.0, 200, false)}, no_merge)), "hh");
  // Straight up and back down is two g: opposite directions never merge.
  EXPECT_EQ(word(tokens_of({draw({{0, 0}, {0.005, 0.25}, {0.01, 0}})})), "gg");
}

TEST(TokenizerStraightness, JitteryGroundStrokeIsOneH) {
  auto rng = seeded_rng(3);
  std::normal_distribution<double> noise(0, 0.0015);
  TimedStroke s = draw({{0, 0}, {1.5, 0}});
  for (auto& p : s) { p.x += noise(rng); p.y += noise(rng); }
  EXPECT_EQ(word(tokens_of({s})), "h");
}

TEST(TokenizerStraightness, LoopAtTheTopOfAnArcIsABAB) {
  // Rise, a clockwise loop hanging below the top, fall.
  std::vector<Vec2> v = graph(0, 0.5, [](double x) { return 0.8 * std::sin(kPi / 2 * x / 0.5); });
  Vec2 top = v.back();
  for (int i = 1; i <= 200; ++i) {
    double a = 2 * kPi * i / 200;
    v.push_back(top + Vec2{0.15 * std::sin(a), 0.15 * (std::cos(a) - 1)});
  }
  for (const Vec2& p : graph(0.5, 1.0, [](double x) { return 0.8 * std::sin(kPi / 2 * (1 - (x - 0.5) / 0.5)); })) v.push_back(p);
  EXPECT_EQ(word(tokens_of({draw_curve(v)})), "abab");
}

// ---- step 5: pauses and pen-ups -----------------------------------------------------------------
TEST(TokenizerPauses, AStopSplitsAndIsRecorded) {
  TimedStroke first = draw({{0, 0}, {0.5, 0}});
  double t_stop = first.back().t;
  for (int i = 1; i <= 40; ++i) first.push_back({0.5, 0.0, t_stop + i * 0.005});  // 0.2 s still
  TimedStroke second = draw({{0.5, 0}, {1.0, 0}}, 1.0, 200, true, first.back().t + 0.005);
  first.insert(first.end(), second.begin(), second.end());
  auto tokens = tokens_of({first});
  ASSERT_EQ(word(tokens), "hh");
  EXPECT_NEAR(tokens[0].pause_after, 0.2, 0.03);
  EXPECT_FALSE(tokens[0].pen_up_after);
  EXPECT_NEAR(tokens[0].end.x, 0.5, 0.016);  // where the pen came within pause_radius of its rest
}

TEST(TokenizerPauses, AShortHesitationIsNoPause) {
  TimedStroke first = draw({{0, 0}, {0.5, 0}});
  double t_stop = first.back().t;
  for (int i = 1; i <= 12; ++i) first.push_back({0.5, 0.0, t_stop + i * 0.005});  // 0.06 s
  TimedStroke second = draw({{0.5, 0}, {1.0, 0}}, 1.0, 200, true, first.back().t + 0.005);
  first.insert(first.end(), second.begin(), second.end());
  EXPECT_EQ(word(tokens_of({first})), "h");
}

TEST(TokenizerPauses, PenUpSplitsAndCountsAsPause) {
  TimedStroke a = draw({{0, 0}, {0.5, 0}});
  TimedStroke b = draw({{0.5, 0}, {1.0, 0}}, 1.0, 200, true, a.back().t + 0.3);
  auto tokens = tokens_of({a, b});
  ASSERT_EQ(word(tokens), "hh");
  EXPECT_TRUE(tokens[0].pen_up_after);
  EXPECT_NEAR(tokens[0].pause_after, 0.3, 1e-9);
  EXPECT_EQ(tokens[0].last, a.size() - 1);
  EXPECT_EQ(tokens[1].first, a.size());
}

// ---- ground runs (ours) -------------------------------------------------------------------------
// A slide drawn straight into a jump at full speed: no corner survives step 3 and the rise shares
// nothing with the slide, yet the slide must come out as its own ground stroke.
TEST(TokenizerGround, ASlideDrawnCursivelyIntoAnArcIsSplitWhereItLiftsOff) {
  std::vector<Vec2> path = graph(0, 1.5, [](double) { return 0.005; });
  for (const Vec2& p : graph(0, 1.0, [](double x) { return 0.6 * std::sin(kPi * x); })) path.push_back({1.5 + p.x, 0.005 + p.y});
  auto tokens = tokens_of({draw_curve(path, 1.5, 120)});
  ASSERT_EQ(word(tokens), "hab");
  EXPECT_NEAR(tokens[0].end.x, 1.5, 0.04) << "the split is where the pen leaves the ground";
  // ... and the same after a landing: an arc that comes down into a slide.
  std::vector<Vec2> landing = graph(0, 1.0, [](double x) { return 0.6 * std::sin(kPi * x); });
  for (const Vec2& p : graph(0, 1.2, [](double) { return 0.0; })) landing.push_back({1.0 + p.x, p.y});
  auto landed = tokens_of({draw_curve(landing, 1.5, 120)});
  ASSERT_EQ(word(landed), "abh");
  EXPECT_NEAR(landed[2].start.x, 1.0, 0.04);
}

// A tip-toe's long low fall is nearly in line with the shuffle it runs into (12 degrees, under
// colinear_angle_deg), and so is a slide with a low straight rise after it: the ground split
// keeps them apart (corpus C: a tip-toe and its shuffle read as one jump, 1.2 m long). A
// shuffle's own approach from 2 cm up stays one stroke along the ground.
TEST(TokenizerGround, AStrokeNearlyInLineWithAStrokeAlongTheGroundStaysApartFromIt) {
  std::vector<Vec2> tiptoe = graph(0, 0.1, [](double x) { return 0.12 * std::sin(kPi / 2 * x / 0.1); });
  tiptoe.push_back({0.66, 0.0});
  for (const Vec2& p : graph(0.68, 1.15, [](double) { return 0.005; })) tiptoe.push_back(p);
  auto tokens = tokens_of({draw_curve(tiptoe, 1.0, 200)});
  ASSERT_GE(tokens.size(), 3u) << word(tokens);
  EXPECT_EQ(tokens.back().symbol, 'h') << word(tokens);
  // It starts where the fall comes within ground_flatness of the floor it lands on.
  EXPECT_NEAR(tokens.back().start.x, 0.6, 0.07) << word(tokens) << ": the shuffle starts where the fall lands";
  std::vector<Vec2> slide = graph(0, 1.3, [](double) { return 0.005; });
  slide.push_back({2.0, 0.14});
  auto slid = tokens_of({draw_curve(slide, 1.0, 200)});
  ASSERT_EQ(word(slid), "hh") << "the slide, then the rise out of it";
  EXPECT_NEAR(slid[0].end.x, 1.3, 0.05);
  std::vector<Vec2> approach{{0, 0.02}, {0.1, 0.005}};
  for (const Vec2& p : graph(0.1, 0.6, [](double) { return 0.005; })) approach.push_back(p);
  EXPECT_EQ(word(tokens_of({draw_curve(approach, 1.0, 200)})), "h");
}

// A mouse at 9 mm a pixel (corpus C, seed 12): a jump's landing, a shuffle one pixel up from
// where it touched down (so the shuffle bows, and is curved), and a corner where it rises into a
// flip. The ground run's end falls on the corner; it still keeps the shuffle apart from the rise.
TEST(TokenizerGround, AShuffleThatEndsAtACornerStaysApartFromTheRise) {
  TimedStroke mouse{
      {1.137, 0.639, 0.552}, {1.146, 0.603, 0.560}, {1.164, 0.567, 0.568}, {1.173, 0.531, 0.576},
      {1.182, 0.495, 0.584}, {1.191, 0.459, 0.592}, {1.191, 0.423, 0.600}, {1.200, 0.387, 0.608},
      {1.209, 0.351, 0.616}, {1.218, 0.315, 0.624}, {1.218, 0.288, 0.632}, {1.227, 0.252, 0.640},
      {1.236, 0.225, 0.648}, {1.236, 0.189, 0.656}, {1.245, 0.162, 0.664}, {1.245, 0.135, 0.672},
      {1.245, 0.108, 0.680}, {1.254, 0.081, 0.688}, {1.254, 0.054, 0.696}, {1.254, 0.027, 0.704},
      {1.263, 0.000, 0.712}, {1.263, 0.009, 0.720}, {1.272, 0.009, 0.736}, {1.281, 0.009, 0.752},
      {1.290, 0.009, 0.768}, {1.299, 0.009, 0.784}, {1.308, 0.009, 0.792}, {1.317, 0.009, 0.808},
      {1.326, 0.009, 0.816}, {1.335, 0.009, 0.824}, {1.344, 0.009, 0.840}, {1.353, 0.009, 0.848},
      {1.362, 0.009, 0.856}, {1.371, 0.009, 0.864}, {1.380, 0.009, 0.872}, {1.389, 0.009, 0.880},
      {1.398, 0.009, 0.888}, {1.407, 0.009, 0.896}, {1.416, 0.009, 0.904}, {1.425, 0.009, 0.912},
      {1.434, 0.009, 0.920}, {1.443, 0.009, 0.928}, {1.452, 0.009, 0.936}, {1.461, 0.009, 0.944},
      {1.470, 0.009, 0.952}, {1.479, 0.009, 0.960}, {1.488, 0.009, 0.976}, {1.497, 0.009, 0.984},
      {1.506, 0.009, 0.992}, {1.515, 0.009, 1.008}, {1.524, 0.009, 1.024}, {1.533, 0.009, 1.040},
      {1.542, 0.018, 1.056}, {1.551, 0.036, 1.072}, {1.560, 0.063, 1.080}, {1.569, 0.090, 1.088},
      {1.578, 0.126, 1.096}, {1.596, 0.153, 1.104}, {1.605, 0.189, 1.112}, {1.623, 0.225, 1.120},
      {1.632, 0.261, 1.128}, {1.650, 0.297, 1.136}, {1.668, 0.333, 1.144}, {1.677, 0.378, 1.152},
      {1.695, 0.414, 1.160}, {1.713, 0.459, 1.168}, {1.731, 0.504, 1.176}, {1.749, 0.549, 1.184},
      {1.776, 0.594, 1.192}, {1.794, 0.648, 1.200}, {1.812, 0.693, 1.208}, {1.839, 0.747, 1.216},
      {1.857, 0.792, 1.224}, {1.884, 0.846, 1.232}, {1.911, 0.891, 1.240}, {1.938, 0.945, 1.248},
      {1.965, 0.990, 1.256}, {1.992, 1.035, 1.264}, {2.019, 1.089, 1.272}, {2.046, 1.134, 1.280},
      {2.073, 1.170, 1.288}, {2.109, 1.215, 1.296}, {2.136, 1.251, 1.304}, {2.163, 1.287, 1.312},
      {2.199, 1.323, 1.320}, {2.226, 1.350, 1.328}, {2.262, 1.377, 1.336}, {2.298, 1.395, 1.344},
      {2.325, 1.413, 1.352}, {2.361, 1.431, 1.360}, {2.388, 1.440, 1.368}};
  auto tokens = tokens_of({mouse});
  auto shuffle = std::find_if(tokens.begin(), tokens.end(), [](const Token& t) { return std::abs(t.start.x - 1.263) < 0.01; });
  ASSERT_NE(shuffle, tokens.end()) << word(tokens);
  EXPECT_NEAR(shuffle->end.x, 1.533, 0.02) << word(tokens) << ": the shuffle ends where the pen lifts off";
}

// A shuffle drawn a little uphill (1.5 cm over 22 cm) from a steep landing, then up into a jump: it is
// split where it leaves its own sloping line, not where it was lowest.
TEST(TokenizerGround, AShuffleDrawnSlightlyUphillEndsWhereItLiftsOff) {
  std::vector<Vec2> path = graph(-0.1, 0, [](double x) { return 0.3 * std::sqrt(-x / 0.1); });
  for (const Vec2& p : graph(0.002, 0.22, [](double x) { return 0.07 * x; })) path.push_back(p);
  for (const Vec2& p : graph(0.222, 0.6, [](double x) { return 0.0154 + 3 * (x - 0.22) - 3.5 * (x - 0.22) * (x - 0.22); }))
    path.push_back(p);
  auto tokens = tokens_of({draw_curve(path, 0.8, 200)});
  auto shuffle = std::find_if(tokens.begin(), tokens.end(), [](const Token& t) { return t.symbol == 'h'; });
  ASSERT_NE(shuffle, tokens.end()) << word(tokens);
  EXPECT_NEAR(shuffle->start.x, 0.0, 0.03) << word(tokens);
  EXPECT_NEAR(shuffle->end.x, 0.22, 0.02) << word(tokens) << ": the shuffle ends where it lifts off";
}

TEST(TokenizerGround, TheFeetOfWalkingArcsAreNoGroundRuns) {
  // Low, long steps touch down and lift off again within less than ground_run_length.
  std::vector<Vec2> path;
  for (int step = 0; step < 3; ++step)
    for (const Vec2& p : graph(0, 0.9, [](double x) { return 0.12 * std::sin(kPi * x / 0.9); }))
      path.push_back({0.9 * step + p.x, p.y});
  EXPECT_EQ(word(tokens_of({draw_curve(path, 1.2, 120)})), "ababab");
}

// ---- step 6: symbols ------------------------------------------------------------------------------
TEST(TokenizerSymbols, AngleRule) {
  struct Case { double degrees; char symbol; };
  for (Case c : {Case{0, 'h'}, Case{20, 'h'}, Case{40, 'e'}, Case{50, 'e'}, Case{70, 'g'}, Case{90, 'g'},
                 Case{110, 'g'}, Case{135, 'f'}, Case{165, 'h'}, Case{180, 'h'}, Case{-45, 'f'}, Case{-80, 'g'},
                 Case{-135, 'e'}, Case{-160, 'h'}}) {
    Vec2 d{std::cos(c.degrees * kPi / 180), std::sin(c.degrees * kPi / 180)};
    auto tokens = tokens_of({draw({{0, 0}, 0.4 * d})});
    EXPECT_EQ(word(tokens), std::string(1, c.symbol)) << c.degrees << " degrees";
  }
}

TEST(TokenizerSymbols, TinyWigglesAreAbsorbed) {
  // A 1 cm hook where the pen lands, then a long line: one token from the first point.
  std::vector<Vec2> v{{0, 0.01}, {0.005, 0}, {0.5, 0.45}};
  auto tokens = tokens_of({draw(v, 1.0, 200, false)});
  ASSERT_EQ(word(tokens), "e");
  EXPECT_EQ(tokens[0].first, 0u);
  // A dot alone gives nothing.
  EXPECT_TRUE(tokens_of({draw({{0, 0}, {0.005, 0}})}).empty());
}

// ---- streaming -----------------------------------------------------------------------------------
TEST(TokenizerStreaming, SameAsBatchAndFinalTokensNeverChange) {
  auto rng = seeded_rng(99);
  for (InputProfile profile : kInputProfiles) {
    for (int rep = 0; rep < 3; ++rep) {
      DoodleOptions options;
      options.profile = profile;
      options.gestures = 5;
      GeneratedDoodle d = generate_doodle(rng, options);
      MotionPoints m = flatten_motion(d.motion);
      auto batch = tokenize(m.points, m.stroke_starts);
      StreamingTokenizer stream;
      std::vector<Token> seen;
      double final_time = 0;
      for (size_t i = 0; i < m.points.size(); ++i) {
        stream.add_point(m.points[i], m.is_stroke_start(i) && i > 0);
        const auto& now = stream.final_tokens();
        ASSERT_GE(now.size(), seen.size());
        for (size_t k = 0; k < seen.size(); ++k) {
          ASSERT_EQ(now[k].symbol, seen[k].symbol);
          ASSERT_EQ(now[k].first, seen[k].first);
          ASSERT_EQ(now[k].last, seen[k].last);
        }
        seen = now;
        ASSERT_GE(stream.final_time(), final_time);
        final_time = stream.final_time();
        if (i % 97 == 0) {
          // The provisional tail continues the final tokens and leaves the state untouched.
          auto tail = stream.provisional_tokens();
          if (!tail.empty() && !now.empty()) { EXPECT_GE(tail.front().first, now.back().last); }
          ASSERT_EQ(stream.final_tokens().size(), now.size());
        }
      }
      stream.finish();
      const auto& streamed = stream.final_tokens();
      ASSERT_EQ(streamed.size(), batch.size()) << profile_name(profile);
      for (size_t k = 0; k < batch.size(); ++k) {
        EXPECT_EQ(streamed[k].symbol, batch[k].symbol);
        EXPECT_EQ(streamed[k].first, batch[k].first);
        EXPECT_EQ(streamed[k].last, batch[k].last);
        EXPECT_EQ(streamed[k].pause_after, batch[k].pause_after);
      }
      // Most of the doodle is final before it ends: the tokenizer's delay is bounded (a doodle
      // that ends resting keeps the token before the rest open: its pause is still growing).
      // Bound: all but the last two tokens that ended 0.6 s before the end (corner look-ahead
      // plus the speed window) are final.
      size_t old_enough = 0;
      for (const Token& t : batch) old_enough += t.t1 < m.points.back().t - 0.6;
      if (d.gestures.back().kind != GestureKind::stand) { EXPECT_GE(seen.size() + 2, old_enough) << profile_name(profile); }
    }
  }
}

// Appends `part` to `all` as a new stroke starting `gap` seconds and `step` metres after the end of
// what is there; returns the part as appended (its points shifted, its indices its own).
MotionPoints append_part(MotionPoints& all, MotionPoints part, double gap, double step) {
  double t_shift = 0, x_shift = 0;
  if (!all.points.empty() && !part.points.empty()) {
    t_shift = all.points.back().t + gap - part.points.front().t;
    x_shift = all.points.back().x + step - part.points.front().x;
  }
  for (auto& p : part.points) p = {p.x + x_shift, p.y, p.t + t_shift};
  size_t offset = all.points.size();
  for (size_t start : part.stroke_starts) all.stroke_starts.push_back(offset + start);
  all.points.insert(all.points.end(), part.points.begin(), part.points.end());
  return part;
}

// The provisional tail comes from a fork that copies only the samples the stages may still read:
// at any point of a long doodle (far past the window the tokenizer keeps), the final tokens and
// the tail are exactly the tokens of the doodle cut there.
TEST(TokenizerStreaming, TheProvisionalTailIsTheDoodleCutThere) {
  auto rng = seeded_rng(123);
  MotionPoints all;
  for (int part = 0; part < 8; ++part) {
    DoodleOptions options;
    options.profile = kInputProfiles[size_t(part) % std::size(kInputProfiles)];
    options.gestures = 10;
    append_part(all, flatten_motion(generate_doodle(rng, options).motion), 0.3, 0.4);
  }
  ASSERT_GT(all.points.size(), 8000u);  // the window is released in blocks of 4096 samples
  StreamingTokenizer stream;
  size_t next_start = 0, checked = 0;
  for (size_t i = 0; i < all.points.size(); ++i) {
    bool pen_down = next_start < all.stroke_starts.size() && all.stroke_starts[next_start] == i;
    if (pen_down) ++next_start;
    stream.add_point(all.points[i], pen_down && i > 0);
    if (i % 211 != 0 || i < 2) continue;
    std::vector<Token> seen = stream.final_tokens();
    for (Token& t : stream.provisional_tokens()) seen.push_back(t);
    std::span<const TimedPoint> cut(all.points.data(), i + 1);
    std::vector<size_t> starts(all.stroke_starts.begin(), all.stroke_starts.begin() + static_cast<std::ptrdiff_t>(next_start));
    auto expected = tokenize(cut, starts);
    ASSERT_EQ(seen.size(), expected.size()) << "cut at point " << i;
    for (size_t k = 0; k < seen.size(); ++k) {
      ASSERT_EQ(seen[k].symbol, expected[k].symbol) << "cut at point " << i << ", token " << k;
      ASSERT_EQ(seen[k].first, expected[k].first) << "cut at point " << i << ", token " << k;
      ASSERT_EQ(seen[k].last, expected[k].last) << "cut at point " << i << ", token " << k;
      ASSERT_DOUBLE_EQ(seen[k].pause_after, expected[k].pause_after) << "cut at point " << i << ", token " << k;
    }
    ++checked;
  }
  EXPECT_GT(checked, 30u);
}

// A long doodle keeps only a window of its samples; what it releases is never needed again. Its
// parts, drawn one after another with the pen lifted 0.6 s between them (longer than any
// look-ahead), tokenize exactly as each part does alone followed by a pen lift.
TEST(TokenizerStreaming, ALongDoodleTokenizesAsItsPartsDoAlone) {
  auto rng = seeded_rng(7);
  std::vector<MotionPoints> parts;
  MotionPoints all;
  std::vector<Token> expected;
  for (int part = 0; part < 24; ++part) {
    DoodleOptions options;
    options.profile = kInputProfiles[size_t(part) % std::size(kInputProfiles)];
    options.gestures = 12;
    size_t offset = all.points.size();
    // Shifted along, starting a new stroke; the part alone tokenizes at the same coordinates.
    MotionPoints m = append_part(all, flatten_motion(generate_doodle(rng, options).motion), 0.6, 0.5);
    ASSERT_FALSE(m.points.empty());
    // Alone, the part also ends with the pen lifted: a dot follows it as the next part does.
    MotionPoints alone = m;
    alone.stroke_starts.push_back(alone.points.size());
    alone.points.push_back({m.points.back().x + 0.5, 0, m.points.back().t + 0.6});
    for (Token t : tokenize(alone.points, alone.stroke_starts)) {
      if (t.last >= m.points.size()) continue;  // the dot's
      t.first += offset;
      t.last += offset;
      expected.push_back(t);
    }
  }
  ASSERT_GT(all.points.size(), 20000u);  // many times the window the tokenizer keeps
  auto whole = tokenize(all.points, all.stroke_starts);
  ASSERT_EQ(whole.size(), expected.size());
  for (size_t k = 0; k < whole.size(); ++k) {
    ASSERT_EQ(whole[k].symbol, expected[k].symbol) << "token " << k;
    ASSERT_EQ(whole[k].first, expected[k].first) << "token " << k;
    ASSERT_EQ(whole[k].last, expected[k].last) << "token " << k;
  }
}

// The falling half of a step is final while the next step is still being drawn (once every stage
// has decided that nothing but a tiny stroke could still join it), not only when the half-arc
// after it is finished too: this is what lets the recognizer commit a step during the next one.
// (The corner stage's look-ahead for the pen's top speed, speed_max_window, is what remains.)
TEST(TokenizerStreaming, ATokenIsFinalSoonAfterThePenMovesOn) {
  auto humps = graph(0, 1.2, [](double x) { return 0.075 * (1 - std::cos(2 * kPi * x / 0.6)); });
  TimedStroke stroke = draw_curve(humps);
  StreamingTokenizer tokenizer;
  double final_at = -1;  // pen x when the first step's 'b' (ending at x = 0.6) became final
  for (size_t i = 0; i < stroke.size(); ++i) {
    tokenizer.add_point(stroke[i], i == 0);
    if (final_at < 0 && tokenizer.final_tokens().size() >= 2) final_at = stroke[i].x;
  }
  ASSERT_GT(final_at, 0.6) << "the first step's fall is final only when the stroke ends";
  EXPECT_LT(final_at, 1.05) << "final only at x = " << final_at << ", when the next step is nearly drawn (it ends at 1.2)";
}

TEST(TokenizerStreaming, ProvisionalTailBecomesTheFinalResult) {
  auto rng = seeded_rng(5);
  GeneratedDoodle d = generate_doodle(rng, {});
  MotionPoints m = flatten_motion(d.motion);
  StreamingTokenizer stream;
  for (size_t i = 0; i < m.points.size(); ++i) stream.add_point(m.points[i], m.is_stroke_start(i) && i > 0);
  std::vector<Token> all = stream.final_tokens();
  auto tail = stream.provisional_tokens();
  all.insert(all.end(), tail.begin(), tail.end());
  stream.finish();
  EXPECT_EQ(word(all), word(stream.final_tokens()));
  EXPECT_TRUE(stream.provisional_tokens().empty());
}

TEST(TokenizerStreaming, TokensDescribeTheirPoints) {
  auto rng = seeded_rng(8);
  for (int rep = 0; rep < 10; ++rep) {
    DoodleOptions options;
    options.profile = kInputProfiles[size_t(rep) % kInputProfiles.size()];
    GeneratedDoodle d = generate_doodle(rng, options);
    MotionPoints m = flatten_motion(d.motion);
    auto tokens = tokenize(m.points, m.stroke_starts);
    ASSERT_FALSE(tokens.empty());
    for (size_t k = 0; k < tokens.size(); ++k) {
      const Token& t = tokens[k];
      ASSERT_LT(t.first, t.last);
      ASSERT_LT(t.last, m.points.size());
      EXPECT_EQ(t.t0, m.points[t.first].t);
      EXPECT_EQ(t.t1, m.points[t.last].t);
      EXPECT_EQ(t.start, m.points[t.first].position());
      EXPECT_GE(t.apex, t.first);
      EXPECT_LE(t.apex, t.last);
      EXPECT_EQ(t.max_y, m.points[t.apex].y);
      EXPECT_GE(t.arc_length, glm::length(t.end - t.start) - 1e-9);
      if (k + 1 < tokens.size()) {
        EXPECT_LE(t.last, tokens[k + 1].first);
        if (!t.pen_up_after && t.pause_after == 0) { EXPECT_EQ(t.last, tokens[k + 1].first); }
      }
    }
  }
}

TEST(TokenizerStreaming, HostileInputNeverCrashes) {
  EXPECT_TRUE(tokenize({}, {}).empty());
  std::vector<TimedPoint> one{{0, 0, 0}};
  EXPECT_TRUE(tokenize(one, std::vector<size_t>{0}).empty());
  // Frozen time, repeated points, NaN, time going backwards, huge jumps.
  std::vector<TimedPoint> bad;
  for (int i = 0; i < 5000; ++i) bad.push_back({0.001 * (i % 7), 0.0, 1.0});
  bad.push_back({std::nan(""), 1.0, 0.5});
  bad.push_back({1e6, -1e6, std::nan("")});
  for (int i = 0; i < 100; ++i) bad.push_back({0.01 * i, 0.3 * (i % 2), 2.0 - 0.01 * i});
  auto tokens = tokenize(bad, std::vector<size_t>{0, 3000, 5001});
  for (const auto& t : tokens) {
    EXPECT_LE(t.first, t.last);
    EXPECT_LT(t.last, bad.size());
    EXPECT_TRUE(std::string("abefgh").find(t.symbol) != std::string::npos);
  }
  // Points after finish() are ignored.
  StreamingTokenizer s;
  s.finish();
  s.add_point({0, 0, 0});
  EXPECT_TRUE(s.points().empty());
}

// A zigzag whose points all share one time puts every sample in every speed window: step 3's
// window maximum was a scan, so 10,000 such points took minutes (the suite's timeout fails it).
// Its speed is in bench/tokenizer_bench.cpp (BM_TokenizeFrozenTime).
TEST(TokenizerStreaming, AZigzagAtOneInstantTokenizesWhole) {
  std::vector<TimedPoint> zigzag;
  for (int i = 0; i < 20000; ++i) zigzag.push_back({0.5 * (i % 2), 0.5 * (i % 2), 0.0});
  auto tokens = tokenize(zigzag, std::vector<size_t>{0});
  ASSERT_FALSE(tokens.empty());
  EXPECT_EQ(tokens.front().first, 0u);
  EXPECT_EQ(tokens.back().last, zigzag.size() - 1);
}

// Two points a thousand kilometres apart, drawn in a second: the word's measures visit the path at
// a bounded number of points per edge (they took 27 s and 4.7 GB before), and it is a slide.
TEST(RecognitionBounds, AnEdgeOfAThousandKilometresIsMeasuredLikeAnyOther) {
  const auto& vocabulary = test::human_vocabulary();
  ASSERT_TRUE(vocabulary) << vocabulary.error().text();
  MotionPoints motion;
  motion.points = {{-1e6, 0, 0}, {1e6, 0.05, 1}, {-1e6, 0, 2}, {1e6, 0.05, 3}};
  motion.stroke_starts = {0};
  Recognition recognition = recognize(motion, **vocabulary, (*vocabulary)->thresholds);
  ASSERT_FALSE(recognition.motions.empty());
  EXPECT_EQ(recognition.motions.back().type, "slide");
}

struct Tally { int right = 0, total = 0; double rate() const { return total ? double(right) / total : 1; } };

// Corpus accuracy: the token word of every generated gesture against the word it should give.
// What still fails (seeds 2024 and 77: 99.4 % of single gestures, 98.2 % of gestures in doodles):
//  - one half of a low, lopsided walk arc (a tiptoe's long fall, a stomp walk's long rise) bows
//    too little and reads as h ("ah", "hb");
//  - the short rise after a small moonwalk loop reads as h or e ("abhb");
//  - on the 60 Hz mouse a fast arc landing into a shuffle keeps no corner at the landing, so the
//    shuffle joins the arc's b; one stomp-in-place stroke pair merged into one g after a walk.
TEST(TokenizerCorpus, SingleGesturesUnderEveryProfile) {
  auto rng = seeded_rng(2024);
  std::map<std::string, Tally> by_kind, by_profile;
  Tally all;
  std::map<std::string, std::map<std::string, int>> failures;
  for (InputProfile profile : kInputProfiles) {
    for (GestureKind kind : kGestureKinds) {
      if (kind == GestureKind::stand) continue;
      for (int rep = 0; rep < 6; ++rep) {
        DoodleOptions options;
        options.profile = profile;
        Direction dir = rep % 2 ? Direction::backward : Direction::forward;
        GeneratedDoodle d = draw_gesture(rng, kind, dir, options);
        auto words = words_by_gesture(d, tokens_of(d));
        bool ok = words[0] == d.gestures[0].word;
        for (Tally* t : {&by_kind[gesture_name(kind)], &by_profile[profile_name(profile)], &all}) { t->total++; t->right += ok; }
        if (!ok) failures[gesture_name(kind)][d.gestures[0].word + "->" + words[0] + "@" + profile_name(profile)]++;
      }
    }
  }
  for (auto& [k, t] : by_kind) std::printf("  %-18s %5.1f%% (%d/%d)\n", k.c_str(), 100 * t.rate(), t.right, t.total);
  for (auto& [k, t] : by_profile) std::printf("  %-18s %5.1f%% (%d/%d)\n", k.c_str(), 100 * t.rate(), t.right, t.total);
  std::printf("  overall %5.1f%%\n", 100 * all.rate());
  for (auto& [k, m] : failures) for (auto& [w, n] : m) std::printf("  fail %s %s x%d\n", k.c_str(), w.c_str(), n);
  EXPECT_GE(all.rate(), 0.95);
}

TEST(TokenizerCorpus, DoodlesUnderEveryProfile) {
  auto rng = seeded_rng(77);
  std::map<std::string, Tally> by_kind, by_profile;
  Tally all;
  std::map<std::string, std::map<std::string, int>> failures;
  for (InputProfile profile : kInputProfiles) {
    for (int rep = 0; rep < 25; ++rep) {
      DoodleOptions options;
      options.profile = profile;
      options.gestures = 6;
      GeneratedDoodle d = generate_doodle(rng, options);
      auto words = words_by_gesture(d, tokens_of(d));
      for (size_t i = 0; i < d.gestures.size(); ++i) {
        bool ok = words[i] == d.gestures[i].word;
        std::string kind = gesture_name(d.gestures[i].kind);
        for (Tally* t : {&by_kind[kind], &by_profile[profile_name(profile)], &all}) { t->total++; t->right += ok; }
        if (!ok) failures[kind][d.gestures[i].word + "->" + words[i] + "@" + profile_name(profile) + (i ? std::string(" after ") + gesture_name(d.gestures[i-1].kind) : "")]++;
      }
    }
  }
  for (auto& [k, t] : by_kind) std::printf("  %-18s %5.1f%% (%d/%d)\n", k.c_str(), 100 * t.rate(), t.right, t.total);
  for (auto& [k, t] : by_profile) std::printf("  %-18s %5.1f%% (%d/%d)\n", k.c_str(), 100 * t.rate(), t.right, t.total);
  std::printf("  overall %5.1f%%\n", 100 * all.rate());
  for (auto& [k, m] : failures) for (auto& [w, n] : m) std::printf("  fail %s %s x%d\n", k.c_str(), w.c_str(), n);
  EXPECT_GE(all.rate(), 0.95);
}

}  // namespace
}  // namespace doodle::test

namespace doodle::test {
namespace {
// Debugging aid, off by default: DOODLE_TOKENIZER_DUMP=kind[:profile[:count]] writes the points and
// tokens of generated single gestures to /tmp/tokdump_N.csv and prints the words.
TEST(TokenizerCorpus, DumpOnRequest) {
  const char* spec = std::getenv("DOODLE_TOKENIZER_DUMP");
  if (!spec) GTEST_SKIP() << "set DOODLE_TOKENIZER_DUMP=kind[:profile[:count]]";
  std::string s = spec, kind_name = s.substr(0, s.find(':')), profile = "tablet";
  int count = 5;
  if (s.find(':') != std::string::npos) {
    std::string rest = s.substr(s.find(':') + 1);
    profile = rest.substr(0, rest.find(':'));
    if (rest.find(':') != std::string::npos) count = std::stoi(rest.substr(rest.find(':') + 1));
  }
  auto rng = seeded_rng(5);
  for (int n = 0; n < count; ++n) {
    DoodleOptions options;
    for (InputProfile p : kInputProfiles) if (profile == profile_name(p)) options.profile = p;
    GeneratedDoodle d;
    if (kind_name == "doodle") d = generate_doodle(rng, options);
    else for (GestureKind k : kGestureKinds) if (kind_name == gesture_name(k)) d = draw_gesture(rng, k, n % 2 ? Direction::backward : Direction::forward, options);
    auto tokens = tokens_of(d);
    auto words = words_by_gesture(d, tokens);
    std::printf("#%d expected %s got", n, d.words().c_str());
    for (auto& w : words) std::printf(" %s", w.c_str());
    std::printf("\n");
    MotionPoints m = flatten_motion(d.motion);
    std::string path = "/tmp/tokdump_" + std::to_string(n) + ".csv";
    FILE* f = std::fopen(path.c_str(), "w");
    for (auto& p : m.points) std::fprintf(f, "p,%g,%g,%g\n", p.x, p.y, p.t);
    for (auto& t : tokens) {
      std::fprintf(f, "t,%c,%zu,%zu\n", t.symbol, t.first, t.last);
      std::printf("   %c [%zu,%zu] t %.3f-%.3f len %.3f area %.4f corner %d pause %.2f pen_up %d\n", t.symbol, t.first, t.last,
                  t.t0, t.t1, t.arc_length, t.signed_area, t.corner_after, t.pause_after, t.pen_up_after);
    }
    std::fclose(f);
  }
}
}  // namespace
}  // namespace doodle::test
