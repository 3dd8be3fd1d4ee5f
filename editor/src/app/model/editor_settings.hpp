// The editor's own settings, kept between sessions in the user's config folder
// ($XDG_CONFIG_HOME/doodle/editor.json, default ~/.config/doodle/editor.json): whether the
// first-run guide was shown, and the Export dialog's settings of each document.
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/model/export_settings.hpp"

namespace doodle::editor {

struct EditorSettings {
  bool guide_seen = false;  // the first-run guide was shown and closed
  // The Export dialog's settings by document (its absolute path), the last exported first.
  std::vector<std::pair<std::string, ExportSettings>> exports;
  static constexpr size_t kMaxDocuments = 50;

  const ExportSettings* export_settings_of(const std::string& document_path) const;
  void remember_export(const std::string& document_path, const ExportSettings& settings);
};

std::string default_editor_settings_file();  // "" without HOME or XDG_CONFIG_HOME

// The settings in `file`; the defaults when it is missing. A file that is not the editor's
// settings (not JSON, too large) is renamed to <file>.bad, kept, and said in `problem`; entries
// that are not valid are left out. Never fails.
EditorSettings read_editor_settings(const std::string& file, std::string* problem = nullptr);
// Written atomically (the project's one writer), its folder made when missing.
bool write_editor_settings(const std::string& file, const EditorSettings& settings, std::string* problem = nullptr);

}  // namespace doodle::editor
