// Tokenizer throughput: batch tokenize() and StreamingTokenizer point by point on long generated
// doodles (10k, 100k, 1M points). Targets: >= 2 M points/s batch, < 1 us per streamed point,
// linear growth.
#include "doodle_generator.hpp"

#include <doodle/sketch.hpp>
#include <doodle/tokenizer.hpp>

#include <benchmark/benchmark.h>

#include <map>

namespace {

using namespace doodle;

// A doodle of at least `count` points: generated 10k-point doodles (all profiles but the mouse,
// 120-200 Hz) laid one after another, shifted in x and t, cut at exactly `count`.
const MotionPoints& doodle_of(size_t count) {
  static std::map<size_t, MotionPoints> cache;
  auto it = cache.find(count);
  if (it != cache.end()) return it->second;
  std::mt19937_64 rng(42);
  test::DoodleOptions options;
  options.profile = test::InputProfile::shaky;
  options.gestures = 40;
  MotionPoints base = flatten_motion(test::generate_doodle(rng, options).motion);
  MotionPoints out;
  double dx = 0, dt = 0;
  while (out.points.size() < count) {
    for (size_t i = 0; i < base.points.size() && out.points.size() < count; ++i) {
      if (base.is_stroke_start(i)) out.stroke_starts.push_back(out.points.size());
      TimedPoint p = base.points[i];
      out.points.push_back({p.x + dx, p.y, p.t + dt});
    }
    dx = out.points.back().x + 0.3;
    dt = out.points.back().t + 0.5;
  }
  return cache.emplace(count, std::move(out)).first->second;
}

void BM_TokenizeBatch(benchmark::State& state) {
  const MotionPoints& m = doodle_of(size_t(state.range(0)));
  size_t tokens = 0;
  for (auto _ : state) {
    auto result = tokenize(m.points, m.stroke_starts);
    tokens = result.size();
    benchmark::DoNotOptimize(result.data());
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(m.points.size()));
  state.counters["tokens"] = double(tokens);
  state.counters["ns_per_point"] = benchmark::Counter(double(m.points.size()) * double(state.iterations()),
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_TokenizeBatch)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);

// A hostile but valid doodle: a zigzag whose points all share t = 0 (every sample in every speed
// window). Must grow linearly: 10k and 100k points.
void BM_TokenizeFrozenTime(benchmark::State& state) {
  std::vector<TimedPoint> zigzag;
  for (int64_t i = 0; i < state.range(0); ++i) zigzag.push_back({0.5 * double(i % 2), 0.5 * double(i % 2), 0.0});
  const std::vector<size_t> starts{0};
  for (auto _ : state) {
    auto result = tokenize(zigzag, starts);
    benchmark::DoNotOptimize(result.data());
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * state.range(0));
}
BENCHMARK(BM_TokenizeFrozenTime)->Arg(10'000)->Arg(100'000)->Unit(benchmark::kMillisecond);

// Point by point, reading the final tokens after each point as an editor would.
void BM_TokenizeStreaming(benchmark::State& state) {
  const MotionPoints& m = doodle_of(size_t(state.range(0)));
  for (auto _ : state) {
    StreamingTokenizer tokenizer;
    size_t next = 0, seen = 0;
    for (size_t i = 0; i < m.points.size(); ++i) {
      bool pen_down = false;
      if (next < m.stroke_starts.size() && m.stroke_starts[next] == i) {
        pen_down = i > 0;
        ++next;
      }
      tokenizer.add_point(m.points[i], pen_down);
      seen = tokenizer.final_tokens().size();
    }
    tokenizer.finish();
    benchmark::DoNotOptimize(seen);
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(m.points.size()));
  state.counters["ns_per_point"] = benchmark::Counter(double(m.points.size()) * double(state.iterations()),
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_TokenizeStreaming)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);

}  // namespace
