// The editor's window and main loop: GLFW + OpenGL 3.3 + Dear ImGui 1.86. Lays out the canvas
// and the panels, routes shortcuts to commands, asks before unsaved work is lost, autosaves,
// offers to recover a crashed session, and sleeps in glfwWaitEventsTimeout when nothing moves.
//
// [SECTION] Window callbacks (pointer events are queued with their own time stamps; ImGui's input
//           is queued too and fed one transition per button and key per frame: UiInputQueue)
// [SECTION] Prompts: unsaved changes, open, save as, export, recovery
// [SECTION] Menu bar, toolbar, shortcuts
// [SECTION] Main loop
#define GLFW_INCLUDE_NONE
#include <GL/gl.h>
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <time.h>

#include "app/model/export_job.hpp"
#include "app/model/ui_input_queue.hpp"
#include "app/ui/editor_app.hpp"
#include "app/ui/ui_layer_cache.hpp"

#include <doodle/files.hpp>
#include "app/ui/editor_ui.hpp"

namespace doodle::editor {

namespace fs = std::filesystem;

namespace {

// Writes the stats file on a thread of its own: write_file_atomically fsyncs the file and its
// folder, which took 15 ms on a quiet disk and up to 700 ms beside a build, once a second in the
// middle of drawing. The newest text wins; what was posted last is on disk once this is gone.
class StatsWriter {
 public:
  explicit StatsWriter(std::string path) : path_(std::move(path)), thread_([this] { run(); }) {}
  ~StatsWriter() {
    {
      std::lock_guard lock(mutex_);
      done_ = true;
    }
    wake_.notify_one();
    thread_.join();
  }
  void post(std::string text) {
    {
      std::lock_guard lock(mutex_);
      pending_ = std::move(text);
      has_pending_ = true;
    }
    wake_.notify_one();
  }

 private:
  void run() {
    std::unique_lock lock(mutex_);
    while (true) {
      wake_.wait(lock, [this] { return has_pending_ || done_; });
      if (!has_pending_) return;
      std::string text = std::move(pending_);
      has_pending_ = false;
      lock.unlock();
      write_file_atomically(path_, text);  // figures only: a failure is not the user's
      lock.lock();
    }
  }
  std::string path_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::string pending_;
  bool has_pending_ = false, done_ = false;
  std::thread thread_;  // last: starts once the rest is ready
};

struct App {
  EditorUi ui;
  GLFWwindow* window = nullptr;
  int wake_frames = 30;  // the first frames: until the window is surely mapped and exposed
  std::string stats_path;
  std::unique_ptr<StatsWriter> stats_writer;  // when stats_path is set
  double last_stats_write = 0;
  int last_right_tab_mode = -1;
  bool camera_placed = false;
  // Enter / Escape pressed while a prompt is open: its default button / Cancel. From the frame's
  // key presses (imgui_state.presses), so that a text field has had the characters typed before.
  bool popup_enter = false, popup_escape = false;
  // Where the last cursor event put the pointer: button and wheel events happen there (asking
  // glfwGetCursorPos would give where the pointer is by the time the event is processed).
  double cursor_x = 0, cursor_y = 0;
  // ImGui's pointer and keys: queued by our callbacks (ImGui's backend installs none), fed to
  // ImGuiIO one frame at a time so that a tap within one frame is not lost. The shortcuts read
  // the same frame's presses, so they happen in the order ImGui sees the keys.
  UiInputQueue imgui_input;
  UiInputState imgui_state;
  double imgui_clock = 0;  // ImGui's time: the stamps of the events fed while some wait (feed_imgui_input)
  // What the window shows, for the stats file: the right column's tab, the open menu and the open
  // prompt (its title, "Replace" for the question before a file is replaced; "" if none).
  std::string visible_tab, open_menu, open_prompt;
  uint64_t still_redraws = 0, still_frames = 0;  // UiLayerCache: frames that drew the still windows anew, of all
  std::string last_export;  // the last export's outcome as the log has it, for the stats file
};

App& app_of(GLFWwindow* window) { return *static_cast<App*>(glfwGetWindowUserPointer(window)); }

// ---------------------------------------------------------------------------------------------
// [SECTION] Window callbacks
// ---------------------------------------------------------------------------------------------

void on_cursor(GLFWwindow* window, double x, double y) {
  App& app = app_of(window);
  app.cursor_x = x, app.cursor_y = y;
  app.ui.events.push_back({PointerEvent::move, 0, x, y, 0, glfwGetTime()});
  app.imgui_input.push(UiInput::cursor_at(x, y), glfwGetTime());
  app.wake_frames = 3;
}

void on_button(GLFWwindow* window, int button, int action, int) {
  App& app = app_of(window);
  app.ui.events.push_back({action == GLFW_PRESS ? PointerEvent::press : PointerEvent::release, button, app.cursor_x,
                           app.cursor_y, 0, glfwGetTime()});
  app.imgui_input.push(UiInput::button_event(button, action == GLFW_PRESS), glfwGetTime());
  app.wake_frames = 3;
}

void on_scroll(GLFWwindow* window, double dx, double dy) {
  App& app = app_of(window);
  app.ui.events.push_back({PointerEvent::scroll, 0, app.cursor_x, app.cursor_y, dy, glfwGetTime()});
  app.imgui_input.push(UiInput::scroll_by(dx, dy), glfwGetTime());
  app.wake_frames = 3;
}

void on_key(GLFWwindow* window, int key, int, int action, int mods) {
  App& app = app_of(window);
  // A repeat is a press for the shortcuts only: ImGui repeats held keys itself.
  if (action == GLFW_REPEAT) app.imgui_input.push(UiInput::key_repeat(key, mods), glfwGetTime());
  else app.imgui_input.push(UiInput::key_event(key, action == GLFW_PRESS, mods), glfwGetTime());
  app.wake_frames = 3;
}

void on_char(GLFWwindow* window, unsigned character) {
  App& app = app_of(window);
  app.imgui_input.push(UiInput::text_input(character), glfwGetTime());
  app.wake_frames = 3;
}
void on_refresh(GLFWwindow* window) { app_of(window).wake_frames = 3; }
void on_size(GLFWwindow* window, int, int) { app_of(window).wake_frames = 3; }
void on_focus(GLFWwindow* window, int focused) {
  if (ImGui::GetCurrentContext()) ImGui::GetIO().AddFocusEvent(focused != 0);
  app_of(window).wake_frames = 3;
}

// One frame's share of the queued input into ImGuiIO, after ImGui_ImplGlfw_NewFrame (which sets the
// display size and the time, and would read the mouse as it is now, not as it was at the events).
void feed_imgui_input(App& app, ImGuiIO& io) {
  UiInputState& state = app.imgui_state;
  std::vector<UiInput> frame = app.imgui_input.take_frame();
  state.apply(frame);
  // ImGui times double clicks (and key repeat) by its own clock: it reads when the frame's events
  // arrived, so that frames spent catching up on a slow machine do not count (ui_clock).
  double clock = ui_clock(app.imgui_clock, frame, state, glfwGetTime());
  if (app.imgui_clock > 0) io.DeltaTime = float(clock - app.imgui_clock);
  app.imgui_clock = clock;
  io.MousePos = state.has_cursor ? ImVec2(float(state.x), float(state.y)) : ImVec2(-FLT_MAX, -FLT_MAX);
  for (int i = 0; i < UiInputState::kButtons && i < IM_ARRAYSIZE(io.MouseDown); ++i)
    io.MouseDown[i] = state.buttons[size_t(i)];
  io.MouseWheel += float(state.wheel_y);
  io.MouseWheelH += float(state.wheel_x);
  for (int k = 0; k < UiInputState::kKeys && k < IM_ARRAYSIZE(io.KeysDown); ++k)
    io.KeysDown[k] = state.keys[size_t(k)];
  auto down = [&](int a, int b) { return state.keys[size_t(a)] || state.keys[size_t(b)]; };
  io.KeyCtrl = down(GLFW_KEY_LEFT_CONTROL, GLFW_KEY_RIGHT_CONTROL);
  io.KeyShift = down(GLFW_KEY_LEFT_SHIFT, GLFW_KEY_RIGHT_SHIFT);
  io.KeyAlt = down(GLFW_KEY_LEFT_ALT, GLFW_KEY_RIGHT_ALT);
  io.KeySuper = down(GLFW_KEY_LEFT_SUPER, GLFW_KEY_RIGHT_SUPER);
  for (unsigned character : state.text) io.AddInputCharacter(character);
}

void request_quit(App& app) {
  if (app.ui.document.dirty()) {
    app.ui.pending = PendingAction::quit;
    app.ui.request_confirm = true;
  } else {
    app.ui.quit = true;
  }
}

void on_close(GLFWwindow* window) {
  App& app = app_of(window);
  glfwSetWindowShouldClose(window, GLFW_FALSE);
  request_quit(app);
  app.wake_frames = 3;
}

// ---------------------------------------------------------------------------------------------
// [SECTION] Prompts
// ---------------------------------------------------------------------------------------------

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
void continue_pending(App& app) {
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
void guarded(App& app, PendingAction action) {
  app.ui.pending = action;
  if (app.ui.document.dirty()) app.ui.request_confirm = true;
  else continue_pending(app);
}

void save_or_ask(App& app) {
  if (app.ui.document.path().empty() || !app.ui.document.save()) start_save_dialog(app.ui);
  else remember_recent(app.ui, app.ui.document.path());
}

void start_export(EditorUi& ui) {
  const char* what = ui.export_kind == ExportKind::video ? "render" : "export";
  ui.document.log.info(std::string("export: ") + what + " to " + ui.export_path);
  if (ui.exports->status().running == 0) ui.export_started = glfwGetTime();
  ui.export_error.clear();
  ui.exports->start(ui.export_kind, to_file(ui.document.content()), ui.document.display_name(), ui.export_path);
}

void draw_prompts(App& app) {
  EditorUi& ui = app.ui;
  app.open_prompt.clear();
  Document& document = ui.document;
  ImVec2 centre(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.5f);
  auto open_popup = [&](bool& request, const char* name) {
    if (request) {
      ImGui::OpenPopup(name);
      request = false;
    }
    ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  };

  open_popup(ui.request_recovery, "Recover unsaved work?");
  if (ImGui::BeginPopupModal("Recover unsaved work?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    app.open_prompt = "Recover unsaved work?";
    if (ui.recovery) {
      ImGui::Text("doodle did not exit cleanly last time.");
      ImGui::Text("Work autosaved %.0f s ago%s%s can be restored.", ui.recovery->age_seconds,
                  ui.recovery->original_path.empty() ? "" : " from ", ui.recovery->original_path.c_str());
      ImGui::Text("%zu motion strokes, %zu character strokes.", ui.recovery->content.sketch.motion.size(),
                  ui.recovery->content.sketch.character.strokes.size());
    }
    if (ImGui::Button("Restore", ImVec2(120, 0)) || app.popup_enter) {
      // The work now lives in this editor, whose own autosave takes it over at the next frame.
      if (ui.recovery) {
        document.restore(ui.recovery->content, ui.recovery->original_path);
        discard_recovery(*ui.recovery);
      }
      ui.recovery.reset();
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard", ImVec2(120, 0))) {
      if (ui.recovery) discard_recovery(*ui.recovery);
      document.log.info("discarded the autosaved session");
      ui.recovery.reset();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }

  // A vocabulary from the user's folders names a plugin that did not come with doodle: a plugin
  // is a program, so nothing runs until the user says so (and the answer is remembered).
  std::vector<PluginRequest> waiting;
  if (const auto& vocabulary = document.scene().vocabulary)
    for (const auto& request : vocabulary->unapproved_plugins)
      if (std::find(ui.plugins_asked.begin(), ui.plugins_asked.end(), request.path) == ui.plugins_asked.end())
        waiting.push_back(request);
  if (!waiting.empty() && !ImGui::IsPopupOpen("Load a plugin?")) ImGui::OpenPopup("Load a plugin?");
  ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (ImGui::BeginPopupModal("Load a plugin?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    app.open_prompt = "Load a plugin?";
    ImGui::Text("The vocabulary '%s' wants to load plugins that did not come with doodle:",
                document.scene().vocabulary ? document.scene().vocabulary->name.c_str() : "");
    for (const auto& request : waiting) ImGui::BulletText("%s  (%s)", request.plugin.c_str(), request.path.c_str());
    ImGui::TextWrapped("A plugin is a program that runs with your rights. Load it only if you trust where it came from.");
    auto answered = [&] {
      for (const auto& request : waiting) ui.plugins_asked.push_back(request.path);
      ImGui::CloseCurrentPopup();
    };
    if (ImGui::Button("Trust and load", ImVec2(150, 0))) {
      for (const auto& request : waiting)
        if (auto approved = approve_plugin(request.path); !approved)
          document.log.error("plugin approval: " + approved.error().text());
        else
          document.log.info("approved plugin " + request.plugin + " (" + request.path + ")");
      answered();
      // The plugin's trial run refuses one that crashes at once; one that crashes later still
      // costs no drawing: the work is on disk before its code runs here.
      ui.autosaver->save_now(document);
      document.reload_vocabularies();
    }
    ImGui::SameLine();
    if (ImGui::Button("Don't load", ImVec2(150, 0)) || app.popup_escape) {
      for (const auto& request : waiting) document.log.info("plugin " + request.plugin + " not loaded");
      answered();
    }
    ImGui::EndPopup();
  }

  open_popup(ui.request_confirm, "Unsaved changes");
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    app.open_prompt = "Unsaved changes";
    ImGui::Text("Save the changes to %s first?", document.display_name().c_str());
    if (ImGui::Button("Save", ImVec2(110, 0)) || app.popup_enter) {
      ImGui::CloseCurrentPopup();
      if (!document.path().empty() && document.save()) {
        remember_recent(ui, document.path());
        continue_pending(app);
      } else {
        start_save_dialog(ui);  // continues the pending action once saved
      }
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard", ImVec2(110, 0))) {
      ImGui::CloseCurrentPopup();
      continue_pending(app);
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(110, 0)) || app.popup_escape) {
      ui.pending = PendingAction::none;
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }

  open_popup(ui.request_open_dialog, "Open sketch");
  if (ImGui::BeginPopupModal("Open sketch", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    app.open_prompt = "Open sketch";
    FileDialogChoice choice = draw_file_dialog(ui, false, app.popup_enter, app.popup_escape);
    if (choice.cancelled || (!choice.path.empty() && open_file(ui, choice.path))) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }

  open_popup(ui.request_save_dialog, "Save sketch as");
  // Kept in the middle as its size changes (the replace question is smaller than the browser).
  ImGui::SetNextWindowPos(centre, ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  if (ImGui::BeginPopupModal("Save sketch as", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    app.open_prompt = "Save sketch as";
    auto save_and_continue = [&](const std::string& path) {
      if (!save_file_as(ui, path)) return;
      ImGui::CloseCurrentPopup();
      if (ui.pending != PendingAction::none) continue_pending(app);
    };
    if (!ui.confirm_replace.empty()) {
      app.open_prompt = "Replace";
      ImGui::Text("%s already exists.", fs::path(ui.confirm_replace).filename().string().c_str());
      ImGui::TextDisabled("%s", fs::path(ui.confirm_replace).parent_path().string().c_str());
      ImGui::Text("Replace it with this sketch?");
      if (ImGui::Button("Replace", ImVec2(110, 0)) || app.popup_enter) {
        std::string path = ui.confirm_replace;
        ui.confirm_replace.clear();
        save_and_continue(path);
      }
      ImGui::SameLine();
      if (ImGui::Button("Back", ImVec2(110, 0)) || app.popup_escape) ui.confirm_replace.clear();
    } else {
      FileDialogChoice choice = draw_file_dialog(ui, true, app.popup_enter, app.popup_escape);
      std::error_code error;
      if (choice.cancelled) {
        ui.pending = PendingAction::none;
        ImGui::CloseCurrentPopup();
      } else if (!choice.path.empty()) {
        bool other_file = fs::absolute(choice.path, error) != fs::absolute(document.path(), error);
        if (fs::exists(choice.path, error) && (document.path().empty() || other_file)) ui.confirm_replace = choice.path;
        else save_and_continue(choice.path);
      }
    }
    ImGui::EndPopup();
  }

  open_popup(ui.request_export_dialog, "Export");
  if (ImGui::BeginPopupModal("Export", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    app.open_prompt = "Export";
    ImGui::Text("%s the animation (replay timing) to", ui.export_kind == ExportKind::video ? "Render" : "Export");
    ImGui::SetNextItemWidth(560);
    bool enter = ImGui::InputText("##out", &ui.export_path, ImGuiInputTextFlags_EnterReturnsTrue);
    if (ImGui::Button("Export", ImVec2(110, 0)) || enter || app.popup_enter) {
      start_export(ui);
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(110, 0)) || app.popup_escape) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

// ---------------------------------------------------------------------------------------------
// [SECTION] Menu bar, toolbar, shortcuts
// ---------------------------------------------------------------------------------------------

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

void request_export(EditorUi& ui, ExportKind kind, const std::string& extension) {
  ui.export_kind = kind;
  ui.export_path = suggested_path(ui.document, extension);
  ui.request_export_dialog = true;
}

void draw_menu_bar(App& app) {
  EditorUi& ui = app.ui;
  Document& document = ui.document;
  app.open_menu.clear();
  if (!ImGui::BeginMainMenuBar()) return;
  // A menu of the bar: Escape closes it (ImGui's keyboard navigation, which would, is off).
  auto begin_menu = [&app](const char* name) {
    if (!ImGui::BeginMenu(name)) return false;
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
      if (ImGui::MenuItem("Video (.mp4)...")) request_export(ui, ExportKind::video, ".mp4");
      if (ImGui::MenuItem("GIF (.gif)...")) request_export(ui, ExportKind::video, ".gif");
      if (ImGui::MenuItem("glTF (.glb)...")) request_export(ui, ExportKind::animation_file, ".glb");
      if (ImGui::MenuItem("BVH (.bvh)...")) request_export(ui, ExportKind::animation_file, ".bvh");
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
    if (ImGui::MenuItem("Slower", "[", false, document.playback.speed > Playback::kSpeeds[0] + 1e-6)) document.playback.slower();
    if (ImGui::MenuItem("Faster", "]", false, document.playback.speed < Playback::kSpeeds[Playback::kSpeedSteps - 1] - 1e-6))
      document.playback.faster();
    if (ImGui::MenuItem("Normal speed", "\\", false, document.playback.speed != 1.0)) document.playback.speed = 1.0;
    ImGui::TextDisabled("speed %.2fx", document.playback.speed);
    ImGui::EndMenu();
  }
  if (begin_menu("View")) {
    if (ImGui::MenuItem("Character mode", "C", document.mode() == EditMode::character)) document.set_mode(EditMode::character);
    if (ImGui::MenuItem("Motion mode", "M", document.mode() == EditMode::motion)) document.set_mode(EditMode::motion);
    ImGui::Separator();
    ImGui::MenuItem("Gesture sheet", "G", &ui.show_gesture_sheet);
    ImGui::MenuItem("Token letters", nullptr, &ui.show_token_letters);
    ImGui::MenuItem("Gesture names", nullptr, &ui.show_gesture_names);
    ImGui::MenuItem("Skeleton", nullptr, &ui.show_skeleton);
    ImGui::MenuItem("Onion skin", "O", &ui.show_onion_skin);
    ImGui::MenuItem("Follow the character", nullptr, &ui.follow_character);
    if (ImGui::MenuItem("Zoom in", "+")) zoom_canvas(ui, 1.25);
    if (ImGui::MenuItem("Zoom out", "-")) zoom_canvas(ui, 1 / 1.25);
    if (ImGui::MenuItem("Reset view", "Home")) place_camera(ui);
    // A developer's aid, not a user's: only with DOODLE_IMGUI_DEMO set.
    if (std::getenv("DOODLE_IMGUI_DEMO")) ImGui::MenuItem("ImGui demo", nullptr, &ui.show_demo);
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

void draw_toolbar(App& app, const Rect& area) {
  EditorUi& ui = app.ui;
  Document& document = ui.document;
  ImGui::SetNextWindowPos(ImVec2(area.x, area.y));
  ImGui::SetNextWindowSize(ImVec2(area.w, area.h));
  ImGui::Begin("##toolbar", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                         ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoSavedSettings);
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
  ImGui::BeginDisabled(!document.can_undo());
  if (ImGui::Button("Undo")) undo(ui);
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("Ctrl+Z  %s", document.undo_label().c_str());
  ImGui::SameLine();
  ImGui::BeginDisabled(!document.can_redo());
  if (ImGui::Button("Redo")) redo(ui);
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("Ctrl+Shift+Z  %s", document.redo_label().c_str());
  ImGui::SameLine();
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
    ImGui::TextColored(ImVec4(0.2f, 0.45f, 0.75f, 1), "| exporting%s... %.0f s", exporting.running > 1 ? " (several)" : "",
                       glfwGetTime() - ui.export_started);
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

void handle_shortcuts(App& app) {
  EditorUi& ui = app.ui;
  Document& document = ui.document;
  ImGuiIO& io = ImGui::GetIO();
  bool popup = ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel);
  for (const KeyPress& k : app.imgui_state.presses) {
    bool ctrl = (k.mods & GLFW_MOD_CONTROL) != 0, shift = (k.mods & GLFW_MOD_SHIFT) != 0;
    if (popup && (k.key == GLFW_KEY_ENTER || k.key == GLFW_KEY_KP_ENTER)) app.popup_enter = true;
    if (popup && k.key == GLFW_KEY_ESCAPE) app.popup_escape = true;
    if (popup || io.WantTextInput) continue;
    if (ctrl) {
      switch (k.key) {
        case GLFW_KEY_N: guarded(app, PendingAction::new_document); break;
        case GLFW_KEY_O: guarded(app, PendingAction::open); break;
        case GLFW_KEY_S:
          if (shift) start_save_dialog(ui);
          else save_or_ask(app);
          break;
        case GLFW_KEY_Z: shift ? redo(ui) : undo(ui); break;
        case GLFW_KEY_Y: redo(ui); break;
        case GLFW_KEY_BACKSPACE: document.apply(edit::ClearMotion{}); break;
        case GLFW_KEY_Q: request_quit(app); break;
        case GLFW_KEY_R: document.apply(edit::RedrawCharacter{}); break;
        default: break;
      }
      continue;
    }
    switch (k.key) {
      case GLFW_KEY_SPACE: document.toggle_play(); break;
      case GLFW_KEY_R: document.replay(); break;
      case GLFW_KEY_L: document.playback.loop = !document.playback.loop; break;
      case GLFW_KEY_C: document.set_mode(EditMode::character); break;
      case GLFW_KEY_M: document.set_mode(EditMode::motion); break;
      case GLFW_KEY_G: ui.show_gesture_sheet = !ui.show_gesture_sheet; break;
      case GLFW_KEY_O: ui.show_onion_skin = !ui.show_onion_skin; break;
      case GLFW_KEY_HOME: place_camera(ui); break;
      case GLFW_KEY_LEFT_BRACKET: document.playback.slower(); break;
      case GLFW_KEY_RIGHT_BRACKET: document.playback.faster(); break;
      case GLFW_KEY_BACKSLASH: document.playback.speed = 1.0; break;
      case GLFW_KEY_EQUAL:
      case GLFW_KEY_KP_ADD: zoom_canvas(ui, 1.25); break;
      case GLFW_KEY_MINUS:
      case GLFW_KEY_KP_SUBTRACT: zoom_canvas(ui, 1 / 1.25); break;
      default: break;
    }
  }
}

void draw_right_column(App& app, const Rect& area) {
  EditorUi& ui = app.ui;
  ImGui::SetNextWindowPos(ImVec2(area.x, area.y));
  ImGui::SetNextWindowSize(ImVec2(area.w, area.h));
  ImGui::Begin("##panels", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                        ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoSavedSettings);
  int mode = int(ui.document.mode());
  if (mode != app.last_right_tab_mode) {  // character mode brings the character panel forward
    if (app.last_right_tab_mode >= 0) ui.right_tab_request = ui.document.mode() == EditMode::character ? 1 : 0;
    app.last_right_tab_mode = mode;
  }
  if (ImGui::BeginTabBar("tabs")) {
    const char* names[] = {"Inspector", "Character", "Vocabulary", "Log"};
    void (*panels[])(EditorUi&) = {draw_inspector_panel, draw_character_panel, draw_vocabulary_panel, draw_log_panel};
    for (int i = 0; i < 4; ++i) {
      ImGuiTabItemFlags flags = ui.right_tab_request == i ? ImGuiTabItemFlags_SetSelected : 0;
      if (ImGui::BeginTabItem(names[i], nullptr, flags)) {
        app.visible_tab = names[i];
        ImGui::BeginChild("panel");
        panels[i](ui);
        ImGui::EndChild();
        ImGui::EndTabItem();
      }
    }
    ui.right_tab_request = -1;
    ImGui::EndTabBar();
  }
  ImGui::End();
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

double cpu_seconds(clockid_t clock) {
  timespec now{};
  clock_gettime(clock, &now);
  return double(now.tv_sec) + double(now.tv_nsec) * 1e-9;
}
double process_cpu_seconds() { return cpu_seconds(CLOCK_PROCESS_CPUTIME_ID); }

float percentile(std::vector<float> values, double p) {
  if (values.empty()) return 0;
  size_t k = size_t(p * double(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + long(k), values.end());
  return values[k];
}

// Figures for tests and benchmarks, written when DOODLE_EDITOR_STATS names a file.
void write_stats(App& app) {
  if (app.stats_path.empty()) return;
  const PerformanceStats& s = app.ui.stats;
  nlohmann::json out = {{"frames", s.frames},
                        {"idle_waits", s.idle_waits},
                        {"busy_frame_ms", {{"count", s.frame_ms.size()}, {"median", percentile(s.frame_ms, 0.5)},
                                           {"p95", percentile(s.frame_ms, 0.95)}, {"worst", percentile(s.frame_ms, 1.0)}}},
                        {"busy_frame_cpu_ms", {{"median", percentile(s.frame_cpu_ms, 0.5)},
                                               {"p95", percentile(s.frame_cpu_ms, 0.95)},
                                               {"worst", percentile(s.frame_cpu_ms, 1.0)}}},
                        {"latency_ms", {{"count", s.latency_ms.size()}, {"median", percentile(s.latency_ms, 0.5)},
                                        {"p95", percentile(s.latency_ms, 0.95)}, {"worst", percentile(s.latency_ms, 1.0)}}},
                        {"recompute_ms", {{"recognition", app.ui.document.scene().recognition_ms},
                                          {"synthesis", app.ui.document.scene().synthesis_ms}}},
                        {"motion_points", app.ui.document.scene().motion.points.size()}};
  // The frames drawn while the pen was down, each phase over them, and the slowest of them phase by
  // phase: where a hitch while drawing comes from.
  std::vector<size_t> drawing;
  for (size_t k = 0; k < s.frame_ms.size() && k < s.phase_ms.size() && k < s.frame_drawing.size(); ++k)
    if (s.frame_drawing[k]) drawing.push_back(k);
  std::vector<float> drawing_ms;
  for (size_t k : drawing) drawing_ms.push_back(s.frame_ms[k]);
  out["drawing_frame_ms"] = {{"count", drawing_ms.size()}, {"median", percentile(drawing_ms, 0.5)},
                             {"p95", percentile(drawing_ms, 0.95)}, {"worst", percentile(drawing_ms, 1.0)},
                             {"over_50", std::count_if(drawing_ms.begin(), drawing_ms.end(), [](float ms) { return ms > 50; })}};
  auto by_phase = [&](const std::vector<FramePhaseMs>& per_frame) {
    nlohmann::json phases = nlohmann::json::object();
    for (size_t p = 0; p < size_t(FramePhase::count); ++p) {
      std::vector<float> values;
      for (size_t k : drawing)
        if (k < per_frame.size()) values.push_back(per_frame[k][p]);
      phases[kFramePhaseNames[p]] = {{"median", percentile(values, 0.5)}, {"p95", percentile(values, 0.95)},
                                     {"worst", percentile(values, 1.0)}};
    }
    return phases;
  };
  // The slowest drawing frame by a measure, with its phases in wall and main-thread CPU time.
  auto slowest = [&](auto&& measure) {
    nlohmann::json worst = nlohmann::json::object();
    if (drawing.empty()) return worst;
    size_t k = *std::max_element(drawing.begin(), drawing.end(), [&](size_t a, size_t b) { return measure(a) < measure(b); });
    worst["ms"] = s.frame_ms[k];
    for (size_t p = 0; p < size_t(FramePhase::count); ++p) {
      worst["wall"][kFramePhaseNames[p]] = s.phase_ms[k][p];
      if (k < s.phase_cpu_ms.size()) worst["cpu"][kFramePhaseNames[p]] = s.phase_cpu_ms[k][p];
    }
    return worst;
  };
  auto thread_cpu = [&](size_t k) {
    float sum = 0;
    if (k < s.phase_cpu_ms.size())
      for (float ms : s.phase_cpu_ms[k]) sum += ms;
    return sum;
  };
  out["drawing_phase_ms"] = by_phase(s.phase_ms);
  out["drawing_phase_cpu_ms"] = by_phase(s.phase_cpu_ms);
  out["worst_drawing_frame"] = slowest([&](size_t k) { return s.frame_ms[k]; });
  out["worst_drawing_frame_by_cpu"] = slowest(thread_cpu);
  out["stats_write_ms"] = s.stats_write_ms;
  // How often the menu bar, toolbar and panels were rasterized anew rather than copied.
  out["still_windows"] = {{"redrawn", app.still_redraws}, {"frames", app.still_frames}};
  // Sketch milliseconds from each gesture's end to the live animation playing it.
  std::vector<float> starts;
  for (double d : app.ui.document.live_start_delays()) starts.push_back(float(1000 * d));
  out["live_start_ms"] = {{"count", starts.size()}, {"median", percentile(starts, 0.5)},
                          {"p90", percentile(starts, 0.9)}, {"worst", percentile(starts, 1.0)}};
  // What the window offers, for tests that drive it: the crashed session's autosave it offers to
  // restore ("" when none).
  out["recovery_offered"] = app.ui.recovery ? app.ui.recovery->autosave_path : "";
  // The right column's tab whose content shows, and the menu of the bar that is open ("" if none).
  out["visible_tab"] = app.visible_tab;
  out["open_menu"] = app.open_menu;
  // The open prompt, and the file browser's folder and path field (the Open and Save-as prompts).
  out["open_prompt"] = app.open_prompt;
  out["browser_folder"] = app.ui.browser.folder();
  out["browser_field"] = app.ui.browser.typed;
  // File > Export: how many run now, and the last one's outcome ("" before any ended).
  out["exports_running"] = app.ui.exports ? app.ui.exports->status().running : 0;
  out["last_export"] = app.last_export;
  if (!app.stats_writer) app.stats_writer = std::make_unique<StatsWriter>(app.stats_path);
  app.stats_writer->post(out.dump(2) + "\n");
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// [SECTION] Main loop
// ---------------------------------------------------------------------------------------------

int run_editor(const EditorOptions& options) {
  // GLFW says why a display or a context was refused; without this the user sees only "cannot".
  glfwSetErrorCallback([](int code, const char* description) {
    std::cerr << "doodle: glfw error " << code << ": " << (description ? description : "") << "\n";
  });
  if (!glfwInit()) {
    std::cerr << "doodle: error: cannot open a window (no display? DISPLAY=" << (std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "")
              << "). Without a display use: doodle render FILE -o OUT.mp4\n";
    return 1;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  auto app = std::make_unique<App>();
  EditorUi& ui = app->ui;
  Document& document = ui.document;
  app->window = glfwCreateWindow(1280, 720, "doodle", nullptr, nullptr);
  if (!app->window) {
    std::cerr << "doodle: error: cannot create an OpenGL 3.3 window\n";
    glfwTerminate();
    return 1;
  }
  GLFWwindow* window = app->window;
  glfwSetWindowUserPointer(window, app.get());
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  // Ours only: ImGui's backend is initialised without callbacks and gets its input from our queue.
  glfwSetCursorPosCallback(window, on_cursor);
  glfwSetMouseButtonCallback(window, on_button);
  glfwSetScrollCallback(window, on_scroll);
  glfwSetKeyCallback(window, on_key);
  glfwSetCharCallback(window, on_char);
  glfwSetWindowRefreshCallback(window, on_refresh);
  glfwSetFramebufferSizeCallback(window, on_size);
  glfwSetWindowFocusCallback(window, on_focus);
  glfwSetWindowCloseCallback(window, on_close);
  glfwGetCursorPos(window, &app->cursor_x, &app->cursor_y);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the layout is fixed; nothing to remember
  // Events are stamped when the loop polls them, so on a slow machine two clicks 0.1 s apart can
  // read a frame further apart: the desktops' own double-click time (0.4-0.5 s), not ImGui's 0.3.
  io.MouseDoubleClickTime = 0.5f;
  ImGui::StyleColorsLight();
  ImGui::GetStyle().FrameRounding = 3;
  ImGui::GetStyle().WindowRounding = 0;
  const char* font = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  std::error_code font_error;
  if (fs::exists(font, font_error)) io.Fonts->AddFontFromFileTTF(font, 15.0f);
  ImGui_ImplGlfw_InitForOpenGL(window, false);
  {
    // The keys whose state ImGui reads: its key map (set by the backend) and the modifiers.
    std::vector<int> state_keys(std::begin(io.KeyMap), std::end(io.KeyMap));
    for (int key : {GLFW_KEY_LEFT_CONTROL, GLFW_KEY_RIGHT_CONTROL, GLFW_KEY_LEFT_SHIFT, GLFW_KEY_RIGHT_SHIFT,
                    GLFW_KEY_LEFT_ALT, GLFW_KEY_RIGHT_ALT, GLFW_KEY_LEFT_SUPER, GLFW_KEY_RIGHT_SUPER})
      state_keys.push_back(key);
    app->imgui_input.set_state_keys(state_keys);
  }
  ImGui_ImplOpenGL3_Init("#version 330 core");

  auto renderer = GlRenderer::create();
  if (!renderer) {
    std::cerr << "doodle: error: " << renderer.error().text() << "\n";
    return 1;
  }
  ui.exports = std::make_unique<ExportJobs>([] { glfwPostEmptyEvent(); });  // wakes the idle loop
  ui.autosaver = std::make_unique<Autosaver>(default_session_files());
  ui.recent_list_file = ui.autosaver->files().recent_files();
  ui.recent_files = read_recent_files(ui.recent_list_file);
  if (const char* stats = std::getenv("DOODLE_EDITOR_STATS")) app->stats_path = stats;
  document.log.info("doodle editor: " + std::string(reinterpret_cast<const char*>(glGetString(GL_RENDERER))));
  if (!options.file.empty()) {
    std::error_code error;
    if (fs::exists(options.file, error)) open_file(ui, options.file);
    else {
      // A new file of that name: saved there on the first Ctrl+S.
      document.set_path(options.file);
      document.log.info("new sketch " + options.file + " (written on the first save)");
    }
  } else {
    document.log.info(document.scene().character.status);
  }
  if (!options.replay_input.empty()) {
    std::ifstream in(options.replay_input, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    auto events = in ? parse_input_log(text.str()) : Result<std::vector<InputEvent>>(make_error("", "cannot open file"));
    if (events) {
      replay_input(document, *events);
      document.log.info("replayed " + std::to_string(events->size()) + " input events from " + options.replay_input);
    } else {
      document.log.error(options.replay_input + ": " + events.error().text());
    }
  }
  std::vector<std::string> set_aside;
  ui.recovery = find_recovery(ui.autosaver->files(), &set_aside);
  for (const auto& bad : set_aside)
    document.log.error("an autosave could not be read; it is kept as " + bad + " and not offered");
  if (ui.recovery) ui.request_recovery = true;

  DrawList scene;
  auto layer_cache = std::make_unique<UiLayerCache>();  // GL objects: goes before the context
  std::string title;
  double next_frame = 0, last_frame = glfwGetTime();
  while (!ui.quit) {
    // Queued input for ImGui keeps frames coming until it is all fed.
    bool busy = document.animating() || app->wake_frames > 0 || ui.drawing || !app->imgui_input.empty();
    if (busy) {
      double wait = next_frame - glfwGetTime();
      if (wait > 0) glfwWaitEventsTimeout(wait);
      else glfwPollEvents();
      if (glfwGetTime() < next_frame) continue;  // an event came early: it is queued with its time
    } else {
      glfwWaitEventsTimeout(1.0);
      ++ui.stats.idle_waits;
      // A running export's elapsed time is redrawn once a second; a finished one is logged.
      if (ui.exports->status().running > 0 || ui.exports->has_outcomes()) app->wake_frames = std::max(app->wake_frames, 1);
      ui.autosaver->update(document, glfwGetTime());
      if (app->wake_frames == 0 && !document.animating()) continue;
    }
    const double frame_start = glfwGetTime(), frame_cpu_start = process_cpu_seconds();
    next_frame = frame_start + 1.0 / 60.0;
    const double dt = std::min(0.1, frame_start - last_frame);
    last_frame = frame_start;
    const bool animating = document.animating() || ui.drawing;
    // Phase times of this frame (PerformanceStats::phase_ms): each lap ends the phase named.
    FramePhaseMs phases{}, phases_cpu{};
    double lap_start = frame_start, lap_cpu_start = cpu_seconds(CLOCK_THREAD_CPUTIME_ID);
    auto lap = [&](FramePhase phase) {
      double now = glfwGetTime(), cpu = cpu_seconds(CLOCK_THREAD_CPUTIME_ID);
      phases[size_t(phase)] += float((now - lap_start) * 1000);
      phases_cpu[size_t(phase)] += float((cpu - lap_cpu_start) * 1000);
      lap_start = now, lap_cpu_start = cpu;
    };

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    feed_imgui_input(*app, io);
    ImGui::NewFrame();
    float width = io.DisplaySize.x, height = io.DisplaySize.y;
    float menu_h = ImGui::GetFrameHeight(), tool_h = ImGui::GetFrameHeightWithSpacing() + 12;
    float right_w = std::min(400.0f, width * 0.34f), timeline_h = std::min(150.0f, height * 0.25f);
    Rect toolbar{0, menu_h, width, tool_h};
    Rect right{width - right_w, menu_h + tool_h, right_w, height - menu_h - tool_h};
    Rect timeline{0, height - timeline_h, width - right_w, timeline_h};
    ui.canvas = Rect{0, menu_h + tool_h, width - right_w, std::max(10.0f, height - menu_h - tool_h - timeline_h)};
    if (!app->camera_placed) {
      place_camera(ui);
      app->camera_placed = true;
    }

    handle_shortcuts(*app);
    const bool was_drawing = ui.drawing;
    process_canvas_input(ui);
    const bool drawing_frame = was_drawing || ui.drawing;
    lap(FramePhase::input);
    document.tick(dt, frame_start);
    follow(ui);
    ui.autosaver->update(document, frame_start);
    for (const ExportOutcome& outcome : ui.exports->take_outcomes()) {
      document.log.add(outcome.ok || outcome.cancelled ? LogLevel::info : LogLevel::error, outcome.message);
      app->last_export = outcome.message;
      if (!outcome.ok && !outcome.cancelled) ui.export_error = outcome.message;
    }
    lap(FramePhase::tick);

    draw_menu_bar(*app);
    draw_toolbar(*app, toolbar);
    draw_right_column(*app, right);
    draw_timeline_panel(ui, timeline);
    draw_gesture_sheet(ui);
    if (ui.show_demo) ImGui::ShowDemoWindow(&ui.show_demo);
    draw_prompts(*app);
    app->popup_enter = app->popup_escape = false;
    draw_canvas_overlay(ui);
    ImGui::Render();
    lap(FramePhase::panels);

    int fb_w = 0, fb_h = 0;
    glfwGetFramebufferSize(window, &fb_w, &fb_h);
    glDisable(GL_SCISSOR_TEST);
    glViewport(0, 0, fb_w, fb_h);
    const float clear_color[4] = {0.93f, 0.93f, 0.93f, 1};
    glClearColor(clear_color[0], clear_color[1], clear_color[2], clear_color[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    float scale_x = width > 0 ? fb_w / width : 1, scale_y = height > 0 ? fb_h / height : 1;
    build_canvas_scene(ui, scene);
    lap(FramePhase::scene);
    View view;
    view.x = int(ui.canvas.x * scale_x);
    view.width = int(ui.canvas.w * scale_x);
    view.height = int(ui.canvas.h * scale_y);
    view.y = fb_h - int((ui.canvas.y + ui.canvas.h) * scale_y);
    view.pixel_ratio = scale_y;
    (*renderer)->draw(scene, ui.camera, view);
    // The menu bar, the toolbar and the panels are copied from the last frame while unchanged.
    const std::vector<StillWindow> still = {{"##MainMenuBar", {0, 0}, {width, menu_h}},
                                            {"##toolbar", {toolbar.x, toolbar.y}, {toolbar.x + toolbar.w, toolbar.y + toolbar.h}},
                                            {"##panels", {right.x, right.y}, {right.x + right.w, right.y + right.h}}};
    layer_cache->render(ImGui::GetDrawData(), still, clear_color,
                       ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel));
    app->still_redraws = layer_cache->rerenders();
    ++app->still_frames;
    lap(FramePhase::render);
    glfwSwapBuffers(window);
    lap(FramePhase::swap);

    const double frame_end = glfwGetTime();
    ++ui.stats.frames;
    if (animating) {
      ui.stats.frame_ms.push_back(float((frame_end - frame_start) * 1000));
      ui.stats.phase_ms.push_back(phases);
      ui.stats.phase_cpu_ms.push_back(phases_cpu);
      ui.stats.frame_drawing.push_back(drawing_frame);
      ui.stats.frame_cpu_ms.push_back(float((process_cpu_seconds() - frame_cpu_start) * 1000));
    }
    for (double t : ui.pending_latency_events) ui.stats.latency_ms.push_back(float((frame_end - t) * 1000));
    ui.pending_latency_events.clear();
    if (app->wake_frames > 0) --app->wake_frames;
    if (document.title() != title) {
      title = document.title();
      glfwSetWindowTitle(window, title.c_str());
    }
    if (frame_end - app->last_stats_write > 1.0) {
      write_stats(*app);
      app->last_stats_write = glfwGetTime();
      ui.stats.stats_write_ms = std::max(ui.stats.stats_write_ms, float((app->last_stats_write - frame_end) * 1000));
    }
  }

  write_stats(*app);
  app->stats_writer.reset();  // the last figures are on disk before the exit
  if (!options.record_input.empty()) {
    if (auto written = write_file_atomically(options.record_input, write_input_log(document.input_events())); !written)
      std::cerr << "doodle: error: " << written.error().text() << "\n";
  }
  ui.exports->wait();  // an export the user started is finished, not lost
  ui.autosaver->clean_exit();
  ui.autosaver.reset();
  layer_cache.reset();
  renderer->reset();
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return 0;
}

}  // namespace doodle::editor
