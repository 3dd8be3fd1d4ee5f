// Recognition end to end on generated doodles (every gesture, forwards and backwards, under every
// input profile): per-motion accuracy and a confusion list are printed, a high bar is asserted.
#include <doodle/recognizer.hpp>
#include <doodle/vocabulary.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>

#include "doodle_generator.hpp"
#include "test_support.hpp"

namespace doodle {
namespace {

using test::ExpectedGesture;
using test::GeneratedDoodle;

std::shared_ptr<Vocabulary> human() {
  const auto& vocabulary = test::human_vocabulary();
  return vocabulary ? vocabulary.value() : nullptr;
}

// The recognized motion that overlaps the expected gesture most in time (-1 when none does).
int matching_motion(const Recognition& recognition, const ExpectedGesture& expected) {
  int best = -1;
  double best_overlap = 0;
  for (size_t i = 0; i < recognition.motions.size(); ++i) {
    const Motion& m = recognition.motions[i];
    if ((m.type == "stand") != (expected.type == "stand")) continue;
    double overlap = std::min(m.t1, expected.t1) - std::max(m.t0, expected.t0);
    double span = std::max(1e-3, expected.t1 - expected.t0);
    if (overlap / span > best_overlap) best_overlap = overlap / span, best = int(i);
  }
  return best_overlap > 0.3 ? best : -1;
}

std::string describe(const std::string& type, Direction direction) {
  return direction == Direction::backward ? type + "(back)" : type;
}

struct Tally {
  std::map<std::string, std::pair<int, int>> per_motion;  // correct, total
  std::map<std::string, int> confusions;                  // "expected -> got"
  std::map<std::string, std::pair<int, int>> per_profile;
  int correct = 0, total = 0;
  void add(const std::string& profile, const std::string& expected, const std::string& got) {
    bool ok = expected == got;
    auto& m = per_motion[expected];
    m.first += ok, m.second += 1;
    auto& p = per_profile[profile];
    p.first += ok, p.second += 1;
    correct += ok, total += 1;
    if (!ok) ++confusions[expected + " -> " + got];
  }
  double accuracy() const { return total ? double(correct) / total : 0; }
  void print(const char* title) const {
    std::printf("%s: %d/%d correct (%.1f %%)\n", title, correct, total, 100 * accuracy());
    for (auto& [name, c] : per_motion) std::printf("  %-22s %3d/%3d  %5.1f %%\n", name.c_str(), c.first, c.second, 100.0 * c.first / c.second);
    for (auto& [name, c] : per_profile) std::printf("  profile %-12s %3d/%3d  %5.1f %%\n", name.c_str(), c.first, c.second, 100.0 * c.first / c.second);
    std::vector<std::pair<int, std::string>> worst;
    for (auto& [pair, n] : confusions) worst.push_back({n, pair});
    std::sort(worst.rbegin(), worst.rend());
    for (size_t i = 0; i < worst.size() && i < 15; ++i) std::printf("  confused %3d x %s\n", worst[i].first, worst[i].second.c_str());
  }
};

void score(const GeneratedDoodle& doodle, const Recognition& recognition, Tally& tally) {
  for (const auto& expected : doodle.gestures) {
    int index = matching_motion(recognition, expected);
    std::string want = describe(expected.type, expected.direction);
    std::string got = index < 0 ? "(nothing)" : describe(recognition.motions[index].type, recognition.motions[index].direction);
    if (index >= 0 && expected.rotations > 1 && recognition.motions[index].rotations != expected.rotations)
      got += " x" + std::to_string(recognition.motions[index].rotations);
    tally.add(test::profile_name(doodle.profile), want, got);
  }
}

Recognition recognize_doodle(const GeneratedDoodle& doodle) {
  auto vocabulary = human();
  return recognize(flatten_motion(doodle.motion), *vocabulary, vocabulary->thresholds);
}

TEST(RecognitionAccuracy, SingleGesturesUnderEveryProfile) {
  ASSERT_TRUE(human());
  auto rng = test::seeded_rng(7);
  Tally tally;
  for (auto profile : test::kInputProfiles) {
    test::DoodleOptions options;
    options.profile = profile;
    for (auto kind : test::kGestureKinds) {
      if (kind == test::GestureKind::stand) continue;
      for (Direction direction : {Direction::forward, Direction::backward}) {
        if (direction == Direction::backward && !test::has_backward_variant(kind)) continue;
        auto doodle = test::draw_gesture(rng, kind, direction, options);
        score(doodle, recognize_doodle(doodle), tally);
      }
    }
  }
  tally.print("single gestures");
  EXPECT_GE(tally.accuracy(), 0.85);
}

TEST(RecognitionAccuracy, ComposedDoodles) {
  ASSERT_TRUE(human());
  auto rng = test::seeded_rng(11);
  Tally tally;
  int doodles = 0;
  for (int round = 0; round < 30; ++round) {
    for (auto profile : test::kInputProfiles) {
      test::DoodleOptions options;
      options.profile = profile;
      options.gestures = 6;
      auto doodle = test::generate_doodle(rng, options);
      score(doodle, recognize_doodle(doodle), tally);
      ++doodles;
    }
  }
  std::printf("%d composed doodles\n", doodles);
  tally.print("composed doodles");
  EXPECT_GE(tally.accuracy(), 0.80);
}

// The core gestures of docs/contract.md alone, where a user's expectations are firmest.
TEST(RecognitionAccuracy, CoreGesturesOfTheContract) {
  ASSERT_TRUE(human());
  using K = test::GestureKind;
  auto rng = test::seeded_rng(13);
  Tally tally;
  for (int round = 0; round < 8; ++round) {
    for (auto profile : test::kInputProfiles) {
      test::DoodleOptions options;
      options.profile = profile;
      options.gestures = 6;
      options.kinds = {K::walk, K::tiptoe, K::stomp_walk, K::stiff_walk, K::shuffle, K::slide,
                       K::stomp_in_place, K::jump, K::leap, K::front_flip, K::back_flip, K::stand};
      auto doodle = test::generate_doodle(rng, options);
      score(doodle, recognize_doodle(doodle), tally);
    }
  }
  tally.print("core gestures");
  EXPECT_GE(tally.accuracy(), 0.85);
}

// Streaming gives the same motions as batch, commits nothing before its gesture ends, and
// prints the recognition delay (sketch time from a gesture's end to its commit).
TEST(RecognitionDelay, StreamingMatchesBatchAndCommitsPromptly) {
  ASSERT_TRUE(human());
  auto rng = test::seeded_rng(17);
  std::vector<double> delays;
  for (int round = 0; round < 20; ++round) {
    test::DoodleOptions options;
    options.profile = test::InputProfile::mouse;
    auto doodle = test::generate_doodle(rng, options);
    Recognition batch = recognize_doodle(doodle);
    StreamingRecognizer streaming(human(), human()->thresholds);
    MotionPoints points = flatten_motion(doodle.motion);
    for (size_t i = 0; i < points.points.size(); ++i) streaming.add_point(points.points[i], i > 0 && points.is_stroke_start(i));
    // Before finish, everything committed must already be what batch says.
    const Recognition& early = streaming.result();
    for (size_t i = 0; i < early.motions.size() && i < batch.motions.size(); ++i)
      EXPECT_EQ(early.motions[i].type, batch.motions[i].type);
    streaming.finish();
    ASSERT_EQ(streaming.result().motions.size(), batch.motions.size());
    for (size_t i = 0; i + 1 < batch.motions.size(); ++i) {  // the last one waits for the end
      if (batch.motions[i].type == "stand") continue;
      delays.push_back(batch.commit_times[i] - batch.motions[i].t1);
    }
  }
  ASSERT_FALSE(delays.empty());
  std::sort(delays.begin(), delays.end());
  double median = delays[delays.size() / 2], p90 = delays[delays.size() * 9 / 10];
  std::printf("recognition delay over %zu gestures: median %.3f s, 90th percentile %.3f s, max %.3f s\n",
              delays.size(), median, p90, delays.back());
  EXPECT_GE(delays.front(), 0.0) << "nothing is committed before its gesture ends";
}

// The live reading: an arc is read when the pen reaches the ground, before its last token is
// final, and the final motion keeps that time as its commit time; streaming and batch agree on
// every motion and every commit time.
TEST(LiveReading, AnArcIsReadWhenThePenReachesTheGround) {
  ASSERT_TRUE(human());
  auto rng = test::seeded_rng(29);
  int arcs = 0, read_early = 0, shown_before_final = 0;
  for (int round = 0; round < 12; ++round) {
    test::DoodleOptions options;
    options.profile = round % 2 ? test::InputProfile::mouse : test::InputProfile::tablet;
    auto doodle = test::generate_doodle(rng, options);
    Recognition batch = recognize_doodle(doodle);
    StreamingRecognizer streaming(human(), human()->thresholds);
    MotionPoints points = flatten_motion(doodle.motion);
    // When each live reading first appeared, by its start time and type.
    std::vector<std::pair<Motion, double>> seen;
    size_t version = streaming.live_version();
    for (size_t i = 0; i < points.points.size(); ++i) {
      streaming.add_point(points.points[i], i > 0 && points.is_stroke_start(i));
      if (streaming.live_version() == version) continue;
      version = streaming.live_version();
      auto live = streaming.provisional_motions();
      for (const Motion& m : live) {
        bool known = std::any_of(seen.begin(), seen.end(), [&](const auto& s) {
          return s.first.type == m.type && std::abs(s.first.t0 - m.t0) < 0.05;
        });
        if (!known) seen.push_back({m, points.points[i].t});
      }
    }
    streaming.finish();
    const Recognition& result = streaming.result();
    ASSERT_EQ(result.motions.size(), batch.motions.size());
    for (size_t i = 0; i < batch.motions.size(); ++i) {
      EXPECT_EQ(result.motions[i].type, batch.motions[i].type);
      EXPECT_DOUBLE_EQ(result.commit_times[i], batch.commit_times[i]);
      EXPECT_GE(batch.commit_times[i] + 1e-9, batch.motions[i].type == "stand" ? batch.motions[i].t0 : batch.motions[i].t1);
    }
    for (size_t i = 0; i + 1 < batch.motions.size(); ++i) {
      const Motion& m = batch.motions[i];
      if (m.type == "stand" || m.type == "unknown" || m.type == "shuffle" || m.type == "slide") continue;
      ++arcs;
      if (batch.commit_times[i] - m.t1 <= 0.1) ++read_early;
      for (const auto& [reading, at] : seen)
        if (reading.type == m.type && std::abs(reading.t0 - m.t0) < 0.05 && at <= batch.commit_times[i] + 1e-9) {
          ++shown_before_final;
          break;
        }
    }
  }
  std::printf("live reading: %d of %d arcs committed within 0.1 s of their end, %d shown live first\n", read_early,
              arcs, shown_before_final);
  ASSERT_GT(arcs, 40);
  EXPECT_GE(read_early, arcs * 8 / 10);
  EXPECT_GE(shown_before_final, read_early);
}

// A shuffle ended by a pause is read as the pen comes to rest, not once the rest is word_pause
// long: the character starts shuffling a moment after the pen stops, with the pen still down.
TEST(LiveReading, AShuffleEndedByAPauseIsReadAsThePenComesToRest) {
  ASSERT_TRUE(human());
  const double rate = 120;
  for (double length : {0.3, 0.6, 1.5}) {  // shuffles, and a slide
    MotionPoints m;
    m.stroke_starts.push_back(0);
    double t = 0;
    for (double x = 0; x <= length; x += 1.2 / rate, t += 1 / rate) m.points.push_back({x, 0.004, t});
    for (int i = 0; i < int(0.8 * rate); ++i, t += 1 / rate) m.points.push_back({length, 0.004, t});
    // ... then a step.
    for (int i = 1; i <= int(0.5 * rate); ++i, t += 1 / rate) {
      double u = i / (0.5 * rate);
      m.points.push_back({length + 0.4 * u, 0.004 + 0.2 * std::sin(kPi * u), t});
    }
    Recognition r = recognize(m, *human(), human()->thresholds);
    ASSERT_GE(r.motions.size(), 2u) << length;
    EXPECT_EQ(r.motions[0].type, length > human()->thresholds.d_maxstep ? "slide" : "shuffle") << length;
    double delay = r.commit_times[0] - r.motions[0].t1;
    EXPECT_LE(delay, human()->thresholds.tokenizer.pause_min_time + 0.05) << length << " m: committed " << delay << " s after its end";
  }
}

}  // namespace
}  // namespace doodle
