// The whole path from a sketch file to an animation, shared by the CLI commands, the renderer,
// the exporters and the editor: vocabulary -> skeleton -> recognition -> synthesis.
#pragma once
#include <doodle/character.hpp>
#include <doodle/recognizer.hpp>
#include <doodle/sketch.hpp>
#include <doodle/synthesis.hpp>
#include <doodle/vocabulary.hpp>

#include <memory>

namespace doodle {

struct LoadedScene {
  SketchFile sketch;
  std::shared_ptr<Vocabulary> vocabulary;
  Skeleton skeleton;
  RecognitionThresholds thresholds;  // scaled for this character
  MotionPoints motion;
};

// Loads the vocabulary the sketch names, resolves a preset, infers the skeleton. A vocabulary
// that needs a plugin the policy does not allow is an error that names the plugin. The scene
// keeps the sketch: move it in when it is not needed after (a long doodle is not copied).
Result<LoadedScene> load_scene(SketchFile sketch, const PluginPolicy& policy = {});
// Synthesis of a loaded scene's recognized motions (replay timing, the vocabulary's motion
// limits; t = 0 at the first motion point). Fails as synthesize does.
Result<Animation> animate_recognition(const LoadedScene& scene, const Recognition& recognition);
// Adds what synthesis noted about each motion to recognition_json_text's motions (docs/contract.md,
// "recognize --json"): "notes" (["compressed"] when it was) and, for flights, "implied_gravity"
// and "gravity".
void add_playback_notes(RecognitionJsonExtras& extras, const Animation& animation);
// load_scene + recognize + synthesize (replay timing).
struct AnimatedScene {
  LoadedScene scene;
  Recognition recognition;
  Animation animation;
};
Result<AnimatedScene> animate_scene(const SketchFile& sketch, const PluginPolicy& policy = {});

}  // namespace doodle
