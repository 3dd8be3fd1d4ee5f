// `doodle recognize --json FILE`: tokenizes, parses and identifies FILE's motion sketch.
#include <doodle/json_text.hpp>

#include <iomanip>
#include <iostream>

#include "cli/scene_loading.hpp"

namespace doodle::cli {
namespace {

// A sketch drawn over a scene: recognition in the gestures' planes, with each motion's place in
// the scene under "scene" (docs/scene.md).
int recognize_in_scene(const Args& args, const std::string& path, const SketchFile& sketch) {
  int code = kExitOk;
  auto animated = animate_in_scene_or_report(args, path, sketch, code);
  if (!animated) return code;
  const Recognition& recognition = animated->animated.recognition;
  RecognitionJsonExtras extras;
  add_playback_notes(extras, animated->animated.animation);
  add_scene_to_recognition_json(extras, recognition.motions, animated->doodle, animated->placement,
                                animated->animated.animation.start_time());
  if (args.has("--json")) {
    std::cout << recognition_json_text(recognition, animated->animated.scene.vocabulary->name, extras);
    return kExitOk;
  }
  auto print = [](const nlohmann::json& p) { std::cout << p[0].get<double>() << ", " << p[1].get<double>() << ", " << p[2].get<double>(); };
  std::cout << std::fixed << std::setprecision(2);
  for (size_t i = 0; i < recognition.motions.size(); ++i) {
    const Motion& motion = recognition.motions[i];
    const nlohmann::json& scene = extras.motions[i].at("scene");
    std::cout << "  " << std::setw(6) << motion.t0 << " - " << std::setw(6) << motion.t1 << "  " << motion.type
              << "  from ";
    print(scene["start"]);
    std::cout << " to ";
    print(scene["end"]);
    std::cout << "\n";
  }
  return kExitOk;
}

int run(const Args& args) {
  int code = kExitOk;
  auto path = single_file_argument("recognize", args, code);
  if (!path) return code;
  auto sketch = read_sketch_or_report(args, *path, code);
  if (!sketch) return code;
  if (!sketch->scene.empty()) return recognize_in_scene(args, *path, *sketch);
  auto scene = load_scene_or_report(args, *path, std::move(*sketch), code);
  if (!scene) return code;
  Recognition recognition = recognize(scene->motion, *scene->vocabulary, scene->thresholds);
  if (args.has("--json")) {
    // What synthesis noted (a motion compressed to its drawn time, a flight's gravity); a program
    // that does not load is `bake`'s error to report, not recognition's.
    RecognitionJsonExtras extras;
    if (auto animation = animate_recognition(*scene, recognition)) add_playback_notes(extras, *animation);
    std::cout << recognition_json_text(recognition, scene->vocabulary->name, extras);
    return kExitOk;
  }
  std::string word;
  for (const auto& token : recognition.tokens) word.push_back(token.symbol);
  std::cout << "tokens: " << word << "\n";
  for (const auto& motion : recognition.motions) {
    std::cout << std::fixed << std::setprecision(2) << "  " << std::setw(6) << motion.t0 << " - "
              << std::setw(6) << motion.t1 << "  " << motion.type;
    if (motion.direction != Direction::none) std::cout << " (" << to_string(motion.direction) << ")";
    if (motion.rotations > 0) std::cout << " x" << motion.rotations;
    std::cout << "  from " << motion.start.x << " to " << motion.end.x << ", height " << motion.height << "\n";
  }
  return kExitOk;
}

DOODLE_COMMAND({"recognize", "recognize [--json] FILE", "tokenize, parse and identify FILE's motion sketch", {}, &run, {}});

}  // namespace
}  // namespace doodle::cli
