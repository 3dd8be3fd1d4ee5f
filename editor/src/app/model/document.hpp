// The editor's document model: content, undo/redo history, dirty flag, file path, the derived
// scene, the stroke being drawn, selection and playback. Panels read it and change it only
// through apply() (undoable edits) and the few view-state methods below. No ImGui, no GL: the
// tests drive it headless.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "app/model/content.hpp"
#include "app/model/event_log.hpp"
#include "app/model/input_log.hpp"
#include "app/model/live_drawing.hpp"
#include "app/model/playback.hpp"
#include "app/model/scene_state.hpp"

namespace doodle::editor {

enum class EditMode { character, motion };

class Document {
 public:
  Document();  // the default content: preset human, ready for a motion

  // --- Content and history ------------------------------------------------------------------
  const DocumentContent& content() const { return content_; }
  const SceneState& scene() const { return scene_; }
  // Applies an undoable edit, re-runs the stale stages. merge: fold into the previous undo step
  // when it was the same kind of edit (a slider being dragged). False when nothing changed.
  bool apply(const EditCommand& command, bool merge = false);
  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  std::string undo_label() const;  // "draw a motion stroke"; "" when there is nothing
  std::string redo_label() const;
  bool undo();
  bool redo();
  size_t undo_depth() const { return undo_.size(); }
  size_t max_undo = 500;

  // Changes on every change of content (edits, undo, redo, open); autosave watches it.
  uint64_t revision() const { return state_id_; }
  bool dirty() const { return state_id_ != saved_id_; }

  // --- Files --------------------------------------------------------------------------------
  const std::string& path() const { return path_; }
  std::string display_name() const;  // file name, "untitled", or "untitled (copy of walk.json)"
  std::string title() const;         // "walk.json* - doodle" ('*': unsaved changes)
  void new_document();               // default content, empty history, not dirty
  // False (and a log entry) when it cannot be read. A bundled example (is_bundled_example) opens
  // as an untitled copy: Save asks where, and nothing is written into the install.
  bool open(const std::string& path);
  const std::string& copied_from() const { return copied_from_; }  // the example's file name, or 
  bool save();                         // to path(); false without one or on failure
  // Names a file that does not exist yet: the first save() writes it.
  void set_path(const std::string& path) { path_ = path; }
  bool save_as(const std::string& path);
  // Crash recovery: the autosaved content becomes the document, dirty, with its original path.
  void restore(DocumentContent content, const std::string& original_path);
  std::string last_error() const { return last_error_; }
  void clear_error() { last_error_.clear(); }  // a prompt that shows last_error() opens afresh

  // --- Vocabularies -------------------------------------------------------------------------
  VocabularyLibrary& library() { return library_; }
  void reload_vocabularies();  // plugins and data from disk again
  // Writes the current overrides into the vocabulary's vocabulary.json (atomic), reloads it and
  // drops the overrides, which are now its own values.
  bool save_thresholds_to_vocabulary();
  double threshold_value(const std::string& name) const;  // effective value (override or vocabulary)
  // What switching to vocabulary `name` would do to a sketched character drawn for another kind
  // (a human's 7 links do not make a mech-bot), for the prompt before the switch; "" when the
  // character survives it (a preset follows the vocabulary).
  std::string vocabulary_switch_warning(const std::string& name);

  // --- Drawing ------------------------------------------------------------------------------
  EditMode mode() const { return mode_; }
  void set_mode(EditMode mode);
  // Pen down/move/hold/up at wall-clock seconds; pen_up applies the stroke as an edit.
  void pen_down(Vec2 world, double wall);
  void pen_move(Vec2 world, double wall);
  void pen_hold(double wall);
  void pen_up(double wall);
  void pen_cancel();
  const LiveDrawing& live() const { return live_; }
  bool drawing() const { return live_.active(); }
  // "Redraw stroke N": the next character stroke drawn replaces stroke `index` (from 0) of the
  // sketched character instead of being added (edit::ReplaceCharacterStroke); -1 cancels. Any
  // other change of the content cancels it too.
  void redraw_character_stroke(int index);
  int stroke_to_redraw() const { return stroke_to_redraw_; }
  // The live animation of the last motion stroke keeps playing after pen-up until it ends.
  bool playing_live() const { return live_playback_; }
  // Every motion stroke's live start delays (LiveDrawing::start_delays), for the editor's stats.
  const std::vector<double>& live_start_delays() const { return live_start_delays_; }
  DrawingSettings drawing_settings;
  // Every pen event and mode switch since the document was made (see input_log.hpp), so that a
  // session can be written out and replayed. Bounded: the oldest events go first.
  const std::vector<InputEvent>& input_events() const { return input_events_; }
  size_t max_input_events = 2'000'000;

  // --- Selection and playback ---------------------------------------------------------------
  int selected_motion() const { return selected_motion_; }
  void select_motion(int index);  // -1: none
  Playback playback;  // speed and loop may be set directly; use the methods below to move it
  void toggle_play();  // Space: from the end starts again
  void replay();       // R: from the start
  void seek(double t); // scrubbing: pauses there
  // The animation the canvas shows now (live while drawing, else replay); null without one.
  const Animation* current_animation() const;
  double current_duration() const;
  // Advances the clocks by dt wall seconds; true when the picture changed (keep animating).
  bool tick(double dt, double wall);
  bool animating() const;
  // The pose to draw now; false when there is no skeleton.
  bool current_pose(Pose& pose) const;

  EventLog log;

 private:
  struct Snapshot {
    DocumentContent content;
    uint64_t id = 0;
    std::string label;
    std::string merge_key;
  };
  void recompute(Stage from);
  // What the plugins of vocabularies loaded since the last call logged, into `log`.
  void log_plugin_messages();
  void set_content(DocumentContent content, uint64_t id, Stage from);
  void finish_live_playback();
  bool step_history(std::vector<Snapshot>& from, std::vector<Snapshot>& to);

  DocumentContent content_;
  SceneState scene_;
  VocabularyLibrary library_;
  std::vector<Snapshot> undo_, redo_;
  uint64_t state_id_ = 1, saved_id_ = 1, next_id_ = 2;
  std::string path_;
  std::string copied_from_;
  std::string last_error_;
  EditMode mode_ = EditMode::motion;
  LiveDrawing live_;
  bool live_playback_ = false;
  std::vector<double> live_start_delays_;
  double last_stroke_end_wall_ = -1;
  int selected_motion_ = -1;
  int stroke_to_redraw_ = -1;
  std::vector<InputEvent> input_events_;
  void record(InputEvent::Kind kind, Vec2 world, double wall);
};

// Writes `values` into the "thresholds" object of <vocabulary_dir>/vocabulary.json atomically
// (temporary file beside it, then rename), keeping everything else in the file.
Result<bool> write_vocabulary_thresholds(const std::string& vocabulary_dir, const std::map<std::string, double>& values);

}  // namespace doodle::editor
