// The editor's settings file: the first-run guide, the Export dialog's settings per document.
#include "app/model/editor_settings.hpp"
#include <doodle/json_text.hpp>

#include <doodle/files.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace doodle::editor {

namespace fs = std::filesystem;

namespace {
constexpr std::uintmax_t kMaxSettingsBytes = 1 << 20;  // a few kilobytes in use; more is not ours
}

const ExportSettings* EditorSettings::export_settings_of(const std::string& document_path) const {
  for (const auto& [path, settings] : exports)
    if (path == document_path) return &settings;
  return nullptr;
}

void EditorSettings::remember_export(const std::string& document_path, const ExportSettings& settings) {
  exports.erase(std::remove_if(exports.begin(), exports.end(), [&](const auto& e) { return e.first == document_path; }),
                exports.end());
  exports.insert(exports.begin(), {document_path, settings});
  if (exports.size() > kMaxDocuments) exports.resize(kMaxDocuments);
}

std::string default_editor_settings_file() {
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && fs::path(xdg).is_absolute())
    return (fs::path(xdg) / "doodle/editor.json").string();
  if (const char* home = std::getenv("HOME"); home && fs::path(home).is_absolute())
    return (fs::path(home) / ".config/doodle/editor.json").string();
  return "";
}

EditorSettings read_editor_settings(const std::string& file, std::string* problem) {
  EditorSettings settings;
  std::error_code error;
  if (file.empty() || !fs::exists(file, error)) return settings;
  auto set_aside = [&](const std::string& why) {
    std::string bad = file + ".bad";
    fs::rename(file, bad, error);
    if (problem) *problem = file + ": " + why + "; it is kept as " + bad + " and the defaults are used";
    return settings;
  };
  auto size = fs::file_size(file, error);
  if (error || size > kMaxSettingsBytes) return set_aside("not the editor's settings (over 1 MB)");
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json root = nlohmann::json::parse(text.str(), nullptr, false);
  if (root.is_discarded() || !root.is_object()) return set_aside("not a JSON object");
  if (auto it = root.find("guide_seen"); it != root.end() && it->is_boolean()) settings.guide_seen = it->get<bool>();
  if (auto it = root.find("exports"); it != root.end() && it->is_array()) {
    for (const auto& entry : *it) {
      if (!entry.is_object() || !entry.contains("document") || !entry["document"].is_string()) continue;
      std::string document = entry["document"].get<std::string>();
      auto exported = export_settings_from_json(entry.value("export", nlohmann::json()));
      if (!fs::path(document).is_absolute() || !exported || settings.export_settings_of(document)) continue;
      settings.exports.emplace_back(document, *exported);
      if (settings.exports.size() == EditorSettings::kMaxDocuments) break;
    }
  }
  return settings;
}

bool write_editor_settings(const std::string& file, const EditorSettings& settings, std::string* problem) {
  if (file.empty()) {
    if (problem) *problem = "no HOME or XDG_CONFIG_HOME to keep the editor's settings in";
    return false;
  }
  nlohmann::json root = {{"guide_seen", settings.guide_seen}, {"exports", nlohmann::json::array()}};
  for (const auto& [document, exported] : settings.exports)
    root["exports"].push_back({{"document", document}, {"export", export_settings_to_json(exported)}});
  std::error_code error;
  if (fs::path(file).has_parent_path()) fs::create_directories(fs::path(file).parent_path(), error);
  auto written = write_file_atomically(file, dump_json(root, 2) + "\n");
  if (!written && problem) *problem = written.error().text();
  return bool(written);
}

}  // namespace doodle::editor
