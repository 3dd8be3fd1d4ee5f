// Helpers shared by all tests: where the source tree and the build are, and seeded randomness.
#pragma once
#include <random>
#include <string>

namespace doodle::test {

std::string source_path(const std::string& relative);  // <source>/relative
std::string binary_path(const std::string& relative);  // <build>/relative
std::string doodle_executable();                       // <build>/bin/doodle

// Runs a shell command; returns its exit status and fills stdout_text (stderr is kept apart).
int run_command(const std::string& command, std::string* stdout_text, std::string* stderr_text = nullptr);

// A reproducible generator: seed from DOODLE_TEST_SEED when set, else the given default.
std::mt19937_64 seeded_rng(uint64_t default_seed);

}  // namespace doodle::test
