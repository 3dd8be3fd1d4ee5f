// `doodle export` of a sketch over a scene (docs/scene.md), end to end on examples/figure1c.json:
// .glb, .gltf and .bvh whose every joint is where `bake --json` places it in [x, y, z] (read back
// here, by three.js and checked by Khronos' validator when installed), and a character that turns
// to face the way it travels.
#include "bvh_reader.hpp"
#include "export_test_support.hpp"

#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

namespace doodle::test {
namespace {

namespace fs = std::filesystem;

// What the contract's exports promise in 3D (issue 16): joints within 2 mm of bake.
constexpr double kJointTolerance = 0.002;
// A travelling motion's end faces its travel within this (radians): the turn is eased, not instant.
constexpr double kFacingTolerance = 20 * kPi / 180;
// Motions shorter than this (metres) travel nowhere in particular.
constexpr double kTravelling = 0.5;
constexpr double kFps = 30;

std::string example() { return source_path("examples/figure1c.json"); }

int doodle(const std::string& arguments, std::string* out = nullptr, std::string* err = nullptr) {
  std::string ignored;
  return run_command(quoted(doodle_executable()) + " " + arguments, out ? out : &ignored, err);
}

// `doodle bake --json` and `recognize --json` of the example, once for all the tests.
struct Baked {
  nlohmann::json bake, recognition;
  double start_time = 0;  // sketch time of the first motion point (animation time 0)
  std::string error;
};
const Baked& baked() {
  static const Baked once = [] {
    Baked b;
    std::string out, err;
    if (doodle("bake --json --fps " + std::to_string(int(kFps)) + " " + quoted(example()), &out, &err) != 0)
      return b.error = "bake: " + err, b;
    b.bake = nlohmann::json::parse(out);
    if (doodle("recognize --json " + quoted(example()), &out, &err) != 0) return b.error = "recognize: " + err, b;
    b.recognition = nlohmann::json::parse(out);
    b.start_time = nlohmann::json::parse(read_file(example()))["motion"][0][0][2].get<double>();
    return b;
  }();
  return once;
}

glm::dvec3 xyz(const nlohmann::json& p) { return {p[0].get<double>(), p[1].get<double>(), p[2].get<double>()}; }

class SceneExport : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(doodle_executable())) << "no " << doodle_executable() << ": build the doodle target";
    ASSERT_EQ(baked().error, "");
    dir_ = scratch_dir(std::string("scene-") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  std::string export_to(const std::string& name, const std::string& options = "") {
    const std::string out = dir_ + "/" + name;
    std::string err;
    EXPECT_EQ(
        doodle("export " + quoted(example()) + " -o " + quoted(out) + " --fps " + std::to_string(int(kFps)) + options,
               nullptr, &err),
        0)
        << err;
    return out;
  }
  static tinygltf::Model load(const std::string& path) {
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string err, warn;
    const bool loaded = path.ends_with(".glb") ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                                               : loader.LoadASCIIFromFile(&model, &err, &warn, path);
    EXPECT_TRUE(loaded) << err;
    return model;
  }
  std::string dir_;
};

TEST_F(SceneExport, GlbAndGltfJointsAreWhereBakePlacesThem) {
  for (const char* name : {"figure1c.glb", "figure1c.gltf"}) {
    SCOPED_TRACE(name);
    const tinygltf::Model model = load(export_to(name));
    ASSERT_EQ(model.skins.size(), 1u);
    ASSERT_EQ(model.animations.size(), 1u);
    GltfPlayer player(model);
    EXPECT_NEAR(player.duration(), baked().bake["duration"].get<double>(), 1e-4);
    double worst = 0;
    for (const auto& frame : baked().bake["frames"]) {
      const auto world = player.world(frame["t"].get<double>());
      for (const auto& [name, at] : frame["joints"].items()) {
        const int node = player.node(name);
        ASSERT_GE(node, 0) << name;
        worst = std::max(worst, glm::length(glm::dvec3(world[size_t(node)][3]) - xyz(at)));
      }
    }
    EXPECT_LT(worst, kJointTolerance);
    RecordProperty(std::string(name) + "_worst_joint_error_m", testing::PrintToString(worst));
  }
}

TEST_F(SceneExport, BothSidesLimbsAreDrawnInOneInk) {
  // In 2D the left limbs' strokes are grey (the far side); over a scene they are seen from every
  // side, and a grey left arm or leg looked like a ghost beside the right one.
  const tinygltf::Model model = load(export_to("inks.glb"));
  ASSERT_EQ(model.meshes.size(), 1u);
  ASSERT_EQ(model.meshes[0].primitives.size(), 1u);
  const int material = model.meshes[0].primitives[0].material;
  ASSERT_GE(material, 0);
  EXPECT_EQ(model.materials[size_t(material)].name, "ink");
  for (const auto& each : model.materials) EXPECT_NE(each.name, "ink_far");
}

TEST_F(SceneExport, WithTheSceneItsProxiesAndCameraComeToo) {
  const tinygltf::Model alone = load(export_to("alone.glb"));
  const tinygltf::Model model = load(export_to("with_scene.glb", " --with-scene"));
  EXPECT_TRUE(alone.cameras.empty());
  // The street has no outline; the wall (cut into four boxes around its window), the building and
  // the house behind become meshes of their faces.
  std::vector<std::string> proxies;
  for (const auto& mesh : model.meshes)
    if (mesh.name.starts_with("proxy ")) proxies.push_back(mesh.name);
  EXPECT_GE(proxies.size(), 6u) << testing::PrintToString(proxies);
  EXPECT_NE(std::find(proxies.begin(), proxies.end(), "proxy building"), proxies.end());
  const auto scene = nlohmann::json::parse(read_file(source_path("examples/figure1c.scene.json")))["camera"];
  ASSERT_EQ(model.cameras.size(), 1u);
  EXPECT_NEAR(model.cameras[0].perspective.yfov, scene["fov"].get<double>() * kPi / 180, 1e-9);
  auto camera = std::find_if(model.nodes.begin(), model.nodes.end(), [](const auto& n) { return n.camera == 0; });
  ASSERT_NE(camera, model.nodes.end());
  ASSERT_EQ(camera->rotation.size(), 4u);
  // A glTF camera looks down its -z: at the scene camera's target, from its position.
  const glm::dquat turn(camera->rotation[3], camera->rotation[0], camera->rotation[1], camera->rotation[2]);
  const glm::dvec3 position{camera->translation[0], camera->translation[1], camera->translation[2]};
  EXPECT_LT(glm::length(position - xyz(scene["position"])), 1e-9);
  const glm::dvec3 looking = turn * glm::dvec3{0, 0, -1};
  EXPECT_GT(glm::dot(looking, glm::normalize(xyz(scene["target"]) - position)), 1 - 1e-9);
  EXPECT_GT((turn * glm::dvec3{0, 1, 0}).y, 0) << "upright";
  // The character is the same with or without the scene.
  EXPECT_EQ(model.animations.size(), 1u);
  EXPECT_EQ(model.skins.size(), 1u);
  EXPECT_EQ(model.skins[0].joints, alone.skins[0].joints);
  std::string err;
  EXPECT_EQ(doodle("export " + quoted(example()) + " -o " + quoted(dir_ + "/x.bvh") + " --with-scene", nullptr, &err),
            2)
      << err;
  EXPECT_EQ(doodle("export " + quoted(source_path("examples/walk_and_flip.json")) + " -o " + quoted(dir_ + "/x.glb") +
                       " --with-scene",
                   nullptr, &err),
            1)
      << err;
  EXPECT_NE(err.find("names no scene"), std::string::npos) << err;
}

TEST_F(SceneExport, BvhJointsAreWhereBakePlacesThem) {
  const BvhFile bvh = parse_bvh(read_file(export_to("figure1c.bvh")));
  const auto& frames = baked().bake["frames"];
  ASSERT_EQ(bvh.frames, frames.size());
  EXPECT_NEAR(bvh.frame_time, 1 / kFps, 1e-8);
  double worst = 0;
  for (size_t k = 0; k < frames.size(); ++k) {
    const auto positions = bvh_positions(bvh, k);
    for (const auto& [name, at] : frames[k]["joints"].items()) {
      const int j = find_joint(bvh, name);
      ASSERT_GE(j, 0) << name;
      worst = std::max(worst, glm::length(positions[size_t(j)] - xyz(at)));
    }
  }
  EXPECT_LT(worst, kJointTolerance);
  RecordProperty("bvh_worst_joint_error_m", testing::PrintToString(worst));
}

// The body turns with the heading: where each travelling motion ends, the hip's forward axis (the
// rig's +x, its right being +z) points the way the motion went, and the right foot is to its right.
TEST_F(SceneExport, TheCharacterFacesTheWayItTravels) {
  const tinygltf::Model model = load(export_to("figure1c.glb"));
  GltfPlayer player(model);
  const int hip = player.node("hip"), right = player.node("right_ankle"), left = player.node("left_ankle");
  ASSERT_GE(hip, 0);
  ASSERT_GE(right, 0);
  ASSERT_GE(left, 0);
  int checked = 0;
  for (const auto& motion : baked().recognition["motions"]) {
    const glm::dvec3 start = xyz(motion["scene"]["start"]), end = xyz(motion["scene"]["end"]);
    glm::dvec3 travel = end - start;
    travel.y = 0;
    if (glm::length(travel) < kTravelling) continue;
    const double t = std::min(motion["t1"].get<double>() - baked().start_time, player.duration());
    const auto world = player.world(t);
    const glm::dvec3 side = glm::normalize(glm::dvec3(world[size_t(hip)][2]));  // the body's right
    const glm::dvec3 facing = glm::normalize(glm::dvec3{side.z, 0, -side.x});
    const double angle = std::acos(std::clamp(glm::dot(facing, glm::normalize(travel)), -1.0, 1.0));
    EXPECT_LT(angle, kFacingTolerance) << motion["type"] << " ending at t = " << t;
    const glm::dvec3 feet = glm::dvec3(world[size_t(right)][3]) - glm::dvec3(world[size_t(left)][3]);
    EXPECT_GT(glm::dot(feet, side), 0) << "the right foot is on the right, " << motion["type"] << " at t = " << t;
    ++checked;
  }
  EXPECT_GE(checked, 3) << "the example walks, flips and leaps across the scene";
}

TEST_F(SceneExport, IsCleanForKhronosValidatorAndPlaysInThreeJs) {
  const std::string tools = node_tools_with("gltf-validator");
  if (tools.empty() || node_tools_with("three").empty())
    DOODLE_SKIP_WITHOUT_TOOL("gltf-validator and three are not installed: run scripts/setup.sh (npm install --prefix "
                             << binary_path("node_tools") << " gltf-validator three)");
  for (const char* name : {"figure1c.glb", "figure1c.gltf", "with_scene.glb", "with_scene.gltf"}) {
    SCOPED_TRACE(name);
    auto report = validate_gltf(tools, export_to(name, std::string(name).starts_with("with") ? " --with-scene" : ""));
    ASSERT_TRUE(report.is_object());
    EXPECT_EQ(report["numErrors"], 0) << report["messages"].dump(2);
    EXPECT_EQ(report["numWarnings"], 0) << report["messages"].dump(2);
  }
  const auto& frames = baked().bake["frames"];
  auto played = play_in_three(tools, dir_ + "/figure1c.glb", kFps, frames.size());
  ASSERT_TRUE(played.is_object());
  std::vector<std::string> names = played["joints"];
  double worst = 0;
  for (size_t k = 0; k < frames.size(); ++k)
    for (const auto& [name, at] : frames[k]["joints"].items()) {
      auto found = std::find(names.begin(), names.end(), name);
      ASSERT_NE(found, names.end()) << name;
      worst = std::max(worst, glm::length(xyz(played["frames"][k][size_t(found - names.begin())]) - xyz(at)));
    }
  EXPECT_LT(worst, kJointTolerance);
  RecordProperty("three_js_worst_joint_error_m", testing::PrintToString(worst));
}

}  // namespace
}  // namespace doodle::test
