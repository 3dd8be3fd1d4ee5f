// The documented range of a number that doodle reads from a file, and the located error for one
// outside it ("programs.walk.stages[2].key.knee: 1e+300 is outside [-360, 360] degrees"). Each
// reader keeps its ranges as named data beside the fields they bound; docs/contract.md
// ("Ranges") lists them all.
#pragma once
#include <doodle/diagnostics.hpp>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace doodle {

struct NumberRange {
  double min = 0, max = 0;
  const char* unit = "";      // "m", "degrees", "leg lengths"; "" for a plain number
  bool min_excluded = false;  // (min, max] rather than [min, max]
  bool holds(double value) const {
    return std::isfinite(value) && (min_excluded ? value > min : value >= min) && value <= max;
  }
  // "[0.001, 1] of the time named by \"of\"", "(0, 0.5]"
  std::string text() const {
    std::ostringstream out;
    out << (min_excluded ? "(" : "[") << min << ", " << max << "]" << (*unit ? " " : "") << unit;
    return out.str();
  }
};

// The number at `where` in its range; else "not a number" or "<value> is outside <range>" there.
inline Result<double> read_number(const nlohmann::json& value, const NumberRange& range, const std::string& where) {
  if (!value.is_number()) return make_error(where, "not a number");
  double number = value.get<double>();
  if (!range.holds(number)) return make_error(where, value.dump() + " is outside " + range.text());
  return number;
}

}  // namespace doodle
