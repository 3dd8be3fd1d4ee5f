// Gestures declared as data (issue 14, item 1): a rules file's motions are recognized with no
// compiled plugin, each condition reads the threshold it names, broken declarations are refused
// with their file, line and place while the others load, and `vocab show` says where each was
// declared.
#include <doodle/recognizer.hpp>
#include <doodle/vocabulary.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <unistd.h>

#include "test_support.hpp"
#include "vocabulary/gesture_rules.hpp"

namespace doodle {
namespace {
namespace fs = std::filesystem;

// Thresholds by name, as the host hands them to identify; a name it lacks gives the fallback.
struct FakeThresholds {
  std::map<std::string, double> values{{"h_walk", 0.4}, {"in_place_max", 0.15}, {"tiptoe_alpha", 0.35}};
  static double get(const void* context, const char* name, double fallback) {
    const auto& values = static_cast<const FakeThresholds*>(context)->values;
    auto it = values.find(name);
    return it == values.end() ? fallback : it->second;
  }
  doodle_thresholds view() const { return {sizeof(doodle_thresholds), this, &FakeThresholds::get}; }
};

doodle_gesture gesture_of(double height, double length, int loops, int clockwise, const char* previous) {
  doodle_gesture g{};
  g.struct_size = sizeof(doodle_gesture);
  g.word = "ab";
  g.height = height;
  g.length = length;
  g.alpha = 0.5;
  g.loops = loops;
  g.clockwise_loops = clockwise;
  g.previous = previous;
  return g;
}

const GestureRule& only_rule(const GestureRules& rules) {
  EXPECT_TRUE(rules.errors.empty()) << rules.errors.front().text();
  EXPECT_EQ(rules.rules.size(), 1u);
  return rules.rules.at(0);
}

TEST(GestureRules, EachConditionReadsItsMeasureAgainstTheThresholdItNames) {
  const GestureRules rules = parse_gesture_rules(R"({"gestures": [
    {"motion": "spin_hop", "expression": "[aegh]+([bfgh]+[aegh]+)*[bfgh]+", "when": [
      {"measure": "height", "above": "h_walk", "times": 0.5},
      {"measure": "length", "at_most": "in_place_max", "else": "it travels"},
      {"measure": "loops", "equals": 1},
      {"measure": "counter_clockwise_loops", "at_least": 1},
      {"measure": "feet_together", "is": false},
      {"measure": "previous", "not_in": ["stand"]}
    ]}]})",
                                                 "rules.json");
  const GestureRule& rule = only_rule(rules);
  EXPECT_EQ(rule.source, "rules.json:2");
  FakeThresholds thresholds;
  const doodle_thresholds view = thresholds.view();
  auto refusal = [&](doodle_gesture g) {
    const char* r = rule_refusal(rule, g, view);
    return std::string(r ? r : "");
  };
  EXPECT_EQ(refusal(gesture_of(0.3, 0.1, 1, 0, "walk")), "");
  EXPECT_EQ(refusal(gesture_of(0.15, 0.1, 1, 0, "walk")), "height not above 0.5 x h_walk");
  EXPECT_EQ(refusal(gesture_of(0.3, 0.5, 1, 0, "walk")), "it travels");
  EXPECT_EQ(refusal(gesture_of(0.3, 0.1, 2, 1, "walk")), "loops not equal to 1");
  EXPECT_EQ(refusal(gesture_of(0.3, 0.1, 1, 1, "walk")), "counter_clockwise_loops not at least 1");
  doodle_gesture together = gesture_of(0.3, 0.1, 1, 0, "walk");
  together.feet_together = 1;
  EXPECT_EQ(refusal(together), "feet_together");
  EXPECT_EQ(refusal(gesture_of(0.3, 0.1, 1, 0, "stand")), "previous not none of stand");
  // The threshold is read when the word is identified: the author's tuning moves the line.
  thresholds.values["h_walk"] = 0.8;
  EXPECT_EQ(refusal(gesture_of(0.3, 0.1, 1, 0, "walk")), "height not above 0.5 x h_walk");
  // One the host lacks (NaN) fails every comparison: the rule takes nothing rather than everything.
  thresholds.values.erase("h_walk");
  EXPECT_EQ(refusal(gesture_of(5, 0.1, 1, 0, "walk")), "height not above 0.5 x h_walk");
}

TEST(GestureRules, BrokenDeclarationsAreNamedWithTheirLineAndPlaceAndTheOthersLoad) {
  const GestureRules rules = parse_gesture_rules(R"({"gestures": [
    {"motion": "a_ok", "expression": "ab", "when": []},
    {"motion": "typo", "expression": "ab", "when": [{"measure": "heigth", "above": "h_walk"}]},
    {"motion": "raw_number", "expression": "ab", "when": [{"measure": "height", "above": 0.4}]},
    {"motion": "no_such", "expression": "ab", "when": [{"measure": "height", "above": "h_jump"}]},
    {"motion": "bad_regex", "expression": "a(b", "when": []},
    {"motion": "Bad Name", "expression": "ab", "when": []},
    {"motion": "wrong_op", "expression": "ab", "when": [{"measure": "flat_top", "above": 1}]},
    {"motion": "no_when", "expression": "ab"},
    {"motion": "typo_key", "expression": "ab", "when": [{"measure": "height", "above": "h_walk", "time": 1.5}]},
    {"motion": "huge", "expression": "ab", "priority": 18446744073709551615, "when": []}
  ]})",
                                                 "r.json");
  ASSERT_EQ(rules.rules.size(), 1u);
  EXPECT_EQ(rules.rules[0].motion, "a_ok");
  ASSERT_EQ(rules.errors.size(), 9u);
  auto error = [&](size_t k) { return rules.errors.at(k).text(); };
  EXPECT_EQ(error(0).rfind("r.json:3: gestures[1].when[0].measure: unknown measure \"heigth\" (one of height,", 0), 0u)
      << error(0);
  EXPECT_EQ(error(1).rfind("r.json:4: gestures[2].when[0].above: name the threshold it reads", 0), 0u) << error(1);
  EXPECT_EQ(error(2).rfind("r.json:5: gestures[3].when[0].above: \"h_jump\" is no threshold of recognition", 0), 0u)
      << error(2);
  EXPECT_EQ(error(3).rfind("r.json:6: gestures[4].expression: ", 0), 0u) << error(3);
  EXPECT_EQ(error(4).rfind("r.json:7: gestures[5].motion: needs a motion name", 0), 0u) << error(4);
  EXPECT_EQ(error(5).rfind("r.json:8: gestures[6].when[0]: \"flat_top\" is compared with is", 0), 0u) << error(5);
  EXPECT_EQ(error(6).rfind("r.json:9: gestures[7].when: needs a list of conditions", 0), 0u) << error(6);
  EXPECT_EQ(error(7).rfind("r.json:10: gestures[8].when[0].\"time\": unknown key", 0), 0u) << error(7);
  EXPECT_EQ(error(8).rfind("r.json:11: gestures[9].priority: must be a whole number from -1000 to 1000", 0), 0u)
      << error(8);
  for (size_t k = 0; k < rules.errors.size(); ++k) EXPECT_NE(error(k).find("; skipped"), std::string::npos) << error(k);
  // Not JSON at all: one error with its line and column.
  // Thousands of declarations: refused whole, with the bound.
  std::string many = R"({"gestures": [)";
  for (int i = 0; i < 300; ++i)
    many += std::string(i ? "," : "") + R"({"motion": "m", "expression": "ab", "when": []})";
  const GestureRules too_many = parse_gesture_rules(many + "]}", "r.json");
  ASSERT_EQ(too_many.errors.size(), 1u);
  EXPECT_EQ(too_many.errors[0].text(), "r.json: 300 gestures (a rules file declares at most 256); none loaded");
  const GestureRules broken = parse_gesture_rules("{\"gestures\": [\n  {\"motion\": }]}", "r.json");
  ASSERT_EQ(broken.errors.size(), 1u);
  EXPECT_NE(broken.errors[0].text().find("line 2"), std::string::npos) << broken.errors[0].text();
}

// A throwaway vocabulary directory: the human's locomotion and jumps, without their in-place
// motions, whose drawings the rules file's "pogo" takes instead.
struct RulesVocabulary {
  fs::path dir;
  explicit RulesVocabulary(const std::string& rules) {
    dir = fs::temp_directory_path() / ("doodle-rules-" + std::to_string(::getpid()));
    fs::create_directories(dir / "programs");
    std::ofstream(dir / "vocabulary.json")
        << R"({"plugins": ["locomotion", "jumps"], "leave_out": ["stomp_in_place", "tuck_jump"]})";
    std::ofstream(dir / "rules.json") << rules;
  }
  ~RulesVocabulary() { fs::remove_all(dir); }
};

const char* kPogoRules = R"({"gestures": [
  {"motion": "pogo", "expression": "[aefg][befg]|[aeg]+[bfg]+", "program": "tuck_jump", "in_place": true,
   "summary": "straight up over the jump line and down on the spot",
   "when": [{"measure": "length", "at_most": "in_place_max", "else": "it travels"},
            {"measure": "height", "above": "h_walk", "else": "it stays below the jump line"}]},
  {"motion": "walk", "expression": "ab", "when": []},
  {"motion": "tuck_jump", "expression": "ab", "when": [{"measure": "loops", "at_least": 5}]}
]})";

MotionPoints example_of(const Vocabulary& human, const std::string& motion) {
  auto example = std::find_if(human.gesture_examples.begin(), human.gesture_examples.end(),
                              [&](const GestureExample& e) { return e.motion == motion; });
  EXPECT_NE(example, human.gesture_examples.end()) << motion;
  return example == human.gesture_examples.end() ? MotionPoints{} : flatten_motion(example->strokes);
}

TEST(GestureRules, AVocabularysRulesFileRecognizesItsMotionWithNoPlugin) {
  RulesVocabulary temp(kPogoRules);
  auto loaded = load_vocabulary_directory(temp.dir.string());
  ASSERT_TRUE(loaded) << loaded.error().text();
  const Vocabulary& v = **loaded;
  auto pogo = std::find_if(v.motions.begin(), v.motions.end(), [](const auto& m) { return m->name == "pogo"; });
  ASSERT_NE(pogo, v.motions.end());
  EXPECT_EQ((*pogo)->plugin, "rules");
  EXPECT_EQ((*pogo)->source, (temp.dir / "rules.json").string() + ":2");
  // The second rule's name is the locomotion plugin's: refused with its place, the first still loads.
  std::string errors;
  for (const auto& e : v.errors) errors += e.text() + "\n";
  EXPECT_NE(errors.find((temp.dir / "rules.json").string() + ":6: motion 'walk': duplicate name"), std::string::npos)
      << errors;
  // A name the vocabulary leaves out is free for a rule.
  auto tuck = std::find_if(v.motions.begin(), v.motions.end(), [](const auto& m) { return m->name == "tuck_jump"; });
  ASSERT_NE(tuck, v.motions.end()) << errors;
  EXPECT_EQ((*tuck)->plugin, "rules");

  auto human = load_vocabulary("human");
  ASSERT_TRUE(human) << human.error().text();
  // The tuck jump's drawing is a pogo now, in place; the stomp's (below the jump line) is not,
  // and its reason says which condition refused it.
  Recognition tall = recognize(example_of(**human, "tuck_jump"), v, v.thresholds);
  ASSERT_EQ(tall.motions.size(), 1u);
  EXPECT_EQ(tall.motions[0].type, "pogo");
  Recognition low = recognize(example_of(**human, "stomp_in_place"), v, v.thresholds);
  ASSERT_EQ(low.motions.size(), 1u);
  EXPECT_EQ(low.motions[0].type, "unknown");
  std::string reasons;
  for (const WordTrace& trace : low.traces) reasons += trace.reason + "\n";
  EXPECT_NE(reasons.find("it stays below the jump line"), std::string::npos) << reasons;
  // The core drawings keep their motions.
  for (const char* motion : {"walk", "jump", "shuffle"}) {
    Recognition core = recognize(example_of(**human, motion), v, v.thresholds);
    ASSERT_FALSE(core.motions.empty()) << motion;
    EXPECT_EQ(core.motions.back().type, motion);
  }
}

TEST(GestureRules, TheExampleVocabularyDeclaresAGestureAsData) {
  auto example = load_vocabulary("example");
  ASSERT_TRUE(example) << example.error().text();
  for (const auto& e : (*example)->errors) ADD_FAILURE() << e.text();
  auto high_kick = std::find_if((*example)->motions.begin(), (*example)->motions.end(),
                                [](const auto& m) { return m->name == "high_kick"; });
  ASSERT_NE(high_kick, (*example)->motions.end());
  EXPECT_EQ((*high_kick)->plugin, "rules");
  EXPECT_TRUE((*high_kick)->has_backward);
  EXPECT_NE((*high_kick)->source.find("vocabularies/example/rules.json:2"), std::string::npos) << (*high_kick)->source;
}

}  // namespace
}  // namespace doodle
