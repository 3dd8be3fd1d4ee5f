// State the panels share that is not part of the document: camera, overlays, layout rectangles,
// pending prompts, the export prompt. One struct, no globals (docs/style.md, "The editor").
#pragma once
#include <doodle/render.hpp>

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/model/autosave.hpp"
#include "app/model/document.hpp"
#include "app/model/doodle_reshape.hpp"
#include "app/model/editor_settings.hpp"
#include "app/model/export_job.hpp"
#include "app/model/file_browser.hpp"
#include "app/model/performance_stats.hpp"
#include "app/model/view_fit.hpp"

struct ImVec2;

namespace doodle::editor {

// Pixel rectangle, top-left origin (ImGui's).
struct Rect {
  float x = 0, y = 0, w = 0, h = 0;
  bool contains(double px, double py) const { return px >= x && py >= y && px < x + w && py < y + h; }
};

// A mouse event as GLFW reported it, stamped when it arrived (not when the frame ran).
struct PointerEvent {
  enum Kind { move, press, release, scroll } kind = move;
  int button = 0;
  double x = 0, y = 0;  // window pixels
  double wheel = 0;     // scroll: wheel steps, + away from the user
  double time = 0;      // glfwGetTime() at the callback
};

// What is waiting for the user to confirm that unsaved changes may go.
enum class PendingAction { none, new_document, open, quit, open_path };

struct EditorUi {
  Document document;
  std::unique_ptr<Autosaver> autosaver;
  std::unique_ptr<ExportJobs> exports;  // File > Export, running on worker threads

  // Canvas
  Rect canvas;
  Camera2D camera;
  bool show_token_letters = true;
  bool show_gesture_names = true;
  bool show_skeleton = false;
  bool show_onion_skin = false;  // ghost poses along the motion, as `doodle render --onion` draws them
  int onion_ghosts = 8;
  int onion_ghosts_shown = 0;    // the ghost poses the canvas drew in the last frame (the stats file says)
  bool follow_character = true;  // while playing (Play, Replay): the view follows the character
  bool fit_pending = false;      // a document was opened: Fit at the next frame, once the canvas is laid out
  bool show_axes = true, show_boxes = false, show_joints = true, show_character_skeleton = true;
  std::vector<PointerEvent> events;  // filled by the GLFW callbacks, drained by the canvas
  bool panning = false;
  double pan_last_x = 0, pan_last_y = 0;
  bool drawing = false;
  std::vector<double> pending_latency_events;  // event times drawn this frame
  // Reshaping (doodle_reshape.hpp): a gesture picked by the user (its name on the canvas, its
  // timeline block, the inspector's list) shows its start, apex and end handles; a drawn stroke's
  // own selection does not, so that drawing on from its end draws. -1: no handles.
  int handles_for = -1;
  ReshapeSettings reshape;
  int brush_reach = 0;  // the points the soft brush would move, as the canvas shows them (0: not shown)
  HandleDrag handle_drag;
  std::vector<Rect> gesture_labels;  // the canvas's gesture names as last drawn, for picking
  // The timeline's edge drag, with the time scale it started under (it stays put while the
  // blocks change length under the pointer).
  TimeStretchDrag stretch;
  double stretch_start_time = 0, stretch_span = 1;
  float stretch_origin_x = 0, stretch_width = 1;

  // Windows and prompts
  bool show_gesture_sheet = false;
  // Help (help_windows.cpp): the getting-started guide and its page, the shortcuts, the docs' place.
  bool show_guide = false, show_shortcuts = false, show_documentation = false;
  int guide_page = 0;
  bool show_demo = false;
  PendingAction pending = PendingAction::none;
  std::string pending_path;
  bool request_open_dialog = false, request_save_dialog = false, request_confirm = false;
  bool request_export_dialog = false, request_recovery = false;
  // Plugin modules the user was asked about this session (answered "not now" or approved): a
  // vocabulary that needs an unapproved plugin asks once, never on every frame.
  std::vector<std::string> plugins_asked;
  FileBrowser browser;                            // the Open and Save-as prompts
  std::string confirm_replace;                    // Save as: the existing file waiting for "Replace"
  std::vector<std::string> recent_files;          // most recent first
  std::string recent_list_file;                   // where they are kept ("" : not kept)
  ExportSettings export_settings;                 // the Export prompt's
  std::optional<ExportSettings> untitled_export;  // an untitled document's, for this session
  EditorSettings settings;                        // kept between sessions (editor_settings.hpp)
  std::string settings_file;                      // where ("" : not kept)
  std::optional<Recovery> recovery;
  bool quit = false;
  int right_tab_request = -1;  // select a tab of the right column next frame

  double export_started = 0;  // glfwGetTime() when the first of the running exports began
  std::string export_error;   // the last export's failure, shown in the toolbar until the next starts

  // The vocabulary panel's switch that waits for the user (the prompt says what it does to a
  // sketched character first): the vocabulary and what the prompt says.
  std::string switch_vocabulary, switch_warning;
  bool request_vocabulary_switch = false;

  // Where the widgets a test clicks are this frame (the canvas message's buttons, the prompts'
  // fields), by name, for the stats file: the window tests find them there, not by guessing pixels.
  std::map<std::string, Rect> widgets;
  std::string canvas_message;       // the character problem the canvas shows with its fixes ("" if none)
  float canvas_message_height = 0;  // its window's height, for the lines under it

  PerformanceStats stats;
};

// The gestures whose canvas name and timeline block are noted in ui.widgets (canvas.gesture.N,
// timeline.block.N): the tests click the first few, and a doodle of hundreds of steps would make
// hundreds of names every frame.
constexpr size_t kNamedGestureWidgets = 32;

// Remembers the last item's rectangle in ui.widgets under `name`.
void note_widget(EditorUi& ui, const std::string& name);

// --- Panels: each draws from the document and changes it only through commands --------------
void draw_canvas_overlay(EditorUi& ui);  // labels, hints and status over the canvas
// A character problem on the canvas, wrapped, with the buttons that fix it (Use preset, Redraw).
void draw_canvas_message(EditorUi& ui);
void process_canvas_input(EditorUi& ui);               // drawing, pan, zoom from ui.events
void build_canvas_scene(EditorUi& ui, DrawList& out);  // the world-space picture for GlRenderer
// The handles the canvas shows: the picked gesture's, when the doodle shown is the document's
// (none while drawing or playing live). While they show, [ and ] size the soft brush.
std::vector<GestureHandle> shown_handles(const EditorUi& ui);
void draw_timeline_panel(EditorUi& ui, const Rect& area);
void draw_inspector_panel(EditorUi& ui);
void draw_character_panel(EditorUi& ui);
void draw_vocabulary_panel(EditorUi& ui);
void draw_gesture_sheet(EditorUi& ui);
void draw_log_panel(EditorUi& ui);

// The body of the Open / Save-as prompt (drawn inside its popup). `path` is the file chosen (a
// click on Open/Save, Enter, a double-click), "" while browsing; cancelled: Cancel or Escape.
struct FileDialogChoice {
  std::string path;
  bool cancelled = false;
};
FileDialogChoice draw_file_dialog(EditorUi& ui, bool for_save, bool enter_pressed, bool escape_pressed);

// A separator with a heading (ImGui 1.86 has no SeparatorText).
void section_heading(const char* text);

// Shared look: a colour per motion type (stable across runs), for the timeline and labels.
unsigned motion_color(const std::string& type, float alpha = 1.0f);  // ImU32

}  // namespace doodle::editor
