// Loads a vocabulary directory: vocabulary.json (plugins, thresholds, preset, programs folder),
// the plugins it names and its keyframe programs. What fails is listed, the rest still loads.
#include <doodle/files.hpp>
#include <doodle/json_text.hpp>
#include <doodle/number_range.hpp>
#include <doodle/thresholds.hpp>
#include <doodle/vocabulary.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "vocabulary/gesture_rules.hpp"
#include "vocabulary/plugin_host.hpp"

namespace doodle {
namespace fs = std::filesystem;
namespace {

using nlohmann::json;

// A leg length far outside a character's scales every jump line to nothing or to the sky.
constexpr NumberRange kPresetLegLengthRange{0.05, 10, "m"};
// A rules file (gesture_rules.hpp) of a few hundred declarations is tens of kilobytes.
constexpr size_t kMostRulesBytes = 1u << 20;

// A vocabulary's JSON files are bounded as a sketch file is (a hostile gestures.json of 300 MB
// would otherwise be read whole), and a folder, a pipe or a device is refused unopened.
Result<json> read_json_file(const fs::path& path) {
  auto text = read_text_file(path.string(), SketchLimits{}.max_bytes, "JSON file");
  if (!text) return text.error();
  auto parsed = parse_json_text(*text);
  if (!parsed) return make_error(path.string(), parsed.error().text());
  return parsed;
}

// The folder of the vocabulary `name` on the search path; empty when there is none. Only names
// are looked up (never a path, never the working directory).
fs::path resolve_vocabulary_dir(const std::string& name) {
  if (!is_valid_name(name)) return {};
  std::error_code error;
  for (const auto& dir : vocabulary_search_path()) {
    fs::path candidate = fs::path(dir) / name;
    // Found as `vocab list` finds it: a vocabulary.json that is a pipe or a device is this
    // vocabulary, refused by its reader ("not a regular file"), not "no such vocabulary".
    if (fs::exists(candidate / "vocabulary.json", error)) return candidate;
  }
  return {};
}

// A file or folder that vocabulary.json names inside its own folder: one plain name, no way out.
bool is_plain_file_name(const std::string& name) {
  return !name.empty() && name.size() <= 128 && name != "." && name != ".." &&
         name.find('/') == std::string::npos && name.find('\0') == std::string::npos;
}

// "../<name>/programs": the programs of a sibling vocabulary in the same search folder (the
// example vocabulary shares the human's), which keeps the folder inside what is searched.
bool is_sibling_programs(const std::string& value) {
  const std::string prefix = "../", suffix = "/programs";
  if (value.size() <= prefix.size() + suffix.size() || value.rfind(prefix, 0) != 0 ||
      value.compare(value.size() - suffix.size(), suffix.size(), suffix) != 0)
    return false;
  return is_valid_name(value.substr(prefix.size(), value.size() - prefix.size() - suffix.size()));
}

// Loads the plugin `name` for the vocabulary if policy allows: bundled modules always, others
// only once approved. What is waiting for approval is listed, and said as an error too.
void load_named_plugin(Vocabulary& vocabulary, const std::string& name, const std::string& file,
                       const PluginPolicy& policy, std::vector<std::string>& taken) {
  if (!is_valid_name(name)) {
    vocabulary.errors.push_back(make_error(file, "plugins: \"" + name +
                                                     "\" is not a plugin name (letters, digits, '_' and '-'): "
                                                     "plugins are named and found on the plugin path, never given by path"));
    return;
  }
  auto module = find_plugin_module(name);
  if (!module) {
    vocabulary.errors.push_back(module.error());
    return;
  }
  // Opened once: what is approved by its hash is what the trial and dlopen load (ModuleFile).
  auto opened = ModuleFile::open(*module);
  if (!opened) {
    vocabulary.errors.push_back(opened.error());
    return;
  }
  bool approved = is_bundled_plugin(*module) || policy.allow_all ||
                  std::find(policy.approved.begin(), policy.approved.end(), *module) != policy.approved.end() ||
                  (policy.use_stored_approvals && module_is_approved(*module, opened->fd()));
  if (!approved) {
    vocabulary.unapproved_plugins.push_back({name, *module});
    vocabulary.errors.push_back(make_error(*module, "plugin '" + name +
                                                        "' is not bundled with doodle and not approved: a plugin is a "
                                                        "program; approve it in the editor, or pass --allow-plugins"));
    return;
  }
  PluginLoadResult loaded = load_plugin_file(*module, taken, {}, opened->fd());
  for (auto& e : loaded.errors) vocabulary.errors.push_back(std::move(e));
  for (auto& m : loaded.messages) vocabulary.plugin_messages.push_back(std::move(m));
  if (loaded.plugin) vocabulary.loaded_plugins.push_back(std::move(loaded.plugin));
  if (!loaded.path.empty()) vocabulary.plugin_paths.push_back(loaded.path);
  for (auto& motion : loaded.motions) {
    taken.push_back(motion->name);
    vocabulary.motions.push_back(std::move(motion));
  }
}

void load_thresholds(Vocabulary& vocabulary, const json& thresholds, const std::string& file) {
  if (!thresholds.is_object()) {
    vocabulary.errors.push_back(make_error(file, "thresholds: must be an object of name: number"));
    return;
  }
  for (auto& [name, value] : thresholds.items()) {
    const ThresholdInfo* info = find_threshold(name);
    std::string where = file + ": thresholds." + name;
    if (!info) {
      vocabulary.errors.push_back(make_error(where, "unknown threshold (see `doodle vocab show` for the names)"));
      continue;
    }
    // The table's range is the one the inspector's slider offers too.
    auto v = read_number(value, NumberRange{info->min, info->max}, where);
    if (!v) {
      vocabulary.errors.push_back(make_error(where, v.error().message + "; the default is kept"));
      continue;
    }
    info->set(vocabulary, *v);
  }
  // Each value may lie within its range and still cross another's: such a pair goes back to its
  // defaults, both, since which of the two was meant is not known.
  const Vocabulary defaults;
  for (const ThresholdOrder* order : misordered_thresholds(vocabulary)) {
    const ThresholdInfo* lower = find_threshold(order->lower);
    const ThresholdInfo* upper = find_threshold(order->upper);
    std::ostringstream message;
    message << order->lower << " (" << lower->get(vocabulary) << ") must not exceed " << order->upper << " ("
            << upper->get(vocabulary) << "): " << order->why << "; both defaults are kept";
    vocabulary.errors.push_back(make_error(file + ": thresholds", message.str()));
    lower->set(vocabulary, lower->get(defaults));
    upper->set(vocabulary, upper->get(defaults));
  }
}

// Loads the programs of one folder; a program already loaded from an earlier folder is kept.
void load_programs(Vocabulary& vocabulary, const fs::path& dir) {
  std::error_code error;
  if (!fs::is_directory(dir, error)) {
    vocabulary.errors.push_back(make_error(dir.string(), "programs folder not found"));
    return;
  }
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir, error))
    if (entry.path().extension() == ".json") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const auto& file : files) {
    auto program = read_json_file(file);
    if (!program) {
      vocabulary.errors.push_back(program.error());
      continue;
    }
    if (!vocabulary.programs.contains(file.stem().string()))
      vocabulary.programs[file.stem().string()] = std::move(program.value());
  }
}

// gestures.json: {"gestures": [{"motion": NAME, "caption": TEXT, "strokes": [[[x, y, t], ...], ...]}]}.
// A missing file is not an error (a vocabulary without a gesture sheet); a broken entry is skipped.
void load_gesture_examples(Vocabulary& vocabulary, const fs::path& file, bool named) {
  std::error_code error;
  if (!fs::exists(file, error)) {
    if (named) vocabulary.errors.push_back(make_error(file.string(), "gestures file not found"));
    return;
  }
  auto root = read_json_file(file);
  if (!root) {
    vocabulary.errors.push_back(root.error());
    return;
  }
  if (!root->is_object() || !root->contains("gestures") || !(*root)["gestures"].is_array()) {
    vocabulary.errors.push_back(make_error(file.string(), "must be an object with a \"gestures\" array"));
    return;
  }
  const json& list = (*root)["gestures"];
  for (size_t i = 0; i < list.size(); ++i) {
    std::string where = "gestures[" + std::to_string(i) + "]";
    const json& item = list[i];
    if (!item.is_object() || !item.contains("motion") || !item["motion"].is_string()) {
      vocabulary.errors.push_back(make_error(file.string(), where + ": needs \"motion\": a motion name"));
      continue;
    }
    if (!is_valid_name(item["motion"].get<std::string>())) {
      vocabulary.errors.push_back(make_error(file.string(), where + ".motion: " + dump_json(item["motion"]) +
                                                                " is not a motion name (letters, digits, '_' and '-')"));
      continue;
    }
    auto strokes = parse_motion_strokes(item.value("strokes", json()), where + ".strokes");
    if (!strokes) {
      vocabulary.errors.push_back(make_error(file.string(), strokes.error().text()));
      continue;
    }
    GestureExample example;
    example.motion = item["motion"].get<std::string>();
    if (item.contains("caption") && item["caption"].is_string()) example.caption = item["caption"].get<std::string>();
    example.strokes = std::move(strokes.value());
    vocabulary.gesture_examples.push_back(std::move(example));
  }
}

// "leave_out": motions of the listed plugins this vocabulary does without (the mech-bot's gaits
// take the drawings of some human motions, and it has no arms for others). A name no plugin
// registered is an error with its place; the others still go.
void leave_out_motions(Vocabulary& vocabulary, const json& root, const std::string& file) {
  if (!root.contains("leave_out")) return;
  const json& names = root["leave_out"];
  if (!names.is_array()) {
    vocabulary.errors.push_back(make_error(file, "leave_out: must be a list of motion names"));
    return;
  }
  for (size_t i = 0; i < names.size(); ++i) {
    std::string where = file + ": leave_out[" + std::to_string(i) + "]";
    if (!names[i].is_string()) {
      vocabulary.errors.push_back(make_error(where, names[i].dump() + " is not a motion name"));
      continue;
    }
    const std::string name = names[i].get<std::string>();
    auto& motions = vocabulary.motions;
    auto found = std::find_if(motions.begin(), motions.end(), [&](const auto& m) { return m->name == name; });
    if (found == motions.end() || (*found)->plugin == "builtin") {
      vocabulary.errors.push_back(make_error(where, "'" + name + "' is no motion of the vocabulary's plugins"));
      continue;
    }
    motions.erase(found);
    vocabulary.left_out.push_back(name);
  }
}

void add_builtin_motions(Vocabulary& vocabulary) {
  // `stand` is not drawn with tokens but with a pause, so the host itself provides it.
  auto stand = std::make_shared<RegisteredMotion>();
  stand->name = "stand";
  stand->plugin = "builtin";
  stand->program = "stand";
  stand->summary = "the pen held still (or lifted) for more than stand_pause";
  vocabulary.motions.push_back(std::move(stand));
}


Result<std::shared_ptr<Vocabulary>> load_vocabulary_at(const fs::path& dir, const PluginPolicy& policy) {
  fs::path file = dir / "vocabulary.json";
  auto root = read_json_file(file);
  if (!root) return root.error();
  if (!root->is_object()) return make_error(file.string(), "must be a JSON object");
  auto vocabulary = std::make_shared<Vocabulary>();
  std::error_code error;
  vocabulary->path = fs::weakly_canonical(dir, error).string();
  vocabulary->bundled = lies_directly_in(dir.string(), bundled_vocabulary_dirs());
  // A string field of vocabulary.json, or the fallback with an error when it is something else.
  auto text_field = [&](const char* key, std::string fallback) {
    if (!root->contains(key)) return fallback;
    if ((*root)[key].is_string()) return (*root)[key].get<std::string>();
    vocabulary->errors.push_back(make_error(file.string(), std::string(key) + ": must be a string"));
    return fallback;
  };
  vocabulary->name = text_field("name", dir.filename().string());
  vocabulary->character_preset = text_field("character", "human");
  if (!is_valid_name(vocabulary->character_preset)) {
    vocabulary->errors.push_back(make_error(file.string(), "character: not a preset name"));
    vocabulary->character_preset = "human";
  }
  std::string kind = text_field("kind", vocabulary->character_preset);
  if (kind == "mechbot") vocabulary->kind = CharacterKind::mechbot;
  else if (kind == "human") vocabulary->kind = CharacterKind::human;
  else vocabulary->errors.push_back(make_error(file.string(), "kind: '" + kind + "' is not human or mechbot"));
  if (root->contains("thresholds")) load_thresholds(*vocabulary, (*root)["thresholds"], file.string());
  if (root->contains("preset_leg_length")) {
    auto leg = read_number((*root)["preset_leg_length"], kPresetLegLengthRange, file.string() + ": preset_leg_length");
    if (leg) vocabulary->preset_leg_length = *leg;
    else vocabulary->errors.push_back(make_error(leg.error().where, leg.error().message + "; 0.84 is kept"));
  }
  if (root->contains("feet_apart_after") && (*root)["feet_apart_after"].is_array())
    for (const auto& name : (*root)["feet_apart_after"])
      if (name.is_string()) vocabulary->feet_apart_after.push_back(name.get<std::string>());

  add_builtin_motions(*vocabulary);
  std::vector<std::string> taken{"stand", "unknown"};
  const json plugins = root->value("plugins", json::array());
  if (!plugins.is_array()) vocabulary->errors.push_back(make_error(file.string(), "plugins: must be an array of names"));
  for (const auto& plugin : plugins.is_array() ? plugins : json::array()) {
    if (!plugin.is_string()) {
      vocabulary->errors.push_back(make_error(file.string(), "plugins: " + dump_json(plugin) + " is not a name"));
      continue;
    }
    std::string name = plugin.get<std::string>();
    vocabulary->plugin_names.push_back(name);
    load_named_plugin(*vocabulary, name, file.string(), policy, taken);
  }
  leave_out_motions(*vocabulary, *root, file.string());
  // A motion left out gives its name up: a rule may take it (and its drawings).
  std::erase_if(taken, [&](const std::string& name) {
    return std::find(vocabulary->left_out.begin(), vocabulary->left_out.end(), name) != vocabulary->left_out.end();
  });
  // "rules": gestures declared as data (default rules.json, when there is one), after the plugins'.
  bool rules_named = root->contains("rules") && (*root)["rules"].is_string();
  std::string rules = rules_named ? (*root)["rules"].get<std::string>() : "rules.json";
  if (root->contains("rules") && !rules_named)
    vocabulary->errors.push_back(make_error(file.string(), "rules: must be a file name in the vocabulary's folder"));
  else if (!is_plain_file_name(rules))
    vocabulary->errors.push_back(make_error(file.string(), "rules: \"" + rules + "\" is not a file name in the vocabulary's folder"));
  else if (std::error_code missing; rules_named || fs::exists(dir / rules, missing)) {
    auto text = read_text_file((dir / rules).string(), kMostRulesBytes, "rules file");
    if (text) add_rule_motions(*vocabulary, parse_gesture_rules(*text, (dir / rules).string()), taken);
    else vocabulary->errors.push_back(text.error());
  }
  // "programs": one folder, or a list of them, the first to hold a program giving it (a
  // vocabulary's own programs before those it borrows from a sibling).
  json folders = root->contains("programs") ? (*root)["programs"] : json("programs");
  if (folders.is_string()) folders = json::array({folders});
  if (!folders.is_array() || folders.empty()) {
    vocabulary->errors.push_back(make_error(file.string(), "programs: must be a folder name or a list of them"));
    folders = json::array({"programs"});
  }
  const bool listed = root->contains("programs") && (*root)["programs"].is_array();
  for (size_t i = 0; i < folders.size(); ++i) {
    std::string where = listed ? "programs[" + std::to_string(i) + "]" : "programs";
    std::string programs = folders[i].is_string() ? folders[i].get<std::string>() : folders[i].dump();
    if (folders[i].is_string() && (is_plain_file_name(programs) || is_sibling_programs(programs))) load_programs(*vocabulary, dir / programs);
    else vocabulary->errors.push_back(make_error(file.string(), where + ": \"" + programs + "\" is not a folder name in the vocabulary's folder (or ../NAME/programs)"));
  }
  bool gestures_named = root->contains("gestures") && (*root)["gestures"].is_string();
  std::string gestures = gestures_named ? (*root)["gestures"].get<std::string>() : "gestures.json";
  if (is_plain_file_name(gestures)) load_gesture_examples(*vocabulary, dir / gestures, gestures_named);
  else vocabulary->errors.push_back(make_error(file.string(), "gestures: \"" + gestures + "\" is not a file name in the vocabulary's folder"));
  vocabulary->threshold_values = threshold_values(*vocabulary);
  return vocabulary;
}

}  // namespace

Result<std::shared_ptr<Vocabulary>> load_vocabulary(const std::string& name, const PluginPolicy& policy) {
  if (!is_valid_name(name))
    return make_error(name, "not a vocabulary name (letters, digits, '_' and '-'); vocabularies are found by name on "
                            "the search path, never by path");
  fs::path dir = resolve_vocabulary_dir(name);
  if (dir.empty()) {
    std::string names;
    for (const auto& n : list_vocabularies()) names += (names.empty() ? "" : ", ") + n;
    return make_error(name, "no such vocabulary (found: " + (names.empty() ? std::string("none") : names) + ")");
  }
  return load_vocabulary_at(dir, policy);
}

Result<std::shared_ptr<Vocabulary>> load_vocabulary_directory(const std::string& dir, const PluginPolicy& policy) {
  return load_vocabulary_at(fs::path(dir), policy);
}

Result<CharacterSketch> load_preset_character(const Vocabulary& vocabulary, const std::string& preset) {
  // A preset lives in the vocabulary of that name: vocabularies/<preset>/character.json.
  fs::path file;
  std::error_code error;
  if (preset == vocabulary.character_preset && fs::exists(fs::path(vocabulary.path) / "character.json", error)) {
    file = fs::path(vocabulary.path) / "character.json";
  } else {
    fs::path dir = resolve_vocabulary_dir(preset);
    if (dir.empty() || !fs::exists(dir / "character.json", error))
      return make_error("character.preset", "no preset character named '" + preset + "'");
    file = dir / "character.json";
  }
  auto root = read_json_file(file);
  if (!root) return root.error();
  std::string text = dump_json(json{{"format", "motion-doodle"}, {"version", 1}, {"character", *root}});
  auto sketch = parse_sketch(text);
  if (!sketch) return make_error(file.string(), sketch.error().text());
  return sketch->character;
}

RecognitionThresholds scaled_for_character(const RecognitionThresholds& thresholds, double leg_length,
                                           double preset_leg_length) {
  RecognitionThresholds scaled = thresholds;
  if (leg_length > 0 && preset_leg_length > 0) {
    double factor = leg_length / preset_leg_length;
    scaled.h_walk *= factor;
    scaled.d_maxstep *= factor;
  }
  return scaled;
}

}  // namespace doodle
