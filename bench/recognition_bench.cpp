// Benchmarks of parsing + identification and of the whole recognition (tokenizer included),
// batch and point by point, on long generated doodles.
#include <benchmark/benchmark.h>
#include <doodle/recognizer.hpp>
#include <doodle/vocabulary.hpp>

#include "long_doodle.hpp"
#include "test_support.hpp"

namespace {

using namespace doodle;
using bench::long_doodle;

std::shared_ptr<Vocabulary> human() {
  const auto& vocabulary = test::human_vocabulary();
  return vocabulary ? vocabulary.value() : nullptr;
}

void BM_RecognizeBatch(benchmark::State& state) {
  auto vocabulary = human();
  const MotionPoints& doodle = long_doodle(size_t(state.range(0)));
  size_t motions = 0;
  for (auto _ : state) {
    Recognition r = recognize(doodle, *vocabulary, vocabulary->thresholds);
    motions = r.motions.size();
    benchmark::DoNotOptimize(r.motions.data());
  }
  state.SetItemsProcessed(int64_t(state.iterations() * doodle.points.size()));
  state.counters["points"] = double(doodle.points.size());
  state.counters["motions"] = double(motions);
}
BENCHMARK(BM_RecognizeBatch)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);

// The same on a 200 Hz tablet doodle: more points for the same drawing.
void BM_RecognizeBatchTablet(benchmark::State& state) {
  auto vocabulary = human();
  const MotionPoints& doodle = long_doodle(size_t(state.range(0)), test::InputProfile::tablet);
  for (auto _ : state) {
    Recognition r = recognize(doodle, *vocabulary, vocabulary->thresholds);
    benchmark::DoNotOptimize(r.motions.data());
  }
  state.SetItemsProcessed(int64_t(state.iterations() * doodle.points.size()));
}
BENCHMARK(BM_RecognizeBatchTablet)->Arg(100'000)->Unit(benchmark::kMillisecond);

void BM_RecognizeStreamingPerPoint(benchmark::State& state) {
  auto vocabulary = human();
  const MotionPoints& doodle = long_doodle(size_t(state.range(0)));
  for (auto _ : state) {
    StreamingRecognizer recognizer(vocabulary, vocabulary->thresholds);
    for (size_t i = 0; i < doodle.points.size(); ++i)
      recognizer.add_point(doodle.points[i], i > 0 && doodle.is_stroke_start(i));
    recognizer.finish();
    benchmark::DoNotOptimize(recognizer.committed_count());
  }
  state.SetItemsProcessed(int64_t(state.iterations() * doodle.points.size()));
}
BENCHMARK(BM_RecognizeStreamingPerPoint)->Arg(10'000)->Arg(100'000)->Unit(benchmark::kMillisecond);

// One word of n points: a zigzag travelling through the air, never touching the ground (a
// hostile sketch, or a child's scribble). Judging where a word ends used to rescan the word from
// its first point at every token: 20k / 40k / 80k points took 0.5 / 1.9 / 8 s. Linear now.
void BM_RecognizeOneLongWord(benchmark::State& state) {
  auto vocabulary = human();
  MotionPoints zigzag;
  const int n = int(state.range(0));
  const double heights[] = {0.3, 0.35, 0.4, 0.7, 0.65, 0.6};
  for (int i = 0; i < n; ++i) zigzag.points.push_back({0.005 * i, heights[i % 6], 0.01 * i});
  zigzag.stroke_starts = {0};
  for (auto _ : state) {
    Recognition r = recognize(zigzag, *vocabulary, vocabulary->thresholds);
    benchmark::DoNotOptimize(r.motions.data());
  }
  state.SetItemsProcessed(int64_t(state.iterations() * n));
}
BENCHMARK(BM_RecognizeOneLongWord)->Arg(20'000)->Arg(80'000)->Unit(benchmark::kMillisecond);

void BM_TokenRegexMatch(benchmark::State& state) {
  auto regex = TokenRegex::compile("a(ba)+b");
  std::string word = "abababab";
  for (auto _ : state) benchmark::DoNotOptimize(regex->full_match(word));
}
BENCHMARK(BM_TokenRegexMatch);

}  // namespace
