// Gestures declared as data (docs/plugins.md, "Gestures as data"): a vocabulary's rules file
// gives motions as a token expression plus conditions on the measured gesture, each naming the
// threshold it reads. The built-in "rules" plugin interprets them; nothing is compiled or loaded.
#pragma once
#include <doodle/diagnostics.hpp>
#include <doodle/plugin.h>
#include <doodle/token_regex.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace doodle {

struct Vocabulary;

// One condition: a measure of the gesture compared with a threshold (by name, scaled by `times`)
// or a number, a flag, or the motion before it against a list of names.
struct GestureCondition {
  enum class Measure {
    height,
    length,
    alpha,
    pause_after,
    turning,  // metres, ratio, seconds, turns
    loops,
    clockwise_loops,
    counter_clockwise_loops,
    dips,
    corners,
    sharp_corners,  // counts
    turning_runs,
    straight_tokens,
    flat_top,
    feet_together,  // flags
    previous,       // the motion before it
  };
  enum class Compare { above, below, at_least, at_most, equals, is, in, not_in };
  Measure measure = Measure::height;
  Compare compare = Compare::above;
  std::string threshold;             // the threshold it reads, or empty for `number`
  double number = 0;                 // a number, or the factor on the threshold (`times`, default 1)
  bool flag = false;                 // for `is`
  std::vector<std::string> motions;  // for `in` and `not_in`
  std::string refusal;               // shown in an unknown's reason when this condition fails the word
};

struct GestureRule {
  std::string motion, expression, program, summary;
  std::string source;  // "FILE:LINE" of its declaration
  bool backward = false, in_place = false;
  int priority = 0;
  std::vector<GestureCondition> when;  // all must hold
  TokenRegex regex;                    // the expression, compiled
};

struct GestureRules {
  std::vector<GestureRule> rules;
  std::vector<Diagnostic> errors;  // broken declarations, each with its place; they are skipped
};

// Reads a rules file's text ({"gestures": [...]}); `file` names it in places and sources.
GestureRules parse_gesture_rules(std::string_view text, const std::string& file);

// Null when the gesture meets every condition of the rule, else the first failing one's refusal.
const char* rule_refusal(const GestureRule& rule, const doodle_gesture& gesture, const doodle_thresholds& thresholds);

// The rules' motions registered in the vocabulary as the built-in plugin "rules" (after the
// compiled plugins: a name one of them took, or in `taken`, is an error with its place).
void add_rule_motions(Vocabulary& vocabulary, GestureRules rules, std::vector<std::string>& taken);

}  // namespace doodle
