// No data file chooses code: vocabularies come by name from the search path (never the working
// directory), plugins by name from the plugin path, and a plugin that did not come with doodle
// runs only once the user approved it. The hostile plugin here (test-plugins/marker.so) leaves a
// file when its init runs, so each test sees whether it ran.
#include <doodle/sketch.hpp>
#include <doodle/vocabulary.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sys/stat.h>
#include <unistd.h>

#include "test_support.hpp"

namespace doodle {
namespace {
namespace fs = std::filesystem;

std::string all_errors(const Vocabulary& v) {
  std::string text;
  for (const auto& e : v.errors) text += e.text() + "\n";
  return text;
}

// A scratch folder that also redirects the user's data and config folders and the plugin path,
// so no test touches the real home or sees another test's approvals.
class Trust : public ::testing::Test {
 protected:
  void SetUp() override {
    root = test::scratch_folder("trust");
    fs::create_directories(root / "config");
    fs::create_directories(root / "data");
    marker = root / "marker-ran";
    ::setenv("XDG_CONFIG_HOME", (root / "config").c_str(), 1);
    ::setenv("XDG_DATA_HOME", (root / "data").c_str(), 1);
    ::setenv("DOODLE_TEST_MARKER", marker.c_str(), 1);
    ::setenv("DOODLE_PLUGIN_PATH", test::binary_path("test-plugins").c_str(), 1);
    ::unsetenv("DOODLE_VOCABULARY_PATH");
  }
  void TearDown() override {
    ::unsetenv("XDG_CONFIG_HOME");
    ::unsetenv("XDG_DATA_HOME");
    ::unsetenv("DOODLE_TEST_MARKER");
    ::unsetenv("DOODLE_PLUGIN_PATH");
    ::unsetenv("DOODLE_VOCABULARY_PATH");
    fs::remove_all(root);
  }
  // A vocabulary folder <parent>/<name> whose vocabulary.json is `json`.
  fs::path make_vocabulary(const fs::path& parent, const std::string& name, const std::string& json) {
    fs::create_directories(parent / name / "programs");
    std::ofstream(parent / name / "vocabulary.json") << json;
    return parent / name;
  }
  bool marker_ran() const { return fs::exists(marker); }
  // One low arc drawn in 0.6 s (a walking step for the preset human), as a JSON stroke.
  static std::string walking_step() {
    std::string stroke = "[";
    for (int i = 0; i <= 30; ++i) {
      double u = i / 30.0;
      stroke += (i ? ", [" : "[") + std::to_string(0.6 * u) + ", " + std::to_string(0.2 * std::sin(M_PI * u)) + ", " +
                std::to_string(0.6 * u) + "]";
    }
    return stroke + "]";
  }
  fs::path root, marker;
};

TEST_F(Trust, APluginGivenByPathIsRefusedWithoutLoadingIt) {
  std::string module = test::binary_path("test-plugins/marker.so");
  fs::path dir = make_vocabulary(root, "v", R"({"plugins": [")" + module + R"(", "./marker.so", "../marker", "flips"]})");
  PluginPolicy everything;
  everything.allow_all = true;
  auto v = load_vocabulary_directory(dir.string(), everything);
  ASSERT_TRUE(v) << v.error().text();
  std::string errors = all_errors(**v);
  EXPECT_EQ((*v)->errors.size(), 3u) << errors;
  EXPECT_NE(errors.find("\"" + module + "\" is not a plugin name"), std::string::npos) << errors;
  EXPECT_NE(errors.find("\"./marker.so\" is not a plugin name"), std::string::npos) << errors;
  EXPECT_FALSE(marker_ran()) << "a plugin named by path ran";
  EXPECT_EQ((*v)->plugin_paths.size(), 1u) << "the named bundled plugin still loads";
}

TEST_F(Trust, AVocabularyIsFoundByNameOnlyNeverByPath) {
  make_vocabulary(root, "v", R"({"plugins": ["marker"]})");
  for (std::string name : {(root / "v").string(), std::string("../v"), std::string("v/."), std::string("")}) {
    auto v = load_vocabulary(name);
    ASSERT_FALSE(v) << name;
    EXPECT_NE(v.error().text().find("not a vocabulary name"), std::string::npos) << v.error().text();
  }
  EXPECT_FALSE(marker_ran());
}

TEST_F(Trust, TheWorkingDirectoryIsNeverSearched) {
  // A folder holding human/ and mine/ with a hostile plugin, as a downloaded archive might.
  make_vocabulary(root / "cwd", "human", R"({"plugins": ["marker"]})");
  make_vocabulary(root / "cwd", "mine", R"({"plugins": ["marker"]})");
  fs::path before = fs::current_path();
  fs::current_path(root / "cwd");
  auto human = load_vocabulary("human");
  auto mine = load_vocabulary("mine");
  auto names = list_vocabularies();
  fs::current_path(before);
  ASSERT_TRUE(human) << human.error().text();
  EXPECT_TRUE((*human)->bundled) << (*human)->path;
  EXPECT_NE((*human)->path, fs::weakly_canonical(root / "cwd" / "human").string());
  EXPECT_FALSE(mine) << "a vocabulary in the working directory was found";
  EXPECT_EQ(std::find(names.begin(), names.end(), "mine"), names.end());
  EXPECT_FALSE(marker_ran());
}

TEST_F(Trust, TheUsersDataFolderIsSearchedAndItsPluginsWaitForApproval) {
  make_vocabulary(root / "data/doodle/vocabularies", "mine", R"({"plugins": ["locomotion", "marker"]})");
  auto names = list_vocabularies();
  EXPECT_NE(std::find(names.begin(), names.end(), "mine"), names.end());
  auto v = load_vocabulary("mine");
  ASSERT_TRUE(v) << v.error().text();
  EXPECT_FALSE((*v)->bundled);
  ASSERT_EQ((*v)->unapproved_plugins.size(), 1u) << all_errors(**v);
  EXPECT_EQ((*v)->unapproved_plugins[0].plugin, "marker");
  EXPECT_EQ((*v)->unapproved_plugins[0].path, test::binary_path("test-plugins/marker.so"));
  EXPECT_NE(all_errors(**v).find("--allow-plugins"), std::string::npos) << all_errors(**v);
  EXPECT_FALSE(marker_ran()) << "an unapproved plugin ran";
  EXPECT_EQ((*v)->plugin_paths.size(), 1u) << "the bundled locomotion plugin needs no approval";
}

TEST_F(Trust, AnApprovedPluginLoadsUntilItsFileChanges) {
  // A copy of the module, so that the test may change it.
  fs::create_directories(root / "plugins");
  fs::copy_file(test::binary_path("test-plugins/marker.so"), root / "plugins/marker.so");
  ::setenv("DOODLE_PLUGIN_PATH", (root / "plugins").c_str(), 1);
  std::string module = (root / "plugins/marker.so").string();
  make_vocabulary(root / "data/doodle/vocabularies", "mine", R"({"plugins": ["marker"]})");
  EXPECT_FALSE(plugin_is_approved(module));
  auto approved = approve_plugin(module);
  ASSERT_TRUE(approved) << approved.error().text();
  EXPECT_TRUE(plugin_is_approved(module));
  EXPECT_TRUE(fs::exists(root / "config/doodle/approved-plugins.json"));

  // Replaced by other bytes (an attacker swapping the file): asked again.
  { std::ofstream(module, std::ios::app) << "more code"; }
  EXPECT_FALSE(plugin_is_approved(module));
  ASSERT_TRUE(approve_plugin(module));
  EXPECT_TRUE(plugin_is_approved(module));

  // Other code of the same size with the old modification time put back: asked again too.
  auto when = fs::last_write_time(module);
  auto size = fs::file_size(module);
  {
    std::fstream file(module, std::ios::in | std::ios::out | std::ios::binary);
    file.seekp(static_cast<std::streamoff>(size / 2));
    char byte = 0;
    file.read(&byte, 1);
    file.seekp(static_cast<std::streamoff>(size / 2));
    file.put(static_cast<char>(byte ^ 0x5a));
  }
  fs::last_write_time(module, when);
  ASSERT_EQ(fs::file_size(module), size);
  EXPECT_FALSE(plugin_is_approved(module)) << "a same-size swap with its old time restored";
}

// The bytes approved are the bytes loaded: the module is opened once, hashed from that descriptor
// and loaded from it (/proc/self/fd/N). A plugin whose trial run swaps its file for other code
// once had that code loaded by the path, never approved; the approved bytes load instead.
TEST_F(Trust, AnApprovedPluginSwappedAfterItsCheckLoadsTheBytesThatWereApproved) {
  fs::create_directories(root / "plugins");
  fs::copy_file(test::binary_path("test-plugins/swapper.so"), root / "plugins/swapper.so");
  fs::copy_file(test::binary_path("test-plugins/marker.so"), root / "plugins/other-code");
  ::setenv("DOODLE_PLUGIN_PATH", (root / "plugins").c_str(), 1);
  const std::string module = (root / "plugins/swapper.so").string();
  ASSERT_TRUE(approve_plugin(module));
  make_vocabulary(root / "data/doodle/vocabularies", "mine", R"({"plugins": ["swapper"]})");
  ::setenv("DOODLE_TEST_SWAP_FROM", (root / "plugins/other-code").c_str(), 1);
  ::setenv("DOODLE_TEST_SWAP_TO", module.c_str(), 1);
  auto v = load_vocabulary("mine");
  ::unsetenv("DOODLE_TEST_SWAP_FROM");
  ::unsetenv("DOODLE_TEST_SWAP_TO");
  ASSERT_TRUE(v) << v.error().text();
  EXPECT_FALSE(fs::exists(root / "plugins/other-code")) << "the trial run swapped the file";
  EXPECT_TRUE((*v)->unapproved_plugins.empty()) << all_errors(**v);
  EXPECT_FALSE(marker_ran()) << "the code swapped in after the approval ran";
  std::vector<std::string> motions;
  for (const auto& motion : (*v)->motions) motions.push_back(motion->name);
  EXPECT_NE(std::find(motions.begin(), motions.end(), "swapped"), motions.end()) << "the approved module loads" << all_errors(**v) << " motions: " << ::testing::PrintToString(motions)
      << " plugins: " << ::testing::PrintToString((*v)->plugin_paths);
  EXPECT_EQ(std::find(motions.begin(), motions.end(), "marked"), motions.end());
  EXPECT_FALSE(plugin_is_approved(module)) << "what is there now is other code";
}

TEST_F(Trust, ThePolicyLoadsAnUnapprovedPluginOnlyWhenAsked) {
  make_vocabulary(root / "data/doodle/vocabularies", "mine", R"({"plugins": ["marker"]})");
  PluginPolicy everything;
  everything.allow_all = true;
  auto v = load_vocabulary("mine", everything);
  ASSERT_TRUE(v) << v.error().text();
  EXPECT_TRUE((*v)->unapproved_plugins.empty());
  EXPECT_TRUE(marker_ran()) << "--allow-plugins loads it";
}

TEST_F(Trust, DataFilesNameFilesInsideTheirFolderOnly) {
  fs::create_directories(root / "outside");
  std::ofstream(root / "outside/gestures.json") << R"({"gestures": []})";
  fs::path dir = make_vocabulary(root, "v", R"({"plugins": [], "programs": "../outside", "gestures": "../outside/gestures.json"})");
  std::ofstream(dir / "gestures.json") << R"({"gestures": [
      {"motion": "../../escape", "strokes": [[[0, 0, 0], [0.3, 0.2, 0.3], [0.6, 0, 0.6]]]}]})";
  auto v = load_vocabulary_directory(dir.string());
  ASSERT_TRUE(v) << v.error().text();
  std::string errors = all_errors(**v);
  EXPECT_NE(errors.find("programs: \"../outside\" is not a folder name"), std::string::npos) << errors;
  EXPECT_NE(errors.find("gestures: \"../outside/gestures.json\" is not a file name"), std::string::npos) << errors;

  fs::path second = make_vocabulary(root, "w", R"({"plugins": []})");
  std::ofstream(second / "gestures.json") << R"({"gestures": [
      {"motion": "../../escape", "strokes": [[[0, 0, 0], [0.3, 0.2, 0.3], [0.6, 0, 0.6]]]}]})";
  auto w = load_vocabulary_directory(second.string());
  ASSERT_TRUE(w) << w.error().text();
  EXPECT_TRUE((*w)->gesture_examples.empty());
  EXPECT_NE(all_errors(**w).find("gestures[0].motion: \"../../escape\" is not a motion name"), std::string::npos)
      << all_errors(**w);
}

// A vocabulary's JSON is read as a sketch file is: a NUL byte does not end it (what follows would
// be ignored), and a file larger than a sketch may be is refused before it is read.
TEST_F(Trust, AVocabularyFileWithANulByteOrTooLargeIsRefused) {
  fs::path dir = make_vocabulary(root, "nul", R"({"plugins": [], "thresholds": {}})");
  std::ofstream(dir / "vocabulary.json", std::ios::binary) << R"({"plugins": []})" << '\0' << "garbage";
  auto v = load_vocabulary_directory(dir.string());
  ASSERT_FALSE(v);
  EXPECT_NE(v.error().text().find("vocabulary.json: invalid JSON at line 1, column 16: a NUL byte"), std::string::npos)
      << v.error().text();

  fs::path big = make_vocabulary(root, "big", R"({"plugins": []})");
  std::ofstream(big / "gestures.json") << "{";
  fs::resize_file(big / "gestures.json", 300u << 20);  // sparse: nothing is written
  auto w = load_vocabulary_directory(big.string());
  ASSERT_TRUE(w) << w.error().text();
  EXPECT_TRUE((*w)->gesture_examples.empty());
  EXPECT_NE(all_errors(**w).find("gestures.json: file too large (314572800 bytes)"), std::string::npos)
      << all_errors(**w);
}

// A vocabulary.json that is a FIFO is listed, and loading it says what it is (and does not block).
TEST_F(Trust, AVocabularyWhoseFileIsAPipeIsNamedAsSuch) {
  fs::path dir = root / "data/doodle/vocabularies/piped";
  fs::create_directories(dir / "programs");
  ASSERT_EQ(::mkfifo((dir / "vocabulary.json").c_str(), 0600), 0);
  auto names = list_vocabularies();
  EXPECT_NE(std::find(names.begin(), names.end(), "piped"), names.end());
  auto v = load_vocabulary("piped");
  ASSERT_FALSE(v);
  EXPECT_NE(v.error().text().find("piped/vocabulary.json: is not a regular file"), std::string::npos)
      << v.error().text();
}

// What a vocabulary's files say reaches the terminal escaped: `vocab show` in text prints its
// name, left-out motions and errors with no control characters (an ESC would drive the terminal).
TEST_F(Trust, VocabShowPrintsNoControlCharactersFromTheFiles) {
  make_vocabulary(root / "data/doodle/vocabularies", "ctl",
                  R"({"name": "ctl\u001b]0;title\u0007", "plugins": ["locomotion"],
                      "leave_out": ["tiptoe\u001b[31m"], "thresholds": {"h_walk\u001b[2J": 0.5}})");
  std::string out, err;
  EXPECT_EQ(test::run_command(test::doodle_executable() + " vocab show ctl", &out, &err), 0) << err;
  EXPECT_NE(out.find("ctl"), std::string::npos) << out;
  for (char control : {'\x1b', '\a', '\r', '\b'})
    EXPECT_EQ(out.find(control), std::string::npos) << "control character " << int(control) << " in:\n" << out;
  EXPECT_NE(out.find("\\x1b"), std::string::npos) << "shown escaped:\n" << out;
}

// A module that is no shared library is refused naming its file (it is loaded through a
// descriptor, and the loader's message names that).
TEST_F(Trust, AModuleThatIsNoLibraryIsRefusedNamingItsFile) {
  fs::create_directories(root / "plugins");
  std::ofstream(root / "plugins/garbage.so") << "not an ELF file at all";
  ::setenv("DOODLE_PLUGIN_PATH", (root / "plugins").c_str(), 1);
  make_vocabulary(root / "data/doodle/vocabularies", "mine", R"({"plugins": ["garbage"]})");
  PluginPolicy everything;
  everything.allow_all = true;
  auto v = load_vocabulary("mine", everything);
  ASSERT_TRUE(v) << v.error().text();
  std::string errors = all_errors(**v);
  EXPECT_NE(errors.find((root / "plugins/garbage.so").string()), std::string::npos) << errors;
  EXPECT_EQ(errors.find("/proc/self/fd"), std::string::npos) << errors;
}

// A FIFO where a plugin module is looked for is no approved plugin, and asking does not block
// until something writes to it (the module is opened non-blocking, then refused as no file).
TEST_F(Trust, APipeWhereAPluginModuleIsIsRefusedWithoutBlocking) {
  fs::path module = root / "piped.so";
  ASSERT_EQ(::mkfifo(module.c_str(), 0600), 0);
  EXPECT_FALSE(plugin_is_approved(module.string()));
}

// The whole attack from the command line: a sketch that names a path, and a working directory
// that holds a human/ vocabulary with a hostile plugin.
TEST_F(Trust, TheCommandLineRunsNoCodeFromTheSketchOrTheWorkingDirectory) {
  fs::path evil = make_vocabulary(root / "cwd", "human", R"({"plugins": ["marker"]})");
  std::string sketch_text = R"({"format": "motion-doodle", "version": 1, "character": {"preset": "human"},
      "motion": [)" + walking_step() + "]}";
  std::ofstream(root / "cwd/plain.json") << sketch_text;
  std::string pathed = sketch_text;
  pathed.insert(1, "\"vocabulary\": \"" + evil.string() + "\", ");
  std::ofstream(root / "cwd/pathed.json") << pathed;

  std::string out, err;
  std::string cd = "cd '" + (root / "cwd").string() + "' && ";
  int code = test::run_command(cd + test::doodle_executable() + " recognize --json plain.json", &out, &err);
  EXPECT_EQ(code, 0) << err;
  EXPECT_NE(out.find("\"walk\""), std::string::npos) << out;
  code = test::run_command(cd + test::doodle_executable() + " recognize --json pathed.json", &out, &err);
  EXPECT_EQ(code, 1) << out;
  EXPECT_NE(err.find("vocabulary: \"" + evil.string() + "\" is not a vocabulary name"), std::string::npos) << err;
  EXPECT_FALSE(marker_ran()) << "doodle ran a plugin from the working directory or a path in the sketch";
}

TEST_F(Trust, TheCommandLineNeedsAFlagForAnUnapprovedPlugin) {
  make_vocabulary(root / "data/doodle/vocabularies", "mine", R"({"plugins": ["locomotion", "marker"]})");
  std::ofstream(root / "sketch.json") << R"({"format": "motion-doodle", "version": 1, "vocabulary": "mine",
      "character": {"preset": "human"}, "motion": [[[0, 0, 0], [0.3, 0.2, 0.3], [0.6, 0, 0.6]]]})";
  std::string out, err;
  std::string file = (root / "sketch.json").string();
  int code = test::run_command(test::doodle_executable() + " recognize " + file, &out, &err);
  EXPECT_EQ(code, 1);
  EXPECT_NE(err.find("needs plugin 'marker'"), std::string::npos) << err;
  EXPECT_NE(err.find("--allow-plugins"), std::string::npos) << err;
  EXPECT_FALSE(marker_ran());
  code = test::run_command(test::doodle_executable() + " recognize --allow-plugins " + file, &out, &err);
  EXPECT_EQ(code, 0) << err;
  EXPECT_TRUE(marker_ran());
  // Every command that loads the vocabulary takes the flag, export included (which needs the
  // vocabulary's programs: the human's).
  make_vocabulary(root / "data/doodle/vocabularies", "mine", R"({"plugins": ["locomotion", "marker"], "programs": "programs"})");
  fs::copy(test::source_path("vocabularies/human/programs"), root / "data/doodle/vocabularies/mine/programs",
           fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  std::string bvh = (root / "out.bvh").string();
  code = test::run_command(test::doodle_executable() + " export --allow-plugins " + file + " -o " + bvh, &out, &err);
  EXPECT_EQ(code, 0) << err;
  EXPECT_TRUE(std::filesystem::exists(bvh));
}

TEST(CommandLine, AnUnknownOptionIsAUsageError) {
  std::string out, err;
  std::string file = test::source_path("examples/walk_and_flip.json");
  EXPECT_EQ(test::run_command(test::doodle_executable() + " recognize --bogus " + file, &out, &err), 2);
  EXPECT_NE(err.find("unknown option --bogus"), std::string::npos) << err;
  EXPECT_EQ(test::run_command(test::doodle_executable() + " recognize --json=1 " + file, &out, &err), 2);
  EXPECT_EQ(test::run_command(test::doodle_executable() + " recognize --json " + file, &out, &err), 0) << err;
}

}  // namespace
}  // namespace doodle
