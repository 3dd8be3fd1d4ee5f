// Low steps drawn by a trembling hand (5-8 mm at 4-9 Hz, as corpus B's shaky profile): a tip-toe's
// early apex is so tight that tremor makes a corner of it, yet it is no inverted V; a V whose
// sides tremor bowed still is one. Through the real tokenizer and recognizer.
#include <doodle/recognizer.hpp>
#include <doodle/vocabulary.hpp>
#include <gtest/gtest.h>

#include "test_support.hpp"

#include <cmath>
#include <functional>
#include <map>
#include <string>

namespace doodle {
namespace {

// The path s in [0, 1] drawn over `seconds` at 150 Hz, a tremor of `amplitude` at `hz` added
// across it, starting and ending on the ground.
MotionPoints trembling(const std::function<Vec2(double)>& path, double seconds, double amplitude, double hz, double phase) {
  MotionPoints motion;
  const double rate = 150;
  int n = int(seconds * rate);
  for (int i = 0; i <= n; ++i) {
    double s = double(i) / n, t = i / rate;
    Vec2 p = path(s);
    double along = std::sin(kPi * s);  // the pen is steady where it touches down
    p += Vec2{0.4, 1.0} * (amplitude * along * std::sin(2 * kPi * hz * t + phase));
    motion.points.push_back({p.x, std::max(p.y, 0.0), t});
  }
  return motion;
}

// A tip-toe step: quarter ellipses, a steep rise `rise` wide to 0.25 m, a fall that leaves the
// apex level and lands 0.3 m further.
Vec2 tiptoe(double s, double rise) {
  const double fall = 0.3 - rise, height = 0.25, split = 0.35;
  if (s < split) {
    double a = 0.5 * kPi * s / split;
    return {rise * (1 - std::cos(a)), height * std::sin(a)};
  }
  double a = 0.5 * kPi * (s - split) / (1 - split);
  return {rise + fall * std::sin(a), height * std::cos(a)};
}

// An inverted V with its corner `top` along, 0.2 m up, 0.4 m long.
Vec2 inverted_v(double s, double top) {
  const double split = top;
  if (s < split) return {0.4 * s, 0.2 * s / split};
  return {0.4 * s, 0.2 * (1 - s) / (1 - split)};
}

class ShakySteps : public test::WithHumanVocabulary {
 protected:
  // How each of a spread of tremors reads the path.
  std::map<std::string, int> readings(const std::function<Vec2(double)>& path) {
    std::map<std::string, int> count;
    for (double amplitude : {0.005, 0.0065, 0.008})
      for (double hz : {4.5, 6.0, 8.5})
        for (double phase : {0.0, 1.6, 3.1, 4.7}) {
          Recognition r = recognize(trembling(path, 0.6, amplitude, hz, phase), *vocabulary, vocabulary->thresholds);
          for (const Motion& m : r.motions)
            if (m.type != "stand") ++count[m.type];
        }
    return count;
  }
};

TEST_F(ShakySteps, ATipToesTightApexIsNoInvertedV) {
  for (double rise : {0.03, 0.04, 0.05}) {
    auto count = readings([rise](double s) { return tiptoe(s, rise); });
    EXPECT_EQ(count["stiff_walk"], 0) << "rise " << rise;
    EXPECT_GE(count["tiptoe"], 30) << "rise " << rise << " (of 36)";
  }
}

TEST_F(ShakySteps, AnInvertedVWhoseSidesTremorBowedIsStillOne) {
  for (double top : {0.35, 0.5, 0.65}) {
    auto count = readings([top](double s) { return inverted_v(s, top); });
    EXPECT_GE(count["stiff_walk"], 33) << "corner at " << top << " (of 36)";
  }
}

}  // namespace
}  // namespace doodle
