// Helpers shared by the subcommands that read one sketch file: argument checks and loading
// with errors reported per docs/contract.md, "Exit status and errors".
#pragma once
#include <doodle/pipeline.hpp>
#include <doodle/placement.hpp>

#include <optional>

#include "cli/command.hpp"

namespace doodle::cli {

// The FILE argument of a command that takes exactly one; reports a usage error otherwise.
std::optional<std::string> single_file_argument(const std::string& command, const Args& args, int& exit_code);

// Reads the sketch file; on failure reports it (exit code in exit_code) and returns nullopt.
std::optional<SketchFile> read_sketch_or_report(const Args& args, const std::string& path, int& exit_code);

// The plugin policy the command line asks for (--allow-plugins).
PluginPolicy plugin_policy(const Args& args);
// Says on stderr what of the vocabulary failed to load (a missing or broken plugin leaves its
// gestures unknown: the user must hear which plugin it was), after what its plugins logged.
void warn_vocabulary_problems(const Vocabulary& vocabulary);
// What the vocabulary's plugins logged while loading, on stderr: "doodle: plugin NAME: message".
// (What they log later, the plugin host prints there itself.)
void print_plugin_messages(const Vocabulary& vocabulary);

// load_scene / animate_scene with the command line's plugin policy; failures are reported (exit
// code in exit_code), what of the vocabulary failed to load is warned about on stderr. The scene
// keeps the sketch (move it in).
std::optional<LoadedScene> load_scene_or_report(const Args& args, const std::string& path, SketchFile sketch,
                                                int& exit_code);
// (A sketch with a scene is refused here: the commands send it to animate_in_scene_or_report.)
std::optional<AnimatedScene> animate_scene_or_report(const Args& args, const std::string& path,
                                                     const SketchFile& sketch, int& exit_code);
// For a sketch with a scene (docs/scene.md): resolves and reads the scene beside the sketch at
// `path`, then back-projects, recognizes and synthesizes; failures are reported as above.
std::optional<AnimatedInScene> animate_in_scene_or_report(const Args& args, const std::string& path,
                                                          const SketchFile& sketch, int& exit_code);

// "WxH" with both in 16..8192.
bool parse_size(const std::string& text, int& width, int& height);
// A positive number option (--fps), or the fallback; reports a usage error when malformed.
std::optional<double> positive_option(const std::string& command, const Args& args, const std::string& name,
                                      double fallback, int& exit_code);

}  // namespace doodle::cli
