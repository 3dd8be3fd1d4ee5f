// Loads a vocabulary directory: vocabulary.json (plugins, thresholds, preset, programs folder),
// the plugins it names and its keyframe programs. What fails is listed, the rest still loads.
#include <doodle/thresholds.hpp>
#include <doodle/vocabulary.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "vocabulary/plugin_host.hpp"

namespace doodle {
namespace fs = std::filesystem;
namespace {

using nlohmann::json;

Result<json> read_json_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return make_error(path.string(), "cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  try {
    return json::parse(text.str());
  } catch (const json::parse_error& error) {
    return make_error(path.string(), std::string("invalid JSON: ") + error.what());
  }
}

fs::path resolve_vocabulary_dir(const std::string& name_or_path) {
  std::error_code error;
  if (name_or_path.find('/') != std::string::npos || fs::exists(fs::path(name_or_path) / "vocabulary.json", error))
    return fs::path(name_or_path);
  for (const auto& dir : vocabulary_search_path()) {
    fs::path candidate = fs::path(dir) / name_or_path;
    if (fs::exists(candidate / "vocabulary.json", error)) return candidate;
  }
  return {};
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
    if (!value.is_number()) {
      vocabulary.errors.push_back(make_error(where, "not a number"));
      continue;
    }
    double v = value.get<double>();
    if (!(v >= info->min && v <= info->max)) {
      std::ostringstream message;
      message << v << " is outside " << info->min << " .. " << info->max << "; the default is kept";
      vocabulary.errors.push_back(make_error(where, message.str()));
      continue;
    }
    info->set(vocabulary, v);
  }
}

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

void add_builtin_motions(Vocabulary& vocabulary) {
  // `stand` is not drawn with tokens but with a pause, so the host itself provides it.
  auto stand = std::make_shared<RegisteredMotion>();
  stand->name = "stand";
  stand->plugin = "builtin";
  stand->program = "stand";
  stand->summary = "the pen held still (or lifted) for more than stand_pause";
  vocabulary.motions.push_back(std::move(stand));
}

}  // namespace

Result<std::shared_ptr<Vocabulary>> load_vocabulary(const std::string& name_or_path) {
  fs::path dir = resolve_vocabulary_dir(name_or_path);
  if (dir.empty()) {
    std::string names;
    for (const auto& n : list_vocabularies()) names += (names.empty() ? "" : ", ") + n;
    return make_error(name_or_path, "no such vocabulary (found: " + (names.empty() ? std::string("none") : names) + ")");
  }
  fs::path file = dir / "vocabulary.json";
  auto root = read_json_file(file);
  if (!root) return root.error();
  if (!root->is_object()) return make_error(file.string(), "must be a JSON object");
  auto vocabulary = std::make_shared<Vocabulary>();
  std::error_code error;
  vocabulary->path = fs::weakly_canonical(dir, error).string();
  vocabulary->name = root->value("name", dir.filename().string());
  vocabulary->character_preset = root->value("character", std::string("human"));
  std::string kind = root->value("kind", vocabulary->character_preset);
  if (kind == "mechbot") vocabulary->kind = CharacterKind::mechbot;
  else if (kind == "human") vocabulary->kind = CharacterKind::human;
  else vocabulary->errors.push_back(make_error(file.string(), "kind: '" + kind + "' is not human or mechbot"));
  if (root->contains("thresholds")) load_thresholds(*vocabulary, (*root)["thresholds"], file.string());
  if (root->contains("preset_leg_length") && (*root)["preset_leg_length"].is_number())
    vocabulary->preset_leg_length = (*root)["preset_leg_length"].get<double>();
  if (root->contains("feet_apart_after") && (*root)["feet_apart_after"].is_array())
    for (const auto& name : (*root)["feet_apart_after"])
      if (name.is_string()) vocabulary->feet_apart_after.push_back(name.get<std::string>());

  add_builtin_motions(*vocabulary);
  std::vector<std::string> taken{"stand", "unknown"};
  const json plugins = root->value("plugins", json::array());
  if (!plugins.is_array()) vocabulary->errors.push_back(make_error(file.string(), "plugins: must be an array of names"));
  for (const auto& plugin : plugins.is_array() ? plugins : json::array()) {
    if (!plugin.is_string()) {
      vocabulary->errors.push_back(make_error(file.string(), "plugins: " + plugin.dump() + " is not a name"));
      continue;
    }
    std::string name = plugin.get<std::string>();
    vocabulary->plugin_names.push_back(name);
    PluginLoadResult loaded = name.find('/') != std::string::npos
                                  ? load_plugin_file((dir / name).string(), taken)
                                  : load_plugin(name, taken);
    for (auto& e : loaded.errors) vocabulary->errors.push_back(std::move(e));
    if (!loaded.path.empty()) vocabulary->plugin_paths.push_back(loaded.path);
    for (auto& motion : loaded.motions) {
      taken.push_back(motion->name);
      vocabulary->motions.push_back(std::move(motion));
    }
  }
  load_programs(*vocabulary, dir / root->value("programs", std::string("programs")));
  bool gestures_named = root->contains("gestures") && (*root)["gestures"].is_string();
  load_gesture_examples(*vocabulary, dir / (gestures_named ? (*root)["gestures"].get<std::string>() : "gestures.json"),
                        gestures_named);
  vocabulary->threshold_values = threshold_values(*vocabulary);
  return vocabulary;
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
  std::string text = json{{"format", "motion-doodle"}, {"version", 1}, {"character", *root}}.dump();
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
