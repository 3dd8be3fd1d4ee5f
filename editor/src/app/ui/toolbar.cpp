// The toolbar under the menu bar: mode, file and edit buttons, playback, and the status that must
// be seen where the user looks (unsaved, a failed autosave, running and failed exports, Cancel).
// Its items flow onto a further row when the window is too narrow for one (EditorHost::toolbar_rows).
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cstdio>

#include "app/ui/editor_host.hpp"

namespace doodle::editor {

namespace {

// Lays the toolbar's items out in rows: each goes beside the last when it fits, else on a new row.
class ToolbarFlow {
 public:
  ToolbarFlow() : right_(ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x) {}
  // Before an item `width` pixels wide.
  void next(float width) {
    if (first_) {
      first_ = false;
      return;
    }
    ImGui::SameLine();
    if (ImGui::GetCursorScreenPos().x + width > right_) {
      ImGui::NewLine();
      ++rows_;
    }
  }
  void button_next(const char* label) { next(ImGui::CalcTextSize(label).x + ImGui::GetStyle().FramePadding.x * 2); }
  void checkbox_next(const char* label) {
    next(ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::CalcTextSize(label).x);
  }
  void text_next(const char* text) { next(ImGui::CalcTextSize(text).x); }
  int rows() const { return rows_; }

 private:
  float right_;
  bool first_ = true;
  int rows_ = 1;
};

}  // namespace

void draw_toolbar(EditorHost& app, const Rect& area) {
  EditorUi& ui = app.ui;
  Document& document = ui.document;
  begin_fixed_window("##toolbar", area);
  ToolbarFlow flow;
  auto tooltip = [](const char* text) {
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
  };
  auto button = [&](const char* label, const char* tip) {
    flow.button_next(label);
    bool pressed = ImGui::Button(label);
    tooltip(tip);
    note_widget(ui, std::string("toolbar.") + label);
    return pressed;
  };
  auto separator = [&] {
    flow.text_next("|");
    ImGui::TextDisabled("|");
  };
  auto mode_button = [&](const char* label, EditMode mode, const char* tip) {
    bool active = document.mode() == mode;
    if (active) ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.26f, 0.59f, 0.98f, 1.0f));
    if (button(label, tip)) document.set_mode(mode);
    if (active) ImGui::PopStyleColor();
  };
  mode_button("Character", EditMode::character, "C: draw the 7 links, then annotations");
  mode_button("Motion", EditMode::motion, "M: draw the motion doodle");
  separator();
  if (button("New", "Ctrl+N: start over with the preset character and no motion"))
    guarded(app, PendingAction::new_document);
  if (button("Open", "Ctrl+O")) guarded(app, PendingAction::open);
  if (button("Save", "Ctrl+S (Save as: Ctrl+Shift+S)")) save_or_ask(app);
  separator();
  // Undo and Redo stay in place when there is nothing to do, their tooltips saying what they would.
  auto history_button = [&](const char* label, bool enabled, void (*action)(EditorUi&), const char* shortcut,
                            const std::string& what) {
    flow.button_next(label);
    ImGui::BeginDisabled(!enabled);
    if (ImGui::Button(label)) action(ui);
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("%s  %s", shortcut, what.c_str());
  };
  history_button("Undo", document.can_undo(), &undo, "Ctrl+Z", document.undo_label());
  history_button("Redo", document.can_redo(), &redo, "Ctrl+Shift+Z", document.redo_label());
  if (button("Clear motion", "Ctrl+Backspace: keep the character, draw the motion again"))
    document.apply(edit::ClearMotion{});
  if (button("Redraw character", "Ctrl+R: forget the character and draw its links again (the motion stays)"))
    document.apply(edit::RedrawCharacter{});
  separator();
  if (button(document.playback.playing ? "Pause" : "Play", "Space")) document.toggle_play();
  if (button("Replay", "R: from the start")) document.replay();
  flow.checkbox_next("Loop");
  ImGui::Checkbox("Loop", &document.playback.loop);
  tooltip("L");
  if (button("Fit", "F: the doodle and the character, start and end, in view (Home: the default view)"))
    fit_to_view(ui);
  flow.checkbox_next("Gestures");
  ImGui::Checkbox("Gestures", &ui.show_gesture_sheet);
  tooltip("G: the gesture sheet");
  char status[96];
  std::snprintf(status, sizeof status, "| %s%s", document.content().sketch.vocabulary.c_str(),
                document.dirty() ? "  (unsaved)" : "");
  flow.text_next(status);
  ImGui::TextDisabled("%s", status);
  note_widget(ui, "toolbar.status");
  // Unsaved work that cannot be autosaved must be said where the user looks, not only in the log.
  if (std::string problem = ui.autosaver->last_error(); !problem.empty() && document.dirty()) {
    flow.text_next("| autosave failed");
    ImGui::TextColored(ImVec4(0.8f, 0.15f, 0.1f, 1), "| autosave failed");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s\nSave the document (Ctrl+S) to keep your work.", problem.c_str());
  }
  ExportStatus exporting = ui.exports->status();
  if (exporting.running > 0) {  // a render reports its frames; glTF and BVH are quick
    std::snprintf(status, sizeof status, "| exporting%s... %.0f s", exporting.running > 1 ? " (several)" : "",
                  glfwGetTime() - ui.export_started);
    flow.text_next(status);
    ImGui::TextColored(ImVec4(0.2f, 0.45f, 0.75f, 1), "%s", status);
    if (exporting.fraction >= 0) {
      flow.next(80);
      ImGui::ProgressBar(float(exporting.fraction), ImVec2(80, 0));
    }
    flow.button_next("Cancel");
    if (ImGui::SmallButton("Cancel")) ui.exports->cancel_all();
    tooltip("stop the export; an earlier file of that name stays as it was");
  } else if (!ui.export_error.empty()) {  // a failed export is said where the user looks, not only in the log
    flow.text_next("| export failed");
    ImGui::TextColored(ImVec4(0.8f, 0.15f, 0.1f, 1), "| export failed");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", ui.export_error.c_str());
  }
  // The layout takes the new height from the next frame on.
  if (flow.rows() != app.toolbar_rows) {
    app.toolbar_rows = flow.rows();
    app.wake_frames = std::max(app.wake_frames, 2);
  }
  ImGui::End();
}

}  // namespace doodle::editor
