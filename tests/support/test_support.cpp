// Implementation of the shared test helpers.
#include "test_support.hpp"

#include <gtest/gtest.h>
#include <doodle/process.hpp>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

#ifndef DOODLE_TEST_SOURCE_DIR
#define DOODLE_TEST_SOURCE_DIR "."
#endif
#ifndef DOODLE_TEST_BINARY_DIR
#define DOODLE_TEST_BINARY_DIR "."
#endif

namespace doodle::test {

std::string source_path(const std::string& relative) { return std::string(DOODLE_TEST_SOURCE_DIR) + "/" + relative; }
std::string binary_path(const std::string& relative) { return std::string(DOODLE_TEST_BINARY_DIR) + "/" + relative; }
std::string doodle_executable() { return binary_path("bin/doodle"); }
std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

ScratchUser::ScratchUser(const std::string& what) : root(scratch_folder(what)) {
  ::setenv("XDG_CONFIG_HOME", (root / "config").c_str(), 1);
  ::setenv("XDG_DATA_HOME", (root / "data").c_str(), 1);
  ::setenv("DOODLE_PLUGIN_PATH", binary_path("test-plugins").c_str(), 1);
}

ScratchUser::~ScratchUser() {
  for (const char* name : {"XDG_CONFIG_HOME", "XDG_DATA_HOME", "DOODLE_PLUGIN_PATH"}) ::unsetenv(name);
  std::error_code error;
  std::filesystem::remove_all(root, error);
}

std::filesystem::path ScratchUser::add_vocabulary(const std::string& name, const std::string& json) const {
  std::filesystem::path dir = root / "data/doodle/vocabularies" / name;
  std::filesystem::create_directories(dir / "programs");
  std::ofstream(dir / "vocabulary.json") << json;
  return dir;
}

int run_command(const std::string& command, std::string* stdout_text, std::string* stderr_text) {
  char err_name[] = "/tmp/doodle-test-stderr-XXXXXX";
  int err_fd = mkstemp(err_name);
  if (err_fd >= 0) close(err_fd);
  std::string full = command + " 2>" + err_name;
  FILE* pipe = popen(full.c_str(), "r");
  if (!pipe) return -1;
  std::string out;
  std::array<char, 65536> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) out.append(buffer.data(), n);
  int status = pclose(pipe);
  if (stdout_text) *stdout_text = std::move(out);
  if (stderr_text) {
    std::ifstream in(err_name);
    std::stringstream text;
    text << in.rdbuf();
    *stderr_text = text.str();
  }
  std::remove(err_name);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::filesystem::path scratch_folder(const std::string& what) {
  namespace fs = std::filesystem;
  fs::path folder = fs::temp_directory_path() / ("doodle-" + what + "-" + std::to_string(::getpid()) + "-" +
                                                 ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

int run_argv(const std::vector<std::string>& argv, std::string* output, bool with_stderr) {
  std::string text;
  int status = run_program(argv, with_stderr, [&](const std::string& line) { text += line; });
  if (output) *output = std::move(text);
  return status;
}

std::mt19937_64 seeded_rng(uint64_t default_seed) {
  if (const char* seed = std::getenv("DOODLE_TEST_SEED")) return std::mt19937_64(std::strtoull(seed, nullptr, 10));
  return std::mt19937_64(default_seed);
}

std::string mutate(std::string text, std::mt19937_64& rng) {
  static const char* fragments[] = {"[",       "]",     "{",        "}",       ",",   ":",   "\"",
                                    "1e999",   "-0",    "null",     "true",    "NaN", "[[[", "9999999999999999999999",
                                    "\\u0000", "\"t\"", "\"../x\"", "\"/tmp\""};
  int mutations = 1 + int(rng() % 4);
  for (int m = 0; m < mutations && !text.empty(); ++m) {
    size_t at = rng() % text.size();
    switch (rng() % 4) {
      case 0: text[at] = char(rng() % 256); break;
      case 1: text.resize(at); break;
      case 2: text.insert(at, fragments[rng() % std::size(fragments)]); break;
      case 3: text.erase(at, 1 + rng() % 8); break;
    }
  }
  return text;
}

double fuzz_seconds(double default_seconds) {
  const char* value = std::getenv("DOODLE_FUZZ_SECONDS");
  double seconds = value ? std::strtod(value, nullptr) : 0;
  return seconds > 0 ? seconds : default_seconds;
}

bool tools_required() {
  const char* value = std::getenv("DOODLE_REQUIRE_TOOLS");
  return value && *value && std::string(value) != "0";
}

const Result<std::shared_ptr<Vocabulary>>& human_vocabulary() {
  static const Result<std::shared_ptr<Vocabulary>> loaded = load_vocabulary("human");
  return loaded;
}

}  // namespace doodle::test
