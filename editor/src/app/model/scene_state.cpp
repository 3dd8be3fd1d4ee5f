// The editor's pipeline: the same stages as doodle::animate_scene, kept apart so that each panel
// can show how far inference got and a slider change re-runs only what it affects.
#include "app/model/scene_state.hpp"

#include "app/model/stroke_problem.hpp"

#include <doodle/thresholds.hpp>

#include <chrono>
#include <utility>

namespace doodle::editor {

namespace {
double milliseconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}
}  // namespace

Result<std::shared_ptr<const Vocabulary>> VocabularyLibrary::get(const std::string& name_or_path) {
  if (auto it = loaded_.find(name_or_path); it != loaded_.end()) return it->second;
  if (auto it = failed_.find(name_or_path); it != failed_.end()) return it->second;
  auto loaded = load_vocabulary(name_or_path);
  if (!loaded) {
    failed_[name_or_path] = loaded.error();
    return loaded.error();
  }
  std::shared_ptr<const Vocabulary> vocabulary = loaded.value();
  loaded_[name_or_path] = vocabulary;
  newly_loaded_.push_back(vocabulary);
  return vocabulary;
}

std::vector<std::shared_ptr<const Vocabulary>> VocabularyLibrary::take_newly_loaded() {
  return std::exchange(newly_loaded_, {});
}

void VocabularyLibrary::reload() {
  loaded_.clear();
  failed_.clear();
  names_.reset();
}

std::vector<std::string> VocabularyLibrary::available() {
  if (!names_) names_ = list_vocabularies();
  return *names_;
}

std::shared_ptr<const Vocabulary> with_overrides(const Vocabulary& vocabulary,
                                                 const std::map<std::string, double>& overrides) {
  auto copy = std::make_shared<Vocabulary>(vocabulary);
  for (const auto& [name, value] : overrides) {
    if (const ThresholdInfo* info = find_threshold(name)) {
      info->set(*copy, value);
      copy->threshold_values[name] = value;
    }
  }
  return copy;
}

Result<Animation> animate(const Skeleton& skeleton, const Vocabulary& vocabulary, const Recognition& recognition,
                          const MotionPoints& motion) {
  SynthesisOptions options;
  options.timing = Timing::replay;
  options.limits = vocabulary.motion_limits;
  if (!motion.points.empty()) options.end_time = motion.points.back().t;
  return synthesize(skeleton, recognition.motions, vocabulary.programs, options);
}

namespace {

void infer_character(SceneState& state, const DocumentContent& content) {
  CharacterStages stages;
  const Vocabulary& vocabulary = *state.vocabulary;
  const CharacterSketch& sketch = content.sketch.character;
  stages.kind = vocabulary.kind;
  CharacterSketch character = sketch;
  if (!sketch.preset.empty()) {
    stages.from_preset = true;
    stages.preset = sketch.preset;
    if (sketch.preset == "mechbot") stages.kind = CharacterKind::mechbot;
    else if (sketch.preset == "human") stages.kind = CharacterKind::human;
    auto preset = load_preset_character(vocabulary, sketch.preset);
    if (!preset) {
      stages.links_needed = link_count(stages.kind);
      stages.failed = true;
      stages.status = "The preset character '" + sketch.preset + "' could not be loaded (" + preset.error().text() +
                      "). Draw one with Redraw character.";
      state.character = std::move(stages);
      return;
    }
    character = preset.value();
  }
  stages.links_needed = link_count(stages.kind);
  for (const auto& stroke : character.strokes) {
    Polyline line;
    line.reserve(stroke.size());
    for (const auto& p : stroke) line.push_back(p.position());
    stages.strokes.push_back(std::move(line));
  }
  const size_t n = size_t(stages.links_needed);
  for (size_t i = 0; i < stages.strokes.size() && i < n; ++i)
    if (stages.strokes[i].size() >= 2) stages.axes.push_back(fit_link_axes(stages.strokes[i]));
  const char* kind_name = to_string(stages.kind);
  if (stages.strokes.size() < n) {
    size_t left = n - stages.strokes.size();
    stages.status = "Draw " + std::to_string(left) + " more link" + (left == 1 ? "" : "s") + " (a " + kind_name +
                    " has " + std::to_string(n) + ": head, torso, " +
                    (stages.kind == CharacterKind::human ? "upper and lower arm, " : "") +
                    "upper and lower leg, foot; any order).";
    state.character = std::move(stages);
    return;
  }
  const CharacterThresholds& thresholds = vocabulary.character_thresholds;
  if (stages.axes.size() == n) {
    std::span<const Polyline> links(stages.strokes.data(), n);
    stages.joints = find_joints(links, stages.axes, thresholds);
    auto labels = label_links(stages.kind, int(n), stages.joints, stages.axes, thresholds);
    if (labels) stages.labels = labels.value();
  }
  auto skeleton = infer_skeleton(stages.kind, stages.strokes, thresholds);
  if (skeleton) {
    stages.skeleton = std::move(skeleton.value());
    size_t annotations = stages.strokes.size() - n;
    stages.status = std::string(stages.from_preset ? "The preset " : "Your ") + kind_name + " is ready" +
                    (annotations ? " (" + std::to_string(annotations) + " annotation" + (annotations == 1 ? ")" : "s)") : "") +
                    (stages.from_preset ? ". Strokes drawn on it in Character mode are annotations (eyes, a hat) bound to"
                                          " the nearest link; Redraw character (Ctrl+R) draws a new one."
                                        : ". Draw annotations (eyes, a hat) or switch to Motion.");
    if (auto follow = follow_annotations(*stages.skeleton, character.follow); !follow)
      stages.status += " An annotation cannot follow: " + follow.error().text() + ".";
  } else {
    // Strokes counted from 1, and the advice names the strokes the failure is about rather than
    // the last one drawn: the culprit of "a second torso" may be stroke 4 of 7.
    stages.failed = true;
    StrokeProblem problem = stroke_problem(skeleton.error());
    stages.culprits = problem.strokes;
    std::string advice;
    int culprit = problem.at >= 0 ? problem.at : problem.strokes.size() == 1 ? problem.strokes[0] : -1;
    if (culprit >= 0) {
      std::string n = std::to_string(culprit + 1);
      advice = "Redraw stroke " + n + " (highlighted; Character panel, Redraw stroke " + n + ")";
    } else if (!problem.strokes.empty()) {
      advice = "Redraw one of the highlighted strokes (Character panel, Redraw stroke)";
    } else {
      advice = "Redraw the links it is about (Character panel, Redraw stroke)";
    }
    stages.status = "Could not build the skeleton. " + problem.text + ". " + advice + ", or Redraw character.";
  }
  state.character = std::move(stages);
}

}  // namespace

void recompute(SceneState& state, const DocumentContent& content, VocabularyLibrary& library, Stage from) {
  if (from == Stage::none) return;
  if (from <= Stage::vocabulary || !state.vocabulary) {
    state.vocabulary.reset();
    state.vocabulary_error.clear();
    from = Stage::character;
  }
  // The overrides may have changed: a fresh copy of the library's vocabulary with them applied.
  auto loaded = library.get(content.sketch.vocabulary);
  if (loaded) {
    state.vocabulary = with_overrides(*loaded.value(), content.thresholds);
    state.vocabulary_error.clear();
  } else {
    state.vocabulary.reset();
    state.vocabulary_error = "vocabulary '" + content.sketch.vocabulary + "': " + loaded.error().text();
  }
  if (!state.vocabulary) {
    state.character = CharacterStages{};
    state.character.failed = true;
    state.character.status = state.vocabulary_error;
    state.recognition = Recognition{};
    state.motion = flatten_motion(content.sketch.motion);
    state.animation.reset();
    state.animation_error = state.vocabulary_error;
    return;
  }
  if (from <= Stage::character) {
    auto start = std::chrono::steady_clock::now();
    infer_character(state, content);
    state.character_ms = milliseconds_since(start);
  }
  const Vocabulary& vocabulary = *state.vocabulary;
  const auto& skeleton = state.character.skeleton;
  state.thresholds = skeleton ? scaled_for_character(vocabulary.thresholds, skeleton->leg_length,
                                                     vocabulary.preset_leg_length)
                              : vocabulary.thresholds;
  auto start = std::chrono::steady_clock::now();
  state.motion = flatten_motion(content.sketch.motion);
  state.recognition = recognize(state.motion, vocabulary, state.thresholds);
  state.recognition_ms = milliseconds_since(start);
  start = std::chrono::steady_clock::now();
  state.animation.reset();
  state.animation_error.clear();
  if (skeleton) {
    auto animation = animate(*skeleton, vocabulary, state.recognition, state.motion);
    if (animation) state.animation = std::move(animation.value());
    else state.animation_error = animation.error().text();
  } else {
    state.animation_error = "no skeleton yet: " + state.character.status;
  }
  state.synthesis_ms = milliseconds_since(start);
}

}  // namespace doodle::editor
