// The document content, its file form and the commands that change it.
#include "app/model/content.hpp"

#include <doodle/number_range.hpp>
#include <doodle/thresholds.hpp>

#include <algorithm>
#include <cmath>

namespace doodle::editor {

DocumentContent default_content() {
  DocumentContent content;
  content.sketch.vocabulary = "human";
  content.sketch.character.preset = "human";
  return content;
}

SketchFile to_file(const DocumentContent& content) {
  SketchFile file = content.sketch;
  if (!content.thresholds.empty()) {
    nlohmann::json& editor = file.extra_top["editor"];
    if (!editor.is_object()) editor = nlohmann::json::object();
    editor["thresholds"] = content.thresholds;
  }
  return file;
}

DocumentContent from_file(SketchFile sketch, std::vector<Diagnostic>* problems) {
  DocumentContent content;
  auto editor = sketch.extra_top.find("editor");
  if (editor != sketch.extra_top.end() && editor->is_object()) {
    auto thresholds = editor->find("thresholds");
    if (thresholds != editor->end() && thresholds->is_object()) {
      for (const auto& [name, value] : thresholds->items()) {
        const ThresholdInfo* info = find_threshold(name);
        if (!info) continue;  // a threshold of another doodle's: ignored, as unknown keys are
        auto number = read_number(value, NumberRange{info->min, info->max}, "editor.thresholds." + name);
        if (number) content.thresholds[name] = *number;
        else if (problems)
          problems->push_back(make_error(number.error().where, number.error().message + "; the vocabulary's value is kept"));
      }
    }
    editor->erase("thresholds");
    if (editor->empty()) sketch.extra_top.erase(editor);
  }
  content.sketch = std::move(sketch);
  return content;
}

std::string describe(const EditCommand& command) {
  struct Visitor {
    std::string operator()(const edit::AddMotionStroke&) const { return "draw a motion stroke"; }
    std::string operator()(const edit::AddCharacterStroke&) const { return "draw a character stroke"; }
    std::string operator()(const edit::ClearMotion&) const { return "clear the motion"; }
    std::string operator()(const edit::RedrawCharacter&) const { return "redraw the character"; }
    std::string operator()(const edit::UsePresetCharacter& c) const {
      return "use the preset " + (c.preset.empty() ? std::string("character") : c.preset);
    }
    std::string operator()(const edit::SetThreshold& c) const { return "set " + c.name; }
    std::string operator()(const edit::ResetThresholds&) const { return "reset the thresholds"; }
    std::string operator()(const edit::SetVocabulary& c) const { return "switch to " + c.name; }
    std::string operator()(const edit::RemoveLastCharacterStroke&) const { return "remove the last character stroke"; }
    std::string operator()(const edit::ReplaceCharacterStroke& c) const {
      return "redraw character stroke " + std::to_string(c.index + 1);
    }
    std::string operator()(const edit::ReplaceMotion& c) const { return c.what; }
    std::string operator()(const edit::SetAnnotationFollow& c) const {
      return (c.follows ? "let stroke " : "hold stroke ") + std::to_string(c.index + 1) +
             (c.follows ? " follow with a lag" : " rigid");
    }
  };
  return std::visit(Visitor{}, command);
}

Stage first_stale_stage(const EditCommand& command) {
  if (std::holds_alternative<edit::AddMotionStroke>(command) || std::holds_alternative<edit::ClearMotion>(command) ||
      std::holds_alternative<edit::ReplaceMotion>(command))
    return Stage::recognition;
  if (std::holds_alternative<edit::SetVocabulary>(command)) return Stage::vocabulary;
  if (auto* c = std::get_if<edit::SetThreshold>(&command)) {
    // Character thresholds (parallel_axes_deg, ...) change the skeleton; the rest recognition.
    for (const char* name : {"parallel_axes_deg", "joint_merge_fraction", "waist_fraction", "upper_back_fraction",
                             "ball_fraction"})
      if (c->name == name) return Stage::character;
    return Stage::recognition;
  }
  return Stage::character;
}

namespace {

bool valid_stroke(const TimedStroke& stroke, std::string* problem) {
  if (stroke.empty()) {
    if (problem) *problem = "an empty stroke";
    return false;
  }
  for (const auto& p : stroke) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.t)) {
      if (problem) *problem = "a stroke with a point that is not finite";
      return false;
    }
  }
  return true;
}

// The character as strokes: a preset becomes its own link strokes (`preset_links`), so that a
// stroke drawn on it is an annotation; without them (the preset could not be loaded) the
// sketch starts empty.
void make_sketched(CharacterSketch& character, const std::vector<TimedStroke>& preset_links) {
  if (character.preset.empty()) return;
  character.preset.clear();
  character.strokes = preset_links;
}

}  // namespace

bool apply_to(DocumentContent& content, const EditCommand& command, std::string* problem) {
  SketchFile& sketch = content.sketch;
  if (auto* c = std::get_if<edit::AddMotionStroke>(&command)) {
    if (!valid_stroke(c->stroke, problem)) return false;
    double last = -INFINITY;
    for (const auto& stroke : sketch.motion)
      if (!stroke.empty()) last = stroke.back().t;
    TimedStroke stroke = c->stroke;
    // Times never go backwards (docs/contract.md): a stroke that starts before the last point is shifted.
    if (stroke.front().t < last) {
      double shift = last - stroke.front().t;
      for (auto& p : stroke) p.t += shift;
    }
    for (size_t i = 1; i < stroke.size(); ++i) stroke[i].t = std::max(stroke[i].t, stroke[i - 1].t);
    sketch.motion.push_back(std::move(stroke));
    return true;
  }
  if (auto* c = std::get_if<edit::AddCharacterStroke>(&command)) {
    if (!valid_stroke(c->stroke, problem)) return false;
    make_sketched(sketch.character, c->preset_links);
    sketch.character.strokes.push_back(c->stroke);
    sketch.character.strokes_have_time = true;
    return true;
  }
  if (auto* c = std::get_if<edit::ReplaceMotion>(&command)) {
    std::vector<TimedStroke> motion;
    double last = -INFINITY;
    for (const auto& stroke : c->motion) {
      if (!valid_stroke(stroke, problem)) return false;
      motion.push_back(stroke);
      // Times never go backwards (docs/contract.md), across strokes too.
      for (auto& p : motion.back()) last = p.t = std::max(p.t, last);
    }
    if (motion == sketch.motion) return false;
    sketch.motion = std::move(motion);
    return true;
  }
  if (std::holds_alternative<edit::ClearMotion>(command)) {
    if (sketch.motion.empty()) return false;
    sketch.motion.clear();
    return true;
  }
  if (std::holds_alternative<edit::RedrawCharacter>(command)) {
    if (sketch.character.preset.empty() && sketch.character.strokes.empty()) return false;
    sketch.character = CharacterSketch{};
    return true;
  }
  if (std::holds_alternative<edit::RemoveLastCharacterStroke>(command)) {
    if (!sketch.character.preset.empty() || sketch.character.strokes.empty()) return false;
    sketch.character.strokes.pop_back();
    std::erase_if(sketch.character.follow,
                  [&](const StrokeFollow& one) { return one.stroke >= sketch.character.strokes.size(); });
    return true;
  }
  if (auto* c = std::get_if<edit::SetAnnotationFollow>(&command)) {
    CharacterSketch& character = sketch.character;
    if (!character.preset.empty() || c->index >= character.strokes.size()) {
      if (problem) *problem = "no annotation stroke " + std::to_string(c->index + 1) + " to follow";
      return false;
    }
    if (!std::isfinite(c->stiffness) || !std::isfinite(c->damping)) {
      if (problem) *problem = "a stiffness or damping that is not finite";
      return false;
    }
    auto it = std::find_if(character.follow.begin(), character.follow.end(),
                           [&](const StrokeFollow& one) { return one.stroke == c->index; });
    if (!c->follows) {
      if (it == character.follow.end()) return false;
      character.follow.erase(it);
      return true;
    }
    const StrokeFollow one{c->index, std::clamp(c->stiffness, kFollowStiffnessRange.min, kFollowStiffnessRange.max),
                           std::clamp(c->damping, kFollowDampingRange.min, kFollowDampingRange.max)};
    if (it != character.follow.end()) {
      if (*it == one) return false;
      *it = one;
      return true;
    }
    if (character.follow.size() >= kMaxFollowingAnnotations) {
      if (problem) *problem = "at most " + std::to_string(kMaxFollowingAnnotations) + " annotations follow";
      return false;
    }
    character.follow.push_back(one);
    return true;
  }
  if (auto* c = std::get_if<edit::ReplaceCharacterStroke>(&command)) {
    if (!valid_stroke(c->stroke, problem)) return false;
    if (!sketch.character.preset.empty() || c->index >= sketch.character.strokes.size()) {
      if (problem) *problem = "no character stroke " + std::to_string(c->index + 1) + " to redraw";
      return false;
    }
    sketch.character.strokes[c->index] = c->stroke;
    sketch.character.strokes_have_time = true;
    return true;
  }
  if (auto* c = std::get_if<edit::UsePresetCharacter>(&command)) {
    std::string preset = c->preset.empty() ? sketch.vocabulary : c->preset;
    if (sketch.character.preset == preset) return false;
    sketch.character = CharacterSketch{};
    sketch.character.preset = preset;
    return true;
  }
  if (auto* c = std::get_if<edit::SetThreshold>(&command)) {
    const ThresholdInfo* info = find_threshold(c->name);
    if (!info) {
      if (problem) *problem = "no threshold named '" + c->name + "'";
      return false;
    }
    if (!std::isfinite(c->value)) {
      if (problem) *problem = c->name + ": not a finite value";
      return false;
    }
    double value = std::clamp(c->value, info->min, info->max);
    auto it = content.thresholds.find(c->name);
    if (it != content.thresholds.end() && it->second == value) return false;
    content.thresholds[c->name] = value;
    return true;
  }
  if (std::holds_alternative<edit::ResetThresholds>(command)) {
    if (content.thresholds.empty()) return false;
    content.thresholds.clear();
    return true;
  }
  if (auto* c = std::get_if<edit::SetVocabulary>(&command)) {
    if (c->name.empty()) {
      if (problem) *problem = "no vocabulary named";
      return false;
    }
    bool changed = sketch.vocabulary != c->name;
    sketch.vocabulary = c->name;
    if (c->use_preset && !c->preset.empty() && sketch.character.preset != c->preset) {
      sketch.character = CharacterSketch{};
      sketch.character.preset = c->preset;
      return true;
    }
    if (!sketch.character.preset.empty() && !c->preset.empty() && sketch.character.preset != c->preset) {
      sketch.character.preset = c->preset;
      changed = true;
    }
    // A mech-bot's annotation is a human's sixth link: a file that let it follow would not load.
    changed |= std::erase_if(sketch.character.follow, [&](const StrokeFollow& one) { return one.stroke < c->links; }) > 0;
    return changed;
  }
  return false;
}

}  // namespace doodle::editor
