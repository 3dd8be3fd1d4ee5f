// Where vocabularies and plugins are found: environment first, then relative to the running
// executable (installed layout and build tree), then the source tree the build came from.
#include <doodle/vocabulary.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#ifndef DOODLE_SOURCE_DIR
#define DOODLE_SOURCE_DIR "."
#endif

namespace doodle {
namespace fs = std::filesystem;
namespace {

std::vector<std::string> split_path_list(const char* value) {
  std::vector<std::string> out;
  if (!value) return out;
  std::stringstream stream(value);
  std::string item;
  while (std::getline(stream, item, ':'))
    if (!item.empty()) out.push_back(item);
  return out;
}

fs::path executable_dir() {
  std::error_code error;
  fs::path exe = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::current_path() : exe.parent_path();
}

void add_if_directory(std::vector<std::string>& out, const fs::path& path) {
  std::error_code error;
  if (!fs::is_directory(path, error)) return;
  std::string text = fs::weakly_canonical(path, error).string();
  if (std::find(out.begin(), out.end(), text) == out.end()) out.push_back(text);
}

}  // namespace

std::vector<std::string> vocabulary_search_path() {
  std::vector<std::string> out;
  for (const auto& item : split_path_list(std::getenv("DOODLE_VOCABULARY_PATH"))) add_if_directory(out, item);
  fs::path bin = executable_dir();
  add_if_directory(out, bin / "../share/doodle/vocabularies");
  add_if_directory(out, fs::path(DOODLE_SOURCE_DIR) / "vocabularies");
  return out;
}

std::vector<std::string> plugin_search_path() {
  std::vector<std::string> out;
  for (const auto& item : split_path_list(std::getenv("DOODLE_PLUGIN_PATH"))) add_if_directory(out, item);
  fs::path bin = executable_dir();
  add_if_directory(out, bin / "../lib/doodle/plugins");
#ifdef DOODLE_BINARY_DIR
  add_if_directory(out, fs::path(DOODLE_BINARY_DIR) / "lib/doodle/plugins");
#endif
  return out;
}

std::vector<std::string> list_vocabularies() {
  std::vector<std::string> names;
  for (const auto& dir : vocabulary_search_path()) {
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(dir, error)) {
      if (!fs::exists(entry.path() / "vocabulary.json")) continue;
      std::string name = entry.path().filename().string();
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace doodle
