// The path from a sketch file to an animation: vocabulary, character (preset or sketched),
// thresholds scaled to the character's legs, recognition, synthesis. Shared by every front end.
#include <doodle/pipeline.hpp>

namespace doodle {

Result<LoadedScene> load_scene(SketchFile file, const PluginPolicy& policy) {
  LoadedScene scene;
  scene.sketch = std::move(file);
  const SketchFile& sketch = scene.sketch;
  auto vocabulary = load_vocabulary(sketch.vocabulary, policy);
  if (!vocabulary) return make_error("vocabulary", vocabulary.error().text());
  if (const auto& waiting = vocabulary.value()->unapproved_plugins; !waiting.empty())
    return make_error("vocabulary " + sketch.vocabulary,
                      "needs plugin '" + waiting.front().plugin + "' (" + waiting.front().path +
                          "), which is not bundled with doodle and not approved: a plugin is a program; "
                          "pass --allow-plugins if you trust it");
  scene.vocabulary = vocabulary.value();

  CharacterSketch character = sketch.character;
  CharacterKind kind = scene.vocabulary->kind;
  if (!character.preset.empty()) {
    auto preset = load_preset_character(*scene.vocabulary, character.preset);
    if (!preset) return preset.error();
    if (character.preset == "mechbot") kind = CharacterKind::mechbot;
    else if (character.preset == "human") kind = CharacterKind::human;
    character = preset.value();
  }
  std::vector<Polyline> strokes;
  for (const auto& stroke : character.strokes) {
    Polyline line;
    for (const auto& p : stroke) line.push_back(p.position());
    strokes.push_back(std::move(line));
  }
  auto skeleton = infer_skeleton(kind, strokes, scene.vocabulary->character_thresholds);
  if (!skeleton) {
    std::string where = sketch.character.preset.empty() ? "character" : "character.preset " + sketch.character.preset;
    return make_error(where, skeleton.error().text());
  }
  scene.skeleton = std::move(skeleton.value());
  if (auto follow = follow_annotations(scene.skeleton, character.follow); !follow) return follow.error();
  scene.thresholds = scaled_for_character(scene.vocabulary->thresholds, scene.skeleton.leg_length,
                                          scene.vocabulary->preset_leg_length);
  scene.motion = flatten_motion(sketch.motion);
  return scene;
}

Result<Animation> animate_recognition(const LoadedScene& scene, const Recognition& recognition) {
  SynthesisOptions options;
  options.timing = Timing::replay;
  options.limits = scene.vocabulary->motion_limits;
  if (!scene.motion.points.empty()) {
    // docs/contract.md: t = 0 is the first motion point, even when the first motion starts later.
    options.start_time = scene.motion.points.front().t;
    options.end_time = scene.motion.points.back().t;
  }
  return synthesize(scene.skeleton, recognition.motions, scene.vocabulary->programs, options);
}

void add_playback_notes(RecognitionJsonExtras& extras, const Animation& animation) {
  const std::vector<MotionPlayback>& playback = animation.playback();
  if (extras.motions.size() < playback.size()) extras.motions.resize(playback.size());
  for (size_t i = 0; i < playback.size(); ++i) {
    nlohmann::json::object_t& motion = extras.motions[i];
    if (playback[i].compressed) motion["notes"] = nlohmann::json::array({"compressed"});
    if (playback[i].implied_gravity > 0) {
      motion["implied_gravity"] = playback[i].implied_gravity;
      motion["gravity"] = playback[i].gravity;
    }
  }
}

Result<AnimatedScene> animate_scene(const SketchFile& sketch, const PluginPolicy& policy) {
  auto scene = load_scene(sketch, policy);
  if (!scene) return scene.error();
  AnimatedScene animated;
  animated.scene = std::move(scene.value());
  animated.recognition = recognize(animated.scene.motion, *animated.scene.vocabulary, animated.scene.thresholds);
  auto animation = animate_recognition(animated.scene, animated.recognition);
  if (!animation) return animation.error();
  animated.animation = std::move(animation.value());
  return animated;
}

}  // namespace doodle
