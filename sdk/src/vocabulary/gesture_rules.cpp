// The built-in "rules" plugin: gestures declared as data in a vocabulary's rules file, read with
// every problem located (FILE:LINE: gestures[i].when[j]: ...) and skipped, and interpreted at
// identification with the thresholds named in each condition.
#include "vocabulary/gesture_rules.hpp"

#include <doodle/json_text.hpp>
#include <doodle/printable_text.hpp>
#include <doodle/recognition_thresholds.hpp>
#include <doodle/vocabulary.hpp>

#include <algorithm>
#include <cmath>
#include <memory>

#include "vocabulary/plugin_host.hpp"

namespace doodle {
namespace {

using nlohmann::json;
using Measure = GestureCondition::Measure;
using Compare = GestureCondition::Compare;

// How a measure is compared: amounts (metres, a ratio, seconds) only with a named threshold, so
// that the author tunes it where every other threshold is tuned; counts and turns with a number or
// a threshold; flags with `is`; the motion before with a list of names.
enum class Kind { amount, count, flag, motion };
struct MeasureName {
  const char* name;
  Measure measure;
  Kind kind;
};
constexpr MeasureName kMeasures[] = {
    {"height", Measure::height, Kind::amount},
    {"length", Measure::length, Kind::amount},
    {"alpha", Measure::alpha, Kind::amount},
    {"pause_after", Measure::pause_after, Kind::amount},
    {"turning", Measure::turning, Kind::count},
    {"loops", Measure::loops, Kind::count},
    {"clockwise_loops", Measure::clockwise_loops, Kind::count},
    {"counter_clockwise_loops", Measure::counter_clockwise_loops, Kind::count},
    {"dips", Measure::dips, Kind::count},
    {"corners", Measure::corners, Kind::count},
    {"sharp_corners", Measure::sharp_corners, Kind::count},
    {"turning_runs", Measure::turning_runs, Kind::count},
    {"straight_tokens", Measure::straight_tokens, Kind::count},
    {"flat_top", Measure::flat_top, Kind::flag},
    {"feet_together", Measure::feet_together, Kind::flag},
    {"previous", Measure::previous, Kind::motion},
};
struct CompareName {
  const char* key;
  Compare compare;
  const char* words;  // for the refusal: "its height is not ..."
};
constexpr CompareName kCompares[] = {
    {"above", Compare::above, "above"},
    {"below", Compare::below, "below"},
    {"at_least", Compare::at_least, "at least"},
    {"at_most", Compare::at_most, "at most"},
    {"equals", Compare::equals, "equal to"},
    {"is", Compare::is, ""},
    {"in", Compare::in, "one of"},
    {"not_in", Compare::not_in, "none of"},
};
constexpr size_t kMostRefusalLength = 120;  // a few words, shown inside an unknown's reason
// Bounds on what a rules file may cost: every word is matched against every rule's automaton.
constexpr size_t kMostRules = 256;
constexpr size_t kMostErrors = 64;
constexpr size_t kMostQuoted = 60;  // characters of a value from the file quoted in a message

// A value from the file as a message quotes it: JSON, printable, cut short.
std::string quoted(const json& value) {
  std::string text = printable_line(dump_json(value));
  return text.size() > kMostQuoted ? text.substr(0, kMostQuoted) + "..." : text;
}

bool compare_fits(Kind kind, Compare compare) {
  switch (kind) {
    case Kind::amount: return compare <= Compare::at_most;
    case Kind::count: return compare <= Compare::equals;
    case Kind::flag: return compare == Compare::is;
    case Kind::motion: return compare == Compare::in || compare == Compare::not_in;
  }
  return false;
}

std::string list_of_measures() {
  std::string names;
  for (const MeasureName& m : kMeasures) names += (names.empty() ? "" : ", ") + std::string(m.name);
  return names;
}

bool is_recognition_threshold(const std::string& name) {
  const auto& table = recognition_threshold_table();
  return std::any_of(table.begin(), table.end(), [&](const auto& entry) { return name == entry.name; });
}

// The line on which each element of the root object's "gestures" array begins, in order: the
// places `vocab show` and the errors give (the DOM keeps none).
std::vector<size_t> gesture_lines(std::string_view text) {
  std::vector<size_t> lines;
  size_t line = 1;
  int depth = 0;
  bool in_list = false, expect = false;
  std::string_view key, last_string;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n') continue;
    if (c == ',' || c == ':') {
      if (c == ',' && in_list && depth == 2) expect = true;
      if (c == ':' && depth == 1) key = last_string;
      continue;
    }
    if (expect && in_list && depth == 2) {
      lines.push_back(line);
      expect = false;
    }
    if (c == '"') {
      const size_t start = ++i;
      for (; i < text.size() && text[i] != '"'; ++i) {
        if (text[i] == '\\')
          ++i;
        else if (text[i] == '\n')
          ++line;
      }
      last_string = text.substr(start, std::min(i, text.size()) - start);
    } else if (c == '[' || c == '{') {
      if (depth == 1 && c == '[' && key == "gestures") in_list = expect = true;
      ++depth;
    } else if (c == ']' || c == '}') {
      if (--depth == 1) in_list = false;
    }
  }
  return lines;
}

Result<GestureCondition> read_condition(const json& item, const std::string& where) {
  if (!item.is_object() || !item.contains("measure") || !item["measure"].is_string())
    return make_error(where, "needs \"measure\": one of " + list_of_measures());
  const std::string name = item["measure"].get<std::string>();
  const MeasureName* measure =
      std::find_if(std::begin(kMeasures), std::end(kMeasures), [&](const MeasureName& m) { return name == m.name; });
  if (measure == std::end(kMeasures))
    return make_error(where + ".measure",
                      "unknown measure " + dump_json(item["measure"]) + " (one of " + list_of_measures() + ")");
  for (const auto& [key, unused] : item.items()) {
    (void)unused;
    bool known =
        key == "measure" || key == "times" || key == "else" ||
        std::any_of(std::begin(kCompares), std::end(kCompares), [&](const CompareName& c) { return key == c.key; });
    if (!known)
      return make_error(where + "." + quoted(json(key)),
                        "unknown key (measure, above, below, at_least, at_most, equals, "
                        "is, in, not_in, times, else)");
  }
  GestureCondition condition;
  condition.measure = measure->measure;
  const CompareName* compare = nullptr;
  for (const CompareName& c : kCompares) {
    if (!item.contains(c.key)) continue;
    if (compare) return make_error(where, std::string("gives both \"") + compare->key + "\" and \"" + c.key + "\"");
    compare = &c;
  }
  if (!compare || !compare_fits(measure->kind, compare->compare))
    return make_error(where, "\"" + name + "\" is compared with " +
                                 (measure->kind == Kind::amount  ? "above, below, at_least or at_most"
                                  : measure->kind == Kind::count ? "above, below, at_least, at_most or equals"
                                  : measure->kind == Kind::flag  ? "is (true or false)"
                                                                 : "in or not_in (a list of motion names)"));
  condition.compare = compare->compare;
  const json& value = item[compare->key];
  const std::string at = where + "." + compare->key;
  std::string against;
  if (measure->kind == Kind::flag) {
    if (!value.is_boolean()) return make_error(at, "must be true or false");
    condition.flag = value.get<bool>();
    against = condition.flag ? "" : "not ";
  } else if (measure->kind == Kind::motion) {
    if (!value.is_array()) return make_error(at, "must be a list of motion names");
    for (size_t k = 0; k < value.size(); ++k) {
      // "" is the start of the doodle: nothing before it.
      if (!value[k].is_string() || (!value[k].get_ref<const std::string&>().empty() &&
                                    !is_motion_name(value[k].get_ref<const std::string&>().c_str())))
        return make_error(at + "[" + std::to_string(k) + "]", quoted(value[k]) + " is not a motion name");
      condition.motions.push_back(value[k].get<std::string>());
      against += (k ? ", " : "") + condition.motions.back();
    }
  } else if (value.is_string()) {
    condition.threshold = value.get<std::string>();
    if (!is_recognition_threshold(condition.threshold))
      return make_error(at, quoted(value) + " is no threshold of recognition (`doodle vocab show` lists them)");
    condition.number = 1;
    if (item.contains("times")) {
      if (!item["times"].is_number() || !std::isfinite(item["times"].get<double>()) ||
          item["times"].get<double>() <= 0 || item["times"].get<double>() > 100)
        return make_error(where + ".times", "must be a number in (0, 100]");
      condition.number = item["times"].get<double>();
    }
    against = (condition.number == 1 ? "" : dump_json(item["times"]) + " x ") + condition.threshold;
  } else if (item.contains("times")) {
    return make_error(where + ".times", "scales a threshold's name, not a number");
  } else if (value.is_number() && measure->kind == Kind::count && std::isfinite(value.get<double>())) {
    condition.number = value.get<double>();
    against = dump_json(value);
  } else {
    return make_error(at, measure->kind == Kind::amount
                              ? "name the threshold it reads (for example \"h_walk\"), so that it is tuned where "
                                "every threshold is"
                              : "must be a number or a threshold's name");
  }
  if (item.contains("else")) {
    if (!item["else"].is_string() || item["else"].get_ref<const std::string&>().size() > kMostRefusalLength)
      return make_error(where + ".else",
                        "must be a few words (at most " + std::to_string(kMostRefusalLength) + " characters)");
    condition.refusal = printable_line(item["else"].get<std::string>());
  } else if (measure->kind == Kind::flag) {
    condition.refusal = std::string(condition.flag ? "not " : "") + name;
  } else {
    condition.refusal = name + " not " + compare->words + " " + against;
  }
  return condition;
}

Result<GestureRule> read_rule(const json& item, const std::string& where, const std::string& source) {
  if (!item.is_object()) return make_error(where, "must be an object with \"motion\", \"expression\" and \"when\"");
  for (const auto& [key, value] : item.items())
    if (key != "motion" && key != "expression" && key != "program" && key != "summary" && key != "backward" &&
        key != "in_place" && key != "priority" && key != "when")
      return make_error(where + "." + printable_line(key),
                        "unknown key (motion, expression, program, summary, "
                        "backward, in_place, priority, when)");
  GestureRule rule;
  rule.source = source;
  if (!item.contains("motion") || !item["motion"].is_string() ||
      !is_motion_name(item["motion"].get_ref<const std::string&>().c_str()))
    return make_error(where + ".motion", "needs a motion name (lower case letters, digits and '_')");
  rule.motion = item["motion"].get<std::string>();
  if (!item.contains("expression") || !item["expression"].is_string())
    return make_error(where + ".expression", "needs a token expression (a b e f g h; ( ) | * + ? [ ] {n,m})");
  rule.expression = item["expression"].get<std::string>();
  auto regex = TokenRegex::compile(rule.expression);
  if (!regex) return make_error(where + ".expression", regex.error().text());
  rule.regex = std::move(regex.value());
  for (const char* key : {"program", "summary"}) {
    if (!item.contains(key)) continue;
    if (!item[key].is_string()) return make_error(where + "." + key, "must be a string");
  }
  rule.program = item.value("program", rule.motion);
  if (!is_valid_name(rule.program)) return make_error(where + ".program", "is not a program name");
  rule.summary = printable_line(item.value("summary", std::string()));
  for (const char* key : {"backward", "in_place"}) {
    if (!item.contains(key)) continue;
    if (!item[key].is_boolean()) return make_error(where + "." + key, "must be true or false");
  }
  rule.backward = item.value("backward", false);
  rule.in_place = item.value("in_place", false);
  if (item.contains("priority")) {
    const json& priority = item["priority"];
    const bool in_range = priority.is_number_unsigned() ? priority.get<uint64_t>() <= 1000
                          : priority.is_number_integer()
                              ? priority.get<int64_t>() >= -1000 && priority.get<int64_t>() <= 1000
                              : false;
    if (!in_range) return make_error(where + ".priority", "must be a whole number from -1000 to 1000");
    rule.priority = item["priority"].get<int>();
  }
  if (!item.contains("when") || !item["when"].is_array())
    return make_error(where + ".when",
                      "needs a list of conditions (an empty one takes every word the expression matches)");
  const json& when = item["when"];
  for (size_t j = 0; j < when.size(); ++j) {
    auto condition = read_condition(when[j], where + ".when[" + std::to_string(j) + "]");
    if (!condition) return condition.error();
    rule.when.push_back(std::move(condition.value()));
  }
  return rule;
}

double measured(const doodle_gesture& g, Measure measure) {
  switch (measure) {
    case Measure::height: return g.height;
    case Measure::length: return g.length;
    case Measure::alpha: return g.alpha;
    case Measure::pause_after: return g.pause_after;
    case Measure::turning: return g.turning;
    case Measure::loops: return g.loops;
    case Measure::clockwise_loops: return g.clockwise_loops;
    case Measure::counter_clockwise_loops: return g.loops - g.clockwise_loops;
    case Measure::dips: return g.dips;
    case Measure::corners: return g.corners;
    case Measure::sharp_corners: return g.sharp_corners;
    case Measure::turning_runs: return g.turning_runs;
    case Measure::straight_tokens: return g.straight_tokens;
    case Measure::flat_top: return g.flat_top;
    case Measure::feet_together: return g.feet_together;
    case Measure::previous: return 0;
  }
  return 0;
}

bool holds(const GestureCondition& c, const doodle_gesture& g, const doodle_thresholds& thresholds) {
  if (c.compare == Compare::in || c.compare == Compare::not_in) {
    const std::string_view previous = g.previous ? g.previous : "";
    bool listed = std::find(c.motions.begin(), c.motions.end(), previous) != c.motions.end();
    return listed == (c.compare == Compare::in);
  }
  const double value = measured(g, c.measure);
  if (c.compare == Compare::is) return (value != 0) == c.flag;
  // A threshold the host lacks is NaN, which fails every comparison: the rule then takes nothing.
  const double limit = c.threshold.empty()
                           ? c.number
                           : c.number * thresholds.get(thresholds.context, c.threshold.c_str(), DOODLE_NO_FALLBACK);
  switch (c.compare) {
    case Compare::above: return value > limit;
    case Compare::below: return value < limit;
    case Compare::at_least: return value >= limit;
    case Compare::at_most: return value <= limit;
    case Compare::equals: return value == limit;
    default: return false;
  }
}

int identify_by_rule(void* user, const doodle_gesture* gesture, const doodle_thresholds* thresholds,
                     doodle_identification* out) {
  const auto& rule = *static_cast<const GestureRule*>(user);
  if (const char* refusal = rule_refusal(rule, *gesture, *thresholds)) {
    out->refusal = refusal;
    return 0;
  }
  if (rule.in_place) out->in_place = 1;
  return 1;
}

}  // namespace

GestureRules parse_gesture_rules(std::string_view text, const std::string& file) {
  GestureRules result;
  auto root = parse_json_text(text);
  if (!root) {
    result.errors.push_back(make_error(file, root.error().text()));
    return result;
  }
  if (!root->is_object() || !root->contains("gestures") || !(*root)["gestures"].is_array()) {
    result.errors.push_back(make_error(file, "must be an object with a \"gestures\" array"));
    return result;
  }
  const json& list = (*root)["gestures"];
  if (list.size() > kMostRules) {
    result.errors.push_back(make_error(file, std::to_string(list.size()) + " gestures (a rules file declares at most " +
                                                 std::to_string(kMostRules) + "); none loaded"));
    return result;
  }
  const std::vector<size_t> lines = gesture_lines(text);
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string source = file + ":" + (i < lines.size() ? std::to_string(lines[i]) : std::string("?"));
    auto rule = read_rule(list[i], "gestures[" + std::to_string(i) + "]", source);
    if (!rule) {
      if (result.errors.size() < kMostErrors)
        result.errors.push_back(make_error(source, rule.error().text() + "; skipped"));
      else if (result.errors.size() == kMostErrors)
        result.errors.push_back(make_error(file, "more broken gestures, not listed"));
      continue;
    }
    result.rules.push_back(std::move(rule.value()));
  }
  return result;
}

const char* rule_refusal(const GestureRule& rule, const doodle_gesture& gesture, const doodle_thresholds& thresholds) {
  for (const GestureCondition& condition : rule.when)
    if (!holds(condition, gesture, thresholds)) return condition.refusal.c_str();
  return nullptr;
}

void add_rule_motions(Vocabulary& vocabulary, GestureRules rules, std::vector<std::string>& taken) {
  for (auto& error : rules.errors) vocabulary.errors.push_back(std::move(error));
  for (GestureRule& rule : rules.rules) {
    if (std::find(taken.begin(), taken.end(), rule.motion) != taken.end()) {
      vocabulary.errors.push_back(make_error(
          rule.source, "motion '" + rule.motion + "': duplicate name (a plugin or an earlier rule has it); skipped"));
      continue;
    }
    auto motion = std::make_shared<RegisteredMotion>();
    // The compiled expression moves to the motion, which recognition matches; the rule kept for
    // identify_by_rule is read for its conditions only.
    motion->regex = std::move(rule.regex);
    auto owned = std::make_shared<const GestureRule>(std::move(rule));
    motion->name = owned->motion;
    motion->plugin = "rules";
    motion->source = owned->source;
    motion->expression = owned->expression;
    motion->program = owned->program;
    motion->summary = owned->summary;
    motion->has_backward = owned->backward;
    motion->priority = owned->priority;
    motion->identify = &identify_by_rule;
    motion->user = const_cast<GestureRule*>(owned.get());  // read only, by identify_by_rule
    motion->user_data = owned;
    taken.push_back(motion->name);
    vocabulary.motions.push_back(std::move(motion));
  }
}

}  // namespace doodle
