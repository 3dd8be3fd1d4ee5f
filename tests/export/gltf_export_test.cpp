// glTF export: read back with tinygltf (joints by name, one skin, one animation spanning the clip,
// node world transforms reproducing the joints), then checked by Khronos' validator and played
// in three.js when node and those packages are installed (scripts/setup.sh installs them).
#include "export_test_support.hpp"

#include <nlohmann/json.hpp>

namespace doodle::test {
namespace {

struct Exported {
  Skeleton skeleton = make_stroked_human();
  ExportClip clip = moving_clip(skeleton);
  tinygltf::Model model;
};

Exported export_and_read_back(GltfContainer container) {
  Exported out;
  auto model = build_gltf_model(out.skeleton, out.clip);
  EXPECT_TRUE(model.ok()) << model.error().text();
  if (!model) return out;
  auto bytes = serialize_gltf(*model, container);
  EXPECT_TRUE(bytes.ok());
  if (!bytes) return out;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  bool loaded = container == GltfContainer::binary
                    ? loader.LoadBinaryFromMemory(&out.model, &err, &warn,
                                                  reinterpret_cast<const unsigned char*>(bytes->data()),
                                                  unsigned(bytes->size()))
                    : loader.LoadASCIIFromString(&out.model, &err, &warn, bytes->data(), unsigned(bytes->size()), "");
  EXPECT_TRUE(loaded) << err;
  EXPECT_EQ(warn, "");
  return out;
}

// Largest x/y distance between each named joint node and the expected joints, over all frames;
// z must be -0.05 on far limbs and 0 elsewhere.
double worst_joint_error(const Exported& e) {
  GltfPlayer player(e.model);
  double worst = 0;
  for (size_t k = 0; k < e.clip.frame_count; ++k) {
    auto world = player.world(e.clip.times[k]);
    auto expected = joint_positions(e.skeleton, e.clip.poses[k]);
    for (JointId id : baked_joint_ids(e.skeleton)) {
      const int node = player.node(to_string(id));
      EXPECT_GE(node, 0) << to_string(id);
      if (node < 0) return 1e9;
      const glm::dvec3 origin(world[size_t(node)][3]);
      worst = std::max(worst, glm::length(Vec2{origin.x, origin.y} - expected[size_t(id)]));
      EXPECT_NEAR(origin.z, is_far_joint(to_string(id)) ? -0.05 : 0.0, 1e-6) << to_string(id);
    }
  }
  return worst;
}

TEST(GltfExport, GlbReadsBackWithJointsSkinAndAnimation) {
  Exported e = export_and_read_back(GltfContainer::binary);
  const auto& model = e.model;
  ASSERT_EQ(model.skins.size(), 1u);
  ASSERT_EQ(model.animations.size(), 1u);
  ASSERT_EQ(model.scenes.size(), 1u);
  EXPECT_EQ(model.asset.version, "2.0");
  // Every baked joint is a node of the skin.
  const auto& skin = model.skins[0];
  for (JointId id : baked_joint_ids(e.skeleton)) {
    GltfPlayer player(model);
    int node = player.node(to_string(id));
    ASSERT_GE(node, 0) << to_string(id);
    EXPECT_NE(std::find(skin.joints.begin(), skin.joints.end(), node), skin.joints.end()) << to_string(id);
  }
  // The skinned mesh node is a root of the scene, apart from the joints.
  int mesh_node = -1;
  for (size_t i = 0; i < model.nodes.size(); ++i)
    if (model.nodes[i].mesh >= 0) mesh_node = int(i);
  ASSERT_GE(mesh_node, 0);
  EXPECT_EQ(model.nodes[size_t(mesh_node)].skin, 0);
  const auto& roots = model.scenes[0].nodes;
  EXPECT_NE(std::find(roots.begin(), roots.end(), mesh_node), roots.end());
  EXPECT_NEAR(GltfPlayer(model).duration(), e.clip.duration, 1e-6);
}

TEST(GltfExport, NodeWorldTransformsReproduceTheJointsAtEveryFrame) {
  Exported e = export_and_read_back(GltfContainer::binary);
  ASSERT_EQ(e.model.animations.size(), 1u);
  EXPECT_LT(worst_joint_error(e), 1e-3);
}

TEST(GltfExport, GltfTextWithEmbeddedBufferReadsBackTheSame) {
  Exported e = export_and_read_back(GltfContainer::json);
  ASSERT_EQ(e.model.animations.size(), 1u);
  ASSERT_EQ(e.model.buffers.size(), 1u);
  EXPECT_LT(worst_joint_error(e), 1e-3);
}

TEST(GltfExport, RotationKeysAreUnitAndNeverFlipSign) {
  Exported e = export_and_read_back(GltfContainer::binary);
  ASSERT_EQ(e.model.animations.size(), 1u);
  GltfPlayer player(e.model);
  int rotations = 0;
  for (const auto& channel : e.model.animations[0].channels) {
    const auto& sampler = e.model.animations[0].samplers[size_t(channel.sampler)];
    EXPECT_EQ(sampler.interpolation, "LINEAR");
    if (channel.target_path != "rotation") continue;
    ++rotations;
    auto q = player.floats(sampler.output);
    for (size_t k = 0; k + 4 <= q.size(); k += 4) {
      EXPECT_NEAR(q[k] * q[k] + q[k + 1] * q[k + 1] + q[k + 2] * q[k + 2] + q[k + 3] * q[k + 3], 1, 1e-5);
      EXPECT_EQ(q[k], 0.0f);  // about z only
      EXPECT_EQ(q[k + 1], 0.0f);
      if (k >= 4) {
        double dot = q[k] * q[k - 4] + q[k + 1] * q[k - 3] + q[k + 2] * q[k - 2] + q[k + 3] * q[k - 1];
        EXPECT_GT(dot, 0) << "sign flip at key " << k / 4;
      }
    }
  }
  EXPECT_GT(rotations, 10);
}

TEST(GltfExport, InverseBindMatricesUndoTheReferencePose) {
  Exported e = export_and_read_back(GltfContainer::binary);
  ASSERT_EQ(e.model.skins.size(), 1u);
  GltfPlayer player(e.model);
  // With no animation applied, the nodes stand in the reference pose: world * inverse bind = I.
  tinygltf::Model still = e.model;
  still.animations.clear();
  still.animations.emplace_back();
  auto world = GltfPlayer(still).world(0);
  auto ibm = player.floats(e.model.skins[0].inverseBindMatrices);
  const auto& joints = e.model.skins[0].joints;
  ASSERT_EQ(ibm.size(), 16 * joints.size());
  for (size_t j = 0; j < joints.size(); ++j) {
    glm::dmat4 inverse_bind = glm::dmat4(glm::make_mat4(ibm.data() + 16 * j));
    glm::dmat4 product = world[size_t(joints[j])] * inverse_bind;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) EXPECT_NEAR(product[c][r], c == r ? 1 : 0, 1e-6);
  }
}

TEST(GltfExport, StrokesAreBoundWithWeightOneAndPositionBounds) {
  Exported e = export_and_read_back(GltfContainer::binary);
  ASSERT_EQ(e.model.meshes.size(), 1u);
  GltfPlayer player(e.model);
  ASSERT_EQ(e.model.meshes[0].primitives.size(), 2u);  // near strokes, and their far twins
  for (const auto& primitive : e.model.meshes[0].primitives) {
    ASSERT_TRUE(primitive.attributes.count("POSITION") && primitive.attributes.count("JOINTS_0") &&
                primitive.attributes.count("WEIGHTS_0"));
    const auto& accessor = e.model.accessors[size_t(primitive.attributes.at("POSITION"))];
    auto positions = player.floats(primitive.attributes.at("POSITION"));
    for (size_t i = 0; i < positions.size(); ++i) {
      EXPECT_GE(positions[i], accessor.minValues[i % 3]);
      EXPECT_LE(positions[i], accessor.maxValues[i % 3]);
    }
    auto weights = player.floats(primitive.attributes.at("WEIGHTS_0"));
    for (size_t i = 0; i < weights.size(); i += 4) EXPECT_EQ(weights[i] + weights[i + 1] + weights[i + 2] + weights[i + 3], 1.0f);
  }
}

TEST(GltfExport, RefusesAnEmptyClip) {
  ExportClip empty;
  auto model = build_gltf_model(make_preset_human(), empty);
  ASSERT_FALSE(model.ok());
  EXPECT_NE(model.error().text().find("no frames"), std::string::npos);
}

TEST(GltfExport, BareSkeletonStillGetsAVisibleSkinnedMesh) {
  const Skeleton skeleton = make_preset_mechbot();  // no strokes
  auto model = build_gltf_model(skeleton, moving_clip(skeleton, 24, 0.5));
  ASSERT_TRUE(model.ok());
  EXPECT_EQ(model->skins.size(), 1u);
  ASSERT_EQ(model->meshes.size(), 1u);
  EXPECT_FALSE(model->meshes[0].primitives.empty());
}

// ---- Khronos' validator: no errors, no warnings. ----

TEST(GltfValidator, GlbAndGltfHaveNoErrorsAndNoWarnings) {
  const std::string tools = node_tools_with("gltf-validator");
  if (tools.empty())
    DOODLE_SKIP_WITHOUT_TOOL("Khronos' gltf-validator is not installed: run scripts/setup.sh (npm install --prefix "
                 << binary_path("node_tools") << " gltf-validator), or set DOODLE_NODE_TOOLS");
  const std::string dir = scratch_dir("validator");
  Skeleton skeleton = make_stroked_human();
  auto model = build_gltf_model(skeleton, moving_clip(skeleton));
  ASSERT_TRUE(model.ok());
  for (auto [container, name] : {std::pair{GltfContainer::binary, "walk.glb"}, std::pair{GltfContainer::json, "walk.gltf"}}) {
    SCOPED_TRACE(name);
    write_file(dir + "/" + name, serialize_gltf(*model, container).value());
    expect_clean_report(validate_gltf(tools, dir + "/" + name));
  }
  // A bare skeleton (bones drawn as sticks) and a one-frame clip are clean too.
  const Skeleton mechbot = make_preset_mechbot();
  write_file(dir + "/mechbot.glb", serialize_gltf(build_gltf_model(mechbot, moving_clip(mechbot, 24, 0.0)).value(),
                                                  GltfContainer::binary).value());
  expect_clean_report(validate_gltf(tools, dir + "/mechbot.glb"));
}

// ---- three.js plays it: joint world positions and the skinned strokes. ----

TEST(GltfInThreeJs, PlaysTheJointsAndSkinsTheStrokes) {
  const std::string tools = node_tools_with("three");
  if (tools.empty())
    DOODLE_SKIP_WITHOUT_TOOL("three.js is not installed: run scripts/setup.sh (npm install --prefix " << binary_path("node_tools")
                 << " three), or set DOODLE_NODE_TOOLS");
  const std::string dir = scratch_dir("three");
  Skeleton skeleton = make_stroked_human();
  ExportClip clip = moving_clip(skeleton);
  write_file(dir + "/walk.glb", serialize_gltf(build_gltf_model(skeleton, clip).value(), GltfContainer::binary).value());
  auto played = play_in_three(tools, dir + "/walk.glb", clip.fps, clip.frame_count);
  ASSERT_TRUE(played.is_object());
  EXPECT_NEAR(played["duration"].get<double>(), clip.duration, 1e-6);
  std::vector<std::string> names = played["joints"];
  double worst = 0;
  for (size_t k = 0; k < clip.frame_count; ++k) {
    auto expected = joint_positions(skeleton, clip.poses[k]);
    for (JointId id : baked_joint_ids(skeleton)) {
      auto at = std::find(names.begin(), names.end(), to_string(id));
      ASSERT_NE(at, names.end()) << to_string(id);
      auto p = played["frames"][k][size_t(at - names.begin())];
      worst = std::max(worst, glm::length(Vec2{p[0].get<double>(), p[1].get<double>()} - expected[size_t(id)]));
    }
  }
  EXPECT_LT(worst, 1e-3);
  // Every skinned ribbon vertex lies within a ribbon width of the stroke points it was made
  // from, at the moment the stroke is in: strokes move with their bones.
  const double reach = ExportOptions{}.ribbon_width * 1.01 + 1e-3;
  for (size_t s = 0; s < played["stroke_frames"].size(); ++s) {
    const size_t k = played["stroke_frames"][s];
    const auto points = stroke_points(skeleton, clip.poses[k]);
    for (const auto& vertex : played["strokes"][s]) {
      Vec2 v{vertex[0].get<double>(), vertex[1].get<double>()};
      double nearest = 1e9;
      for (Vec2 p : points) nearest = std::min(nearest, glm::length(v - p));
      EXPECT_LT(nearest, reach) << "frame " << k;
    }
  }
}

}  // namespace
}  // namespace doodle::test
