// The sketch file (docs/contract.md, format "motion-doodle" version 1): the character (a preset or its
// strokes) and the motion doodle. The reader validates everything and reports the place of errors.
#pragma once
#include <doodle/diagnostics.hpp>
#include <doodle/geometry.hpp>
#include <doodle/number_range.hpp>

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace doodle {

// An annotation (hair, ears, a tail, a scarf) that follows its link with a lag: a damped angular
// spring about the point where it hangs from the link (docs/contract.md, "character.follow").
// Stiffness pulls it back to the rigid pose (its natural frequency is sqrt(stiffness) rad/s);
// damping takes the swing out. Their ranges and defaults are these, and nowhere else.
inline constexpr NumberRange kFollowStiffnessRange{1, 2000, "1/s^2"};
inline constexpr NumberRange kFollowDampingRange{0.5, 200, "1/s"};
inline constexpr double kDefaultFollowStiffness = 40;
inline constexpr double kDefaultFollowDamping = 6;
// The most annotations that follow in one character: each keeps its lag for the whole animation
// (240 numbers a second, some 3.5 MB for an hour).
inline constexpr size_t kMaxFollowingAnnotations = 64;

struct StrokeFollow {
  size_t stroke = 0;  // index into CharacterSketch::strokes; an annotation (checked with the skeleton)
  double stiffness = kDefaultFollowStiffness;
  double damping = kDefaultFollowDamping;
  bool operator==(const StrokeFollow&) const = default;
};

struct CharacterSketch {
  std::string preset;                // "human", "mechbot", ... ; empty when strokes are given
  std::vector<TimedStroke> strokes;  // links first, then annotations; t = 0 when not given
  bool strokes_have_time = false;    // written back as [x, y, t] when true, else [x, y]
  std::vector<StrokeFollow> follow;  // annotations that lag, in the file's order; empty: all rigid
  bool operator==(const CharacterSketch&) const = default;
};

struct SketchFile {
  std::string vocabulary = "human";  // a name on the vocabulary search path (never a path)
  CharacterSketch character;
  std::vector<TimedStroke> motion;  // pen-down strokes in drawing order, t non-decreasing
  // A scene file (docs/scene.md) as written: a relative path inside the sketch's folder, checked
  // for form by the reader and resolved by resolve_scene_path; empty: the sketch is 2D.
  std::string scene;
  nlohmann::json extra_top = nlohmann::json::object();  // unknown keys, preserved on write
  bool operator==(const SketchFile&) const = default;
};

// Limits that keep hostile input from exhausting the machine; each is reported, never crashes.
struct SketchLimits {
  size_t max_bytes = 256u << 20;        // 256 MiB of JSON
  size_t max_points = 5'000'000;        // over all strokes
  // Character and motion strokes together: an hour of doodling (all that animates) at ten strokes a
  // second is 36,000. It bounds, before parsing, the arrays that hold no numbers (strokes, and empty
  // arrays), each of which nlohmann's DOM spends some fifty bytes on for two of text.
  size_t max_strokes = 100'000;
  double max_abs_coordinate = 1.0e6;    // metres
  double max_abs_time = 1.0e7;          // seconds
  int max_depth = 64;                   // JSON nesting
};

// A name that data may give for something the program then finds by itself (a vocabulary, a
// preset, a plugin, a motion that becomes a file name): 1 to 64 letters, digits, '_' and '-', so
// that no name from a file can reach outside the folders that are searched for it.
bool is_valid_name(std::string_view name);

// Parses the text of a sketch file. Errors name the JSON place: "motion[0][17]: t goes backwards".
Result<SketchFile> parse_sketch(std::string_view text, const SketchLimits& limits = {});
// Reads motion strokes ([[[x, y, t], ...], ...], t non-decreasing) from JSON found elsewhere (a
// vocabulary's gesture examples); errors name the place below `where`: "gestures[3].motion[0][2]".
Result<std::vector<TimedStroke>> parse_motion_strokes(const nlohmann::json& value, const std::string& where,
                                                      const SketchLimits& limits = {});
// Reads and parses a file; errors are prefixed with the file name.
Result<SketchFile> read_sketch_file(const std::string& path, const SketchLimits& limits = {});

// The file a sketch's "scene" names, resolved against the sketch file's folder: it must stay inside
// that folder once every symbolic link is followed, and be a regular file. Errors name "scene".
Result<std::string> resolve_scene_path(const std::string& sketch_path, const std::string& scene);

// Writes version 1; parse_sketch(write_sketch(s)) == s.
std::string write_sketch(const SketchFile& sketch);
// Atomic save: writes a temporary beside the target, flushes it, then renames over the target.
Result<bool> save_sketch_file(const std::string& path, const SketchFile& sketch);

// All motion points in drawing order as one sequence (its indices are the "first"/"last" of
// tokens), with the index where each pen-down stroke starts (pen-up time counts as a pause).
struct MotionPoints {
  std::vector<TimedPoint> points;
  std::vector<size_t> stroke_starts;
  bool is_stroke_start(size_t index) const;
};
MotionPoints flatten_motion(const std::vector<TimedStroke>& motion);

}  // namespace doodle
