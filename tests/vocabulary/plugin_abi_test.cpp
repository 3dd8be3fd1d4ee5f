// The plugin ABI as an outside author meets it: which versions load where, the struct sizes the
// host hands out, deinit once nothing can call the plugin any more, extensions asked for by id,
// and what a plugin logs reaching the user (docs/plugins.md, "The ABI").
#include <doodle/plugin.h>
#include <doodle/recognizer.hpp>
#include <doodle/vocabulary.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "test_support.hpp"
#include "vocabulary/plugin_host.hpp"

namespace doodle {
namespace {
namespace fs = std::filesystem;

std::string test_plugin(const std::string& name) { return test::binary_path("test-plugins/" + name + ".so"); }

std::string abi_text(uint32_t major, uint32_t minor) { return std::to_string(major) + "." + std::to_string(minor); }
const std::string kHostAbi = abi_text(DOODLE_PLUGIN_ABI_MAJOR, DOODLE_PLUGIN_ABI_MINOR);

std::string all_errors(const std::vector<Diagnostic>& errors) {
  std::string text;
  for (const auto& e : errors) text += e.text() + "\n";
  return text;
}

std::vector<std::string> lines_of(const std::vector<PluginMessage>& messages) {
  std::vector<std::string> lines;
  for (const auto& m : messages) lines.push_back(m.line());
  return lines;
}

bool has_motion(const std::vector<std::shared_ptr<const RegisteredMotion>>& motions, const std::string& name) {
  return std::any_of(motions.begin(), motions.end(), [&](auto& m) { return m->name == name; });
}

// A scratch folder holding the vocabulary `v` (vocabularies/v), with the test plugins on the plugin
// path and $DOODLE_TEST_MARKER in it: the lifecycle plugin writes "init" and "deinit" there.
class PluginAbiTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root = test::scratch_folder("abi");
    fs::create_directories(root / "vocabularies/v/programs");
    marker = root / "marker";
    ::setenv("DOODLE_TEST_MARKER", marker.c_str(), 1);
    ::setenv("DOODLE_PLUGIN_PATH", test::binary_path("test-plugins").c_str(), 1);
  }
  void TearDown() override {
    ::unsetenv("DOODLE_TEST_MARKER");
    ::unsetenv("DOODLE_PLUGIN_PATH");
    fs::remove_all(root);
  }
  // Loads `v` with vocabulary.json `json`, every plugin allowed (trust is vocabulary_trust_test's).
  std::shared_ptr<Vocabulary> load(const std::string& json) {
    std::ofstream(root / "vocabularies/v/vocabulary.json") << json;
    PluginPolicy policy;
    policy.allow_all = true;
    auto vocabulary = load_vocabulary_directory((root / "vocabularies/v").string(), policy);
    EXPECT_TRUE(vocabulary) << (vocabulary ? "" : vocabulary.error().text());
    return vocabulary ? vocabulary.value() : nullptr;
  }
  // What the lifecycle plugin wrote to the marker, one line a call.
  std::string marks() const {
    std::ifstream in(marker);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  fs::path root, marker;
};

TEST(PluginAbi, APluginLoadsInAHostOfItsMajorWithTheSameMinorOrANewerOne) {
  EXPECT_TRUE(doodle_plugin_abi_is_compatible(1, 3, 1, 0)) << "built for 1.0, loads in 1.3";
  EXPECT_TRUE(doodle_plugin_abi_is_compatible(2, 3, 2, 3));
  EXPECT_TRUE(doodle_plugin_abi_is_compatible(2, 0, 2, 0));
  EXPECT_FALSE(doodle_plugin_abi_is_compatible(2, 3, 2, 4)) << "needs a newer minor";
  EXPECT_FALSE(doodle_plugin_abi_is_compatible(2, 3, 1, 0)) << "an older major";
  EXPECT_FALSE(doodle_plugin_abi_is_compatible(2, 3, 3, 0)) << "a newer major";
}

TEST(PluginAbi, HasFieldSaysWhetherAStructReachesTheField) {
  doodle_gesture gesture{};
  gesture.struct_size = offsetof(doodle_gesture, turning);  // as a host built before `turning` would
  EXPECT_TRUE(DOODLE_HAS_FIELD(&gesture, doodle_gesture, word));
  EXPECT_TRUE(DOODLE_HAS_FIELD(&gesture, doodle_gesture, turning_runs));
  EXPECT_FALSE(DOODLE_HAS_FIELD(&gesture, doodle_gesture, turning));
  gesture.struct_size = sizeof(doodle_gesture);
  EXPECT_TRUE(DOODLE_HAS_FIELD(&gesture, doodle_gesture, turning));
  doodle_identification out{};
  out.struct_size = offsetof(doodle_identification, refusal);
  EXPECT_FALSE(DOODLE_HAS_FIELD(&out, doodle_identification, refusal));
  const doodle_host* none = nullptr;
  EXPECT_FALSE(DOODLE_HAS_FIELD(none, doodle_host, get_extension));
}

TEST_F(PluginAbiTest, APluginBuiltForAnOlderMinorLoadsInANewerHost) {
  PluginAbi newer{DOODLE_PLUGIN_ABI_MAJOR, DOODLE_PLUGIN_ABI_MINOR + 3};
  for (const char* name : {"lifecycle", "old_style"}) {
    PluginLoadResult loaded = load_plugin_file(test_plugin(name), {}, newer);
    EXPECT_TRUE(loaded.errors.empty()) << name << ": " << all_errors(loaded.errors);
    EXPECT_EQ(loaded.motions.size(), 1u) << name;
    EXPECT_TRUE(loaded.plugin) << name;
  }
  std::string told = "plugin lifecycle: host ABI " + abi_text(newer.major, newer.minor);
  PluginLoadResult loaded = load_plugin_file(test_plugin("lifecycle"), {}, newer);
  auto lines = lines_of(loaded.messages);
  EXPECT_TRUE(std::any_of(lines.begin(), lines.end(), [&](auto& l) { return l.rfind(told, 0) == 0; }))
      << "the plugin sees the host's minor";
}

TEST_F(PluginAbiTest, APluginThatNeedsANewerMinorIsRefusedWithTheFileAndBothVersions) {
  auto v = load(R"({"plugins": ["locomotion", "newer_minor"]})");
  ASSERT_TRUE(v);
  ASSERT_EQ(v->errors.size(), 1u) << all_errors(v->errors);
  EXPECT_EQ(v->errors[0].where, test_plugin("newer_minor"));
  std::string versions = "built for plugin ABI " + abi_text(DOODLE_PLUGIN_ABI_MAJOR, DOODLE_PLUGIN_ABI_MINOR + 1) +
                         ", this doodle's is " + kHostAbi + ": it needs a newer doodle";
  EXPECT_NE(v->errors[0].message.find(versions), std::string::npos) << v->errors[0].message;
  EXPECT_FALSE(has_motion(v->motions, "from_the_future"));
  EXPECT_TRUE(has_motion(v->motions, "walk")) << "the good plugin still loads";
  // The minor alone was the reason: a host of that minor loads it.
  PluginLoadResult loaded =
      load_plugin_file(test_plugin("newer_minor"), {}, {DOODLE_PLUGIN_ABI_MAJOR, DOODLE_PLUGIN_ABI_MINOR + 1});
  EXPECT_TRUE(loaded.errors.empty()) << all_errors(loaded.errors);
  EXPECT_TRUE(has_motion(loaded.motions, "from_the_future"));
}

TEST_F(PluginAbiTest, APluginOfTheFirstMajorIsRefusedByItsFirstFieldBeforeItsInitRuns) {
  // Its init aborts: refusing it any later would end the test.
  auto v = load(R"({"plugins": ["abi_one", "jumps"]})");
  ASSERT_TRUE(v);
  ASSERT_EQ(v->errors.size(), 1u) << all_errors(v->errors);
  EXPECT_EQ(v->errors[0].where, test_plugin("abi_one"));
  EXPECT_NE(v->errors[0].message.find("built for plugin ABI 1, this doodle's is " + kHostAbi), std::string::npos)
      << v->errors[0].message;
  EXPECT_NE(v->errors[0].message.find("rebuild it"), std::string::npos) << v->errors[0].message;
  EXPECT_TRUE(has_motion(v->motions, "jump"));
}

TEST_F(PluginAbiTest, ADescriptorWithOnlyTheOldVersionFieldStillLoads) {
  auto v = load(R"({"plugins": ["old_style"]})");
  ASSERT_TRUE(v);
  EXPECT_TRUE(v->errors.empty()) << all_errors(v->errors);
  EXPECT_TRUE(has_motion(v->motions, "old_step"));
}

TEST_F(PluginAbiTest, DeinitRunsOnceWhenTheLastCopyOfTheVocabularyAndOfItsMotionsIsGone) {
  // A module's trial run (in a child, once a process) calls init and deinit too: let it happen
  // first, so that what follows counts this process's own load only.
  load(R"({"plugins": ["lifecycle"]})");
  fs::remove(marker);
  auto v = load(R"({"plugins": ["lifecycle"]})");
  ASSERT_TRUE(v);
  ASSERT_TRUE(v->errors.empty()) << all_errors(v->errors);
  EXPECT_EQ(marks(), "init\n");
  auto copy = std::make_shared<Vocabulary>(*v);  // as the editor copies it to apply its sliders
  v.reset();
  EXPECT_EQ(marks(), "init\n") << "a copy still holds the plugin";
  auto motion =
      *std::find_if(copy->motions.begin(), copy->motions.end(), [](auto& m) { return m->name == "lifecycle_step"; });
  copy.reset();
  EXPECT_EQ(marks(), "init\n") << "a motion that calls into the plugin still exists";
  ::testing::internal::CaptureStderr();
  motion.reset();
  std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(marks(), "init\ndeinit\n") << "deinit once, with the host init was given";
  // Logged once the vocabulary is in use, a message goes to stderr directly.
  EXPECT_NE(err.find("doodle: plugin lifecycle: goodbye from deinit\n"), std::string::npos) << err;
}

TEST_F(PluginAbiTest, APluginThatRefusesToLoadGetsNoDeinit) {
  PluginLoadResult loaded = load_plugin_file(test_plugin("refuses"), {});
  EXPECT_FALSE(loaded.plugin);
  EXPECT_TRUE(loaded.motions.empty());
}

TEST_F(PluginAbiTest, WhatAPluginLogsWhileLoadingIsKeptWithItsNameAndSeverity) {
  auto v = load(R"({"plugins": ["locomotion", "lifecycle"]})");
  ASSERT_TRUE(v);
  ASSERT_TRUE(v->errors.empty()) << all_errors(v->errors);
  ASSERT_EQ(v->plugin_messages.size(), 4u);
  const PluginMessage& hello = v->plugin_messages[0];
  EXPECT_EQ(hello.plugin, "lifecycle");
  EXPECT_EQ(hello.module, test_plugin("lifecycle"));
  EXPECT_EQ(hello.severity, PluginMessage::Severity::info);
  EXPECT_EQ(hello.line(), "plugin lifecycle: hello from init");
  const PluginMessage& warning = v->plugin_messages[2];
  EXPECT_EQ(warning.severity, PluginMessage::Severity::warning) << "through the doodle.log extension";
  EXPECT_EQ(warning.line(), "plugin lifecycle: warning: a warning from init");
}

TEST_F(PluginAbiTest, AThresholdAPluginMisspellsIsNamedInAWarningAtLoad) {
  auto v = load(R"({"plugins": ["misspelled_threshold"]})");
  ASSERT_TRUE(v);
  ASSERT_TRUE(v->errors.empty()) << all_errors(v->errors);
  EXPECT_TRUE(has_motion(v->motions, "misspelt")) << "a warning, not a refusal";
  std::vector<std::string> lines = lines_of(v->plugin_messages);
  ASSERT_EQ(lines.size(), 1u) << "d_maxstep is a threshold: only h_wlak is warned about";
  EXPECT_NE(lines[0].find("plugin misspelled_threshold: warning: reads the threshold 'h_wlak'"), std::string::npos)
      << lines[0];
}

// The trial child reports threshold names filtered and bounded; a plugin can write lines of its
// own on the pipe it inherits, so the parent holds them to the same: at most 16 names, each at
// most 64 of letters, digits, '_', '-' (any other byte a '?'). One that floods the pipe is refused.
TEST_F(PluginAbiTest, LinesAPluginForgesOnItsTrialReportAreHeldToWhatTheHostReports) {
  auto v = load(R"({"plugins": ["forged_report"]})");
  ASSERT_TRUE(v);
  ASSERT_TRUE(v->errors.empty()) << all_errors(v->errors);
  std::vector<std::string> lines = lines_of(v->plugin_messages);
  EXPECT_EQ(lines.size(), kMaxUnknownThresholds);
  const std::string prefix = "reads the threshold '";
  for (const std::string& line : lines) {
    size_t at = line.find(prefix);
    ASSERT_NE(at, std::string::npos) << line;
    std::string name = line.substr(at + prefix.size());
    name = name.substr(0, name.find('\''));
    EXPECT_FALSE(name.empty()) << line;
    EXPECT_LE(name.size(), 64u) << line;
    EXPECT_EQ(name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-?"),
              std::string::npos)
        << line;
  }
  EXPECT_NE(std::find_if(lines.begin(), lines.end(),
                         [](const std::string& line) { return line.find("'??????etc?passwd'") != std::string::npos; }),
            lines.end());

  auto flooded = load(R"({"plugins": ["flood_report"]})");
  ASSERT_TRUE(flooded);
  EXPECT_NE(all_errors(flooded->errors).find("wrote more than 65536 bytes on its trial run's report pipe"),
            std::string::npos)
      << all_errors(flooded->errors);
  EXPECT_FALSE(has_motion(flooded->motions, "forged"));
}

TEST_F(PluginAbiTest, TheBundledPluginsReadOnlyThresholdsRecognitionHas) {
  auto v = load(R"({"plugins": ["locomotion", "jumps", "flips", "gymnastics", "mechbot"]})");
  ASSERT_TRUE(v);
  ASSERT_TRUE(v->errors.empty()) << all_errors(v->errors);
  for (const std::string& line : lines_of(v->plugin_messages))
    EXPECT_EQ(line.find("reads the threshold"), std::string::npos) << line;
}

TEST_F(PluginAbiTest, AnUnknownExtensionIdGivesNull) {
  // The plugin asks for "doodle.no_such_extension" (and a null id) and refuses to load, status 5,
  // on anything but NULL.
  auto v = load(R"({"plugins": ["lifecycle"]})");
  ASSERT_TRUE(v);
  EXPECT_TRUE(v->errors.empty()) << all_errors(v->errors);
  auto lines = lines_of(v->plugin_messages);
  EXPECT_NE(std::find(lines.begin(), lines.end(), "plugin lifecycle: doodle.no_such_extension: NULL"), lines.end());
}

// Records the struct sizes of what the host hands to identify.
struct SeenSizes {
  uint32_t gesture = 0, thresholds = 0, identification = 0;
};
int record_sizes(void* user, const doodle_gesture* gesture, const doodle_thresholds* thresholds,
                 doodle_identification* out) {
  auto& seen = *static_cast<SeenSizes*>(user);
  seen = {gesture->struct_size, thresholds->struct_size, out->struct_size};
  return 1;
}

TEST_F(PluginAbiTest, TheHostSetsStructSizeOnWhatItHandsOut) {
  auto v = load(R"({"plugins": ["lifecycle"]})");
  ASSERT_TRUE(v);
  auto lines = lines_of(v->plugin_messages);
  std::string host = "plugin lifecycle: host ABI " + kHostAbi + ", struct_size " + std::to_string(sizeof(doodle_host));
  EXPECT_NE(std::find(lines.begin(), lines.end(), host), lines.end()) << "doodle_host";

  Vocabulary vocabulary;
  SeenSizes seen;
  auto motion = std::make_shared<RegisteredMotion>();
  motion->name = "sized";
  motion->identify = &record_sizes;
  motion->user = &seen;
  motion->regex = TokenRegex::compile("h").value();
  vocabulary.motions.push_back(motion);
  Word word;
  word.symbols = "h";
  doodle_gesture gesture{};  // struct_size 0, as a caller may build one: the host sets it
  gesture.word = "h";
  Motion identified = identify_word(word, gesture, vocabulary, vocabulary.thresholds, nullptr);
  EXPECT_EQ(identified.type, "sized");
  EXPECT_EQ(seen.gesture, sizeof(doodle_gesture));
  EXPECT_EQ(seen.thresholds, sizeof(doodle_thresholds));
  EXPECT_EQ(seen.identification, sizeof(doodle_identification));
}

TEST_F(PluginAbiTest, TheCommandLinePrintsWhatAPluginLogsOnStderr) {
  std::ofstream(root / "vocabularies/v/vocabulary.json") << R"({"plugins": ["lifecycle"]})";
  std::string out, err;
  std::string command = "DOODLE_VOCABULARY_PATH='" + (root / "vocabularies").string() + "' " +
                        test::doodle_executable() + " vocab show v --allow-plugins";
  EXPECT_EQ(test::run_command(command, &out, &err), 0) << err;
  EXPECT_NE(err.find("doodle: plugin lifecycle: hello from init\n"), std::string::npos) << err;
  EXPECT_NE(err.find("doodle: plugin lifecycle: warning: a warning from init\n"), std::string::npos) << err;
  EXPECT_NE(err.find("doodle: plugin lifecycle: goodbye from deinit\n"), std::string::npos) << err;
  EXPECT_EQ(marks(), "init\ndeinit\ninit\ndeinit\n") << "its trial run in a child, then the command's own load, "
                                                        "which unloads its vocabulary too";
}

}  // namespace
}  // namespace doodle
