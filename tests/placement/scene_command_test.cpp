// `doodle bake --json` and `doodle recognize --json` on a sketch with a scene, end to end: [x, y, z]
// joints, each motion's place in the scene, and hostile or broken scenes refused with exit 1.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "test_support.hpp"

namespace doodle::test {
namespace {

namespace fs = std::filesystem;

std::string doodle(const std::string& arguments, int& status, std::string* err = nullptr) {
  std::string out, error;
  status = run_command(doodle_executable() + " " + arguments, &out, &error);
  if (err) *err = error;
  return out;
}

TEST(SceneCommands, BakeGivesEveryJointInThreeDimensions) {
  int status = 0;
  std::string err;
  std::string out = doodle("bake --json --fps 30 " + source_path("examples/figure1c.json"), status, &err);
  ASSERT_EQ(status, 0) << err;
  auto baked = nlohmann::json::parse(out);
  EXPECT_EQ(baked["fps"], 30);
  ASSERT_FALSE(baked["frames"].empty());
  double widest_z = 0;
  for (const auto& frame : baked["frames"]) {
    for (const char* name : {"hip", "neck", "head_top", "right_knee", "right_ankle", "right_toe", "left_knee",
                             "left_ankle", "left_toe", "right_wrist", "left_wrist"})
      ASSERT_EQ(frame["joints"][name].size(), 3u) << name;
    ASSERT_EQ(frame["com"].size(), 3u);
    widest_z = std::max(widest_z, std::abs(frame["joints"]["hip"][2].get<double>()));
  }
  EXPECT_GT(widest_z, 0.5) << "the example's route turns across the street";
}

TEST(SceneCommands, RecognizeSaysWhereEachMotionIsInTheScene) {
  int status = 0;
  std::string err;
  auto out = nlohmann::json::parse(doodle("recognize --json " + source_path("examples/figure1c.json"), status, &err));
  ASSERT_EQ(status, 0) << err;
  ASSERT_FALSE(out["motions"].empty());
  for (const auto& motion : out["motions"]) {
    ASSERT_EQ(motion["scene"]["start"].size(), 3u);
    ASSERT_EQ(motion["scene"]["end"].size(), 3u);
    ASSERT_EQ(motion["scene"]["heading"].size(), 3u);
  }
  EXPECT_FALSE(out["scene"]["planes"].empty());
  // The two-dimensional keys keep their meaning in the unrolled frame: every gesture goes forward.
  for (const auto& motion : out["motions"]) {
    EXPECT_NE(motion["direction"], "backward") << motion.dump();
  }
}

TEST(SceneCommands, HostileAndBrokenScenesAreRefused) {
  fs::path root = scratch_folder("scene-commands");
  fs::create_directories(root / "sketch");
  fs::create_directories(root / "outside");
  fs::copy_file(source_path("examples/figure1c.scene.json"), root / "outside" / "street.json");
  fs::create_symlink(root / "outside", root / "sketch" / "away");
  std::ofstream(root / "sketch" / "broken.json") << R"({"format": "doodle-scene", "version": 1, "proxies": []})";
  auto sketch = nlohmann::json::parse(std::ifstream(source_path("examples/figure1c.json")));
  const std::pair<nlohmann::json, std::string> cases[] = {
      {"/etc/passwd", "scene: \"/etc/passwd\" is an absolute path"},
      {"../outside/street.json", "climbs out"},
      {"away/street.json", "leads outside the sketch's folder"},
      {"missing.json", "no such file"},
      {"broken.json", "broken.json: camera: missing"},
      {42, "scene: must be a relative path"},
  };
  for (const auto& [scene, expected] : cases) {
    sketch["scene"] = scene;
    fs::path file = root / "sketch" / "doodle.json";
    std::ofstream(file) << sketch.dump();
    for (const char* command : {"bake --json ", "recognize --json "}) {
      int status = 0;
      std::string err;
      std::string out = doodle(command + file.string(), status, &err);
      EXPECT_EQ(status, 1) << command << scene.dump() << "\n" << err;
      EXPECT_NE(err.find(expected), std::string::npos) << command << scene.dump() << "\n" << err;
      EXPECT_NE(out.find("\"error\""), std::string::npos) << out;
    }
  }
}

}  // namespace
}  // namespace doodle::test
