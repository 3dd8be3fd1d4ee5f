// Folder listings, typed paths and recent files for the Open and Save-as dialogs.
#include "app/model/file_browser.hpp"
#include <doodle/json_text.hpp>

#include <doodle/files.hpp>
#include <doodle/vocabulary.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace doodle::editor {

namespace fs = std::filesystem;

namespace {

std::string lower(std::string text) {
  for (char& c : text) c = char(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

bool ends_with_case_insensitive(const std::string& name, const std::string& suffix) {
  return name.size() >= suffix.size() && lower(name.substr(name.size() - suffix.size())) == lower(suffix);
}

// Absolute and lexically normal, without a trailing separator (the root stays "/").
fs::path normal_folder(const fs::path& folder) {
  std::error_code error;
  fs::path absolute = fs::absolute(folder.empty() ? fs::path(".") : folder, error);
  if (error) absolute = folder;
  fs::path normal = absolute.lexically_normal();
  std::string text = normal.string();
  while (text.size() > 1 && text.back() == '/') text.pop_back();
  return text;
}

std::string expand_home(const std::string& typed) {
  if (typed.empty() || typed[0] != '~' || (typed.size() > 1 && typed[1] != '/')) return typed;
  const char* home = std::getenv("HOME");
  return (home && *home ? std::string(home) : std::string()) + typed.substr(1);
}

bool is_folder(const fs::path& path) {
  std::error_code error;
  return fs::is_directory(path, error);
}

}  // namespace

bool name_before(const std::string& a, const std::string& b) {
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    unsigned char ca = static_cast<unsigned char>(a[i]), cb = static_cast<unsigned char>(b[j]);
    if (std::isdigit(ca) && std::isdigit(cb)) {
      size_t i_end = i, j_end = j;
      while (i_end < a.size() && std::isdigit(static_cast<unsigned char>(a[i_end]))) ++i_end;
      while (j_end < b.size() && std::isdigit(static_cast<unsigned char>(b[j_end]))) ++j_end;
      std::string da = a.substr(i, i_end - i), db = b.substr(j, j_end - j);
      da.erase(0, std::min(da.find_first_not_of('0'), da.size()));
      db.erase(0, std::min(db.find_first_not_of('0'), db.size()));
      if (da.size() != db.size()) return da.size() < db.size();
      if (da != db) return da < db;
      i = i_end, j = j_end;
      continue;
    }
    int la = std::tolower(ca), lb = std::tolower(cb);
    if (la != lb) return la < lb;
    ++i, ++j;
  }
  if ((a.size() - i) != (b.size() - j)) return a.size() - i < b.size() - j;
  return a < b;  // equal but for case or leading zeros: still a strict, stable order
}

FolderListing list_folder(const std::string& folder, const std::string& extension) {
  FolderListing listing;
  fs::path shown = normal_folder(folder);
  listing.folder = shown.string();
  if (shown != shown.root_path()) {
    listing.entries.push_back({FolderEntry::parent, "..", normal_folder(shown.parent_path()).string()});
  }
  std::vector<FolderEntry> folders, files;
  std::error_code error;
  fs::directory_iterator it(shown, fs::directory_options::skip_permission_denied, error);
  if (error) {
    listing.error = shown.string() + ": " + error.message();
    return listing;
  }
  for (; it != fs::directory_iterator(); it.increment(error)) {
    if (error) break;
    std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code kind_error;
    if (it->is_directory(kind_error)) {  // follows symbolic links
      folders.push_back({FolderEntry::folder, name, (shown / name).string()});
    } else if (ends_with_case_insensitive(name, extension) && it->is_regular_file(kind_error)) {
      files.push_back({FolderEntry::file, name, (shown / name).string()});
    }
  }
  if (error) listing.error = shown.string() + ": " + error.message();
  auto by_name = [](const FolderEntry& a, const FolderEntry& b) { return name_before(a.name, b.name); };
  std::sort(folders.begin(), folders.end(), by_name);
  std::sort(files.begin(), files.end(), by_name);
  listing.entries.insert(listing.entries.end(), folders.begin(), folders.end());
  listing.entries.insert(listing.entries.end(), files.begin(), files.end());
  return listing;
}

TypedPath interpret_typed_path(const std::string& typed, const std::string& current_folder) {
  std::string text = expand_home(typed);
  fs::path path = text;
  if (path.is_relative()) path = fs::path(current_folder.empty() ? "." : current_folder) / path;
  bool folder_only = text.empty() || text.back() == '/' || is_folder(path) || path.filename() == "." ||
                     path.filename() == "..";
  if (folder_only) return {normal_folder(path).string(), ""};
  return {normal_folder(path.parent_path()).string(), path.filename().string()};
}

std::string with_default_extension(const std::string& file_name, const std::string& extension) {
  if (file_name.empty() || fs::path(file_name).has_extension()) return file_name;
  return file_name + extension;
}

// --- FileBrowser -----------------------------------------------------------------------------

void FileBrowser::start(const std::string& path, bool keep_file_name, const std::string& extension) {
  extension_ = extension;
  keep_file_name_ = keep_file_name;
  TypedPath where = interpret_typed_path(path, "");
  show(where.folder);
  typed = where.file.empty() ? (fs::path(listing_.folder) / "").string() : (fs::path(where.folder) / where.file).string();
}

void FileBrowser::show(const std::string& folder) { listing_ = list_folder(folder, extension_); }

void FileBrowser::refresh() { show(listing_.folder); }

void FileBrowser::enter(const std::string& folder) {
  std::string file = keep_file_name_ ? interpret_typed_path(typed, listing_.folder).file : "";
  show(folder);
  typed = (fs::path(listing_.folder) / file).string();
}

void FileBrowser::pick(const std::string& file_path) { typed = file_path; }

void FileBrowser::typed_changed() {
  TypedPath where = interpret_typed_path(typed, listing_.folder);
  if (where.folder != listing_.folder && is_folder(where.folder)) show(where.folder);
}

std::string FileBrowser::submit() {
  TypedPath where = interpret_typed_path(typed, listing_.folder);
  if (where.file.empty()) {
    enter(where.folder);
    return "";
  }
  std::string file = keep_file_name_ ? with_default_extension(where.file, extension_) : where.file;
  return (fs::path(where.folder) / file).string();
}

bool FileBrowser::press(const std::string& path, double time, double double_click_seconds) {
  bool second = !last_press_.empty() && path == last_press_ && time - last_press_time_ <= double_click_seconds;
  last_press_ = second ? "" : path;  // a third press starts again
  last_press_time_ = time;
  return second;
}

std::string FileBrowser::selected_path() const {
  TypedPath where = interpret_typed_path(typed, listing_.folder);
  if (where.file.empty() || where.folder != listing_.folder) return "";
  return (fs::path(where.folder) / where.file).string();
}

// --- Recent files ----------------------------------------------------------------------------

std::vector<std::string> add_recent(std::vector<std::string> recent, const std::string& path, size_t limit) {
  if (path.empty()) return recent;
  std::string absolute = normal_folder(path).string();
  recent.erase(std::remove(recent.begin(), recent.end(), absolute), recent.end());
  recent.insert(recent.begin(), absolute);
  if (recent.size() > limit) recent.resize(limit);
  return recent;
}

bool is_inside_folder(const std::string& path, const std::string& folder) {
  if (path.empty() || folder.empty()) return false;
  std::error_code error;
  fs::path file = fs::weakly_canonical(fs::absolute(path, error), error);
  fs::path dir = fs::weakly_canonical(fs::absolute(folder, error), error);
  if (error) return false;
  if (dir.filename().empty()) dir = dir.parent_path();  // "/a/b/": its last element is ""
  auto [dir_end, file_at] = std::mismatch(dir.begin(), dir.end(), file.begin(), file.end());
  return dir_end == dir.end() && file_at != file.end();
}

bool is_bundled_example(const std::string& path) {
  std::string examples = bundled_data_dir("examples");
  return !examples.empty() && is_inside_folder(path, examples);
}

std::string user_documents_folder() {
  std::error_code error;
  if (const char* home = std::getenv("HOME"); home && fs::path(home).is_absolute()) {
    if (fs::is_directory(fs::path(home) / "Documents", error)) return (fs::path(home) / "Documents").string();
    if (fs::is_directory(home, error)) return home;
  }
  return fs::current_path(error).string();
}

std::vector<std::string> read_recent_files(const std::string& list_file) {
  std::vector<std::string> recent;
  std::ifstream in(list_file);
  if (!in) return recent;
  nlohmann::json list = nlohmann::json::parse(in, nullptr, false);
  if (!list.is_array()) return recent;
  for (const auto& item : list)
    if (item.is_string() && !item.get<std::string>().empty()) recent.push_back(item.get<std::string>());
  return recent;
}

bool write_recent_files(const std::string& list_file, const std::vector<std::string>& recent) {
  std::error_code error;
  fs::path file = list_file;
  if (file.has_parent_path()) fs::create_directories(file.parent_path(), error);
  return bool(write_file_atomically(file.string(), dump_json(nlohmann::json(recent), 2) + "\n"));
}

}  // namespace doodle::editor
