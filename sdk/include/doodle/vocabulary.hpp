// A vocabulary directory (vocabularies/<name>/vocabulary.json): which plugins to load, the
// thresholds, the character preset and the keyframe programs. Loading never throws: what fails
// is listed in `errors` with its file and reason, and everything else still loads.
#pragma once
#include <doodle/character.hpp>
#include <doodle/diagnostics.hpp>
#include <doodle/motion_limits.hpp>
#include <doodle/recognizer.hpp>
#include <doodle/scene_thresholds.hpp>
#include <doodle/sketch.hpp>

#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace doodle {

// How one motion is drawn, as data (gestures.json): the doodle a learner copies, shown on the
// gesture sheet and in docs/vocabulary.md. `strokes` may hold gestures before the one shown (a
// leap needs a walking step first); the example is the last motion named `motion`.
struct GestureExample {
  std::string motion;
  std::string caption;
  std::vector<TimedStroke> strokes;
};

// A message a plugin logged while it loaded (doodle_host::log or the "doodle.log" extension).
struct PluginMessage {
  enum class Severity { info, warning, error };
  std::string plugin;  // the plugin's name
  std::string module;  // its shared module
  Severity severity = Severity::info;
  std::string text;    // one line
  // "plugin NAME: text", with "warning: " or "error: " before the text when it is one.
  std::string line() const;
};

// A plugin that was found but not loaded because nobody approved it yet.
struct PluginRequest {
  std::string plugin;  // its name in vocabulary.json
  std::string path;    // the module that would be loaded
};

// A loaded vocabulary: what recognition reads of it (MotionVocabulary: thresholds, motions, feet
// apart after), and the rest, which the character, synthesis and scene stages and the editor read.
struct Vocabulary : MotionVocabulary {
  std::string name;
  std::string path;               // the directory
  bool bundled = false;           // one of the vocabularies installed with doodle
  std::string character_preset;   // "human" or "mechbot": the preset of this vocabulary
  CharacterKind kind = CharacterKind::human;
  CharacterThresholds character_thresholds;
  MotionLimits motion_limits;  // how fast synthesis may move the body (motion_limits.hpp)
  SceneThresholds scene_thresholds;  // sketching over a 3D scene (scene_thresholds.hpp)
  std::map<std::string, double> threshold_values;  // every threshold by name, as loaded
  std::vector<std::string> plugin_names;
  std::vector<std::string> left_out;               // motions its plugins registered that it does without
  std::vector<std::string> plugin_paths;           // resolved shared modules that loaded
  std::vector<std::shared_ptr<LoadedPlugin>> loaded_plugins;  // one per plugin whose init succeeded
  std::vector<PluginMessage> plugin_messages;      // what the plugins logged while loading, in order
  std::vector<PluginRequest> unapproved_plugins;        // found, waiting for the user's approval
  nlohmann::json programs = nlohmann::json::object();  // staged keyframe programs by name
  double preset_leg_length = 0.84;                 // leg length h_walk and d_maxstep are given for
  std::vector<GestureExample> gesture_examples;    // from "gestures" (default gestures.json), in file order
  std::vector<Diagnostic> errors;  // what failed to load (where = file)
};

// Where vocabularies and plugins are searched, first match wins; never the working directory:
// $DOODLE_VOCABULARY_PATH (colon-separated), the user's vocabularies
// ($XDG_DATA_HOME/doodle/vocabularies, default ~/.local/share/doodle/vocabularies), then the bundled
// ones. Plugins: $DOODLE_PLUGIN_PATH, $XDG_DATA_HOME/doodle/plugins, then the bundled ones.
std::vector<std::string> vocabulary_search_path();
std::vector<std::string> plugin_search_path();
// The folders that came with doodle, whose contents are ours and trusted. An installed doodle
// (P/bin/doodle with P/share/doodle beside it) has only its own: P/share/doodle/vocabularies and
// P/lib/doodle/plugins. Run from a build tree: the source tree's vocabularies/ and the build's
// lib/doodle/plugins.
std::vector<std::string> bundled_vocabulary_dirs();
std::vector<std::string> bundled_plugin_dirs();
// A bundled data folder by name ("vocabularies", "examples"): P/share/doodle/NAME when installed,
// else the source tree's NAME/; "" when it is not there.
std::string bundled_data_dir(const std::string& name);

// Names of the vocabularies found on the search path.
std::vector<std::string> list_vocabularies();

// A plugin is code: one from outside the bundled plugin folder loads only once the user approved
// it (the editor asks and remembers; the CLI takes --allow-plugins). Approvals are kept in
// $XDG_CONFIG_HOME/doodle/approved-plugins.json (default ~/.config), each for one module file
// as it was (path, size and modification time): a module replaced since is asked about again.
struct PluginPolicy {
  bool allow_all = false;                // load every plugin found (the CLI's --allow-plugins)
  bool use_stored_approvals = true;      // honour approved-plugins.json
  std::vector<std::string> approved;     // module paths approved for this load
};

// The approvals store (approved-plugins.json): is this module approved, and approve one.
bool plugin_is_approved(const std::string& module_path);
Result<bool> approve_plugin(const std::string& module_path);

// Loads a vocabulary by name (letters, digits, '_' and '-', see is_valid_name) from the search
// path. Fails only when the name is not a name, no such vocabulary exists or its vocabulary.json
// is unreadable; broken plugins and data are listed in Vocabulary::errors, plugins waiting for
// approval in Vocabulary::unapproved_plugins.
Result<std::shared_ptr<Vocabulary>> load_vocabulary(const std::string& name, const PluginPolicy& policy = {});
// Loads the vocabulary in a folder the caller chose itself (tests, tools): never pass a path read
// from a data file. Plugins are still found by name on the plugin path only.
Result<std::shared_ptr<Vocabulary>> load_vocabulary_directory(const std::string& dir, const PluginPolicy& policy = {});

// The preset character's sketch (vocabularies/<preset>/character.json) as link strokes.
Result<CharacterSketch> load_preset_character(const Vocabulary& vocabulary, const std::string& preset);

// Scales h_walk and d_maxstep by the character's leg length relative to the preset's.
RecognitionThresholds scaled_for_character(const RecognitionThresholds& thresholds,
                                           double leg_length, double preset_leg_length);

}  // namespace doodle
