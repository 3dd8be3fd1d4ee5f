// The sketch reader's fast path: a sketch file split into its motion points, read straight into
// strokes, and its other top-level values, each parsed as JSON on its own. Internal to the sketch stage.
#pragma once
#include <doodle/json_text.hpp>
#include <doodle/sketch.hpp>

#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>
#include <vector>

namespace doodle::detail {

struct PlainSketch {
  PlainSketch() = default;
  PlainSketch(PlainSketch&&) = default;
  PlainSketch& operator=(PlainSketch&&) = default;
  // Frees the document allocating nothing: this may be unwinding from std::bad_alloc.
  ~PlainSketch() { free_json(root); }
  nlohmann::json root = nlohmann::json::object();  // every top-level key but "motion"
  std::vector<TimedStroke> motion;                 // as read_motion would give it: empty strokes left out
  size_t motion_points = 0;
};

// The text as a PlainSketch when it is plainly well formed: a top-level object whose "motion" (if
// any) is strokes of [x, y, t] numbers in range with t never decreasing, whose other values parse,
// with no key given twice. Anything else (an error, an escape in a top-level key, an odd number)
// gives nothing, and the reader then parses the whole text with the DOM, which names the place.
// Whatever this accepts, the DOM reader accepts too, with the same values. point_bound: at least
// as many motion points as the text holds (its shape's commas / 2), to read them without regrowing.
std::optional<PlainSketch> split_plain_sketch(std::string_view text, const SketchLimits& limits, size_t point_bound);

// The reader without the fast path: every value through nlohmann's DOM (what parse_sketch falls
// back to, and what the tests hold the fast path to).
Result<SketchFile> parse_sketch_with_dom(std::string_view text, const SketchLimits& limits);

}  // namespace doodle::detail
