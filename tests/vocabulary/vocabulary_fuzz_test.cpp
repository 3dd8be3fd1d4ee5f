// Fuzzing the vocabulary loader: mutated copies of the bundled human vocabulary.json,
// gestures.json and a keyframe program, loaded for a bounded time (longer with
// DOODLE_FUZZ_SECONDS). The loader must always return, every problem must name its file, and no
// mutation may make it load a plugin from outside the bundled folder.
#include <doodle/vocabulary.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "test_support.hpp"

namespace doodle {
namespace {
namespace fs = std::filesystem;

TEST(VocabularyFuzz, MutatedFilesNeverCrashAndEveryProblemIsPlaced) {
  auto rng = test::seeded_rng(20261217);
  fs::path human = test::source_path("vocabularies/human");
  // The human's vocabulary.json with thresholds tuned, as a user's has (the bundled one changes none).
  nlohmann::json tuned = nlohmann::json::parse(test::read_text(human / "vocabulary.json"));
  tuned["thresholds"] = {{"h_walk", 0.45}, {"d_maxstep", 1.1}, {"tiptoe_alpha", 0.3}, {"ground_tolerance", 0.07}};
  const std::string vocabulary = tuned.dump(2);
  const std::string gestures = test::read_text(human / "gestures.json");
  const std::string walk = test::read_text(human / "programs/walk.json");
  ASSERT_FALSE(vocabulary.empty());
  fs::path dir = fs::temp_directory_path() / ("doodle-vocab-fuzz-" + std::to_string(::getpid()));
  auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(test::fuzz_seconds(4));
  size_t runs = 0, loaded = 0;
  while (std::chrono::steady_clock::now() < deadline && runs < 20000) {
    fs::remove_all(dir);
    fs::create_directories(dir / "programs");
    int target = int(rng() % 3);
    std::ofstream(dir / "vocabulary.json") << (target == 0 ? test::mutate(vocabulary, rng) : vocabulary);
    std::ofstream(dir / "gestures.json") << (target == 1 ? test::mutate(gestures, rng) : gestures);
    std::ofstream(dir / "programs/walk.json") << (target == 2 ? test::mutate(walk, rng) : walk);
    auto result = load_vocabulary_directory(dir.string());
    if (result) {
      ++loaded;
      for (const auto& problem : (*result)->errors) ASSERT_FALSE(problem.where.empty()) << problem.message;
      for (const auto& module : (*result)->plugin_paths)
        ASSERT_NE(module.find("/lib/doodle/plugins/"), std::string::npos) << "loaded " << module;
    } else {
      ASSERT_FALSE(result.error().text().empty());
    }
    ++runs;
  }
  fs::remove_all(dir);
  EXPECT_GT(runs, 50u);
  std::printf("fuzz: %zu mutated vocabularies, %zu loaded\n", runs, loaded);
}

}  // namespace
}  // namespace doodle
