// Where vocabularies and plugins are found: the environment, then the user's data folder, then
// the bundled ones: an installed doodle's own folders beside its executable, or else the build and
// source trees it was built from. Never the working directory: starting doodle in a folder must
// not change which code it runs.
#include <doodle/vocabulary.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#ifndef DOODLE_SOURCE_DIR
#define DOODLE_SOURCE_DIR "."
#endif
// The installed layout below the prefix (the top-level CMakeLists.txt sets both from one place).
#ifndef DOODLE_INSTALL_DATA_DIR
#define DOODLE_INSTALL_DATA_DIR "share/doodle"
#endif
#ifndef DOODLE_INSTALL_PLUGIN_DIR
#define DOODLE_INSTALL_PLUGIN_DIR "lib/doodle/plugins"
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
    if (!item.empty() && fs::path(item).is_absolute()) out.push_back(item);  // a relative entry would be the cwd's
  return out;
}

fs::path executable_dir() {
  std::error_code error;
  fs::path exe = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::path() : exe.parent_path();
}

// $XDG_DATA_HOME/doodle/<what>, default ~/.local/share/doodle/<what>; empty without a home.
fs::path user_data_dir(const char* what) {
  const char* xdg = std::getenv("XDG_DATA_HOME");
  if (xdg && fs::path(xdg).is_absolute()) return fs::path(xdg) / "doodle" / what;
  const char* home = std::getenv("HOME");
  if (home && fs::path(home).is_absolute()) return fs::path(home) / ".local/share/doodle" / what;
  return {};
}

// The prefix P when this executable runs installed (P/bin/doodle beside P/share/doodle), else
// empty. An installed doodle uses only its own folders, so that it works once the trees it was
// built from are gone and never trusts a build tree that someone may still be changing.
fs::path installed_prefix() {
  fs::path bin = executable_dir();
  if (bin.empty()) return {};
  std::error_code error;
  fs::path prefix = bin.parent_path();
  return fs::is_directory(prefix / DOODLE_INSTALL_DATA_DIR / "vocabularies", error) ? prefix : fs::path();
}

void add_if_directory(std::vector<std::string>& out, const fs::path& path) {
  std::error_code error;
  if (path.empty() || !path.is_absolute() || !fs::is_directory(path, error)) return;
  std::string text = fs::weakly_canonical(path, error).string();
  if (std::find(out.begin(), out.end(), text) == out.end()) out.push_back(text);
}

// The environment's folders, then the user's, then the bundled ones, each once.
std::vector<std::string> search_path(const char* variable, const char* user_folder,
                                     const std::vector<std::string>& bundled) {
  std::vector<std::string> out;
  for (const auto& item : split_path_list(std::getenv(variable))) add_if_directory(out, item);
  add_if_directory(out, user_data_dir(user_folder));
  for (const auto& dir : bundled) add_if_directory(out, dir);
  return out;
}

}  // namespace

std::string bundled_data_dir(const std::string& name) {
  fs::path prefix = installed_prefix();
  fs::path dir = prefix.empty() ? fs::path(DOODLE_SOURCE_DIR) / name : prefix / DOODLE_INSTALL_DATA_DIR / name;
  std::vector<std::string> found;
  add_if_directory(found, dir);
  return found.empty() ? "" : found.front();
}

std::vector<std::string> bundled_vocabulary_dirs() {
  std::string dir = bundled_data_dir("vocabularies");
  return dir.empty() ? std::vector<std::string>{} : std::vector<std::string>{dir};
}

std::vector<std::string> bundled_plugin_dirs() {
  std::vector<std::string> out;
  if (fs::path prefix = installed_prefix(); !prefix.empty()) {
    add_if_directory(out, prefix / DOODLE_INSTALL_PLUGIN_DIR);
    return out;
  }
  // The build tree: beside the executable (build/bin/../lib/doodle/plugins), and the build this
  // SDK was compiled in, for executables elsewhere (tests, tools).
  if (fs::path bin = executable_dir(); !bin.empty()) add_if_directory(out, bin / "../lib/doodle/plugins");
#ifdef DOODLE_BINARY_DIR
  add_if_directory(out, fs::path(DOODLE_BINARY_DIR) / "lib/doodle/plugins");
#endif
  return out;
}

std::vector<std::string> vocabulary_search_path() {
  return search_path("DOODLE_VOCABULARY_PATH", "vocabularies", bundled_vocabulary_dirs());
}

std::vector<std::string> plugin_search_path() {
  return search_path("DOODLE_PLUGIN_PATH", "plugins", bundled_plugin_dirs());
}

std::vector<std::string> list_vocabularies() {
  std::vector<std::string> names;
  for (const auto& dir : vocabulary_search_path()) {
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(dir, error)) {
      std::string name = entry.path().filename().string();
      if (!is_valid_name(name) || !fs::exists(entry.path() / "vocabulary.json", error)) continue;
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace doodle
