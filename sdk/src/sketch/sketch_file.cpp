// Reader and writer of sketch files (docs/contract.md "Sketch files", version 1). The reader checks
// every value and names its JSON place; hostile input is bounded before it is parsed.
#include <doodle/files.hpp>
#include <doodle/json_text.hpp>
#include <doodle/sketch.hpp>

#include "sketch/plain_sketch.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <new>
#include <sstream>
#include <tuple>

namespace doodle {
namespace {

using nlohmann::json;

std::string index_path(const std::string& base, size_t index) {
  return base + "[" + std::to_string(index) + "]";
}

struct StrokeReader {
  const SketchLimits& limits;
  size_t points_seen = 0;

  // Reads [[x, y], ...] or [[x, y, t], ...]; require_time demands the t.
  Result<TimedStroke> read(const json& value, const std::string& where, bool require_time,
                           bool& saw_time) {
    if (!value.is_array()) return make_error(where, "a stroke must be an array of points");
    TimedStroke stroke;
    stroke.reserve(value.size());
    for (size_t i = 0; i < value.size(); ++i) {
      std::string place = index_path(where, i);
      const json& point = value[i];
      if (!point.is_array()) return make_error(place, "a point must be an array [x, y" +
                                                          std::string(require_time ? ", t]" : "] or [x, y, t]"));
      if (point.size() != 2 && point.size() != 3)
        return make_error(place, "a point has 2 or 3 numbers, this one has " + std::to_string(point.size()));
      if (require_time && point.size() != 3) return make_error(place, "a motion point needs [x, y, t]");
      double coords[3] = {0, 0, 0};
      for (size_t k = 0; k < point.size(); ++k) {
        if (!point[k].is_number()) return make_error(place, std::string("not a number: ") + "xyt"[k]);
        double v = point[k].get<double>();
        if (!std::isfinite(v)) return make_error(place, std::string("not a finite number: ") + "xyt"[k]);
        double bound = k == 2 ? limits.max_abs_time : limits.max_abs_coordinate;
        if (std::abs(v) > bound) {
          std::ostringstream message;
          message << "xyt"[k] << " = " << v << " is out of range (|" << "xyt"[k] << "| <= " << bound << ")";
          return make_error(place, message.str());
        }
        coords[k] = v;
      }
      if (point.size() == 3) saw_time = true;
      if (++points_seen > limits.max_points)
        return make_error(place, "too many points (more than " + std::to_string(limits.max_points) + ")");
      stroke.push_back({coords[0], coords[1], coords[2]});
    }
    return stroke;
  }
};

// "character.follow": the annotations that lag ([{"stroke": 8, "stiffness": 40, "damping": 6}]).
// Whether a stroke is an annotation depends on the character's kind, which the skeleton knows
// (follow_annotations); here each entry names an existing stroke, once, with numbers in range.
Result<std::vector<StrokeFollow>> read_follow(const json& value, size_t stroke_count) {
  const std::string base = "character.follow";
  if (!value.is_array())
    return make_error(base, "must be an array of {\"stroke\": N, \"stiffness\": S, \"damping\": D}");
  if (value.size() > kMaxFollowingAnnotations)
    return make_error(base, std::to_string(value.size()) + " annotations follow, more than the " +
                                std::to_string(kMaxFollowingAnnotations) + " one character may have");
  std::vector<StrokeFollow> follow;
  std::vector<size_t> first_entry(stroke_count, value.size());
  for (size_t i = 0; i < value.size(); ++i) {
    const std::string where = index_path(base, i);
    const json& entry = value[i];
    if (!entry.is_object())
      return make_error(where, "must be an object {\"stroke\": N, \"stiffness\": S, \"damping\": D}");
    if (!entry.contains("stroke")) return make_error(where + ".stroke", "missing (the annotation stroke that follows)");
    const json& index = entry["stroke"];
    if (!index.is_number_integer() || index.get<long long>() < 0)
      return make_error(where + ".stroke", dump_json(index) + " is not a stroke index (a whole number from 0)");
    StrokeFollow one;
    const long long stroke = index.get<long long>();
    if (stroke >= (long long)stroke_count)
      return make_error(where + ".stroke", "no stroke " + std::to_string(stroke) + ": the character has " +
                                               std::to_string(stroke_count) + " strokes");
    one.stroke = size_t(stroke);
    if (first_entry[one.stroke] < value.size())
      return make_error(where + ".stroke", "stroke " + std::to_string(stroke) + " already follows (" +
                                               index_path(base, first_entry[one.stroke]) + ")");
    first_entry[one.stroke] = i;
    const std::tuple<const char*, const NumberRange&, double&> springs[] = {
        {"stiffness", kFollowStiffnessRange, one.stiffness}, {"damping", kFollowDampingRange, one.damping}};
    for (const auto& [key, range, field] : springs)
      if (entry.contains(key)) {
        auto number = read_number(entry[key], range, where + "." + key);
        if (!number) return number.error();
        field = *number;
      }
    follow.push_back(one);
  }
  return follow;
}

Result<CharacterSketch> read_character(const json& value, StrokeReader& strokes) {
  if (!value.is_object()) return make_error("character", "must be an object with \"preset\" or \"strokes\"");
  CharacterSketch character;
  bool has_preset = value.contains("preset"), has_strokes = value.contains("strokes");
  if (has_preset == has_strokes)
    return make_error("character", "needs exactly one of \"preset\" and \"strokes\"");
  if (has_preset) {
    if (!value["preset"].is_string() || !is_valid_name(value["preset"].get<std::string>()))
      return make_error("character.preset", "must be a preset name such as \"human\" (letters, digits, '_' and '-')");
    character.preset = value["preset"].get<std::string>();
    if (value.contains("follow"))
      return make_error("character.follow", "a preset has no annotation strokes to follow: give the character's "
                                            "\"strokes\" (the editor saves them once an annotation is drawn)");
    return character;
  }
  const json& list = value["strokes"];
  if (!list.is_array()) return make_error("character.strokes", "must be an array of strokes");
  for (size_t i = 0; i < list.size(); ++i) {
    std::string where = index_path("character.strokes", i);
    bool saw_time = false;
    auto stroke = strokes.read(list[i], where, false, saw_time);
    if (!stroke) return stroke.error();
    if (stroke->empty()) return make_error(where, "a stroke needs at least one point");
    character.strokes_have_time |= saw_time;
    character.strokes.push_back(std::move(stroke.value()));
  }
  if (value.contains("follow")) {
    auto follow = read_follow(value["follow"], character.strokes.size());
    if (!follow) return follow.error();
    character.follow = std::move(follow.value());
  }
  return character;
}

Result<std::vector<TimedStroke>> read_motion(const json& value, StrokeReader& strokes,
                                             const std::string& base = "motion") {
  if (!value.is_array()) return make_error(base, "must be an array of strokes");
  std::vector<TimedStroke> motion;
  double last_t = -INFINITY;
  for (size_t i = 0; i < value.size(); ++i) {
    std::string where = index_path(base, i);
    bool saw_time = false;
    auto stroke = strokes.read(value[i], where, true, saw_time);
    if (!stroke) return stroke.error();
    for (size_t k = 0; k < stroke->size(); ++k) {
      double t = (*stroke)[k].t;
      if (t < last_t) {
        std::ostringstream message;
        message << "t goes backwards (" << t << " after " << last_t << ")";
        return make_error(index_path(where, k), message.str());
      }
      last_t = t;
    }
    if (stroke->empty()) continue;  // an empty pen-down stroke carries nothing
    motion.push_back(std::move(stroke.value()));
  }
  return motion;
}

// The longest "scene" value: a short relative path, never a way to smuggle bytes in.
constexpr size_t kMaxScenePathLength = 255;

// The form of "scene" (docs/contract.md): a relative path that never climbs out of the sketch's
// folder. Where its links lead is resolve_scene_path's to check, once the sketch's own path is known.
Result<std::string> read_scene_field(const json& value) {
  if (!value.is_string()) return make_error("scene", "must be a relative path to a scene file (a string)");
  const std::string path = value.get<std::string>();
  if (path.empty()) return make_error("scene", "is empty: give the scene file's path or leave the key out");
  if (path.size() > kMaxScenePathLength)
    return make_error("scene", "is longer than " + std::to_string(kMaxScenePathLength) + " characters");
  for (unsigned char c : path)
    if (c < 0x20 || c == 0x7f || c == '\\')
      return make_error("scene", "contains a control character or a backslash: give a plain relative path with '/'");
  if (path.front() == '/' || path.front() == '~')
    return make_error("scene", "\"" + path + "\" is an absolute path: a sketch names a scene relative to its own folder");
  for (const auto& part : std::filesystem::path(path))
    if (part == "..")
      return make_error("scene", "\"" + path + "\" climbs out with \"..\": a sketch may only name a scene beside it");
  return path;
}

json stroke_json(const TimedStroke& stroke, bool with_time) {
  json out = json::array();
  for (const auto& p : stroke) out.push_back(with_time ? json{p.x, p.y, p.t} : json{p.x, p.y});
  return out;
}


// What comes before the motion in the reader's order of checks: the root's form, format, version,
// vocabulary and character. The motion is read between the two halves so errors keep that order.
Result<bool> read_head(const json& root, StrokeReader& strokes, SketchFile& sketch) {
  if (!root.is_object()) return make_error("", "a sketch file is a JSON object");
  if (!root.contains("format") || root["format"] != "motion-doodle")
    return make_error("format", "must be \"motion-doodle\"");
  if (!root.contains("version")) return make_error("version", "missing (this reader reads version 1)");
  if (!root["version"].is_number_integer() || root["version"].get<long long>() != 1)
    return make_error("version", "unsupported version " + dump_json(root["version"]) + " (this reader reads 1)");
  if (root.contains("vocabulary")) {
    if (!root["vocabulary"].is_string()) return make_error("vocabulary", "must be a vocabulary name");
    if (!is_valid_name(root["vocabulary"].get<std::string>()))
      return make_error("vocabulary", dump_json(root["vocabulary"]) +
                                          " is not a vocabulary name (letters, digits, '_' and '-'): a sketch "
                                          "names its vocabulary, it never gives a path");
    sketch.vocabulary = root["vocabulary"].get<std::string>();
  }
  if (!root.contains("character")) return make_error("character", "missing");
  auto character = read_character(root["character"], strokes);
  if (!character) return character.error();
  sketch.character = std::move(character.value());
  return true;
}

// What comes after the motion: the scene, and the unknown keys kept for the writer.
constexpr size_t kMaxKeptExtraValues = 100'000;  // unknown top-level keys kept for writing back

// How many JSON values `value` holds (itself included), counted up to `limit` and no further.
size_t values_within(const json& value, size_t limit) {
  size_t count = 1;
  if (value.is_array() || value.is_object())
    for (const json& child : value) {
      if (count > limit) break;
      count += values_within(child, limit - count);
    }
  return count;
}

Result<bool> read_tail(const json& root, SketchFile& sketch) {
  if (root.contains("scene")) {
    auto scene = read_scene_field(root["scene"]);
    if (!scene) return scene.error();
    sketch.scene = std::move(scene.value());
  }
  // Unknown keys are kept for writing back, up to kMaxKeptExtraValues values in all; larger
  // ones are ignored: a copy of millions of values would double the memory a read takes, and
  // freeing it later allocates as much again (nlohmann's destructor), which could abort.
  size_t kept = 0;
  for (auto& [key, value] : root.items())
    if (key != "format" && key != "version" && key != "vocabulary" && key != "character" && key != "motion" &&
        key != "scene") {
      size_t values = values_within(value, kMaxKeptExtraValues - kept);
      if (kept + values > kMaxKeptExtraValues) continue;
      kept += values;
      sketch.extra_top[key] = value;
    }
  return true;
}

// Arrays and objects a valid sketch opens besides one per point and per stroke: the root, the
// character, the lists of strokes, and what unknown keys hold.
constexpr size_t kOtherContainers = 1024;
// Strings and keys a sketch may hold, a memory budget (the DOM spends some fifty bytes on each, so
// 100 MB): a sketch names a few things itself, and unknown keys another tool wrote are read past
// (kept up to kMaxKeptExtraValues) as long as they fit in it.
constexpr size_t kMostStrings = 2'000'000;
// Values besides three numbers a point and a stroke each: characters, follow entries, unknown keys.
constexpr size_t kOtherValues = 1'000'000;

// The bounds of SketchLimits that the text's shape shows before it is parsed: a file of a few
// megabytes of "[]" would otherwise cost the DOM reader some fifty times its size.
Result<JsonShape> check_shape(std::string_view text, const SketchLimits& limits) {
  JsonShape shape = scan_json_shape(text);
  if (shape.bare_arrays > limits.max_strokes + kOtherContainers)
    return make_error("", std::to_string(shape.bare_arrays) + " strokes or other arrays holding no numbers (" +
                              "a sketch has at most " + std::to_string(limits.max_strokes) + " strokes)");
  if (shape.containers > limits.max_points + limits.max_strokes + kOtherContainers)
    return make_error("", std::to_string(shape.containers) + " arrays and objects (a sketch has at most " +
                              std::to_string(limits.max_points) + " points and " +
                              std::to_string(limits.max_strokes) + " strokes)");
  // Scalars are refused by count too: 30 million empty strings cost the DOM 4 GB.
  if (shape.strings > kMostStrings)
    return make_error("", std::to_string(shape.strings) + " strings and keys (a sketch holds at most " +
                              std::to_string(kMostStrings) + ")");
  if (shape.commas > 3 * limits.max_points + limits.max_strokes + kOtherValues)
    return make_error("", "at least " + std::to_string(shape.commas + 1) + " values (a sketch has at most " +
                              std::to_string(limits.max_points) + " points of three numbers and " +
                              std::to_string(limits.max_strokes) + " strokes)");
  return shape;
}

}  // namespace

bool is_valid_name(std::string_view name) {
  if (name.empty() || name.size() > 64) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

bool MotionPoints::is_stroke_start(size_t index) const {
  return std::binary_search(stroke_starts.begin(), stroke_starts.end(), index);
}

Result<std::vector<TimedStroke>> parse_motion_strokes(const nlohmann::json& value, const std::string& where,
                                                      const SketchLimits& limits) {
  StrokeReader strokes{limits};
  return read_motion(value, strokes, where);
}

namespace {

// The DOM reader, for text whose size and shape were checked.
Result<SketchFile> read_checked_text_with_dom(std::string_view text, const SketchLimits& limits) {
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) return make_error("", "empty file");
  auto parsed = parse_json_text(text, limits.max_depth);
  if (!parsed) return parsed.error();
  json root = std::move(parsed.value());
  FreeJsonOnExit freed(root);  // running out of memory below is an error, not an abort
  StrokeReader strokes{limits};
  SketchFile sketch;
  if (auto head = read_head(root, strokes, sketch); !head) return head.error();
  if (root.contains("motion")) {
    auto motion = read_motion(root["motion"], strokes);
    if (!motion) return motion.error();
    sketch.motion = std::move(motion.value());
  }
  if (auto tail = read_tail(root, sketch); !tail) return tail.error();
  return sketch;
}

Result<JsonShape> check_size_and_shape(std::string_view text, const SketchLimits& limits) {
  if (text.size() > limits.max_bytes)
    return make_error("", "file too large (" + std::to_string(text.size()) + " bytes)");
  return check_shape(text, limits);
}

}  // namespace

namespace detail {

Result<SketchFile> parse_sketch_with_dom(std::string_view text, const SketchLimits& limits) {
  if (auto checked = check_size_and_shape(text, limits); !checked) return checked.error();
  return read_checked_text_with_dom(text, limits);
}

}  // namespace detail

Result<SketchFile> parse_sketch(std::string_view text, const SketchLimits& limits) {
  auto shape = check_size_and_shape(text, limits);
  if (!shape) return shape.error();
  // Each point [x, y, t] holds two commas: no more points than half the text's commas.
  auto plain = detail::split_plain_sketch(text, limits, shape->commas / 2 + 1);
  if (plain) {
    StrokeReader strokes{limits};
    SketchFile sketch;
    if (read_head(plain->root, strokes, sketch) && read_tail(plain->root, sketch) &&
        strokes.points_seen + plain->motion_points <= limits.max_points) {
      sketch.motion = std::move(plain->motion);
      return sketch;
    }
  }
  plain.reset();  // its strokes are not held while the DOM is built
  // Not plain, or refused: the DOM reader names the place, and says exactly what it always said.
  return read_checked_text_with_dom(text, limits);
}

Result<SketchFile> read_sketch_file(const std::string& path, const SketchLimits& limits) {
  Result<SketchFile> sketch = make_error(path, kOutOfMemoryReading);
  try {
    auto text = read_text_file(path, limits.max_bytes, "sketch file");
    if (!text) return text.error();
    sketch = parse_sketch(text.value(), limits);
  } catch (const std::bad_alloc&) {
    // Every document was freed on the way out (FreeJsonOnExit, PlainSketch), so the message fits.
    return make_error(path, kOutOfMemoryReading);
  }
  if (!sketch) {
    Diagnostic error = sketch.error();
    return make_error(path, error.text());
  }
  return sketch;
}

Result<std::string> resolve_scene_path(const std::string& sketch_path, const std::string& scene) {
  namespace fs = std::filesystem;
  std::error_code error;
  // The reader checked the form (relative, no ".."); what is left to check is where the links lead.
  fs::path folder = fs::weakly_canonical(fs::absolute(fs::path(sketch_path), error).parent_path(), error);
  if (error) return make_error("scene", "cannot resolve the sketch's folder: " + error.message());
  fs::path target = fs::weakly_canonical(folder / scene, error);
  if (error) return make_error("scene", "cannot resolve " + fs::path(scene).string() + ": " + error.message());
  auto [end, unused] = std::mismatch(folder.begin(), folder.end(), target.begin(), target.end());
  (void)unused;
  if (end != folder.end())
    return make_error("scene", "\"" + scene + "\" leads outside the sketch's folder (to " + target.string() +
                                   "): a sketch may only name a scene beside it");
  auto status = fs::status(target, error);
  if (error || !fs::exists(status)) return make_error("scene", "\"" + scene + "\": no such file beside the sketch");
  if (!fs::is_regular_file(status)) return make_error("scene", "\"" + scene + "\" is not a regular file");
  return target.string();
}

std::string write_sketch(const SketchFile& sketch) {
  json root = json::object();
  root["format"] = "motion-doodle";
  root["version"] = 1;
  root["vocabulary"] = sketch.vocabulary;
  json character = json::object();
  if (!sketch.character.preset.empty()) {
    character["preset"] = sketch.character.preset;
  } else {
    json strokes = json::array();
    for (const auto& stroke : sketch.character.strokes)
      strokes.push_back(stroke_json(stroke, sketch.character.strokes_have_time));
    character["strokes"] = std::move(strokes);
    if (!sketch.character.follow.empty()) {
      json follow = json::array();
      for (const StrokeFollow& one : sketch.character.follow)
        follow.push_back({{"stroke", one.stroke}, {"stiffness", one.stiffness}, {"damping", one.damping}});
      character["follow"] = std::move(follow);
    }
  }
  root["character"] = std::move(character);
  json motion = json::array();
  for (const auto& stroke : sketch.motion) motion.push_back(stroke_json(stroke, true));
  root["motion"] = std::move(motion);
  if (!sketch.scene.empty()) root["scene"] = sketch.scene;
  for (auto& [key, value] : sketch.extra_top.items()) root[key] = value;
  return dump_json(root) + "\n";
}

Result<bool> save_sketch_file(const std::string& path, const SketchFile& sketch) {
  return write_file_atomically(path, write_sketch(sketch));
}

MotionPoints flatten_motion(const std::vector<TimedStroke>& motion) {
  MotionPoints out;
  size_t count = 0;
  for (const auto& stroke : motion) count += stroke.size();
  out.points.reserve(count);
  prefer_huge_pages(out.points.data(), count * sizeof(TimedPoint));
  out.stroke_starts.reserve(motion.size());
  for (const auto& stroke : motion) {
    out.stroke_starts.push_back(out.points.size());
    out.points.insert(out.points.end(), stroke.begin(), stroke.end());
  }
  return out;
}

}  // namespace doodle
