// Reading JSON as the sketch and scene readers do (parse_json_text: the DOM, every key's place
// tracked for duplicates): linear in the input whatever its shape, also for long arrays of objects.
#include <doodle/json_text.hpp>
#include <benchmark/benchmark.h>

#include <string>

namespace {

// A sketch-like file whose unknown key holds n small objects.
std::string objects_file(size_t n) {
  std::string text = R"({"format":"motion-doodle","version":1,"character":{"preset":"human"},"extra":[)";
  for (size_t i = 0; i < n; ++i) text += (i ? "," : "") + std::string(R"({"x":1.5,"y":2})");
  return text + "]}";
}

void BM_ParseJsonArrayOfObjects(benchmark::State& state) {
  const std::string text = objects_file(size_t(state.range(0)));
  for (auto _ : state) {
    auto parsed = doodle::parse_json_text(text, 32);
    benchmark::DoNotOptimize(parsed);
  }
  state.SetBytesProcessed(int64_t(state.iterations() * text.size()));
}
BENCHMARK(BM_ParseJsonArrayOfObjects)->Arg(10'000)->Arg(100'000)->Unit(benchmark::kMillisecond);

}  // namespace
