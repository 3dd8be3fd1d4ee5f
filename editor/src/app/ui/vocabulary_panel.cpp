// The vocabulary panel: the vocabularies found on the search path (switch between them), the
// current one's plugins and motions, what failed to load and why, what the plugins logged, and reload.
#include <imgui.h>

#include <algorithm>

#include "app/ui/editor_ui.hpp"

namespace doodle::editor {

void draw_vocabulary_panel(EditorUi& ui) {
  Document& document = ui.document;
  const SceneState& scene = document.scene();
  const std::string& current = document.content().sketch.vocabulary;
  ImGui::TextUnformatted("Vocabulary:");
  for (const auto& name : document.library().available()) {
    ImGui::SameLine();
    if (ImGui::RadioButton(name.c_str(), name == current) && name != current) {
      // A sketched character that the new vocabulary cannot read: say so first, offer its preset.
      std::string warning = document.vocabulary_switch_warning(name);
      if (warning.empty()) {
        document.apply(edit::SetVocabulary{name, ""});
      } else {
        ui.switch_vocabulary = name;
        ui.switch_warning = warning;
        ui.request_vocabulary_switch = true;
      }
    }
    note_widget(ui, "vocabulary." + name);
  }
  if (ImGui::Button("Reload vocabularies and plugins")) {
    ui.autosaver->save_now(document);  // a rebuilt plugin is new code: the work is on disk first
    document.reload_vocabularies();
  }
  if (!scene.vocabulary) {
    ImGui::TextColored(ImVec4(0.8f, 0.15f, 0.1f, 1), "%s", scene.vocabulary_error.c_str());
    return;
  }
  const Vocabulary& vocabulary = *scene.vocabulary;
  ImGui::TextWrapped("%s (%s character, preset '%s')\n%s", vocabulary.name.c_str(), to_string(vocabulary.kind),
                     vocabulary.character_preset.c_str(), vocabulary.path.c_str());

  section_heading("plugins");
  for (const auto& plugin : vocabulary.plugin_names) {
    auto it = std::find_if(vocabulary.plugin_paths.begin(), vocabulary.plugin_paths.end(),
                           [&](const std::string& path) { return path.find(plugin) != std::string::npos; });
    if (it != vocabulary.plugin_paths.end()) ImGui::BulletText("%s: %s", plugin.c_str(), it->c_str());
    else ImGui::TextColored(ImVec4(0.8f, 0.15f, 0.1f, 1), "  %s: not loaded", plugin.c_str());
  }
  section_heading("load errors");
  if (vocabulary.errors.empty()) ImGui::TextDisabled("none");
  for (const auto& error : vocabulary.errors)
    ImGui::TextColored(ImVec4(0.8f, 0.15f, 0.1f, 1), "%s", error.text().c_str());

  section_heading("plugin messages");
  if (vocabulary.plugin_messages.empty()) ImGui::TextDisabled("none");
  for (const auto& message : vocabulary.plugin_messages) {
    if (message.severity == PluginMessage::Severity::info) ImGui::TextWrapped("%s", message.line().c_str());
    else ImGui::TextColored(ImVec4(0.75f, 0.45f, 0.0f, 1), "%s", message.line().c_str());
  }

  section_heading("motions");
  ImGui::Text("%zu motions registered", vocabulary.motions.size());
  if (ImGui::BeginTable("motions", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_ScrollY,
                        ImVec2(0, 220))) {
    ImGui::TableSetupColumn("motion");
    ImGui::TableSetupColumn("plugin");
    ImGui::TableSetupColumn("expression");
    ImGui::TableHeadersRow();
    for (const auto& motion : vocabulary.motions) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::Text("%s%s", motion->name.c_str(), motion->has_backward ? " (+back)" : "");
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(motion->plugin.c_str());
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(motion->expression.c_str());
    }
    ImGui::EndTable();
  }
  if (ImGui::Button("Open the gesture sheet")) ui.show_gesture_sheet = true;
  section_heading("search path");
  for (const auto& path : vocabulary_search_path()) ImGui::BulletText("%s", path.c_str());
  for (const auto& path : plugin_search_path()) ImGui::BulletText("plugins: %s", path.c_str());
}

}  // namespace doodle::editor
