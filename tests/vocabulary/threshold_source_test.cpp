// One source of truth for thresholds (docs/vocabulary.md, "Thresholds"): a default lives only in
// the host's table. The bundled plugins keep no fallbacks and name only thresholds recognition
// has, and the bundled vocabulary.json files list only the values they change.
#include <doodle/recognition_thresholds.hpp>
#include <doodle/thresholds.hpp>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "test_support.hpp"

namespace doodle {
namespace {
namespace fs = std::filesystem;

std::vector<fs::path> plugin_sources() {
  std::vector<fs::path> sources;
  for (const auto& entry : fs::recursive_directory_iterator(test::source_path("plugins")))
    if (entry.path().extension() == ".cpp" || entry.path().extension() == ".hpp") sources.push_back(entry.path());
  return sources;
}

TEST(ThresholdSource, EveryThresholdABundledPluginReadsIsOneRecognitionHasWithNoFallbackOfItsOwn) {
  std::set<std::string> known;
  for (const RecognitionThresholdName& named : recognition_threshold_table()) known.insert(named.name);
  // Reads are threshold(t, "name") in the shared rules and t->get(context, "name", fallback) in
  // the example; a number after the name would be a default of the plugin's own.
  const std::regex read(R"re((?:threshold\(\s*t\s*,|->get\(\s*[a-z_>-]+\s*,)\s*"([a-z_0-9]+)"\s*(,\s*([^)]*))?\))re");
  size_t reads = 0;
  for (const fs::path& source : plugin_sources()) {
    const std::string text = test::read_text(source);
    for (std::sregex_iterator it(text.begin(), text.end(), read), end; it != end; ++it) {
      ++reads;
      EXPECT_TRUE(known.count((*it)[1])) << source << " reads '" << (*it)[1] << "', which recognition does not have";
      if ((*it)[2].matched) {
        EXPECT_EQ((*it)[3].str(), "DOODLE_NO_FALLBACK") << source << ": " << it->str();
      }
    }
  }
  EXPECT_GT(reads, 20u) << "the pattern must find the plugins' reads";
}

TEST(ThresholdSource, TheBundledVocabulariesListOnlyThresholdsTheyChangeFromTheTable) {
  const Vocabulary defaults;
  for (const char* name : {"human", "mechbot", "example"}) {
    nlohmann::json root = nlohmann::json::parse(test::read_text(test::source_path("vocabularies/") + name + "/vocabulary.json"));
    if (!root.contains("thresholds")) continue;
    for (const auto& [threshold, value] : root["thresholds"].items()) {
      const ThresholdInfo* info = find_threshold(threshold);
      ASSERT_TRUE(info) << name << ": " << threshold;
      EXPECT_NE(value.get<double>(), info->get(defaults))
          << name << "/vocabulary.json repeats the default of " << threshold << ": the table is its one source";
    }
  }
}

}  // namespace
}  // namespace doodle
