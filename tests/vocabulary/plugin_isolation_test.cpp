// Plugins that crash, hang or quit cost only their own gestures: each is tried in a child process
// before the process trusts it and refused by name when the trial fails, while this test process
// survives and the rest of the vocabulary still recognizes its gestures; one that crashes later,
// at run time, is named by the command line. The hostile modules: broken_plugins/hostile.cpp.
#include <doodle/recognizer.hpp>
#include <doodle/vocabulary.hpp>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "test_support.hpp"

namespace doodle {
namespace {
namespace fs = std::filesystem;

// A low arc from x0 to x1 (0.6 s a metre), as JSON points and as timed points.
TimedStroke arc(double x0, double x1, double height, double t0) {
  TimedStroke stroke;
  for (int i = 0; i <= 30; ++i) {
    double u = i / 30.0;
    stroke.push_back({x0 + (x1 - x0) * u, height * std::sin(kPi * u), t0 + 0.6 * (x1 - x0) * u});
  }
  return stroke;
}
std::string json_of(const std::vector<TimedStroke>& strokes) {
  std::string text = "[";
  for (const auto& stroke : strokes) {
    text += text.size() > 1 ? ", [" : "[";
    for (size_t i = 0; i < stroke.size(); ++i)
      text += (i ? ", [" : "[") + std::to_string(stroke[i].x) + ", " + std::to_string(stroke[i].y) + ", " +
              std::to_string(stroke[i].t) + "]";
    text += "]";
  }
  return text + "]";
}

class PluginIsolation : public ::testing::Test {
 protected:
  // The user's vocabulary "mine": the bundled locomotion and `hostile`.
  fs::path vocabulary_with(const std::string& hostile) {
    return user.add_vocabulary("mine", R"({"plugins": ["locomotion", ")" + hostile + R"("]})");
  }
  // Runs `recognize --allow-plugins` on a walking step, then an arc 4 m high (which `fragile`, after
  // passing its trial, crashes on): the exit status, and stdout and stderr in `output`.
  int recognize_crashing_sketch(std::string& output) {
    fs::path sketch = user.root / "sketch.json";
    std::ofstream(sketch) << R"({"format": "motion-doodle", "version": 1, "vocabulary": "mine",
      "character": {"preset": "human"}, "motion": )" +
                                 json_of({arc(0, 0.6, 0.2, 0), arc(0.6, 2.6, 4.0, 0.36)}) + "}";
    return test::run_argv({test::doodle_executable(), "recognize", "--allow-plugins", sketch.string()}, &output, true);
  }
  test::ScratchUser user{"isolation"};
};

struct Hostile {
  const char* plugin;
  const char* what;  // what the refusal says happened, after "plugin 'x' (path) "
};

class HostilePlugin : public PluginIsolation, public ::testing::WithParamInterface<Hostile> {};

TEST_P(HostilePlugin, IsRefusedByNameAfterItsTrialRunAndTheRestStillRecognizes) {
  const Hostile hostile = GetParam();
  PluginPolicy everything;
  everything.allow_all = true;
  auto started = std::chrono::steady_clock::now();
  auto v = load_vocabulary_directory(vocabulary_with(hostile.plugin).string(), everything);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  ASSERT_TRUE(v) << v.error().text();
  // Still here: the plugin's code ran in a child process only.
  std::string module = test::binary_path("test-plugins/" + std::string(hostile.plugin) + ".so");
  std::string expected = "plugin '" + std::string(hostile.plugin) + "' (" + module + ") " + hostile.what;
  std::string errors;
  for (const auto& e : (*v)->errors) errors += e.text() + "\n";
  ASSERT_EQ((*v)->errors.size(), 1u) << errors;
  EXPECT_EQ((*v)->errors[0].where, module);
  EXPECT_NE(errors.find(expected), std::string::npos) << "expected: " << expected << "\nerrors: " << errors;
  EXPECT_EQ((*v)->plugin_paths.size(), 1u) << "only locomotion loaded";
  for (const auto& motion : (*v)->motions) EXPECT_NE(motion->name, hostile.plugin);
  EXPECT_LT(seconds, 10.0) << "a hung trial is stopped at its limit";

  // The rest of the vocabulary recognizes its gestures: two walking steps.
  auto r = recognize(flatten_motion({arc(0, 0.6, 0.2, 0), arc(0.6, 1.2, 0.2, 0.36)}), **v, (*v)->thresholds);
  ASSERT_FALSE(r.motions.empty());
  for (const auto& motion : r.motions) EXPECT_EQ(motion.type, "walk");
}

INSTANTIATE_TEST_SUITE_P(
    CrashHangOrQuit, HostilePlugin,
    ::testing::Values(Hostile{"crash_init", "crashed with SIGSEGV in init during its trial run"},
                      Hostile{"crash_identify", "crashed with SIGSEGV in identify of motion 'crash_identify' during its trial run"},
                      Hostile{"hang_identify", "did not finish its trial run within 2 s (stopped in identify of motion 'hang_identify')"},
                      Hostile{"exit_init", "exited (status 0) in init during its trial run without finishing it"}),
    [](const ::testing::TestParamInfo<Hostile>& info) { return std::string(info.param.plugin); });

TEST_F(PluginIsolation, ABundledPluginPassesItsTrialRun) {
  auto v = load_vocabulary("human");
  ASSERT_TRUE(v) << v.error().text();
  EXPECT_TRUE((*v)->errors.empty()) << (*v)->errors[0].text();
  EXPECT_EQ((*v)->plugin_paths.size(), (*v)->plugin_names.size());
}

// The crash report is written by a signal handler, which escapes nothing: a newline in the plugin
// folder's name must already be escaped in the label it writes, so the report stays one line.
TEST_F(PluginIsolation, ACrashReportStaysOneLineWhateverThePluginFolderIsCalled) {
  vocabulary_with("fragile");
  fs::path odd = user.root / "odd\nfolder";
  fs::create_directories(odd);
  fs::copy_file(test::binary_path("test-plugins/fragile.so"), odd / "fragile.so");
  ::setenv("DOODLE_PLUGIN_PATH", odd.c_str(), 1);
  std::string output;
  int code = recognize_crashing_sketch(output);
  ::setenv("DOODLE_PLUGIN_PATH", test::binary_path("test-plugins").c_str(), 1);
  EXPECT_NE(code, 0) << output;
  EXPECT_NE(output.find("odd\\nfolder/fragile.so) crashed with SIGSEGV in identify of motion 'fragile'"),
            std::string::npos)
      << output;
  EXPECT_EQ(output.find("odd\nfolder"), std::string::npos) << output;
}

TEST_F(PluginIsolation, APluginThatCrashesAfterItsTrialIsNamedByTheCommandLine) {
  vocabulary_with("fragile");
  std::string output;
  int code = recognize_crashing_sketch(output);
  EXPECT_NE(code, 0) << output;
  std::string module = test::binary_path("test-plugins/fragile.so");
  EXPECT_NE(output.find("doodle: error: plugin 'fragile' (" + module +
                        ") crashed with SIGSEGV in identify of motion 'fragile'"),
            std::string::npos)
      << output;
  // Without the arc it crashes on, the same vocabulary recognizes the step.
  fs::path sketch = user.root / "sketch.json";
  std::ofstream(sketch) << R"({"format": "motion-doodle", "version": 1, "vocabulary": "mine",
      "character": {"preset": "human"}, "motion": )" + json_of({arc(0, 0.6, 0.2, 0)}) + "}";
  code = test::run_argv({test::doodle_executable(), "recognize", "--json", "--allow-plugins", sketch.string()}, &output);
  EXPECT_EQ(code, 0) << output;
  EXPECT_NE(output.find("\"walk\""), std::string::npos) << output;
}

}  // namespace
}  // namespace doodle
