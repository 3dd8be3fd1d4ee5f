// A vocabulary directory (vocabularies/<name>/vocabulary.json): which plugins to load, the
// thresholds, the character preset and the keyframe programs. Loading never throws: what fails
// is listed in `errors` with its file and reason, and everything else still loads.
#pragma once
#include <doodle/character.hpp>
#include <doodle/diagnostics.hpp>
#include <doodle/motion_limits.hpp>
#include <doodle/scene_thresholds.hpp>
#include <doodle/sketch.hpp>
#include <doodle/tokenizer.hpp>

#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace doodle {

struct RegisteredMotion;  // defined in recognizer.hpp
// A plugin whose init succeeded (sdk/src/vocabulary/plugin_host.cpp). Held by the vocabulary that
// loaded it, its copies and its motions; the last of them to go calls the plugin's deinit.
struct LoadedPlugin;

// The thresholds of recognition for one vocabulary; names match vocabulary.json "thresholds".
struct RecognitionThresholds {
  TokenizerThresholds tokenizer;
  double h_walk = 0.40;           // jump line above the ground (metres, for the preset's legs)
  double d_maxstep = 1.00;        // longest walking step
  double stand_pause = 0.5;       // pen still this long: the character stands
  double hold_window = 0.1;       // the pen counts as held (for stand_pause) where it moves less
  double hold_radius = 0.004;     // than this in hold_window: the slow end of one stroke and the
                                  // slow start of the next are not part of the stand
  double tremor_window = 0.25;    // where a held pen trembles, its position averaged over this (s)
  double tiptoe_alpha = 0.35;     // apex ratio below this: tip-toe
  double stomp_alpha = 0.65;      // apex ratio above this: stomp walk
  double apex_band = 0.002;       // the apex is placed within the stretch around the highest point
                                  // within this of its height, dividing it as it divides the word
                                  // (a low arc's top is a long plateau of equal pixel rows on a
                                  // mouse: its first point is too early)
  double ground_tolerance = 0.08; // the pen within this of y = 0 counts as on the ground
  double min_clearance = 0.0;     // jumps whose start/end lack clearance get a vertical offset
  double loop_min_backtrack = 0.025; // a curl must turn back in x by this much to be a loop
  double loop_heading_back = 0.6;   // ... while heading back: backtrack >= this * the chord since
                                    // the pen was farthest (a retraced up-and-down stroke is not a loop)
  double loop_min_net_turning = 0.2; // a lone loop turns the pen net this much (turns) beyond the arc
  double base_max_against_deg = 90; // the loops' sense: an arc's own turning (start to end tangent)
                                    // seeming to turn against its travel by more than this is taken
                                    // the travel's way round (a steep arc's ends are half a turn apart)
  double corner_turn_deg = 50;      // a junction where the pen turns this much (over corner_reach
  double corner_reach = 0.02;       // metres each side) is a corner, even if the tokenizer split there
                                    // for another reason (the top of an inverted V), when both
  double nearly_straight_bow = 0.05; // sides bow less than this (|area| / chord^2)
  double corner_wide_turn_deg = 75; // a junction turning this much over corner_wide_reach each
  double corner_wide_reach = 0.03;  // metres of path each side, and corner_concentration of the
  double corner_concentration = 0.7; // turn between its sides' chords (at least 80 degrees for a V),
                                    // is a corner however its sides bow (a shaky or pixelated
                                    // inverted V): the tangent turns within a short stretch, where a
                                    // rounded step's top turns a little all the way along
  double top_corner_depth = 0.1;    // a sharp corner of the structure pass (sharp_turn_deg within
                                    // sharp_turn_reach, straight sides) no deeper than this * the
                                    // height below the apex is a corner of the top (where a shaky
                                    // V's tokens need not meet); tremor's kinks lie far lower
  // The structure pass (words.cpp, measure_structure): the word's path walked with dividers.
  double structure_spacing = 0.01;   // the dividers' spacing (m)
  double sharp_turn_deg = 75;        // turning this much between the chords sharp_turn_reach before
  double sharp_turn_reach = 0.02;    // and after a point (m) is a sharp corner; the tangent is the chord twice that
  double sharp_turn_one_side_deg = 90;  // ... where both sides run nearly straight, or one for a turn this sharp
  double turning_run_deg = 45;       // turning one way this much before turning back is a run
  double arc_max_sharp_corners = 1;  // an arc and its loops (steps, jumps, flips) are smooth: at most this many sharp corners
  double figure_max_sharp_corners = 3;  // a flat top, a dip or a low loop (butterfly, handspring, moonwalk): at most this many
  double curl_max_turning_runs = 5;  // loops, dips and flat tops turn back and forth at most this often
  double min_gesture_length = 0.08; // a lone token shorter than this that fits nothing is a tick, not a gesture
  // Live reading (recognizer.cpp, read_provisionally): when the pen comes down to the ground the
  // open word is read from the tokens so far, at up to this many points of each visit to it ...
  double provisional_attempts = 3;
  double provisional_end_tolerance = 0.35; // ... and it stands when the final word ends within this (s)
  double provisional_max_points = 4096;    // a tail longer than this is not read early (bounds the work)
  double step_min_height = 0.03;    // arcs lower than this are not steps (noise on a shuffle)
  double flat_top_fraction = 0.4;   // an airborne arc staying within flat_top_band of its height
  double flat_top_band = 0.05;      // below its (levelled) top for this fraction of its length has
                                    // a flat top (butterfly); a round top, however broad, stays
                                    // there for under a third
  double low_dip_fraction = 0.5;  // a junction lower than this * the arc before it (and * h_walk) ends a word
  double in_place_max = 0.15;     // words travelling less than this are done in place
  double word_pause = 0.25;       // a pause this long on the ground ends a word (shuffles)
};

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

struct Vocabulary {
  std::string name;
  std::string path;               // the directory
  bool bundled = false;           // one of the vocabularies installed with doodle
  std::string character_preset;   // "human" or "mechbot": the preset of this vocabulary
  CharacterKind kind = CharacterKind::human;
  RecognitionThresholds thresholds;
  CharacterThresholds character_thresholds;
  MotionLimits motion_limits;  // how fast synthesis may move the body (motion_limits.hpp)
  SceneThresholds scene_thresholds;  // sketching over a 3D scene (scene_thresholds.hpp)
  std::map<std::string, double> threshold_values;  // every threshold by name, as loaded
  std::vector<std::string> plugin_names;
  std::vector<std::string> plugin_paths;           // resolved shared modules that loaded
  std::vector<std::shared_ptr<LoadedPlugin>> loaded_plugins;  // one per plugin whose init succeeded
  std::vector<PluginMessage> plugin_messages;      // what the plugins logged while loading, in order
  std::vector<PluginRequest> unapproved_plugins;        // found, waiting for the user's approval
  nlohmann::json programs = nlohmann::json::object();  // staged keyframe programs by name
  std::vector<std::shared_ptr<const RegisteredMotion>> motions;  // from the plugins, in load order
  std::vector<std::string> feet_apart_after;       // motions that end with the feet apart (a jump after them is a leap)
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
