// Reading JSON as the sketch and scene readers do (parse_json_text: the DOM, every key's place
// tracked for duplicates): linear in the input whatever its shape, also for long arrays of objects.
// And the sketch reader, alone and in the whole of `doodle recognize --json` (docs/benchmarks.md,
// "Reading and writing at the CLI").
#include <doodle/files.hpp>
#include <doodle/json_text.hpp>
#include <doodle/pipeline.hpp>
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>
#include <unistd.h>

#include "long_doodle.hpp"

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

// parse_sketch on a sketch of n motion points (60 Hz mouse) as the editor writes it.
void BM_ReadSketch(benchmark::State& state) {
  const std::string text = doodle::write_sketch(doodle::bench::long_sketch(size_t(state.range(0))));
  size_t points = 0;
  for (auto _ : state) {
    auto sketch = doodle::parse_sketch(text);
    points = doodle::flatten_motion(sketch.value().motion).points.size();
    benchmark::DoNotOptimize(points);
  }
  state.SetItemsProcessed(int64_t(state.iterations() * points));
  state.SetBytesProcessed(int64_t(state.iterations() * text.size()));
}
BENCHMARK(BM_ReadSketch)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);

// What `doodle recognize --json FILE` does for a 2D sketch (editor/src/commands/recognize.cpp),
// in process: read the file, load the vocabulary and skeleton, recognize, note what synthesis
// notes, write the JSON text. The process start and the plugins' trial runs (once a process) are
// left out; time `build/bin/doodle recognize --json FILE` for those.
void BM_RecognizeJsonCommand(benchmark::State& state) {
  const size_t n = size_t(state.range(0));
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("doodle-bench-" + std::to_string(::getpid()) + "-" + std::to_string(n) + ".json"))
                               .string();
  if (!doodle::save_sketch_file(path, doodle::bench::long_sketch(n))) {
    state.SkipWithError("cannot write the sketch");
    return;
  }
  size_t points = 0, bytes = 0;
  for (auto _ : state) {
    auto sketch = doodle::read_sketch_file(path);
    auto scene = doodle::load_scene(std::move(sketch.value()));
    doodle::Recognition recognition = doodle::recognize(scene->motion, *scene->vocabulary, scene->thresholds);
    doodle::RecognitionJsonExtras extras;
    if (auto animation = doodle::animate_recognition(*scene, recognition)) doodle::add_playback_notes(extras, *animation);
    std::string text = doodle::recognition_json_text(recognition, scene->vocabulary->name, extras);
    points = scene->motion.points.size(), bytes = text.size();
    benchmark::DoNotOptimize(text.data());
  }
  std::filesystem::remove(path);
  state.SetItemsProcessed(int64_t(state.iterations() * points));
  state.counters["output_bytes"] = double(bytes);
}
BENCHMARK(BM_RecognizeJsonCommand)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);

}  // namespace
