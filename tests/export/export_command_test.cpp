// `doodle export` end to end on the bundled example: usage and input errors per docs/contract.md, then
// .glb/.gltf/.bvh files whose joints match `bake` at the same fps (read back here, checked by
// Khronos' validator and played in three.js when installed). The tests that need the whole
// pipeline skip, saying why, while the example cannot be animated yet.
#include "bvh_reader.hpp"
#include "export_test_support.hpp"

#include <nlohmann/json.hpp>

namespace doodle::test {
namespace {

namespace fs = std::filesystem;

std::string example() { return source_path("examples/walk_and_flip.json"); }

int doodle(const std::string& arguments, std::string* err = nullptr) {
  std::string out;
  return run_command(quoted(doodle_executable()) + " " + arguments, &out, err);
}

class ExportCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(doodle_executable())) << "no " << doodle_executable() << ": build the doodle target";
    dir_ = scratch_dir(::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  // The example animated in this process (null, and a failure, when synthesis cannot animate it).
  const AnimatedScene* animated() {
    if (!scene_) {
      auto sketch = read_sketch_file(example());
      scene_ = sketch ? animate_scene(*sketch) : Result<AnimatedScene>(sketch.error());
    }
    return scene_->ok() ? &scene_->value() : nullptr;
  }
  std::string why_not_animated() {
    animated();
    return "the example cannot be animated yet: " + scene_->error().text();
  }
  // Once for all the tests: animating the example is the slow part.
  static inline std::optional<Result<AnimatedScene>> scene_;
  std::string dir_;
};

TEST_F(ExportCommand, UsageErrorsExitTwo) {
  std::string err;
  EXPECT_EQ(doodle("export " + quoted(example()), &err), 2);
  EXPECT_NE(err.find("-o"), std::string::npos) << err;
  EXPECT_EQ(doodle("export -o " + quoted(dir_ + "/a.glb"), &err), 2);
  EXPECT_EQ(doodle("export " + quoted(example()) + " -o " + quoted(dir_ + "/a.fbx"), &err), 2);
  for (const char* extension : {".glb", ".gltf", ".bvh"}) EXPECT_NE(err.find(extension), std::string::npos) << err;
  EXPECT_EQ(doodle("export " + quoted(example()) + " -o " + quoted(dir_ + "/a.glb") + " --fps 0", &err), 2);
  EXPECT_EQ(doodle("export " + quoted(example()) + " -o " + quoted(dir_ + "/a.glb") + " --fps x", &err), 2);
  EXPECT_EQ(doodle("export " + quoted(example()) + " -o " + quoted(dir_ + "/a.glb") + " --bogus", &err), 2);
  EXPECT_TRUE(fs::is_empty(dir_)) << "a usage error writes nothing";
}

TEST_F(ExportCommand, BadInputExitsOneWithTheFileNamed) {
  std::string err;
  const std::string missing = dir_ + "/missing.json";
  EXPECT_EQ(doodle("export " + quoted(missing) + " -o " + quoted(dir_ + "/a.glb"), &err), 1);
  EXPECT_NE(err.find("doodle: error: "), std::string::npos) << err;
  EXPECT_NE(err.find("missing.json"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir_ + "/a.glb"));
}

TEST_F(ExportCommand, UnwritableOutputExitsOneAndLeavesNothing) {
  if (!animated()) FAIL() << why_not_animated();
  std::string err;
  EXPECT_EQ(doodle("export " + quoted(example()) + " -o " + quoted(dir_ + "/no/such/folder/a.glb"), &err), 1);
  EXPECT_NE(err.find("a.glb"), std::string::npos) << err;
  EXPECT_TRUE(fs::is_empty(dir_));
}

// Joints of a .glb/.gltf written by the command, against bake at the same fps.
double worst_gltf_error(const std::string& path, const AnimatedScene& scene, double fps) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  const bool binary = path.ends_with(".glb");
  const bool loaded = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                             : loader.LoadASCIIFromFile(&model, &err, &warn, path);
  EXPECT_TRUE(loaded) << err;
  if (!loaded) return 1e9;
  EXPECT_EQ(model.skins.size(), 1u);
  EXPECT_EQ(model.animations.size(), 1u);
  GltfPlayer player(model);
  EXPECT_NEAR(player.duration(), scene.animation.duration(), 1e-4);
  const auto frames = bake(scene.animation, fps);
  double worst = 0;
  for (const BakedFrame& frame : frames) {
    auto world = player.world(frame.t);
    for (JointId id : baked_joint_ids(scene.animation.skeleton())) {
      const int node = player.node(to_string(id));
      EXPECT_GE(node, 0) << to_string(id);
      if (node < 0) return 1e9;
      const glm::dvec3 origin(world[size_t(node)][3]);
      worst = std::max(worst, glm::length(Vec2{origin.x, origin.y} - frame.joints[size_t(id)]));
    }
  }
  return worst;
}

TEST_F(ExportCommand, GlbAndGltfMatchBakeAtTheSameFps) {
  if (!animated()) FAIL() << why_not_animated();
  for (auto [name, fps] : {std::pair{"walk.glb", 60.0}, std::pair{"walk.gltf", 24.0}}) {
    SCOPED_TRACE(name);
    const std::string out = dir_ + "/" + name;
    std::string err;
    ASSERT_EQ(doodle("export " + quoted(example()) + " -o " + quoted(out) + " --fps " + std::to_string(fps), &err), 0)
        << err;
    EXPECT_LT(worst_gltf_error(out, *animated(), fps), 1e-3);
  }
  // Only the outputs are left: the temporaries were renamed into place.
  size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) {
    ++files;
    EXPECT_EQ(entry.path().string().find(".tmp-"), std::string::npos) << entry.path();
  }
  EXPECT_EQ(files, 2u);
}

TEST_F(ExportCommand, DefaultFpsIsBakesSixty) {
  if (!animated()) FAIL() << why_not_animated();
  const std::string out = dir_ + "/walk.bvh";
  ASSERT_EQ(doodle("export " + quoted(example()) + " -o " + quoted(out)), 0);
  const std::string text = read_file(out);
  EXPECT_NE(text.find("Frames: " + std::to_string(bake(animated()->animation, 60).size()) + "\n"), std::string::npos);
  EXPECT_NE(text.find("Frame Time: 0.01666667\n"), std::string::npos);
}

TEST_F(ExportCommand, BvhMatchesBakeAtTheSameFps) {
  if (!animated()) FAIL() << why_not_animated();
  const std::string out = dir_ + "/walk.bvh";
  ASSERT_EQ(doodle("export " + quoted(example()) + " -o " + quoted(out) + " --fps 30"), 0);
  BvhFile bvh = parse_bvh(read_file(out));
  const auto frames = bake(animated()->animation, 30);
  ASSERT_EQ(bvh.frames, frames.size());
  EXPECT_NEAR(bvh.frame_time, 1.0 / 30, 1e-8);
  double worst = 0;
  for (size_t k = 0; k < frames.size(); ++k) {
    auto positions = bvh_positions(bvh, k);
    for (JointId id : baked_joint_ids(animated()->animation.skeleton())) {
      const int j = find_joint(bvh, to_string(id));
      ASSERT_GE(j, 0) << to_string(id);
      const glm::dvec3 p = positions[size_t(j)];
      worst = std::max(worst, glm::length(Vec2{p.x, p.y} - frames[k].joints[size_t(id)]));
    }
  }
  EXPECT_LT(worst, 1e-3);
  RecordProperty("bvh_worst_joint_error_m", testing::PrintToString(worst));
}

TEST_F(ExportCommand, ExampleIsCleanForKhronosValidatorAndPlaysInThreeJs) {
  if (!animated()) FAIL() << why_not_animated();
  const std::string tools = node_tools_with("gltf-validator");
  if (tools.empty() || node_tools_with("three").empty())
    DOODLE_SKIP_WITHOUT_TOOL("gltf-validator and three are not installed: run scripts/setup.sh (npm install --prefix "
                 << binary_path("node_tools") << " gltf-validator three)");
  const double fps = 30;
  const std::string out = dir_ + "/walk.glb";
  ASSERT_EQ(doodle("export " + quoted(example()) + " -o " + quoted(out) + " --fps 30"), 0);
  auto report = validate_gltf(tools, out);
  ASSERT_TRUE(report.is_object());
  EXPECT_EQ(report["numErrors"], 0) << report["messages"].dump(2);
  EXPECT_EQ(report["numWarnings"], 0) << report["messages"].dump(2);

  const auto frames = bake(animated()->animation, fps);
  auto played = play_in_three(tools, out, fps, frames.size());
  ASSERT_TRUE(played.is_object());
  std::vector<std::string> names = played["joints"];
  double worst = 0;
  for (size_t k = 0; k < frames.size(); ++k)
    for (JointId id : baked_joint_ids(animated()->animation.skeleton())) {
      auto at = std::find(names.begin(), names.end(), to_string(id));
      ASSERT_NE(at, names.end()) << to_string(id);
      auto p = played["frames"][k][size_t(at - names.begin())];
      worst = std::max(worst, glm::length(Vec2{p[0].get<double>(), p[1].get<double>()} - frames[k].joints[size_t(id)]));
    }
  EXPECT_LT(worst, 1e-3);
  RecordProperty("three_js_worst_joint_error_m", testing::PrintToString(worst));
}

}  // namespace
}  // namespace doodle::test
