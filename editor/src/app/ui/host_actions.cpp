// What the menu bar, the toolbar, the shortcuts and the prompts do alike: files (asking first
// when unsaved changes would go), recent files, exports, undo and redo, the canvas camera.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <algorithm>
#include <filesystem>

#include "app/ui/editor_host.hpp"

namespace doodle::editor {

namespace fs = std::filesystem;

void request_quit(EditorHost& app) {
  if (app.ui.document.dirty()) {
    app.ui.pending = PendingAction::quit;
    app.ui.request_confirm = true;
  } else {
    app.ui.quit = true;
  }
}

std::string suggested_path(const Document& document, const std::string& extension) {
  fs::path base = document.path().empty() ? fs::current_path() / "untitled.json" : fs::path(document.path());
  base.replace_extension(extension);
  return base.string();
}

void remember_recent(EditorUi& ui, const std::string& path) {
  ui.recent_files = add_recent(ui.recent_files, path);
  if (!ui.recent_list_file.empty()) write_recent_files(ui.recent_list_file, ui.recent_files);
}

bool open_file(EditorUi& ui, const std::string& path) {
  if (!ui.document.open(path)) return false;
  remember_recent(ui, path);
  return true;
}

bool save_file_as(EditorUi& ui, const std::string& path) {
  if (!ui.document.save_as(path)) return false;
  remember_recent(ui, path);
  return true;
}

void start_open_dialog(EditorUi& ui) {
  const std::string& current = ui.document.path();
  ui.browser.start(current.empty() ? "" : (fs::path(current).parent_path() / "").string(), false);
  ui.document.clear_error();
  ui.request_open_dialog = true;
}

void start_save_dialog(EditorUi& ui) {
  ui.browser.start(suggested_path(ui.document, ".json"), true);
  ui.confirm_replace.clear();
  ui.document.clear_error();
  ui.request_save_dialog = true;
}

// Runs what was waiting for unsaved changes to be dealt with.
void continue_pending(EditorHost& app) {
  EditorUi& ui = app.ui;
  PendingAction action = ui.pending;
  ui.pending = PendingAction::none;
  switch (action) {
    case PendingAction::new_document: ui.document.new_document(); break;
    case PendingAction::open: start_open_dialog(ui); break;
    case PendingAction::open_path: open_file(ui, ui.pending_path); break;
    case PendingAction::quit: ui.quit = true; break;
    case PendingAction::none: break;
  }
}

// Asks first when there are unsaved changes.
void guarded(EditorHost& app, PendingAction action) {
  app.ui.pending = action;
  if (app.ui.document.dirty())
    app.ui.request_confirm = true;
  else
    continue_pending(app);
}

void save_or_ask(EditorHost& app) {
  if (app.ui.document.path().empty() || !app.ui.document.save())
    start_save_dialog(app.ui);
  else
    remember_recent(app.ui, app.ui.document.path());
}

void request_export(EditorUi& ui, ExportKind kind, const std::string& extension) {
  ui.export_kind = kind;
  ui.export_path = suggested_path(ui.document, extension);
  ui.request_export_dialog = true;
}

void start_export(EditorUi& ui) {
  const char* what = ui.export_kind == ExportKind::video ? "render" : "export";
  ui.document.log.info(std::string("export: ") + what + " to " + ui.export_path);
  if (ui.exports->status().running == 0) ui.export_started = glfwGetTime();
  ui.export_error.clear();
  ui.exports->start(ui.export_kind, to_file(ui.document.content()), ui.document.display_name(), ui.export_path);
}

void place_camera(EditorUi& ui) {
  // The character near the left edge, the ground a little above the bottom, 3.4 m of height in view.
  double ppm = std::max(40.0, ui.canvas.h / 3.4);
  ui.camera.pixels_per_metre = ppm;
  ui.camera.center = {ui.canvas.w * 0.5 / ppm - 0.9, ui.canvas.h * 0.5 / ppm - 0.35};
}

// Zooms about the middle of the canvas (the wheel zooms about the pointer).
void zoom_canvas(EditorUi& ui, double factor) {
  ui.camera.pixels_per_metre = std::clamp(ui.camera.pixels_per_metre * factor, 20.0, 3000.0);
}

void undo(EditorUi& ui) {
  if (ui.document.drawing()) return;
  if (!ui.document.undo()) ui.document.log.info("nothing to undo");
}

void redo(EditorUi& ui) {
  if (ui.document.drawing()) return;
  if (!ui.document.redo()) ui.document.log.info("nothing to redo");
}

void follow(EditorUi& ui) {
  if (!ui.follow_character || ui.document.drawing() || !ui.document.animating()) return;
  Pose pose;
  if (!ui.document.current_pose(pose)) return;
  double half = ui.canvas.w * 0.5 / ui.camera.pixels_per_metre;
  double offset = pose.hip.x - ui.camera.center.x;
  if (offset > half * 0.6) ui.camera.center.x = pose.hip.x - half * 0.6;
  if (offset < -half * 0.6) ui.camera.center.x = pose.hip.x + half * 0.6;
}

void begin_fixed_window(const char* name, const Rect& area) {
  ImGui::SetNextWindowPos(ImVec2(area.x, area.y));
  ImGui::SetNextWindowSize(ImVec2(area.w, area.h));
  ImGui::Begin(name, nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoBringToFrontOnFocus |
                   ImGuiWindowFlags_NoSavedSettings);
}

}  // namespace doodle::editor
