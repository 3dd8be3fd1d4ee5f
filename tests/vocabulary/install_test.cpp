// The installed layout (docs/contract.md): `cmake --install` into a scratch prefix, then the installed
// doodle run from another folder uses only what was installed, and a plugin project of one's own
// builds against the installed CMake package (find_package(doodle), doodle::plugin) and loads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unistd.h>

#include "test_support.hpp"

#ifndef DOODLE_CMAKE_COMMAND
#define DOODLE_CMAKE_COMMAND "cmake"
#endif
#ifndef DOODLE_CMAKE_GENERATOR
#define DOODLE_CMAKE_GENERATOR "Unix Makefiles"
#endif
#ifndef DOODLE_CXX_COMPILER
#define DOODLE_CXX_COMPILER "c++"
#endif

namespace doodle {
namespace {
namespace fs = std::filesystem;

bool starts_with(const std::string& text, const std::string& prefix) { return text.rfind(prefix, 0) == 0; }

// A scratch root holding the prefix and a working folder that is neither tree, with the user's
// data, config and the search path variables pointed into it (no test sees the real home).
class Installed : public ::testing::Test {
 protected:
  void SetUp() override {
    root = test::scratch_folder("install");
    fs::create_directories(root / "elsewhere");
    ::setenv("XDG_CONFIG_HOME", (root / "config").c_str(), 1);
    ::setenv("XDG_DATA_HOME", (root / "data").c_str(), 1);
    ::unsetenv("DOODLE_PLUGIN_PATH");
    ::unsetenv("DOODLE_VOCABULARY_PATH");
    before = fs::current_path();
  }
  void TearDown() override {
    fs::current_path(before);
    for (const char* name : {"XDG_CONFIG_HOME", "XDG_DATA_HOME", "DOODLE_PLUGIN_PATH", "DOODLE_VOCABULARY_PATH"})
      ::unsetenv(name);
    std::error_code error;
    fs::remove_all(root, error);
  }

  // `cmake --install <build> --prefix <prefix>`; true when it worked (its output is in `log`).
  bool install(const fs::path& prefix) {
    return test::run_argv({DOODLE_CMAKE_COMMAND, "--install", test::binary_path(""), "--prefix", prefix.string()},
                          &log, true) == 0;
  }

  // The installed doodle run in root/elsewhere: its exit status, stdout (or with with_stderr both).
  int doodle(const fs::path& prefix, std::vector<std::string> arguments, std::string* output, bool with_stderr = false) {
    arguments.insert(arguments.begin(), (prefix / "bin/doodle").string());
    fs::current_path(root / "elsewhere");
    int status = test::run_argv(arguments, output, with_stderr);
    fs::current_path(before);
    return status;
  }

  nlohmann::json doodle_json(const fs::path& prefix, const std::vector<std::string>& arguments) {
    std::string out;
    int status = doodle(prefix, arguments, &out);
    EXPECT_EQ(status, 0) << out;
    auto json = nlohmann::json::parse(out, nullptr, false);
    EXPECT_FALSE(json.is_discarded()) << out;
    return json;
  }

  fs::path root, before;
  std::string log;
};

// Installed, then moved (a prefix is not baked in), with one vocabulary and one plugin taken out
// again: the installed doodle must not fetch them from the source and build trees it came from,
// which is what keeps it working once those are gone.
TEST_F(Installed, TheInstalledDoodleUsesOnlyItsOwnFolders) {
  ASSERT_TRUE(install(root / "stage")) << log;
  fs::rename(root / "stage", root / "moved");
  const fs::path prefix = fs::weakly_canonical(root / "moved");
  for (const char* file : {"bin/doodle", "lib/doodle/plugins/locomotion.so", "share/doodle/vocabularies/human/vocabulary.json",
                           "share/doodle/examples/walk_and_flip.json", "include/doodle/plugin.h",
                           "lib/cmake/doodle/doodleConfig.cmake", "lib/cmake/doodle/doodleConfigVersion.cmake"})
    EXPECT_TRUE(fs::is_regular_file(prefix / file)) << file << " is not installed\n" << log;
  fs::remove_all(prefix / "share/doodle/vocabularies/mechbot");
  fs::remove(prefix / "lib/doodle/plugins/example.so");

  auto names = doodle_json(prefix, {"vocab", "list", "--json"});
  auto listed = [&](const std::string& name) { return std::find(names.begin(), names.end(), name) != names.end(); };
  EXPECT_TRUE(listed("human")) << names.dump();
  EXPECT_FALSE(listed("mechbot")) << "the installed doodle found a vocabulary that is not installed: " << names.dump();

  auto human = doodle_json(prefix, {"vocab", "show", "human", "--json"});
  EXPECT_TRUE(starts_with(human.value("path", ""), (prefix / "share/doodle/vocabularies").string())) << human["path"];
  ASSERT_EQ(human["plugin_files"].size(), 4u) << human.dump(2);
  for (const auto& file : human["plugin_files"])
    EXPECT_TRUE(starts_with(file.get<std::string>(), (prefix / "lib/doodle/plugins").string())) << file;
  EXPECT_TRUE(human["errors"].empty()) << human["errors"].dump(2);

  auto example = doodle_json(prefix, {"vocab", "show", "example", "--json"});
  EXPECT_NE(example["errors"].dump().find("example.so"), std::string::npos)
      << "the plugin taken out of the installation loaded from elsewhere: " << example.dump(2);
  for (const auto& file : example["plugin_files"])
    EXPECT_TRUE(starts_with(file.get<std::string>(), prefix.string())) << file;

  auto recognized =
      doodle_json(prefix, {"recognize", "--json", (prefix / "share/doodle/examples/walk_and_flip.json").string()});
  std::vector<std::string> types;
  for (const auto& motion : recognized["motions"]) types.push_back(motion.value("type", ""));
  EXPECT_NE(std::find(types.begin(), types.end(), "walk"), types.end()) << recognized["motions"].dump();
  EXPECT_NE(std::find(types.begin(), types.end(), "front_flip"), types.end()) << recognized["motions"].dump();
}

// docs/plugins.md "Outside the source tree", step by step: the project file, the template's code
// renamed, configure and build against the prefix, a vocabulary of one's own naming the plugin,
// and the installed doodle loading it from DOODLE_PLUGIN_PATH once allowed.
TEST_F(Installed, APluginProjectOfOnesOwnBuildsAgainstThePackageAndLoads) {
  const fs::path project_file = test::source_path("tests/vocabulary/plugin_project/CMakeLists.txt");
  const std::string project_text = test::read_text(project_file);
  ASSERT_FALSE(project_text.empty()) << project_file;
  EXPECT_NE(test::read_text(test::source_path("docs/plugins.md")).find(project_text), std::string::npos)
      << "docs/plugins.md no longer shows " << project_file << " as it is";

  ASSERT_TRUE(install(root / "prefix")) << log;
  const fs::path prefix = fs::weakly_canonical(root / "prefix");
  const fs::path project = root / "mymoves";
  fs::create_directories(project);
  fs::copy_file(project_file, project / "CMakeLists.txt");
  std::string code = test::read_text(test::source_path("plugins/example/example.cpp"));
  const std::string entry_name = "\"example\", \"1.0\"";
  ASSERT_NE(code.find(entry_name), std::string::npos) << "the template's entry no longer names itself so";
  code.replace(code.find(entry_name), entry_name.size(), "\"mymoves\", \"1.0\"");
  std::ofstream(project / "mymoves.cpp") << code;

  std::string out;
  ASSERT_EQ(test::run_argv({DOODLE_CMAKE_COMMAND, "-S", project.string(), "-B", (project / "build").string(), "-G",
                            DOODLE_CMAKE_GENERATOR, "-DCMAKE_BUILD_TYPE=Release", "-DCMAKE_CXX_COMPILER=" DOODLE_CXX_COMPILER,
                            "-DCMAKE_PREFIX_PATH=" + prefix.string()},
                           &out, true),
            0)
      << out;
  ASSERT_EQ(test::run_argv({DOODLE_CMAKE_COMMAND, "--build", (project / "build").string()}, &out, true), 0) << out;
  const fs::path module = project / "build/mymoves.so";
  ASSERT_TRUE(fs::is_regular_file(module)) << out;

  // A vocabulary of one's own: the installed human one copied, with the new plugin as its only one.
  const fs::path vocabularies = root / "vocabularies";
  fs::create_directories(vocabularies);
  fs::copy(prefix / "share/doodle/vocabularies/human", vocabularies / "mine", fs::copy_options::recursive);
  auto vocabulary = nlohmann::json::parse(test::read_text(vocabularies / "mine/vocabulary.json"));
  vocabulary["name"] = "mine";
  vocabulary["plugins"] = {"mymoves"};
  std::ofstream(vocabularies / "mine/vocabulary.json") << vocabulary.dump(2);
  ::setenv("DOODLE_VOCABULARY_PATH", vocabularies.c_str(), 1);
  ::setenv("DOODLE_PLUGIN_PATH", (project / "build").c_str(), 1);

  // The template's kick: a straight stroke up, then a curved fall, lower than the jump line.
  nlohmann::json stroke = nlohmann::json::array();
  for (int i = 0; i <= 20; ++i) stroke.push_back({0.02 * i / 20, 0.3 * i / 20, 0.2 * i / 20});
  for (int i = 1; i <= 30; ++i) {
    double a = i / 30.0 * M_PI / 2;
    stroke.push_back({0.02 + 0.38 * std::sin(a), 0.3 * std::cos(a), 0.2 + 0.4 * i / 30});
  }
  nlohmann::json sketch = {{"format", "motion-doodle"}, {"version", 1}, {"vocabulary", "mine"},
                           {"character", {{"preset", "human"}}}, {"motion", {stroke}}};
  const std::string kick = (root / "kick.json").string();
  std::ofstream(kick) << sketch.dump();

  // Not bundled, so not loaded until the user allows it.
  EXPECT_EQ(doodle(prefix, {"recognize", "--json", kick}, &out, true), 1) << out;
  EXPECT_NE(out.find("--allow-plugins"), std::string::npos) << out;

  auto shown = doodle_json(prefix, {"vocab", "show", "mine", "--json", "--allow-plugins"});
  ASSERT_EQ(shown["plugin_files"].size(), 1u) << shown.dump(2);
  EXPECT_EQ(fs::weakly_canonical(shown["plugin_files"][0].get<std::string>()), fs::weakly_canonical(module));
  bool listed = false;
  for (const auto& motion : shown["motions"]) listed |= motion.value("name", "") == "kick" && motion.value("plugin", "") == "mymoves";
  EXPECT_TRUE(listed) << shown["motions"].dump(2);

  auto recognized = doodle_json(prefix, {"recognize", "--json", "--allow-plugins", kick});
  ASSERT_EQ(recognized["motions"].size(), 1u) << recognized.dump(2);
  EXPECT_EQ(recognized["motions"][0].value("type", ""), "kick") << recognized.dump(2);
}

}  // namespace
}  // namespace doodle
