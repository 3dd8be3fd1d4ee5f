// The tokenizer (paper 4.2, figure 8): each step alone, streaming against batch, and generated corpora.
#include "doodle_generator.hpp"
#include "test_support.hpp"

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

struct Tally { int right = 0, total = 0; double rate() const { return total ? double(right) / total : 1; } };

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
