// Helpers shared by all tests: where the source tree and the build are, and seeded randomness.
#pragma once
#include <doodle/vocabulary.hpp>
#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <filesystem>
#include <string>
#include <vector>

namespace doodle::test {

std::string source_path(const std::string& relative);      // <source>/relative
std::string binary_path(const std::string& relative);      // <build>/relative
std::string doodle_executable();                           // <build>/bin/doodle
std::string read_text(const std::filesystem::path& path);  // a file's bytes; "" when it cannot be read
// An empty folder for the running test, outside the source and build trees:
// <tmp>/doodle-<what>-<pid>-<test name> (removed first if an earlier run left it).
std::filesystem::path scratch_folder(const std::string& what);

// A scratch folder standing in for the user's data and config folders (XDG_DATA_HOME,
// XDG_CONFIG_HOME), with the test plugins (build/test-plugins) on DOODLE_PLUGIN_PATH, so that a
// test touches no real home and sees no other test's approvals. Undone when it goes.
class ScratchUser {
 public:
  explicit ScratchUser(const std::string& what);
  ~ScratchUser();
  ScratchUser(const ScratchUser&) = delete;
  ScratchUser& operator=(const ScratchUser&) = delete;
  // The user's vocabulary <data>/doodle/vocabularies/<name>: `json` as its vocabulary.json and an
  // empty programs folder.
  std::filesystem::path add_vocabulary(const std::string& name, const std::string& json) const;
  const std::filesystem::path root;
};

// Runs a shell command; returns its exit status and fills stdout_text (stderr is kept apart).
int run_command(const std::string& command, std::string* stdout_text, std::string* stderr_text = nullptr);
// Runs argv[0] (a path) with argv as it is through doodle::run_program, no shell: returns its
// exit status and fills `output` with its stdout, and with with_stderr its stderr interleaved.
int run_argv(const std::vector<std::string>& argv, std::string* output, bool with_stderr = false);

// A reproducible generator: seed from DOODLE_TEST_SEED when set, else the given default.
std::mt19937_64 seeded_rng(uint64_t default_seed);

// One to four random mutations of a text (a byte changed, a cut, a JSON fragment inserted, a few
// bytes erased): the fuzz tests' input. How long they run: fuzz_seconds(default), which
// DOODLE_FUZZ_SECONDS overrides (longer on request).
std::string mutate(std::string text, std::mt19937_64& rng);
double fuzz_seconds(double default_seconds);

// True when DOODLE_REQUIRE_TOOLS is set (scripts/test.sh sets it after installing everything):
// a missing tool (ffmpeg, headless OpenGL, gltf-validator, three.js) is then a failure, not a skip.
bool tools_required();

// The bundled human vocabulary, loaded once per process; the error says why it did not load.
const Result<std::shared_ptr<Vocabulary>>& human_vocabulary();

// A fixture whose tests run with the human vocabulary (a test fails with the loader's message
// when it does not load).
class WithHumanVocabulary : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto& loaded = human_vocabulary();
    ASSERT_TRUE(loaded) << loaded.error().text();
    vocabulary = loaded.value();
  }
  std::shared_ptr<const Vocabulary> vocabulary;
};

}  // namespace doodle::test

// Skips a test whose tool is missing on a developer's machine; fails it where the tools must be.
#define DOODLE_SKIP_WITHOUT_TOOL(message)                                                        \
  do {                                                                                           \
    if (::doodle::test::tools_required()) FAIL() << message << " (DOODLE_REQUIRE_TOOLS is set)"; \
    GTEST_SKIP() << message;                                                                     \
  } while (0)
