// The main menu bar: File, Edit, Play and View; each item calls the action its shortcut calls.
#include <cstdlib>
#include <imgui.h>

#include "app/ui/editor_host.hpp"

namespace doodle::editor {

void draw_menu_bar(EditorHost& app) {
  EditorUi& ui = app.ui;
  Document& document = ui.document;
  app.open_menu.clear();
  if (!ImGui::BeginMainMenuBar()) return;
  // A menu of the bar: Escape closes it (ImGui's keyboard navigation, which would, is off).
  auto begin_menu = [&app](const char* name) {
    if (!ImGui::BeginMenu(name)) {
      note_widget(app.ui, std::string("menu.") + name);  // where its title is, while it is closed
      return false;
    }
    app.open_menu = name;
    if (app.popup_escape) ImGui::CloseCurrentPopup();
    return true;
  };
  if (begin_menu("File")) {
    if (ImGui::MenuItem("New", "Ctrl+N")) guarded(app, PendingAction::new_document);
    if (ImGui::MenuItem("Open...", "Ctrl+O")) guarded(app, PendingAction::open);
    if (ImGui::BeginMenu("Open Recent", !ui.recent_files.empty())) {
      std::string chosen;  // opened after the loop: opening reorders the list
      for (const std::string& recent : ui.recent_files)
        if (ImGui::MenuItem(recent.c_str())) chosen = recent;
      if (!chosen.empty()) {
        ui.pending_path = chosen;
        guarded(app, PendingAction::open_path);
      }
      ImGui::Separator();
      if (ImGui::MenuItem("Clear the list")) {
        ui.recent_files.clear();
        if (!ui.recent_list_file.empty()) write_recent_files(ui.recent_list_file, ui.recent_files);
      }
      ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Save", "Ctrl+S")) save_or_ask(app);
    if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S")) start_save_dialog(ui);
    if (ImGui::BeginMenu("Export")) {
      // The first four rows as they always were (the window tests find them there).
      for (ExportFormat format : {ExportFormat::mp4, ExportFormat::gif, ExportFormat::glb, ExportFormat::bvh,
                                  ExportFormat::gltf, ExportFormat::png_frames}) {
        std::string label = std::string(export_format_info(format).label) + "...";
        if (ImGui::MenuItem(label.c_str())) request_export(ui, format);
      }
      ImGui::Separator();
      if (ImGui::MenuItem("Export again...", "Ctrl+E")) request_export(ui, std::nullopt);
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) request_quit(app);
    ImGui::EndMenu();
  }
  if (begin_menu("Edit")) {
    std::string undo_text = "Undo " + document.undo_label(), redo_text = "Redo " + document.redo_label();
    if (ImGui::MenuItem(undo_text.c_str(), "Ctrl+Z", false, document.can_undo())) undo(ui);
    if (ImGui::MenuItem(redo_text.c_str(), "Ctrl+Shift+Z", false, document.can_redo())) redo(ui);
    ImGui::Separator();
    if (ImGui::MenuItem("Clear motion", "Ctrl+Backspace")) document.apply(edit::ClearMotion{});
    if (ImGui::MenuItem("Redraw character", "Ctrl+R")) document.apply(edit::RedrawCharacter{});
    if (ImGui::MenuItem("Use the preset character")) document.apply(edit::UsePresetCharacter{""});
    if (ImGui::MenuItem("Reset thresholds")) document.apply(edit::ResetThresholds{});
    ImGui::EndMenu();
  }
  if (begin_menu("Play")) {
    if (ImGui::MenuItem(document.playback.playing ? "Pause" : "Play", "Space")) document.toggle_play();
    if (ImGui::MenuItem("Replay from the start", "R")) document.replay();
    ImGui::MenuItem("Loop", "L", &document.playback.loop);
    ImGui::Separator();
    if (ImGui::MenuItem("Slower", "[", false, document.playback.speed > Playback::kSpeeds[0] + 1e-6))
      document.playback.slower();
    if (ImGui::MenuItem("Faster", "]", false,
                        document.playback.speed < Playback::kSpeeds[Playback::kSpeedSteps - 1] - 1e-6))
      document.playback.faster();
    if (ImGui::MenuItem("Normal speed", "\\", false, document.playback.speed != 1.0)) document.playback.speed = 1.0;
    ImGui::TextDisabled("speed %.2fx", document.playback.speed);
    ImGui::EndMenu();
  }
  if (begin_menu("View")) {
    if (ImGui::MenuItem("Character mode", "C", document.mode() == EditMode::character))
      document.set_mode(EditMode::character);
    if (ImGui::MenuItem("Motion mode", "M", document.mode() == EditMode::motion)) document.set_mode(EditMode::motion);
    ImGui::Separator();
    ImGui::MenuItem("Gesture sheet", "G", &ui.show_gesture_sheet);
    ImGui::MenuItem("Token letters", nullptr, &ui.show_token_letters);
    ImGui::MenuItem("Gesture names", nullptr, &ui.show_gesture_names);
    ImGui::MenuItem("Skeleton", nullptr, &ui.show_skeleton);
    ImGui::MenuItem("Onion skin", "O", &ui.show_onion_skin);
    ImGui::MenuItem("Follow the character while playing", nullptr, &ui.follow_character);
    if (ImGui::MenuItem("Fit the doodle and character", "F")) fit_to_view(ui);
    if (ImGui::MenuItem("Zoom in", "+")) zoom_canvas(ui, 1.25);
    if (ImGui::MenuItem("Zoom out", "-")) zoom_canvas(ui, 1 / 1.25);
    if (ImGui::MenuItem("Reset view", "Home")) place_camera(ui);
    // A developer's aid, not a user's: only with DOODLE_IMGUI_DEMO set.
    if (std::getenv("DOODLE_IMGUI_DEMO")) ImGui::MenuItem("ImGui demo", nullptr, &ui.show_demo);
    ImGui::EndMenu();
  }
  if (begin_menu("Help")) {
    if (ImGui::MenuItem("Getting started", "F1")) {
      ui.show_guide = true;
      ui.guide_page = 0;
    }
    ImGui::MenuItem("Gesture sheet", "G", &ui.show_gesture_sheet);
    ImGui::MenuItem("Keyboard shortcuts", nullptr, &ui.show_shortcuts);
    ImGui::MenuItem("Documentation", nullptr, &ui.show_documentation);
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

}  // namespace doodle::editor
