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
  fs::path base = !document.path().empty()          ? fs::path(document.path())
                  : !document.copied_from().empty() ? fs::path(user_documents_folder()) / document.copied_from()
                                                    : fs::current_path() / "untitled.json";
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
  ui.fit_pending = true;  // the doodle and the character, start and end, in view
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

namespace {
// The key the document's export settings are remembered under: its absolute path ("" untitled).
std::string export_key(const Document& document) {
  std::error_code error;
  return document.path().empty() ? "" : fs::absolute(document.path(), error).lexically_normal().string();
}
}  // namespace

void request_export(EditorUi& ui, std::optional<ExportFormat> format) {
  std::string key = export_key(ui.document);
  const ExportSettings* remembered =
      key.empty() ? (ui.untitled_export ? &*ui.untitled_export : nullptr) : ui.settings.export_settings_of(key);
  if (remembered) {
    ui.export_settings = *remembered;
    if (format) set_export_format(ui.export_settings, *format);
  } else {
    ui.export_settings =
        default_export_settings(ui.document.path(), format.value_or(ExportFormat::mp4), user_documents_folder());
  }
  ui.request_export_dialog = true;
}

void save_settings(EditorUi& ui) {
  std::string problem;
  if (!ui.settings_file.empty() && !write_editor_settings(ui.settings_file, ui.settings, &problem))
    ui.document.log.error("could not keep the editor's settings: " + problem);
}

void start_export(EditorUi& ui) {
  const ExportSettings& chosen = ui.export_settings;
  const ExportFormatInfo& format = export_format_info(chosen.format);
  std::string out = export_output_path(chosen);
  const char* what = format.kind == ExportKind::video ? "render" : "export";
  ui.document.log.info(std::string("export: ") + what + " to " + out + " at " + std::to_string(chosen.fps) + " fps" +
                       (format.kind == ExportKind::video
                            ? ", " + std::to_string(chosen.width) + " x " + std::to_string(chosen.height)
                            : std::string()));
  if (ui.exports->status().running == 0) ui.export_started = glfwGetTime();
  ui.export_error.clear();
  RenderSettings settings = ui.exports->render_settings;
  settings.fps = chosen.fps;
  settings.width = chosen.width;
  settings.height = chosen.height;
  ui.exports->start(format.kind, to_file(ui.document.content()), ui.document.display_name(), out, settings);
  // Remembered for this document: the next Export starts from these.
  if (std::string key = export_key(ui.document); key.empty()) {
    ui.untitled_export = chosen;
  } else {
    ui.settings.remember_export(key, chosen);
    save_settings(ui);
  }
}

void place_camera(EditorUi& ui) { ui.camera = default_view(ui.canvas.w, ui.canvas.h); }

void fit_to_view(EditorUi& ui) { ui.camera = fit_view(content_bounds(ui.document.scene()), ui.canvas.w, ui.canvas.h); }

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
  // Only while playing: between the strokes of a drawing the canvas stays put under the pen.
  if (!ui.follow_character || ui.document.drawing() || !ui.document.playback.playing) return;
  Pose pose;
  if (!ui.document.current_pose(pose)) return;
  ui.camera = followed_view(ui.camera, pose.hip.x, ui.canvas.w);
}

void note_widget(EditorUi& ui, const std::string& name) {
  ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
  ui.widgets[name] = Rect{min.x, min.y, max.x - min.x, max.y - min.y};
}

void begin_fixed_window(const char* name, const Rect& area) {
  ImGui::SetNextWindowPos(ImVec2(area.x, area.y));
  ImGui::SetNextWindowSize(ImVec2(area.w, area.h));
  ImGui::Begin(name, nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoBringToFrontOnFocus |
                   ImGuiWindowFlags_NoSavedSettings);
}

}  // namespace doodle::editor
