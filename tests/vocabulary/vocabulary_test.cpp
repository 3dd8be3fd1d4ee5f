// Vocabularies and the plugin host: the bundled vocabularies load whole, and broken plugins or
// data are refused with the file and the reason while everything else still loads.
#include <doodle/recognizer.hpp>
#include <doodle/thresholds.hpp>
#include <doodle/vocabulary.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <unistd.h>

#include "test_support.hpp"

namespace doodle {
namespace {
namespace fs = std::filesystem;

std::shared_ptr<Vocabulary> load(const std::string& name) {
  auto vocabulary = load_vocabulary(name);
  EXPECT_TRUE(vocabulary) << (vocabulary ? "" : vocabulary.error().text());
  return vocabulary ? vocabulary.value() : nullptr;
}

bool has_motion(const Vocabulary& v, const std::string& name) {
  return std::any_of(v.motions.begin(), v.motions.end(), [&](auto& m) { return m->name == name; });
}

std::string all_errors(const Vocabulary& v) {
  std::string text;
  for (const auto& e : v.errors) text += e.text() + "\n";
  return text;
}

// A throwaway vocabulary directory whose vocabulary.json is `json`.
struct TempVocabulary {
  fs::path dir;
  explicit TempVocabulary(const std::string& json) {
    static int counter = 0;
    dir = fs::temp_directory_path() / ("doodle-vocab-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::create_directories(dir / "programs");
    std::ofstream(dir / "vocabulary.json") << json;
  }
  ~TempVocabulary() { fs::remove_all(dir); }
};

std::string test_plugin(const std::string& name) { return test::binary_path("test-plugins/" + name + ".so"); }

// Loads a throwaway vocabulary with the test plugins on the plugin path, all allowed (the tests
// of the trust rules are in vocabulary_trust_test.cpp).
std::shared_ptr<Vocabulary> load_with_test_plugins(const TempVocabulary& temp) {
  ::setenv("DOODLE_PLUGIN_PATH", test::binary_path("test-plugins").c_str(), 1);
  PluginPolicy policy;
  policy.allow_all = true;
  auto vocabulary = load_vocabulary_directory(temp.dir.string(), policy);
  ::unsetenv("DOODLE_PLUGIN_PATH");
  EXPECT_TRUE(vocabulary) << (vocabulary ? "" : vocabulary.error().text());
  return vocabulary ? vocabulary.value() : nullptr;
}

TEST(Vocabulary, TheBundledVocabulariesAreFound) {
  auto names = list_vocabularies();
  EXPECT_NE(std::find(names.begin(), names.end(), "human"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "mechbot"), names.end());
}

TEST(Vocabulary, HumanHasEighteenMotionsThirtyOneWithBackwardVariants) {
  auto human = load("human");
  ASSERT_TRUE(human);
  EXPECT_TRUE(human->errors.empty()) << all_errors(*human);
  size_t backward = 0;
  for (const auto& m : human->motions) backward += m->has_backward;
  EXPECT_EQ(human->motions.size(), 18u);
  EXPECT_EQ(human->motions.size() + backward, 31u);
  for (const char* core : {"walk", "tiptoe", "stomp_walk", "stiff_walk", "moonwalk", "shuffle", "slide",
                           "stomp_in_place", "hop", "jump", "leap", "front_flip", "back_flip", "stand"})
    EXPECT_TRUE(has_motion(*human, core)) << core;
  EXPECT_EQ(human->kind, CharacterKind::human);
  EXPECT_DOUBLE_EQ(human->thresholds.h_walk, 0.40);
  EXPECT_DOUBLE_EQ(human->thresholds.d_maxstep, 1.00);
  EXPECT_DOUBLE_EQ(human->threshold_values.at("stand_pause"), 0.5);
}

TEST(Vocabulary, MechbotHasItsOwnGaitsAndTheHumanMotionsItCanDo) {
  auto mechbot = load("mechbot");
  ASSERT_TRUE(mechbot);
  EXPECT_TRUE(mechbot->errors.empty()) << all_errors(*mechbot);
  EXPECT_EQ(mechbot->kind, CharacterKind::mechbot);
  for (const char* gait : {"march", "skitter", "quake_stomp", "thruster_hop", "spring_jump"}) {
    auto m = std::find_if(mechbot->motions.begin(), mechbot->motions.end(), [&](auto& m) { return m->name == gait; });
    ASSERT_NE(m, mechbot->motions.end()) << gait;
    EXPECT_EQ((*m)->plugin, "mechbot") << gait;
    ASSERT_TRUE(mechbot->programs.contains(gait)) << gait;
    EXPECT_NE(mechbot->programs[gait].value("summary", "").find("mech-bot"), std::string::npos)
        << gait << ": its own program, not a borrowed one";
  }
  for (const char* kept : {"walk", "stiff_walk", "moonwalk", "shuffle", "slide", "jump", "leap", "front_flip",
                           "back_flip", "stand"})
    EXPECT_TRUE(has_motion(*mechbot, kept)) << kept;
  // Their drawings are the gaits' (tip-toe, stomp walk, stomp in place, hop, tuck jump), or they
  // need arms (the twist, the butterfly, the handspring).
  for (const char* gone : {"tiptoe", "stomp_walk", "stomp_in_place", "hop", "tuck_jump", "flip_twist", "butterfly",
                           "front_handspring"})
    EXPECT_FALSE(has_motion(*mechbot, gone)) << gone;
  // `vocab show` names those its plugins registered and it left out (the rest are not loaded).
  EXPECT_EQ(mechbot->left_out, (std::vector<std::string>{"tiptoe", "stomp_walk", "stomp_in_place", "hop",
                                                         "tuck_jump", "flip_twist"}));
  EXPECT_TRUE(load("human")->left_out.empty());
  EXPECT_TRUE(mechbot->programs.contains("hold")) << "the filler comes from the human's programs";
}

TEST(Vocabulary, UnknownNameSaysWhatExists) {
  auto missing = load_vocabulary("klingon");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().text().find("no such vocabulary"), std::string::npos);
  EXPECT_NE(missing.error().text().find("human"), std::string::npos);
}

TEST(PluginHost, RefusesAPluginOfAnotherAbiVersion) {
  TempVocabulary temp(R"({"plugins": ["locomotion", "wrong_abi"]})");
  auto v = load_with_test_plugins(temp);
  ASSERT_TRUE(v);
  ASSERT_EQ(v->errors.size(), 1u) << all_errors(*v);
  EXPECT_EQ(v->errors[0].where, test_plugin("wrong_abi"));
  std::string versions = "built for plugin ABI " + std::to_string(DOODLE_PLUGIN_ABI_MAJOR + 1) + ", this doodle's is " +
                         std::to_string(DOODLE_PLUGIN_ABI_MAJOR) + "." + std::to_string(DOODLE_PLUGIN_ABI_MINOR);
  EXPECT_NE(v->errors[0].message.find(versions), std::string::npos) << v->errors[0].message;
  EXPECT_TRUE(has_motion(*v, "walk")) << "the good plugin still loads";
}

TEST(PluginHost, RefusesAModuleWithoutTheEntryPoint) {
  TempVocabulary temp(R"({"plugins": ["missing_symbol", "jumps"]})");
  auto v = load_with_test_plugins(temp);
  ASSERT_TRUE(v);
  ASSERT_EQ(v->errors.size(), 1u) << all_errors(*v);
  EXPECT_NE(v->errors[0].message.find("missing symbol doodle_plugin_entry"), std::string::npos);
  EXPECT_TRUE(has_motion(*v, "jump"));
}

TEST(PluginHost, RefusesEachBrokenMotionButKeepsTheGoodOne) {
  TempVocabulary temp(R"({"plugins": ["locomotion", "bad_motions"]})");
  auto v = load_with_test_plugins(temp);
  ASSERT_TRUE(v);
  std::string errors = all_errors(*v);
  EXPECT_EQ(v->errors.size(), 3u) << errors;
  EXPECT_NE(errors.find("motion 'broken': expression \"a(b\" at 3: missing ')'"), std::string::npos) << errors;
  EXPECT_NE(errors.find("motion 'walk': duplicate name"), std::string::npos) << errors;
  EXPECT_NE(errors.find("motion 'lazy': no identify callback"), std::string::npos) << errors;
  EXPECT_TRUE(has_motion(*v, "cartwheel"));
  EXPECT_FALSE(has_motion(*v, "broken"));
  EXPECT_FALSE(has_motion(*v, "lazy"));
  auto walk = std::find_if(v->motions.begin(), v->motions.end(), [](auto& m) { return m->name == "walk"; });
  ASSERT_NE(walk, v->motions.end());
  EXPECT_EQ((*walk)->plugin, "locomotion") << "the first registration of a name wins";
}

TEST(PluginHost, APluginThatRefusesLeavesNothingBehind) {
  TempVocabulary temp(R"({"plugins": ["refuses"]})");
  auto v = load_with_test_plugins(temp);
  ASSERT_TRUE(v);
  ASSERT_EQ(v->errors.size(), 1u) << all_errors(*v);
  EXPECT_NE(v->errors[0].message.find("refused to load (status 7)"), std::string::npos);
  EXPECT_FALSE(has_motion(*v, "ghost"));
}

TEST(PluginHost, AMissingPluginIsNamed) {
  TempVocabulary temp(R"({"plugins": ["no_such_plugin", "flips"]})");
  auto v = load_with_test_plugins(temp);
  ASSERT_TRUE(v);
  ASSERT_EQ(v->errors.size(), 1u) << all_errors(*v);
  EXPECT_EQ(v->errors[0].where, "no_such_plugin.so");
  EXPECT_TRUE(has_motion(*v, "front_flip"));
}

TEST(VocabularyData, BrokenThresholdsAreListedAndDefaultsKept) {
  TempVocabulary temp(R"({"plugins": [], "thresholds": {"h_walk": "high", "d_maxstep": -4,
                          "jump_height": 1, "stand_pause": 0.8}})");
  auto v = load_with_test_plugins(temp);
  ASSERT_TRUE(v);
  std::string errors = all_errors(*v);
  EXPECT_EQ(v->errors.size(), 3u) << errors;
  EXPECT_NE(errors.find("thresholds.h_walk: not a number"), std::string::npos) << errors;
  EXPECT_NE(errors.find("thresholds.d_maxstep: -4 is outside"), std::string::npos) << errors;
  EXPECT_NE(errors.find("thresholds.jump_height: unknown threshold"), std::string::npos) << errors;
  EXPECT_DOUBLE_EQ(v->thresholds.h_walk, 0.40);
  EXPECT_DOUBLE_EQ(v->thresholds.d_maxstep, 1.00);
  EXPECT_DOUBLE_EQ(v->thresholds.stand_pause, 0.8);
}

TEST(VocabularyData, ThresholdsThatCrossEachOtherAreNamedAndBothDefaultsKept) {
  // Each within its range, but the least step higher than the jump line and a flight's least
  // gravity above its most: no arc would be a step, every flight clamped both ways.
  TempVocabulary temp(R"({"plugins": [], "thresholds": {"step_min_height": 0.25, "h_walk": 0.2,
                          "gravity_min": 30, "gravity_max": 20, "d_maxstep": 1.5}})");
  auto v = load_with_test_plugins(temp);
  ASSERT_TRUE(v);
  std::string errors = all_errors(*v);
  EXPECT_EQ(v->errors.size(), 2u) << errors;
  std::string file = (temp.dir / "vocabulary.json").string();
  EXPECT_NE(errors.find(file + ": thresholds: step_min_height (0.25) must not exceed h_walk (0.2)"), std::string::npos) << errors;
  EXPECT_NE(errors.find("gravity_min (30) must not exceed gravity_max (20)"), std::string::npos) << errors;
  Vocabulary defaults;
  EXPECT_DOUBLE_EQ(v->thresholds.step_min_height, defaults.thresholds.step_min_height);
  EXPECT_DOUBLE_EQ(v->thresholds.h_walk, defaults.thresholds.h_walk);
  EXPECT_DOUBLE_EQ(v->motion_limits.gravity_min, defaults.motion_limits.gravity_min);
  EXPECT_DOUBLE_EQ(v->motion_limits.gravity_max, defaults.motion_limits.gravity_max);
  EXPECT_DOUBLE_EQ(v->thresholds.d_maxstep, 1.5);  // in order with the rest: kept
  // The defaults are in order.
  EXPECT_TRUE(misordered_thresholds(defaults).empty());
}

TEST(VocabularyData, NumbersOutsideTheirRangesAreNamedWithTheValueAndTheRange) {
  TempVocabulary temp(R"({"plugins": [], "preset_leg_length": 1e-320,
                          "thresholds": {"h_walk": 1e300, "d_maxstep": 1e-320, "stand_pause": -1}})");
  std::ofstream(temp.dir / "gestures.json") << R"({"gestures": [
      {"motion": "walk", "strokes": [[[0, 0, 0], [1e300, 0.2, 0.3]]]},
      {"motion": "hop", "strokes": [[[0, 0, -1e300]]]},
      {"motion": "jump", "strokes": [[[0, 0, 0], [0.5, 1.0, 0.4], [1.0, 0, 0.8]]]}]})";
  auto v = load_with_test_plugins(temp);
  ASSERT_TRUE(v);
  std::string errors = all_errors(*v);
  std::string file = (temp.dir / "vocabulary.json").string();
  for (std::string expected : {file + ": preset_leg_length: 1e-320 is outside [0.05, 10] m; 0.84 is kept",
                               file + ": thresholds.h_walk: 1e+300 is outside [", file + ": thresholds.d_maxstep: 1e-320 is outside [",
                               file + ": thresholds.stand_pause: -1 is outside [",
                               std::string("gestures.json: gestures[0].strokes[0][1]: x = 1e+300 is out of range"),
                               std::string("gestures.json: gestures[1].strokes[0][0]: t = -1e+300 is out of range")})
    EXPECT_NE(errors.find(expected), std::string::npos) << "expected: " << expected << "\nerrors: " << errors;
  EXPECT_EQ(v->errors.size(), 6u) << errors;
  EXPECT_DOUBLE_EQ(v->preset_leg_length, 0.84);
  EXPECT_DOUBLE_EQ(v->thresholds.h_walk, 0.40);
  EXPECT_DOUBLE_EQ(v->thresholds.d_maxstep, 1.00);
  ASSERT_EQ(v->gesture_examples.size(), 1u) << "the entry in range still loads";
}

TEST(VocabularyData, UnreadableVocabularyJsonIsAnError) {
  TempVocabulary temp("{ not json");
  auto v = load_vocabulary_directory(temp.dir.string());
  ASSERT_FALSE(v);
  EXPECT_NE(v.error().text().find("vocabulary.json: invalid JSON"), std::string::npos) << v.error().text();
}

TEST(VocabularyData, BrokenProgramFilesAreListed) {
  TempVocabulary temp(R"({"plugins": []})");
  std::ofstream(temp.dir / "programs" / "walk.json") << "{ \"stages\": [ ";
  std::ofstream(temp.dir / "programs" / "jump.json") << "{ \"stages\": [] }";
  auto v = load_with_test_plugins(temp);
  ASSERT_TRUE(v);
  ASSERT_EQ(v->errors.size(), 1u) << all_errors(*v);
  EXPECT_NE(v->errors[0].where.find("walk.json"), std::string::npos);
  EXPECT_TRUE(v->programs.contains("jump"));
  EXPECT_FALSE(v->programs.contains("walk"));
}

TEST(VocabularyData, LeftOutMotionsAreGoneAndOnesNoPluginHasAreNamed) {
  TempVocabulary temp(R"({"plugins": ["locomotion"], "leave_out": ["tiptoe", "tiptoo", 3, "stand"]})");
  auto v = load_with_test_plugins(temp);
  ASSERT_TRUE(v);
  std::string errors = all_errors(*v);
  std::string file = (temp.dir / "vocabulary.json").string();
  EXPECT_EQ(v->errors.size(), 3u) << errors;
  EXPECT_NE(errors.find(file + ": leave_out[1]: 'tiptoo' is no motion of the vocabulary's plugins"), std::string::npos)
      << errors;
  EXPECT_NE(errors.find(file + ": leave_out[2]: 3 is not a motion name"), std::string::npos) << errors;
  EXPECT_NE(errors.find(file + ": leave_out[3]: 'stand' is no motion"), std::string::npos) << errors;
  EXPECT_FALSE(has_motion(*v, "tiptoe"));
  EXPECT_TRUE(has_motion(*v, "walk"));
  EXPECT_TRUE(has_motion(*v, "stand"));
  // The human's tip-toe drawing is not read as the motion left out.
  auto human = load("human");
  ASSERT_TRUE(human);
  auto example = std::find_if(human->gesture_examples.begin(), human->gesture_examples.end(),
                              [](const GestureExample& e) { return e.motion == "tiptoe"; });
  ASSERT_NE(example, human->gesture_examples.end());
  const MotionPoints points = flatten_motion(example->strokes);
  ASSERT_EQ(recognize(points, *human, human->thresholds).motions.at(0).type, "tiptoe");
  Recognition r = recognize(points, *v, v->thresholds);
  ASSERT_FALSE(r.motions.empty());
  for (const auto& m : r.motions) EXPECT_NE(m.type, "tiptoe");
}

TEST(VocabularyData, ProgramsComeFromEachFolderListedTheFirstHoldingOneGivingIt) {
  TempVocabulary temp(R"({"plugins": []})");
  const std::string sibling = temp.dir.filename().string() + "-lender";
  const fs::path lender = temp.dir.parent_path() / sibling;
  fs::create_directories(lender / "programs");
  std::ofstream(temp.dir / "programs" / "walk.json") << R"({"summary": "own", "stages": []})";
  std::ofstream(lender / "programs" / "walk.json") << R"({"summary": "borrowed", "stages": []})";
  std::ofstream(lender / "programs" / "jump.json") << R"({"summary": "borrowed", "stages": []})";
  std::ofstream(temp.dir / "vocabulary.json")
      << R"({"plugins": [], "programs": ["programs", "../)" << sibling << R"(/programs", "/etc", 5]})";
  auto v = load_with_test_plugins(temp);
  fs::remove_all(lender);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->programs["walk"].value("summary", ""), "own");
  EXPECT_EQ(v->programs["jump"].value("summary", ""), "borrowed");
  std::string errors = all_errors(*v);
  EXPECT_EQ(v->errors.size(), 2u) << errors;
  EXPECT_NE(errors.find("programs[2]: \"/etc\" is not a folder name"), std::string::npos) << errors;
  EXPECT_NE(errors.find("programs[3]: \"5\" is not a folder name"), std::string::npos) << errors;
}

TEST(Thresholds, EveryNamedThresholdRoundTripsThroughTheTable) {
  Vocabulary v;
  std::set<std::string> names;
  for (const auto& info : threshold_table()) {
    EXPECT_TRUE(names.insert(info.name).second) << "duplicate threshold " << info.name;
    EXPECT_LT(info.min, info.max) << info.name;
    double value = info.min + 0.25 * (info.max - info.min);
    info.set(v, value);
    EXPECT_DOUBLE_EQ(info.get(v), value) << info.name;
  }
  EXPECT_TRUE(names.count("h_walk") && names.count("corner_speed_fraction") && names.count("parallel_axes_deg"));
}

TEST(Thresholds, JumpLineAndStepScaleWithTheLegs) {
  RecognitionThresholds base;
  auto scaled = scaled_for_character(base, 0.42, 0.84);
  EXPECT_DOUBLE_EQ(scaled.h_walk, 0.20);
  EXPECT_DOUBLE_EQ(scaled.d_maxstep, 0.50);
  EXPECT_DOUBLE_EQ(scaled.stand_pause, base.stand_pause);
}

}  // namespace
}  // namespace doodle
