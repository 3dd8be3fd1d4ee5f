// The document model: edits with undo/redo, files, drawing with live recognition, playback.
#include "app/model/document.hpp"
#include <doodle/json_text.hpp>

#include "app/model/file_browser.hpp"

#include <doodle/files.hpp>

#include <doodle/thresholds.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace doodle::editor {

namespace fs = std::filesystem;

Document::Document() : content_(default_content()) { recompute(Stage::vocabulary); }

void Document::recompute(Stage from) {
  editor::recompute(scene_, content_, library_, from);
  log_plugin_messages();
  if (selected_motion_ >= int(scene_.recognition.motions.size())) selected_motion_ = -1;
  double duration = current_duration();
  if (playback.time > duration) playback.time = duration;
}

namespace {

std::string merge_key_of(const EditCommand& command) {
  if (auto* c = std::get_if<edit::SetThreshold>(&command)) return "threshold:" + c->name;
  if (auto* c = std::get_if<edit::ReplaceMotion>(&command)) return "motion:" + c->what;
  if (auto* c = std::get_if<edit::SetAnnotationFollow>(&command)) return "follow:" + std::to_string(c->index);
  return "";
}

bool is_character_threshold(const std::string& name) {
  return name == "parallel_axes_deg" || name == "joint_merge_fraction" || name == "waist_fraction" ||
         name == "upper_back_fraction" || name == "ball_fraction";
}

// The stage to re-run when the content jumps from `before` to `after` (undo, redo).
Stage stage_between(const DocumentContent& before, const DocumentContent& after) {
  if (before.sketch.vocabulary != after.sketch.vocabulary) return Stage::vocabulary;
  if (!(before.sketch.character == after.sketch.character)) return Stage::character;
  for (const auto& info : threshold_table()) {
    if (!is_character_threshold(info.name)) continue;
    auto a = before.thresholds.find(info.name), b = after.thresholds.find(info.name);
    bool has_a = a != before.thresholds.end(), has_b = b != after.thresholds.end();
    if (has_a != has_b || (has_a && a->second != b->second)) return Stage::character;
  }
  return Stage::recognition;
}

}  // namespace

bool Document::apply(const EditCommand& original, bool merge) {
  EditCommand command = original;
  if (auto* c = std::get_if<edit::SetVocabulary>(&command)) {
    auto vocabulary = library_.get(c->name);
    if (!vocabulary) {
      log.error("cannot switch to vocabulary '" + c->name + "': " + vocabulary.error().text());
      return false;
    }
    if (c->preset.empty()) c->preset = vocabulary.value()->character_preset;
    c->links = size_t(link_count(vocabulary.value()->kind));
  }
  // A stroke on a preset is an annotation of it: the preset's own strokes go into the sketch first.
  if (auto* c = std::get_if<edit::AddCharacterStroke>(&command);
      c && !content_.sketch.character.preset.empty() && c->preset_links.empty() && scene_.vocabulary) {
    if (auto preset = load_preset_character(*scene_.vocabulary, content_.sketch.character.preset))
      c->preset_links = preset.value().strokes;
  }
  DocumentContent next = content_;
  std::string problem;
  if (!apply_to(next, command, &problem)) {
    if (!problem.empty()) log.warning(describe(command) + ": " + problem);
    return false;
  }
  std::string key = merge_key_of(command);
  bool merged = merge && !key.empty() && !undo_.empty() && redo_.empty() && undo_.back().merge_key == key;
  if (!merged) {
    undo_.push_back({content_, state_id_, describe(command), key});
    if (undo_.size() > max_undo) undo_.erase(undo_.begin());
  }
  redo_.clear();
  stroke_to_redraw_ = -1;
  content_ = std::move(next);
  state_id_ = next_id_++;
  recompute(first_stale_stage(command));
  if (std::holds_alternative<edit::ClearMotion>(command)) {
    // Nothing left to select or to play out: the cleared doodle's live animation stops with it.
    selected_motion_ = -1;
    if (live_playback_) finish_live_playback();
    playback.time = 0;
  }
  if (std::holds_alternative<edit::RedrawCharacter>(command)) {
    set_mode(EditMode::character);
    log.info("Redraw the character: " + scene_.character.status);
  } else if (std::holds_alternative<edit::AddCharacterStroke>(command) ||
             std::holds_alternative<edit::ReplaceCharacterStroke>(command) ||
             std::holds_alternative<edit::RemoveLastCharacterStroke>(command) ||
             std::holds_alternative<edit::UsePresetCharacter>(command)) {
    log.add(scene_.character.failed ? LogLevel::warning : LogLevel::info, scene_.character.status);
  } else if (std::holds_alternative<edit::SetVocabulary>(command)) {
    log.info("vocabulary " + content_.sketch.vocabulary + ": " + scene_.character.status);
  }
  return true;
}

std::string Document::vocabulary_switch_warning(const std::string& name) {
  const CharacterSketch& character = content_.sketch.character;
  if (!character.preset.empty() || character.strokes.empty() || name == content_.sketch.vocabulary) return "";
  auto next = library_.get(name);
  if (!next || !scene_.vocabulary || next.value()->kind == scene_.vocabulary->kind) return "";
  CharacterKind from = scene_.vocabulary->kind, to = next.value()->kind;
  auto links = [](CharacterKind kind) {
    return kind == CharacterKind::human ? std::string("head, torso, upper and lower arm, upper and lower leg, foot")
                                        : std::string("head, torso, upper leg, lower leg, foot");
  };
  return "Your character was drawn as a " + std::string(to_string(from)) + " (" + std::to_string(link_count(from)) +
         " links). A " + to_string(to) + " is drawn with " + std::to_string(link_count(to)) + " links (" + links(to) +
         "), so these strokes will not make one. Use the " + next.value()->character_preset +
         " preset, or keep the strokes and redraw the character after switching.";
}

void Document::set_content(DocumentContent content, uint64_t id, Stage from) {
  pen_cancel();
  stroke_to_redraw_ = -1;
  content_ = std::move(content);
  state_id_ = id;
  recompute(from);
}

std::string Document::undo_label() const { return undo_.empty() ? "" : undo_.back().label; }
std::string Document::redo_label() const { return redo_.empty() ? "" : redo_.back().label; }

// Undo and redo are the same move between the two stacks: the top of `from` becomes the content,
// and the current content goes on `to` under that snapshot's label.
bool Document::step_history(std::vector<Snapshot>& from, std::vector<Snapshot>& to) {
  if (from.empty()) return false;
  Snapshot target = std::move(from.back());
  from.pop_back();
  Stage stage = stage_between(content_, target.content);
  to.push_back({content_, state_id_, target.label, ""});
  set_content(std::move(target.content), target.id, stage);
  return true;
}

bool Document::undo() { return step_history(undo_, redo_); }
bool Document::redo() { return step_history(redo_, undo_); }

std::string Document::display_name() const {
  if (!path_.empty()) return fs::path(path_).filename().string();
  return copied_from_.empty() ? "untitled" : "untitled (copy of " + copied_from_ + ")";
}

std::string Document::title() const { return display_name() + (dirty() ? "*" : "") + " - doodle"; }

void Document::new_document() {
  undo_.clear();
  redo_.clear();
  path_.clear();
  copied_from_.clear();
  state_id_ = saved_id_ = next_id_++;
  selected_motion_ = -1;
  playback = Playback{};
  playback.speed = 1;
  live_playback_ = false;
  last_stroke_end_wall_ = -1;
  set_content(default_content(), state_id_, Stage::vocabulary);
  mode_ = EditMode::motion;
  log.info("new document: " + scene_.character.status);
}

bool Document::open(const std::string& path) {
  auto sketch = read_sketch_file(path);
  if (!sketch) {
    last_error_ = sketch.error().text();
    log.error(last_error_);
    return false;
  }
  undo_.clear();
  redo_.clear();
  bool example = is_bundled_example(path);
  path_ = example ? "" : path;
  copied_from_ = example ? fs::path(path).filename().string() : "";
  state_id_ = saved_id_ = next_id_++;
  selected_motion_ = -1;
  playback = Playback{};
  live_playback_ = false;
  last_stroke_end_wall_ = -1;
  std::vector<Diagnostic> problems;
  set_content(from_file(std::move(sketch.value()), &problems), state_id_, Stage::vocabulary);
  for (const auto& problem : problems) log.warning(path + ": " + problem.text());
  mode_ = scene_.character.skeleton ? EditMode::motion : EditMode::character;
  if (example) log.info("opened a copy of the example " + path + ": saving asks where to keep it");
  log.info("opened " + path + ": " + std::to_string(content_.sketch.motion.size()) + " motion strokes, " +
           std::to_string(scene_.recognition.motions.size()) + " motions; " + scene_.character.status);
  return true;
}

bool Document::save() {
  if (path_.empty()) {
    last_error_ = "no file name yet: use Save As";
    return false;
  }
  return save_as(path_);
}

bool Document::save_as(const std::string& path) {
  if (is_bundled_example(path)) {
    last_error_ = path + ": is in the bundled examples (" + bundled_data_dir("examples") +
                  "); save your copy in a folder of your own";
    log.error("could not save: " + last_error_);
    return false;
  }
  auto saved = save_sketch_file(path, to_file(content_));
  if (!saved) {
    last_error_ = path + ": " + saved.error().text();
    log.error("could not save: " + last_error_);
    return false;
  }
  path_ = path;
  copied_from_.clear();
  saved_id_ = state_id_;
  log.info("saved " + path);
  return true;
}

void Document::restore(DocumentContent content, const std::string& original_path) {
  undo_.clear();
  redo_.clear();
  path_ = original_path;
  copied_from_.clear();
  saved_id_ = next_id_++;  // never equal to the restored state: it is unsaved
  selected_motion_ = -1;
  playback = Playback{};
  live_playback_ = false;
  set_content(std::move(content), next_id_++, Stage::vocabulary);
  mode_ = scene_.character.skeleton ? EditMode::motion : EditMode::character;
  log.info("restored the last session" + (original_path.empty() ? std::string() : " of " + original_path));
}

void Document::log_plugin_messages() {
  for (const auto& vocabulary : library_.take_newly_loaded())
    for (const PluginMessage& message : vocabulary->plugin_messages)
      log.add(message.severity == PluginMessage::Severity::error     ? LogLevel::error
              : message.severity == PluginMessage::Severity::warning ? LogLevel::warning
                                                                      : LogLevel::info,
              message.line());
}

void Document::reload_vocabularies() {
  library_.reload();
  recompute(Stage::vocabulary);
  if (scene_.vocabulary) {
    log.info("reloaded vocabulary " + scene_.vocabulary->name + " (" + std::to_string(scene_.vocabulary->motions.size()) +
             " motions, " + std::to_string(scene_.vocabulary->errors.size()) + " load errors)");
    for (const auto& e : scene_.vocabulary->errors) log.warning(e.text());
  } else {
    log.error(scene_.vocabulary_error);
  }
}

double Document::threshold_value(const std::string& name) const {
  const ThresholdInfo* info = find_threshold(name);
  if (!info || !scene_.vocabulary) return 0;
  return info->get(*scene_.vocabulary);
}

Result<bool> write_vocabulary_thresholds(const std::string& vocabulary_dir, const std::map<std::string, double>& values) {
  fs::path file = fs::path(vocabulary_dir) / "vocabulary.json";
  std::ifstream in(file);
  if (!in) return make_error(file.string(), "cannot be read");
  nlohmann::json root = nlohmann::json::parse(in, nullptr, false);
  if (root.is_discarded() || !root.is_object()) return make_error(file.string(), "is not a JSON object");
  nlohmann::json& thresholds = root["thresholds"];
  if (!thresholds.is_object()) thresholds = nlohmann::json::object();
  for (const auto& [name, value] : values) thresholds[name] = value;
  // The one atomic writer: a unique temporary (two editors saving at once do not collide), fsynced.
  if (auto written = write_file_atomically(file.string(), dump_json(root, 2) + "\n"); !written) return written.error();
  return true;
}

bool Document::save_thresholds_to_vocabulary() {
  if (content_.thresholds.empty()) {
    log.info("no threshold differs from the vocabulary's: nothing to save");
    return false;
  }
  auto vocabulary = library_.get(content_.sketch.vocabulary);
  if (!vocabulary) {
    log.error(vocabulary.error().text());
    return false;
  }
  auto written = write_vocabulary_thresholds(vocabulary.value()->path, content_.thresholds);
  if (!written) {
    last_error_ = written.error().text();
    log.error("could not save the thresholds: " + last_error_);
    return false;
  }
  log.info("saved " + std::to_string(content_.thresholds.size()) + " thresholds to " + vocabulary.value()->path +
           "/vocabulary.json");
  library_.reload();
  recompute(Stage::vocabulary);
  apply(edit::ResetThresholds{});
  return true;
}

void Document::record(InputEvent::Kind kind, Vec2 world, double wall) {
  if (input_events_.size() >= max_input_events && !input_events_.empty())
    input_events_.erase(input_events_.begin(), input_events_.begin() + std::ptrdiff_t(input_events_.size() / 2));
  input_events_.push_back({kind, world, wall});
}

void Document::set_mode(EditMode mode) {
  if (mode == mode_) return;
  record(mode == EditMode::character ? InputEvent::Kind::character_mode : InputEvent::Kind::motion_mode, {0, 0},
         input_events_.empty() ? 0 : input_events_.back().wall);
  pen_cancel();
  mode_ = mode;
}

void Document::pen_down(Vec2 world, double wall) {
  record(InputEvent::Kind::down, world, wall);
  live_playback_ = false;
  playback.playing = false;
  DrawTarget target = mode_ == EditMode::motion ? DrawTarget::motion : DrawTarget::character;
  live_.begin(target, scene_, content_, world, wall, last_stroke_end_wall_, drawing_settings);
}

void Document::pen_move(Vec2 world, double wall) {
  record(InputEvent::Kind::move, world, wall);
  live_.add(world, wall);
}
void Document::pen_hold(double wall) {
  record(InputEvent::Kind::hold, {0, 0}, wall);
  live_.hold(wall);
}

void Document::pen_up(double wall) {
  record(InputEvent::Kind::up, {0, 0}, wall);
  if (!live_.active()) return;
  live_.add(live_.stroke().back().position(), wall);
  DrawTarget target = live_.target();
  TimedStroke stroke = live_.end();
  last_stroke_end_wall_ = wall;
  if (target == DrawTarget::motion)
    live_start_delays_.insert(live_start_delays_.end(), live_.start_delays().begin(), live_.start_delays().end());
  if (stroke.size() < 2) {  // a click, not a stroke
    live_.cancel();
    return;
  }
  if (target == DrawTarget::motion) {
    bool has_live = live_.animation().has_value();
    apply(edit::AddMotionStroke{std::move(stroke)});
    live_playback_ = has_live;
    if (!scene_.recognition.motions.empty()) select_motion(int(scene_.recognition.motions.size()) - 1);
    if (!live_playback_) live_.cancel();
  } else {
    live_.cancel();
    if (stroke_to_redraw_ >= 0) apply(edit::ReplaceCharacterStroke{size_t(stroke_to_redraw_), std::move(stroke)});
    else apply(edit::AddCharacterStroke{std::move(stroke)});
  }
}

void Document::redraw_character_stroke(int index) {
  const CharacterSketch& character = content_.sketch.character;
  bool valid = index >= 0 && character.preset.empty() && size_t(index) < character.strokes.size();
  stroke_to_redraw_ = valid ? index : -1;
  if (valid) set_mode(EditMode::character);
}

void Document::pen_cancel() {
  if (live_.active()) record(InputEvent::Kind::cancel, {0, 0}, input_events_.empty() ? 0 : input_events_.back().wall);
  live_.cancel();
  live_playback_ = false;
}

void Document::select_motion(int index) {
  selected_motion_ = index >= 0 && index < int(scene_.recognition.motions.size()) ? index : -1;
}

const Animation* Document::current_animation() const {
  if ((live_.active() || live_playback_) && live_.animation()) return &*live_.animation();
  return scene_.animation ? &*scene_.animation : nullptr;
}

double Document::current_duration() const {
  const Animation* animation = current_animation();
  return animation ? animation->duration() : 0;
}

bool Document::animating() const { return live_.active() || live_playback_ || playback.playing; }

void Document::toggle_play() {
  if (live_playback_) finish_live_playback();
  playback.toggle(current_duration());
}

void Document::replay() {
  if (live_playback_) finish_live_playback();
  playback.replay();
}

void Document::seek(double t) {
  if (live_playback_) finish_live_playback();
  playback.pause();
  playback.seek(t, current_duration());
}

void Document::finish_live_playback() {
  live_playback_ = false;
  live_.cancel();
  playback.playing = false;
  playback.time = current_duration();
}

bool Document::tick(double dt, double wall) {
  if (live_.active()) {
    live_.hold(wall);
    const Animation* animation = current_animation();
    // The clock stops at the end of what has been recognized so far, as the character does.
    if (animation) playback.time = std::clamp(live_.sketch_now() - animation->start_time(), 0.0, animation->duration());
    return true;
  }
  if (live_playback_) {
    playback.time += dt;
    if (playback.time >= current_duration()) finish_live_playback();
    return true;
  }
  return playback.advance(dt, current_duration());
}

bool Document::current_pose(Pose& pose) const {
  const auto& skeleton = scene_.character.skeleton;
  if (!skeleton) return false;
  const Animation* animation = current_animation();
  bool live = (live_.active() || live_playback_) && live_.animation();
  bool has_motions = live ? !live_.recognition().motions.empty() : !scene_.recognition.motions.empty();
  if (animation && has_motions) {
    animation->sample_into(playback.time, pose);
    return true;
  }
  // Nothing recognized yet: the character stands at the doodle's first point (docs/contract.md).
  pose = reference_pose(*skeleton);
  double x0 = 0;
  if (live && !live_.points().empty()) x0 = live_.points().front().x;
  else if (live_.active() && !live_.stroke().empty() && live_.target() == DrawTarget::motion) x0 = live_.stroke().front().x;
  else if (!scene_.motion.points.empty()) x0 = scene_.motion.points.front().x;
  pose.hip.x += x0;
  return true;
}

}  // namespace doodle::editor
