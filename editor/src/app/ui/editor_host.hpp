// The editor's host: the state that the main window, the menu bar, the toolbar, the prompts and
// the shortcuts share (EditorHost), and the actions they all call. Each of those is one file of
// editor/src/app/ui/ (the way ImHex splits its host); editor_app.cpp runs them frame by frame.
#pragma once
#include <memory>
#include <string>

#include "app/model/export_job.hpp"
#include "app/model/performance_stats.hpp"
#include "app/model/ui_input_queue.hpp"
#include "app/ui/editor_ui.hpp"

struct GLFWwindow;
struct ImGuiIO;

namespace doodle::editor {

struct EditorHost {
  EditorUi ui;
  GLFWwindow* window = nullptr;
  int wake_frames = 30;  // the first frames: until the window is surely mapped and exposed
  std::string stats_path;
  std::unique_ptr<StatsWriter> stats_writer;  // when stats_path is set
  double last_stats_write = 0;
  int last_right_tab_mode = -1;
  bool camera_placed = false;
  double canvas_w = 0, canvas_h = 0;  // the canvas's size at the last frame: a resize keeps the ground in view
  int toolbar_rows = 1;               // the toolbar wraps onto more rows in a narrow window
  // Enter / Escape pressed while a prompt is open: its default button / Cancel. From the frame's
  // key presses (imgui_state.presses), so that a text field has had the characters typed before.
  bool popup_enter = false, popup_escape = false;
  // A prompt was open when the last frame's shortcuts ran: its text field's WantTextInput lasts a
  // frame after it closes, and must not swallow the first shortcut pressed then.
  bool popup_last_frame = false;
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
  std::string last_export;                       // the last export's outcome as the log has it, for the stats file
};

// --- main_window.cpp: GLFW callbacks (pointer events are queued with their own time stamps;
// ImGui's input is queued too and fed one transition per button and key per frame) ----------
void install_window_callbacks(EditorHost& app);
void feed_imgui_input(EditorHost& app, ImGuiIO& io);

// --- host_actions.cpp: what menus, toolbar, shortcuts and prompts do alike -----------------
void request_quit(EditorHost& app);  // asks first when there are unsaved changes
bool open_file(EditorUi& ui, const std::string& path);
bool save_file_as(EditorUi& ui, const std::string& path);
void remember_recent(EditorUi& ui, const std::string& path);
void start_open_dialog(EditorUi& ui);
void start_save_dialog(EditorUi& ui);
void continue_pending(EditorHost& app);               // runs what waited for unsaved changes
void guarded(EditorHost& app, PendingAction action);  // asks first when there are unsaved changes
void save_or_ask(EditorHost& app);
// The document's path with another extension ("untitled" in the working folder without one; a
// copy of an example under its own name in the user's documents folder).
std::string suggested_path(const Document& document, const std::string& extension);
// Opens the Export prompt with the document's remembered settings (its defaults the first time),
// in `format`, or the remembered one when none is given (Ctrl+E).
void request_export(EditorUi& ui, std::optional<ExportFormat> format);
void start_export(EditorUi& ui);   // the prompt's Export: runs it in the background, remembers the settings
void save_settings(EditorUi& ui);  // the editor's settings to their file (the log says why not)
void place_camera(EditorUi& ui);   // Home: the default view
void fit_to_view(EditorUi& ui);    // F: the doodle and the character, start and end
void zoom_canvas(EditorUi& ui, double factor);
void undo(EditorUi& ui);
void redo(EditorUi& ui);
void follow(EditorUi& ui);  // "Follow the character": keeps it in view
// Begins an undecorated ImGui window that fills `area` and stays behind the others (the toolbar,
// the column of panels); the caller ends it.
void begin_fixed_window(const char* name, const Rect& area);

// --- one file each ---------------------------------------------------------------------------
void draw_prompts(EditorHost& app);       // prompts.cpp: unsaved changes, open, save as, export, recovery, plugins
void draw_menu_bar(EditorHost& app);      // menu_bar.cpp
void draw_help_windows(EditorHost& app);  // help_windows.cpp: the guide, the shortcuts, the docs
void draw_toolbar(EditorHost& app, const Rect& area);       // toolbar.cpp
void handle_shortcuts(EditorHost& app);                     // shortcuts.cpp
void draw_right_column(EditorHost& app, const Rect& area);  // panel_column.cpp: the tabs of panels
void write_stats(EditorHost& app);                          // stats_file.cpp: DOODLE_EDITOR_STATS

}  // namespace doodle::editor
