// The editor's one formatting of numbers and names.
#include "app/model/ui_format.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace doodle::editor {

namespace {

// Below this a value keeps two significant digits instead of two decimals.
constexpr double kSmallValue = 0.1;

bool is_name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.'; }

}  // namespace

std::string ui_number(double value) {
  if (!std::isfinite(value)) return value != value ? "nan" : (value > 0 ? "inf" : "-inf");
  char text[32];
  double magnitude = std::abs(value);
  if (magnitude > 0 && magnitude < kSmallValue)
    std::snprintf(text, sizeof text, "%.2g", value);
  else
    std::snprintf(text, sizeof text, "%.2f", value);
  std::string out = text;
  if (out == "-0.00") out = "0.00";
  return out;
}

std::string ui_seconds(double seconds) { return ui_number(seconds) + " s"; }

std::string motion_name(const Motion& motion) {
  std::string name = motion.type == "unknown" ? "? unknown" : motion.type;
  if (motion.rotations > 1) name += " x" + std::to_string(motion.rotations);
  if (motion.direction == Direction::backward) name += " (back)";
  return name;
}

std::string readable_reason(std::string_view reason) {
  std::string out;
  out.reserve(reason.size());
  size_t i = 0;
  while (i < reason.size()) {
    bool starts_number =
        std::isdigit(static_cast<unsigned char>(reason[i])) && (i == 0 || !is_name_char(reason[i - 1]));
    if (!starts_number) {
      out.push_back(reason[i++]);
      continue;
    }
    // A number: digits, one decimal point, an exponent. Only one with a fraction is rounded, so
    // counts ("loops 2") and names with digits ("strokes 1, 2") stay as they are.
    size_t end = i;
    while (end < reason.size() && std::isdigit(static_cast<unsigned char>(reason[end]))) ++end;
    bool fraction =
        end + 1 < reason.size() && reason[end] == '.' && std::isdigit(static_cast<unsigned char>(reason[end + 1]));
    if (fraction) {
      ++end;
      while (end < reason.size() && std::isdigit(static_cast<unsigned char>(reason[end]))) ++end;
    }
    if (end + 1 < reason.size() && (reason[end] == 'e' || reason[end] == 'E')) {
      size_t exponent = end + 1;
      if (exponent < reason.size() && (reason[exponent] == '+' || reason[exponent] == '-')) ++exponent;
      if (exponent < reason.size() && std::isdigit(static_cast<unsigned char>(reason[exponent]))) {
        fraction = true;
        end = exponent;
        while (end < reason.size() && std::isdigit(static_cast<unsigned char>(reason[end]))) ++end;
      }
    }
    std::string number(reason.substr(i, end - i));
    out += fraction ? ui_number(std::strtod(number.c_str(), nullptr)) : number;
    i = end;
  }
  return out;
}

double shown_alpha(const Motion& motion, const WordTrace* trace) {
  if (trace && motion.type != "stand") return trace->features.alpha;
  return motion.duration() > 1e-9 ? (motion.t_apex - motion.t0) / motion.duration() : 0;
}

std::string clock_text(double time, double duration) {
  duration = std::max(0.0, duration);
  return ui_number(std::clamp(time, 0.0, duration)) + " / " + ui_seconds(duration);
}

}  // namespace doodle::editor
