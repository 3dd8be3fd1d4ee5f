// Implementation of the shared sketch-loading helpers of the subcommands.
#include "cli/scene_loading.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <regex>

namespace doodle::cli {

std::optional<std::string> single_file_argument(const std::string& command, const Args& args, int& exit_code) {
  if (args.positional.size() != 1) {
    exit_code = report_usage(command, args.positional.empty() ? "missing FILE" : "expected one FILE");
    return std::nullopt;
  }
  return args.positional[0];
}

std::optional<SketchFile> read_sketch_or_report(const Args& args, const std::string& path, int& exit_code) {
  auto sketch = read_sketch_file(path);
  if (!sketch) {
    // read_sketch_file prefixes the path already; report_error must not repeat it.
    exit_code = report_error(args, "", sketch.error().text());
    return std::nullopt;
  }
  return std::move(sketch.value());
}

std::optional<double> positive_option(const std::string& command, const Args& args, const std::string& name,
                                      double fallback, int& exit_code) {
  if (!args.has(name)) return fallback;
  // A plain decimal number (no hex, no spaces) from a frame every 100 s to 1000 a second: below,
  // a frame's time is no number a BVH or a player can hold (1e-320 frames a second is inf s).
  constexpr double kLowest = 0.01, kHighest = 1000;
  std::string text = args.get(name);
  double value = 0;
  auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() || !std::isfinite(value) ||
      value < kLowest || value > kHighest) {
    exit_code = report_usage(command, name + " must be a number from 0.01 to 1000, not '" + text + "'");
    return std::nullopt;
  }
  return value;
}

PluginPolicy plugin_policy(const Args& args) {
  PluginPolicy policy;
  policy.allow_all = args.has("--allow-plugins");
  return policy;
}

void print_plugin_messages(const Vocabulary& vocabulary) {
  for (const auto& message : vocabulary.plugin_messages) print_diagnostic(message.line());
}

void warn_vocabulary_problems(const Vocabulary& vocabulary) {
  // A plugin's messages first: they were logged before, and often explain, its refusal.
  print_plugin_messages(vocabulary);
  for (const auto& problem : vocabulary.errors) print_diagnostic("warning: " + problem.text());
}

std::optional<LoadedScene> load_scene_or_report(const Args& args, const std::string& path, SketchFile sketch,
                                                int& exit_code) {
  auto scene = load_scene(std::move(sketch), plugin_policy(args));
  if (!scene) {
    exit_code = report_error(args, path, scene.error().text());
    return std::nullopt;
  }
  warn_vocabulary_problems(*scene->vocabulary);
  return std::move(scene.value());
}

std::optional<AnimatedScene> animate_scene_or_report(const Args& args, const std::string& path,
                                                     const SketchFile& sketch, int& exit_code) {
  if (!sketch.scene.empty()) {
    exit_code = report_error(args, path,
                             "scene: this sketch is drawn over a scene (3D), and this command is 2D only; `doodle "
                             "bake`, `recognize`, `render` and `export` place it in its scene");
    return std::nullopt;
  }
  auto animated = animate_scene(sketch, plugin_policy(args));
  if (!animated) {
    exit_code = report_error(args, path, animated.error().text());
    return std::nullopt;
  }
  warn_vocabulary_problems(*animated->scene.vocabulary);
  return std::move(animated.value());
}

std::optional<AnimatedInScene> animate_in_scene_or_report(const Args& args, const std::string& path,
                                                          const SketchFile& sketch, int& exit_code) {
  auto fail = [&](const std::string& message) {
    exit_code = report_error(args, path, message);
    return std::nullopt;
  };
  auto scene_path = resolve_scene_path(path, sketch.scene);
  if (!scene_path) return fail(scene_path.error().text());
  auto scene = read_scene_file(*scene_path);
  if (!scene) return fail("scene: " + scene.error().text());
  auto animated = animate_in_scene(sketch, *scene, plugin_policy(args));
  if (!animated) return fail(animated.error().text());
  warn_vocabulary_problems(*animated->animated.scene.vocabulary);
  return std::move(animated.value());
}

bool parse_size(const std::string& text, int& width, int& height) {
  static const std::regex size(R"((\d{1,5})[xX](\d{1,5}))");
  std::smatch match;
  if (!std::regex_match(text, match, size)) return false;
  width = std::stoi(match[1]);
  height = std::stoi(match[2]);
  return width >= 16 && height >= 16 && width <= 8192 && height <= 8192;
}

}  // namespace doodle::cli
