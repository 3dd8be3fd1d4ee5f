// The stats file (DOODLE_EDITOR_STATS): the model's performance figures and what the window shows
// (tab, menu, prompt, file browser), for the tests that drive the window and for benchmarks.
#include "app/ui/editor_host.hpp"
#include <doodle/json_text.hpp>

#include "app/model/ui_format.hpp"

namespace doodle::editor {

// Figures for tests and benchmarks, written when DOODLE_EDITOR_STATS names a file.
void write_stats(EditorHost& app) {
  if (app.stats_path.empty()) return;
  nlohmann::json out = performance_figures(app.ui.stats, app.ui.document);
  // How often the menu bar, toolbar and panels were rasterized anew rather than copied.
  out["still_windows"] = {{"redrawn", app.still_redraws}, {"frames", app.still_frames}};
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
  // The canvas's rectangle (window pixels) and the part of the world it shows, the message it
  // shows about the character, and where the widgets tests click are.
  const Rect& canvas = app.ui.canvas;
  out["canvas"] = {canvas.x, canvas.y, canvas.w, canvas.h};
  Bounds view = app.ui.camera.visible(int(canvas.w), int(canvas.h));
  out["view"] = {{"min", {view.min.x, view.min.y}}, {"max", {view.max.x, view.max.y}}};
  out["canvas_message"] = app.ui.canvas_message;
  nlohmann::json widgets = nlohmann::json::object();
  for (const auto& [name, rect] : app.ui.widgets) widgets[name] = {rect.x, rect.y, rect.w, rect.h};
  out["widgets"] = widgets;
  out["toolbar_rows"] = app.toolbar_rows;
  // Help's windows that are open, and the guide's page (from 0).
  nlohmann::json help = nlohmann::json::array();
  if (app.ui.show_guide) help.push_back("guide");
  if (app.ui.show_shortcuts) help.push_back("shortcuts");
  if (app.ui.show_documentation) help.push_back("documentation");
  out["help"] = help;
  out["guide_page"] = app.ui.guide_page;
  // The Export prompt's settings, and the document's name as the title has it.
  out["export_settings"] = export_settings_to_json(app.ui.export_settings);
  out["document_name"] = app.ui.document.display_name();
  out["document_path"] = app.ui.document.path();
  out["vocabulary"] = app.ui.document.content().sketch.vocabulary;
  // The recognized motions as the timeline shows them, the one selected (-1: none), whether its
  // handles show, and the undo depth: what the reshaping tests drag and undo.
  nlohmann::json motions = nlohmann::json::array();
  for (const Motion& motion : app.ui.document.scene().recognition.motions)
    motions.push_back({{"type", motion.type},
                       {"name", motion_name(motion)},
                       {"height", motion.height},
                       {"t0", motion.t0},
                       {"t1", motion.t1}});
  out["motions"] = motions;
  out["selected_motion"] = app.ui.document.selected_motion();
  out["handles_for"] = app.ui.handles_for;
  out["undo_depth"] = app.ui.document.undo_depth();
  out["reshaping"] = app.ui.handle_drag.active() || app.ui.stretch.active();
  // The soft brush's radius and the points it would move from under the pointer, and the ghost
  // poses the canvas drew last.
  out["brush_radius_m"] = app.ui.reshape.brush_radius_m;
  out["brush_reach"] = app.ui.brush_reach;
  out["onion_ghosts"] = app.ui.onion_ghosts_shown;
  if (!app.stats_writer) app.stats_writer = std::make_unique<StatsWriter>(app.stats_path);
  app.stats_writer->post(dump_json(out, 2) + "\n");
}

}  // namespace doodle::editor
