// The toolbar under the menu bar: mode, file and edit buttons, playback, and the status that must
// be seen where the user looks (unsaved, a failed autosave, running and failed exports, Cancel).
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "app/ui/editor_host.hpp"

namespace doodle::editor {

void draw_toolbar(EditorHost& app, const Rect& area) {
  EditorUi& ui = app.ui;
  Document& document = ui.document;
  begin_fixed_window("##toolbar", area);
  auto mode_button = [&](const char* label, EditMode mode, const char* tip) {
    bool active = document.mode() == mode;
    if (active) ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.26f, 0.59f, 0.98f, 1.0f));
    if (ImGui::Button(label)) document.set_mode(mode);
    if (active) ImGui::PopStyleColor();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tip);
    ImGui::SameLine();
  };
  mode_button("Character", EditMode::character, "C: draw the 7 links, then annotations");
  mode_button("Motion", EditMode::motion, "M: draw the motion doodle");
  ImGui::TextDisabled("|");
  ImGui::SameLine();
  auto tooltip = [](const char* text) {
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
  };
  if (ImGui::Button("New")) guarded(app, PendingAction::new_document);
  tooltip("Ctrl+N: start over with the preset character and no motion");
  ImGui::SameLine();
  if (ImGui::Button("Open")) guarded(app, PendingAction::open);
  tooltip("Ctrl+O");
  ImGui::SameLine();
  if (ImGui::Button("Save")) save_or_ask(app);
  tooltip("Ctrl+S (Save as: Ctrl+Shift+S)");
  ImGui::SameLine();
  ImGui::TextDisabled("|");
  ImGui::SameLine();
  // Undo and Redo stay in place when there is nothing to do, their tooltips saying what they would.
  auto history_button = [&](const char* label, bool enabled, void (*action)(EditorUi&), const char* shortcut,
                            const std::string& what) {
    ImGui::BeginDisabled(!enabled);
    if (ImGui::Button(label)) action(ui);
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("%s  %s", shortcut, what.c_str());
    ImGui::SameLine();
  };
  history_button("Undo", document.can_undo(), &undo, "Ctrl+Z", document.undo_label());
  history_button("Redo", document.can_redo(), &redo, "Ctrl+Shift+Z", document.redo_label());
  if (ImGui::Button("Clear motion")) document.apply(edit::ClearMotion{});
  tooltip("Ctrl+Backspace: keep the character, draw the motion again");
  ImGui::SameLine();
  if (ImGui::Button("Redraw character")) document.apply(edit::RedrawCharacter{});
  tooltip("Ctrl+R: forget the character and draw its links again (the motion stays)");
  ImGui::SameLine();
  ImGui::TextDisabled("|");
  ImGui::SameLine();
  if (ImGui::Button(document.playback.playing ? "Pause" : "Play")) document.toggle_play();
  tooltip("Space");
  ImGui::SameLine();
  if (ImGui::Button("Replay")) document.replay();
  tooltip("R: from the start");
  ImGui::SameLine();
  ImGui::Checkbox("Loop", &document.playback.loop);
  tooltip("L");
  ImGui::SameLine();
  ImGui::Checkbox("Gestures", &ui.show_gesture_sheet);
  tooltip("G: the gesture sheet");
  ImGui::SameLine();
  const std::string& vocabulary = document.content().sketch.vocabulary;
  ImGui::TextDisabled("| %s%s", vocabulary.c_str(), document.dirty() ? "  (unsaved)" : "");
  // Unsaved work that cannot be autosaved must be said where the user looks, not only in the log.
  if (std::string problem = ui.autosaver->last_error(); !problem.empty() && document.dirty()) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(0.8f, 0.15f, 0.1f, 1), "| autosave failed");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s\nSave the document (Ctrl+S) to keep your work.", problem.c_str());
  }
  ExportStatus exporting = ui.exports->status();
  if (exporting.running > 0) {  // a render reports its frames; glTF and BVH are quick
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(0.2f, 0.45f, 0.75f, 1), "| exporting%s... %.0f s",
                       exporting.running > 1 ? " (several)" : "", glfwGetTime() - ui.export_started);
    if (exporting.fraction >= 0) {
      ImGui::SameLine();
      ImGui::ProgressBar(float(exporting.fraction), ImVec2(80, 0));
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("Cancel")) ui.exports->cancel_all();
    tooltip("stop the export; an earlier file of that name stays as it was");
  } else if (!ui.export_error.empty()) {  // a failed export is said where the user looks, not only in the log
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(0.8f, 0.15f, 0.1f, 1), "| export failed");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", ui.export_error.c_str());
  }
  ImGui::End();
}

}  // namespace doodle::editor
