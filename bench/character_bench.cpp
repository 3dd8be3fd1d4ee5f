// Benchmark of character inference (paper 3.1): infer_skeleton on a generated 7-link human of
// 80 points per link, the size of a hand-drawn character.
#include <doodle/character.hpp>

#include <benchmark/benchmark.h>

#include "character_generator.hpp"

namespace {

void BM_InferSkeletonHuman7x80(benchmark::State& state) {
  std::mt19937_64 rng(42);
  doodle::test::CharacterGeneratorOptions options;
  options.min_points = options.max_points = 80;
  options.annotation_probability = 0;
  doodle::test::GeneratedCharacter character =
      doodle::test::generate_character(rng, doodle::CharacterKind::human, options);
  for (auto _ : state) {
    auto skeleton = doodle::infer_skeleton(doodle::CharacterKind::human, character.strokes);
    if (!skeleton) state.SkipWithError(skeleton.error().text().c_str());
    benchmark::DoNotOptimize(skeleton);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_InferSkeletonHuman7x80)->Unit(benchmark::kMicrosecond);

}  // namespace
