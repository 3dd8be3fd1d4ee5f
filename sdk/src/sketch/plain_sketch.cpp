// The sketch reader's fast path (plain_sketch.hpp): the motion points, the bulk of a sketch file,
// are read by hand from the text into strokes with no DOM; every other top-level value goes through
// parse_json_text on its own. It only says yes or no: a located error is the DOM reader's to give.
#include "sketch/plain_sketch.hpp"

#include <doodle/files.hpp>
#include <doodle/json_text.hpp>

#include <fast_float/fast_float.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>

namespace doodle::detail {
namespace {

// Nesting of a motion point inside the sketch: the root, motion, a stroke, the point.
constexpr int kMotionPointDepth = 4;
// An integer token longer than this may not fit an int64 (nlohmann then reads it another way); it
// is out of every range of a point anyway, so it is left to the DOM reader to refuse.
constexpr size_t kMaxIntegerDigits = 18;

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

// Where the reading is: p moves forward only, so every function here is linear in the text.
struct Cursor {
  const char* p;
  const char* end;
  void skip_space() {
    while (p != end && is_space(*p)) ++p;
  }
  bool take(char c) {
    skip_space();
    if (p == end || *p != c) return false;
    ++p;
    return true;
  }
  bool peek(char c) {
    skip_space();
    return p != end && *p == c;
  }
};

const char* skip_digits(const char* p, const char* end) {
  while (p != end && is_digit(*p)) ++p;
  return p;
}

// A JSON number at the cursor, as nlohmann reads it into a double: an integer token exactly (so
// "-0" is 0, not -0.0), any other through from_chars, correctly rounded as nlohmann's strtod. The
// grammar is checked first, since from_chars alone would take "01", "1." or "inf".
bool read_number(Cursor& at, double& out) {
  at.skip_space();
  const char* begin = at.p;
  const char* p = begin;
  const char* end = at.end;
  bool negative = p != end && *p == '-';
  if (negative) ++p;
  const char* digits = p;
  if (p == end || !is_digit(*p)) return false;
  p = *p == '0' ? p + 1 : skip_digits(p, end);
  const char* integer_end = p;
  bool integer = true;
  if (p != end && *p == '.') {
    if (++p == end || !is_digit(*p)) return false;
    p = skip_digits(p, end);
    integer = false;
  }
  if (p != end && (*p == 'e' || *p == 'E')) {
    if (++p != end && (*p == '+' || *p == '-')) ++p;
    if (p == end || !is_digit(*p)) return false;
    p = skip_digits(p, end);
    integer = false;
  }
  if (integer) {
    if (size_t(integer_end - digits) > kMaxIntegerDigits) return false;
    int64_t value = 0;
    for (const char* d = digits; d != integer_end; ++d) value = value * 10 + (*d - '0');
    out = double(negative ? -value : value);
  } else {
    // fast_float rounds as correctly as from_chars (libstdc++'s goes through strtod, a fifth of
    // reading a file), but saturates over- and underflow without saying so: those few, zero
    // included, are read again by from_chars, which does say.
    auto [stop, error] = fast_float::from_chars(begin, p, out, fast_float::chars_format::general);
    if (error != std::errc() || stop != p) return false;
    if (!std::isnormal(out)) {
      auto [exact_stop, exact_error] = std::from_chars(begin, p, out, std::chars_format::general);
      if (exact_error != std::errc() || exact_stop != p) return false;  // the DOM reader decides
    }
  }
  at.p = p;
  return true;
}

// What read_motion (sketch_file.cpp) accepts of every point, and no more. The points are counted
// as they come, so a file of too many is refused before they are all held.
struct MotionChecks {
  const SketchLimits& limits;
  double last_t = -INFINITY;
  size_t points = 0;
  bool accepts(double x, double y, double t) {
    if (std::abs(x) > limits.max_abs_coordinate || std::abs(y) > limits.max_abs_coordinate) return false;
    if (std::abs(t) > limits.max_abs_time || t < last_t || ++points > limits.max_points) return false;
    last_t = t;
    return true;
  }
};

bool read_point(Cursor& at, MotionChecks& checks, TimedStroke& stroke) {
  double x, y, t;
  if (!at.take('[') || !read_number(at, x) || !at.take(',') || !read_number(at, y) || !at.take(',') ||
      !read_number(at, t) || !at.take(']'))
    return false;
  if (!checks.accepts(x, y, t)) return false;
  stroke.push_back({x, y, t});
  return true;
}

// [ element, ... ] with read_element called on each; an empty array is fine.
template <class ReadElement>
bool read_array(Cursor& at, ReadElement read_element) {
  if (!at.take('[')) return false;
  if (at.take(']')) return true;
  do {
    if (!read_element()) return false;
  } while (at.take(','));
  return at.take(']');
}

// The strokes are read into one buffer with room for every point the text may hold (untouched
// room costs no memory), so that no stroke grows by copying; each is then copied out sized to
// fit, but the last is moved: a doodle of one long stroke is written once.
bool read_motion_strokes(Cursor& at, const SketchLimits& limits, size_t point_bound, PlainSketch& out) {
  MotionChecks checks{limits};
  TimedStroke stroke;
  stroke.reserve(std::min(point_bound, limits.max_points));
  prefer_huge_pages(stroke.data(), stroke.capacity() * sizeof(TimedPoint));
  if (!at.take('[')) return false;
  if (at.take(']')) return true;
  for (;;) {
    stroke.clear();
    if (!read_array(at, [&] { return read_point(at, checks, stroke); })) return false;
    out.motion_points = checks.points;
    const bool last = !at.take(',');
    if (!stroke.empty()) {
      if (last)
        out.motion.push_back(std::move(stroke));
      else
        out.motion.push_back(stroke);
    }
    if (last) return at.take(']');
  }
}

// A top-level key of plain printable ASCII; an escape or any other byte is the DOM reader's to read.
bool read_plain_key(Cursor& at, std::string& key) {
  if (!at.take('"')) return false;
  const char* begin = at.p;
  while (at.p != at.end && *at.p != '"') {
    unsigned char c = static_cast<unsigned char>(*at.p);
    if (c < 0x20 || c > 0x7e || c == '\\') return false;
    ++at.p;
  }
  if (at.p == at.end) return false;
  key.assign(begin, at.p++);
  return true;
}

// At an opening quote: past the closing one, escapes skipped whole (parse_json_text checks them).
bool skip_string(Cursor& at) {
  for (++at.p; at.p != at.end; ++at.p) {
    if (*at.p == '\\') {
      if (++at.p == at.end) return false;
    } else if (*at.p == '"') {
      ++at.p;
      return true;
    }
  }
  return false;
}

// At an opening bracket: past the one that closes it, counted by kind of bracket only.
bool skip_brackets(Cursor& at) {
  size_t depth = 0;
  while (at.p != at.end) {
    char c = *at.p;
    if (c == '"') {
      if (!skip_string(at)) return false;
      continue;
    }
    ++at.p;
    if (c == '[' || c == '{')
      ++depth;
    else if ((c == ']' || c == '}') && --depth == 0)
      return true;
  }
  return false;
}

// The text of the value at the cursor, found by its quotes and brackets only: parse_json_text
// then parses it alone, so what is inside is checked as strictly as in the whole file.
bool skip_value(Cursor& at, std::string_view& value) {
  at.skip_space();
  const char* begin = at.p;
  if (at.p == at.end) return false;
  if (*at.p == '"') {
    if (!skip_string(at)) return false;
  } else if (*at.p == '[' || *at.p == '{') {
    if (!skip_brackets(at)) return false;
  } else {
    while (at.p != at.end && *at.p != ',' && *at.p != '}' && *at.p != ']' && !is_space(*at.p)) ++at.p;
  }
  if (at.p == begin) return false;
  value = std::string_view(begin, size_t(at.p - begin));
  return true;
}

bool read_top_value(Cursor& at, const std::string& key, const SketchLimits& limits, size_t point_bound,
                    bool& saw_motion, PlainSketch& out) {
  if (key == "motion") {
    if (saw_motion || limits.max_depth < kMotionPointDepth) return false;
    saw_motion = true;
    return read_motion_strokes(at, limits, point_bound, out);
  }
  std::string_view text;
  if (out.root.contains(key) || !skip_value(at, text)) return false;
  auto value = parse_json_text(text, limits.max_depth - 1);  // inside the root: one level less
  if (!value) return false;
  out.root[key] = std::move(value.value());
  return true;
}

}  // namespace

std::optional<PlainSketch> split_plain_sketch(std::string_view text, const SketchLimits& limits, size_t point_bound) {
  Cursor at{text.data(), text.data() + text.size()};
  PlainSketch out;
  bool saw_motion = false;
  std::string key;
  if (limits.max_depth < 1 || !at.take('{')) return std::nullopt;  // even the root is too deep
  if (!at.take('}')) {
    do {
      if (!read_plain_key(at, key) || !at.take(':') || !read_top_value(at, key, limits, point_bound, saw_motion, out))
        return std::nullopt;
    } while (at.take(','));
    if (!at.take('}')) return std::nullopt;
  }
  at.skip_space();
  if (at.p != at.end) return std::nullopt;
  return out;
}

}  // namespace doodle::detail
