// glTF characters (docs/export.md, "Your own character (glTF rig)"): the Rigify meta-rig that
// Blender exported (tests/fixtures/rigs, made by tools/make_rigify_fixture.py) read, mapped and
// driven by a walk and a jump; hostile rig files refused with a place; `doodle export
// --character` end to end.
#include "doodle_generator.hpp"
#include "export/character_rig.hpp"
#include "export_test_support.hpp"

#include <doodle/sketch.hpp>

#include <chrono>
#include <random>

namespace doodle::test {
namespace {

namespace fs = std::filesystem;

// How close the rig's planted ankle stays to our scaled one (the contract's figure for feet).
constexpr double kStanceFootTolerance = 0.01;  // metres
// Our foot counts as planted where its ankle moves slower than this and is near its rest height.
constexpr double kPlantedSpeed = 0.05;   // m/s
constexpr double kPlantedHeight = 0.02;  // m above the reference pose's ankle
// A key track "follows" when its rotation turns by more than this over the clip.
constexpr double kLeastTurn = 0.01;  // radians

std::string fixture_path() { return source_path("tests/fixtures/rigs/rigify_metarig.glb"); }

std::string fixture_bytes() {
  if (!fs::exists(fixture_path())) return "";
  return read_file(fixture_path());
}

// Skips, saying how to make it, when the fixture is absent (a checkout without Git LFS or the like).
#define REQUIRE_FIXTURE(bytes)                                                                         \
  if (!(bytes).empty()) {                                                                              \
  } else                                                                                               \
    GTEST_SKIP() << "no " << fixture_path() << ": make it with blender -b --factory-startup --python " \
                 << "tests/export/tools/make_rigify_fixture.py"

CharacterRig read_fixture() {
  auto rig = read_character_rig(fixture_bytes());
  EXPECT_TRUE(rig) << rig.error().text();
  return rig ? std::move(rig.value()) : CharacterRig{};
}

std::string serialize(const tinygltf::Model& model) { return serialize_gltf(model, GltfContainer::binary).value(); }

// A walk, two more steps, a jump and a step, animated by the whole pipeline (null, and a
// failure, when it cannot be).
const Animation* walk_and_jump() {
  static const std::optional<AnimatedScene> animated = []() -> std::optional<AnimatedScene> {
    std::mt19937_64 rng(16);
    const auto doodle = draw_gestures(rng,
                                      {{GestureKind::walk, Direction::forward},
                                       {GestureKind::walk, Direction::forward},
                                       {GestureKind::walk, Direction::forward},
                                       {GestureKind::jump, Direction::forward},
                                       {GestureKind::walk, Direction::forward}},
                                      DoodleOptions{});
    SketchFile sketch;
    sketch.character.preset = "human";
    sketch.motion = doodle.motion;
    auto scene = animate_scene(sketch);
    if (!scene) ADD_FAILURE() << scene.error().text();
    if (!scene) return std::nullopt;
    return std::move(scene.value());
  }();
  return animated ? &animated->animation : nullptr;
}

// ---- Reading and mapping ----

TEST(CharacterRig, TheRigifyFixtureMapsEveryRequiredBone) {
  const std::string bytes = fixture_bytes();
  REQUIRE_FIXTURE(bytes);
  const CharacterRig rig = read_fixture();
  auto bones = map_human_bones(rig);
  ASSERT_TRUE(bones) << bones.error().text();
  EXPECT_EQ(bones->convention, "Rigify");
  const std::map<HumanBone, std::string> expected = {{HumanBone::hips, "spine"},
                                                     {HumanBone::spine, "spine.001"},
                                                     {HumanBone::head, "spine.006"},
                                                     {HumanBone::neck, "spine.004"},
                                                     {HumanBone::right_thigh, "thigh.R"},
                                                     {HumanBone::right_shin, "shin.R"},
                                                     {HumanBone::right_foot, "foot.R"},
                                                     {HumanBone::right_toe, "toe.R"},
                                                     {HumanBone::left_thigh, "thigh.L"},
                                                     {HumanBone::left_shin, "shin.L"},
                                                     {HumanBone::left_foot, "foot.L"},
                                                     {HumanBone::left_toe, "toe.L"},
                                                     {HumanBone::right_upper_arm, "upper_arm.R"},
                                                     {HumanBone::right_forearm, "forearm.R"},
                                                     {HumanBone::left_hand, "hand.L"}};
  for (const auto& [bone, name] : expected) {
    ASSERT_TRUE(bones->has(bone)) << to_string(bone);
    EXPECT_EQ(rig.model.nodes[size_t((*bones)[bone])].name, name) << to_string(bone);
  }
  for (size_t b = 0; b < size_t(HumanBone::count); ++b)
    EXPECT_TRUE(!is_required_bone(HumanBone(b)) || bones->has(HumanBone(b))) << to_string(HumanBone(b));
}

TEST(CharacterRig, MixamoAndOurOwnNamesMapToo) {
  const std::string bytes = fixture_bytes();
  REQUIRE_FIXTURE(bytes);
  // The fixture's bones renamed as Mixamo (prefix, Right/Left) and as our own export names them.
  const std::map<std::string, std::pair<std::string, std::string>> renames = {
      {"spine", {"mixamorig:Hips", "hip"}},
      {"spine.001", {"mixamorig:Spine", "waist"}},
      {"spine.006", {"mixamorig:Head", "neck"}},
      {"thigh.R", {"mixamorig:RightUpLeg", "right_hip"}},
      {"shin.R", {"mixamorig:RightLeg", "right_knee"}},
      {"foot.R", {"mixamorig:RightFoot", "right_ankle"}},
      {"thigh.L", {"mixamorig:LeftUpLeg", "left_hip"}},
      {"shin.L", {"mixamorig:LeftLeg", "left_knee"}},
      {"foot.L", {"mixamorig:LeftFoot", "left_ankle"}}};
  for (auto [convention, second] : {std::pair{"Mixamo", false}, std::pair{"doodle", true}}) {
    CharacterRig rig = read_fixture();
    for (auto& node : rig.model.nodes) {
      auto found = renames.find(node.name);
      if (found != renames.end()) node.name = second ? found->second.second : found->second.first;
    }
    auto reread = read_character_rig(serialize(rig.model));
    ASSERT_TRUE(reread) << reread.error().text();
    auto bones = map_human_bones(reread.value());
    ASSERT_TRUE(bones) << convention << ": " << bones.error().text();
    EXPECT_EQ(bones->convention, convention);
  }
}

TEST(CharacterRig, AnUnmappableRigIsRefusedNamingTheMissingBones) {
  const std::string bytes = fixture_bytes();
  REQUIRE_FIXTURE(bytes);
  CharacterRig rig = read_fixture();
  for (auto& node : rig.model.nodes)
    if (node.name == "thigh.R" || node.name == "shin.L") node.name = "bone_" + std::to_string(node.name.size());
  auto reread = read_character_rig(serialize(rig.model));
  ASSERT_TRUE(reread) << reread.error().text();
  auto bones = map_human_bones(reread.value());
  ASSERT_FALSE(bones);
  EXPECT_EQ(bones.error().where, "skins[0].joints");
  for (const char* missing : {"right_thigh", "left_shin"})
    EXPECT_NE(bones.error().message.find(missing), std::string::npos) << bones.error().message;
  EXPECT_EQ(bones.error().message.find("right_shin"), std::string::npos) << bones.error().message;
  EXPECT_NE(bones.error().message.find("the rig's bones include '"), std::string::npos) << "a few of the rig's names";

  // A name from the file is printed clamped and escaped, never as a terminal control.
  rig.model.nodes[size_t(rig.model.skins[0].joints[0])].name = "evil\n\x1b[2J" + std::string(500, 'x');
  auto hostile = read_character_rig(serialize(rig.model));
  ASSERT_TRUE(hostile) << hostile.error().text();
  auto refused = map_human_bones(hostile.value());
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().message.find_first_of("\n\x1b"), std::string::npos) << refused.error().message;
  EXPECT_NE(refused.error().message.find("'evil\\n\\x1b[2J"), std::string::npos) << refused.error().message;
  EXPECT_LT(refused.error().message.size(), 1000u);
}

// ---- Hostile rig files ----

void expect_refused(const std::string& bytes, const std::string& place, const CharacterRigLimits& limits = {}) {
  auto rig = read_character_rig(bytes, limits);
  ASSERT_FALSE(rig) << "read a rig that should be refused at " << place;
  EXPECT_NE(rig.error().text().find(place), std::string::npos) << rig.error().text();
}

TEST(CharacterRig, HostileFilesAreRefusedWithAPlace) {
  const std::string bytes = fixture_bytes();
  REQUIRE_FIXTURE(bytes);
  expect_refused(bytes.substr(0, bytes.size() / 2), "glb: the header says");
  expect_refused(bytes.substr(0, 10), "glb: cut short");
  expect_refused(bytes, "nodes: too many", CharacterRigLimits{.max_nodes = 10});
  expect_refused(bytes, "too large", CharacterRigLimits{.max_bytes = 1000});

  const CharacterRig rig = read_fixture();
  const auto node_named = [&](const tinygltf::Model& model, const std::string& name) {
    for (size_t i = 0; i < model.nodes.size(); ++i)
      if (model.nodes[i].name == name) return int(i);
    return -1;
  };
  {
    tinygltf::Model model = rig.model;
    model.nodes[size_t(node_named(model, "shin.R"))].children.push_back(int(model.nodes.size()) + 5);
    expect_refused(serialize(model), "nodes[" + std::to_string(node_named(model, "shin.R")) + "].children[");
  }
  {
    tinygltf::Model model = rig.model;  // the armature's root made a child of a toe: a cycle
    model.nodes[size_t(node_named(model, "toe.R"))].children.push_back(node_named(model, "metarig"));
    expect_refused(serialize(model), "a cycle in the node tree");
  }
  {
    tinygltf::Model model = rig.model;
    model.skins[0].joints[3] = -7;
    expect_refused(serialize(model), "skins[0].joints[3]: no such node");
  }
  {
    // A node scaled to nothing is refused where the retarget needs it (the armature's root, above
    // every bone), and left alone elsewhere (a face bone, like Rigify's hidden widgets).
    const Skeleton human = make_preset_human();
    ExportClip still;
    still.times = {0};
    still.poses = {reference_pose(human)};
    still.frame_count = 1;
    for (auto [name, refused] : {std::pair{"metarig", true}, std::pair{"nose.004", false}}) {
      tinygltf::Model model = rig.model;
      auto& node = model.nodes[size_t(node_named(model, name))];
      node.translation.clear();
      node.rotation.clear();
      node.scale.clear();
      node.matrix = std::vector<double>(16, 0.0);
      node.matrix[15] = 1;
      auto out = export_clip_on_character(human, still, serialize(model), ExportFormat::glb);
      EXPECT_EQ(!out, refused) << name;
      const std::string expected = refused ? "nodes[" + std::to_string(node_named(model, name)) +
                                                 "]: scaled to nothing: the bones below it cannot be turned"
                                           : "";
      EXPECT_EQ(out ? "" : out.error().text(), expected);
    }
  }
  // A .gltf whose buffer is another file: refused before anything is opened.
  expect_refused(R"({"asset": {"version": "2.0"}, "buffers": [{"uri": "../../etc/passwd", "byteLength": 4}]})",
                 "buffers[0].uri: refers to another file");
  expect_refused(R"({"asset": {"version": "2.0"}, "images": [{"uri": "face.png"}]})",
                 "images[0].uri: refers to another file");
  expect_refused(std::string(100, '['), "nested 100 levels deep");
  expect_refused(R"({"asset": {"version": "2.0"}, "nodes": [{"name": "a"}]})", "skins: the file has no skin");
}

TEST(CharacterRig, CorruptedBytesNeverCrash) {
  const std::string bytes = fixture_bytes();
  REQUIRE_FIXTURE(bytes);
  std::mt19937_64 rng(4);
  size_t refused = 0;
  for (int trial = 0; trial < 200; ++trial) {
    std::string corrupt = bytes;
    // A few bytes of the JSON chunk (where the indices are), or anywhere.
    const size_t span = trial % 2 ? corrupt.size() : std::min<size_t>(corrupt.size(), 20000);
    for (int k = 0; k < 1 + trial % 8; ++k) corrupt[rng() % span] = char(rng());
    auto rig = read_character_rig(corrupt);
    if (!rig) {
      ++refused;
      EXPECT_FALSE(rig.error().text().empty());
      continue;
    }
    auto bones = map_human_bones(rig.value());
    if (!bones) continue;
    ASSERT_TRUE(walk_and_jump());
    const ExportClip clip = sample_clip(*walk_and_jump(), 10);
    (void)retarget_clip(rig.value(), bones.value(), walk_and_jump()->skeleton(), clip);
  }
  EXPECT_GT(refused, 0u);
}

// ---- Retargeting ----

struct Retargeted {
  CharacterRig rig;
  BoneMap bones;
  RetargetedClip motion;
  ExportClip clip;
  std::string glb;
};

// The walk and jump on the fixture, once for all the tests (null, and a failure, when it fails).
const Retargeted* retargeted() {
  static const std::optional<Retargeted> result = []() -> std::optional<Retargeted> {
    if (!walk_and_jump()) return std::nullopt;
    Retargeted r;
    r.rig = read_fixture();
    auto bones = map_human_bones(r.rig);
    if (!bones) ADD_FAILURE() << bones.error().text();
    if (!bones) return std::nullopt;
    r.bones = bones.value();
    r.clip = sample_clip(*walk_and_jump(), 60);
    auto motion = retarget_clip(r.rig, r.bones, walk_and_jump()->skeleton(), r.clip);
    if (!motion) ADD_FAILURE() << motion.error().text();
    if (!motion) return std::nullopt;
    r.motion = motion.value();
    auto model = build_character_model(r.rig, r.bones, r.motion, r.clip);
    if (!model) ADD_FAILURE() << model.error().text();
    if (!model) return std::nullopt;
    r.glb = serialize(model.value());
    return r;
  }();
  return result ? &*result : nullptr;
}

#define REQUIRE_RETARGETED(name)               \
  REQUIRE_FIXTURE(fixture_bytes());            \
  const Retargeted* name##_ptr = retargeted(); \
  ASSERT_TRUE(name##_ptr);                     \
  const Retargeted& name = *name##_ptr

// Where our point shows on the rig's output: our motion scaled about our reference hip's x.
Vec2 scaled_on_rig(const RetargetedClip& motion, Vec2 ours) {
  return {motion.origin_x + motion.scale * (ours.x - motion.origin_x), motion.scale * ours.y};
}

// The farthest the rig's ankles (its feet's origins, by retargeted_world_positions) get from ours,
// scaled, over every frame of the clip.
double worst_ankle_error(const CharacterRig& rig, const BoneMap& bones, const RetargetedClip& motion,
                         const Skeleton& skeleton, const ExportClip& clip) {
  double worst = 0;
  for (size_t k = 0; k < clip.frame_count; ++k) {
    const auto joints = joint_positions(skeleton, clip.poses[k]);
    const auto world = retargeted_world_positions(rig, bones, motion, k);
    for (auto [id, bone] : {std::pair{JointId::right_ankle, HumanBone::right_foot},
                            std::pair{JointId::left_ankle, HumanBone::left_foot}}) {
      const glm::dvec3 at = world[size_t(bones[bone])];
      worst = std::max(worst, glm::length(Vec2{at.x, at.y} - scaled_on_rig(motion, joints[size_t(id)])));
    }
  }
  return worst;
}

TEST(CharacterRetarget, PlantedAnklesStayWithinACentimetreOfOursScaled) {
  REQUIRE_RETARGETED(r);
  const Skeleton& skeleton = walk_and_jump()->skeleton();
  // The written file, played by the tests' own glTF player (FK over its nodes).
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(r.glb.data()),
                                          unsigned(r.glb.size())))
      << err;
  const GltfPlayer player(model);
  const double rest_ankle = joint_positions(skeleton, reference_pose(skeleton))[size_t(JointId::right_ankle)].y;
  double worst = 0, worst_anywhere = 0;
  size_t planted = 0;
  for (auto [joint, node] : {std::pair{JointId::right_ankle, "foot.R"}, std::pair{JointId::left_ankle, "foot.L"}}) {
    const int foot = player.node(node);
    ASSERT_GE(foot, 0);
    for (size_t k = 1; k < r.clip.frame_count; ++k) {
      const Vec2 ours = joint_positions(skeleton, r.clip.poses[k])[size_t(joint)];
      const Vec2 before = joint_positions(skeleton, r.clip.poses[k - 1])[size_t(joint)];
      const Vec2 scaled = scaled_on_rig(r.motion, ours);
      const glm::dvec3 rig = glm::dvec3(player.world(r.clip.times[k])[size_t(foot)][3]);
      const double error = glm::length(Vec2{rig.x, rig.y} - scaled);
      worst_anywhere = std::max(worst_anywhere, error);
      const double speed = glm::length(ours - before) * r.clip.fps;
      if (speed > kPlantedSpeed || ours.y > rest_ankle + kPlantedHeight) continue;
      ++planted;
      worst = std::max(worst, error);
    }
  }
  EXPECT_GT(planted, 20u) << "the walk plants its feet";
  EXPECT_LT(worst, kStanceFootTolerance);
  std::printf(
      "[ figure ] ankle error on the Rigify fixture: worst %.4f mm over %zu planted frames, %.4f mm over all "
      "%zu (scale %.3f)\n",
      worst * 1000, planted, worst_anywhere * 1000, r.clip.frame_count - 1, r.motion.scale);
}

TEST(CharacterRetarget, EveryMappedBoneFollowsTheWalk) {
  REQUIRE_RETARGETED(r);
  using B = HumanBone;
  for (B bone : {B::hips, B::spine, B::head, B::right_thigh, B::right_shin, B::right_foot, B::right_toe, B::left_thigh,
                 B::left_shin, B::left_foot, B::left_toe, B::right_upper_arm, B::right_forearm, B::left_upper_arm,
                 B::left_forearm}) {
    const auto at = std::find(r.motion.driven.begin(), r.motion.driven.end(), r.bones[bone]);
    ASSERT_NE(at, r.motion.driven.end()) << to_string(bone) << " has no key track";
    const auto& track = r.motion.rotations[size_t(at - r.motion.driven.begin())];
    double most = 0;
    for (const glm::dquat& q : track) most = std::max(most, glm::angle(q * glm::inverse(track.front())));
    EXPECT_GT(most, kLeastTurn) << to_string(bone) << " never turns";
  }
  // The hips travel with ours: about the walk's length, scaled.
  EXPECT_GT(glm::length(r.motion.hips_translation.back() - r.motion.hips_translation.front()), 1.0);
}

TEST(CharacterRetarget, TheRigFacesPlusXLikeOurs) {
  REQUIRE_RETARGETED(r);
  const auto start = retargeted_world_positions(r.rig, r.bones, r.motion, 0);
  const auto end = retargeted_world_positions(r.rig, r.bones, r.motion, r.clip.frame_count - 1);
  const glm::dvec3 travel = end[size_t(r.bones[HumanBone::hips])] - start[size_t(r.bones[HumanBone::hips])];
  EXPECT_GT(travel.x, 1.0);
  EXPECT_LT(std::abs(travel.z), 0.05);
  // Its right side towards the viewer (+z), as our sketched limbs; its toes ahead of its ankles.
  EXPECT_GT(start[size_t(r.bones[HumanBone::right_thigh])].z, start[size_t(r.bones[HumanBone::left_thigh])].z);
  EXPECT_GT(start[size_t(r.bones[HumanBone::right_toe])].x, start[size_t(r.bones[HumanBone::right_foot])].x);
  EXPECT_GT(start[size_t(r.bones[HumanBone::head])].y, start[size_t(r.bones[HumanBone::hips])].y + 0.3);
}

TEST(CharacterRetarget, OurOwnExportDrivesItselfAtItsOwnSize) {
  const Animation* animation = walk_and_jump();
  ASSERT_TRUE(animation);
  auto own = export_animation(*animation, ExportFormat::glb, 30);
  ASSERT_TRUE(own) << own.error().text();
  auto rig = read_character_rig(own.value());
  ASSERT_TRUE(rig) << rig.error().text();
  auto bones = map_human_bones(rig.value());
  ASSERT_TRUE(bones) << bones.error().text();
  EXPECT_EQ(bones->convention, "doodle");
  const ExportClip clip = sample_clip(*animation, 30);
  auto motion = retarget_clip(rig.value(), bones.value(), animation->skeleton(), clip);
  ASSERT_TRUE(motion) << motion.error().text();
  EXPECT_NEAR(motion->scale, 1.0, 1e-6);
  // Our own rig, driven by our own motion, puts its ankles where bake does.
  EXPECT_LT(worst_ankle_error(rig.value(), bones.value(), motion.value(), animation->skeleton(), clip),
            kStanceFootTolerance);
}

TEST(CharacterRetarget, RigifysGeneratedDeformBonesAreDrivenToo) {
  // Rigify's generated rig, only its DEF- bones (make_rigify_fixture.py): thighs, arms, pelvis and
  // breasts hang from the rig's root, so they are carried with the hips and the chest.
  const std::string path = source_path("tests/fixtures/rigs/rigify_generated.glb");
  if (!fs::exists(path)) GTEST_SKIP() << "no " << path << ": make it with tests/export/tools/make_rigify_fixture.py";
  const Animation* animation = walk_and_jump();
  ASSERT_TRUE(animation);
  auto rig = read_character_rig(read_file(path));
  ASSERT_TRUE(rig) << rig.error().text();
  auto bones = map_human_bones(rig.value());
  ASSERT_TRUE(bones) << bones.error().text();
  EXPECT_EQ(bones->convention, "Rigify");
  EXPECT_EQ(rig->model.nodes[size_t((*bones)[HumanBone::right_thigh])].name, "DEF-thigh.R");
  EXPECT_EQ(rig->model.nodes[size_t((*bones)[HumanBone::head])].name, "DEF-spine.006");
  const ExportClip clip = sample_clip(*animation, 30);
  auto motion = retarget_clip(rig.value(), bones.value(), animation->skeleton(), clip);
  ASSERT_TRUE(motion) << motion.error().text();
  EXPECT_EQ(motion->carried.size(), 4u) << "both thighs and both upper arms";
  EXPECT_FALSE(motion->passengers.empty()) << "the pelvis and the breasts ride along";
  EXPECT_LT(worst_ankle_error(rig.value(), bones.value(), motion.value(), animation->skeleton(), clip),
            kStanceFootTolerance);
  // Every skin joint moves with the body: none is left standing at the start.
  const auto start = retargeted_world_positions(rig.value(), bones.value(), motion.value(), 0);
  const auto end = retargeted_world_positions(rig.value(), bones.value(), motion.value(), clip.frame_count - 1);
  for (int joint : rig->model.skins[size_t(rig->skin)].joints)
    EXPECT_GT(end[size_t(joint)].x - start[size_t(joint)].x, 1.0) << rig->model.nodes[size_t(joint)].name;
  const std::string tools = node_tools_with("gltf-validator");
  if (tools.empty()) return;  // the validator's own test says why it skips
  auto model = build_character_model(rig.value(), bones.value(), motion.value(), clip);
  ASSERT_TRUE(model) << model.error().text();
  const std::string dir = scratch_dir("character_generated");
  write_file(dir + "/generated.glb", serialize(model.value()));
  expect_clean_report(validate_gltf(tools, dir + "/generated.glb"));
}

TEST(CharacterRetarget, RetargetTimePerFrame) {
  REQUIRE_RETARGETED(r);
  const auto begin = std::chrono::steady_clock::now();
  auto motion = retarget_clip(r.rig, r.bones, walk_and_jump()->skeleton(), r.clip);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  ASSERT_TRUE(motion);
  std::printf("[ figure ] retarget onto the Rigify fixture: %.2f us per frame (%zu frames)\n",
              seconds * 1e6 / double(r.clip.times.size()), r.clip.times.size());
}

TEST(CharacterExport, TheWrittenFilesAreCleanForKhronosValidator) {
  const std::string tools = node_tools_with("gltf-validator");
  if (tools.empty())
    DOODLE_SKIP_WITHOUT_TOOL("Khronos' gltf-validator is not installed: run scripts/setup.sh (npm install --prefix "
                             << binary_path("node_tools") << " gltf-validator), or set DOODLE_NODE_TOOLS");
  REQUIRE_RETARGETED(r);
  const std::string dir = scratch_dir("character_validator");
  write_file(dir + "/rigify.glb", r.glb);
  auto gltf = export_clip_on_character(walk_and_jump()->skeleton(), r.clip, fixture_bytes(), ExportFormat::gltf);
  ASSERT_TRUE(gltf) << gltf.error().text();
  write_file(dir + "/rigify.gltf", gltf.value());
  for (const char* name : {"rigify.glb", "rigify.gltf"}) {
    SCOPED_TRACE(name);
    expect_clean_report(validate_gltf(tools, dir + "/" + name));
  }
}

TEST(CharacterExport, ThreeJsPlaysTheRigWithItsAnklesOnOurs) {
  const std::string tools = node_tools_with("three");
  if (tools.empty())
    DOODLE_SKIP_WITHOUT_TOOL("three.js is not installed: run scripts/setup.sh (npm install --prefix "
                             << binary_path("node_tools") << " three), or set DOODLE_NODE_TOOLS");
  REQUIRE_RETARGETED(r);
  const std::string dir = scratch_dir("character_three");
  write_file(dir + "/rigify.glb", r.glb);
  const nlohmann::json played = play_in_three(tools, dir + "/rigify.glb", r.clip.fps, r.clip.frame_count);
  ASSERT_TRUE(played.is_object());
  const Skeleton& skeleton = walk_and_jump()->skeleton();
  double worst = 0;
  // three.js drops the '.' of Blender's names (PropertyBinding.sanitizeNodeName): foot.R is footR.
  for (auto [joint, name] : {std::pair{JointId::right_ankle, "footR"}, std::pair{JointId::left_ankle, "footL"}}) {
    const auto& names = played["joints"];
    const auto at = std::find(names.begin(), names.end(), name);
    ASSERT_NE(at, names.end()) << name << " in " << names.dump();
    const size_t column = size_t(at - names.begin());
    for (size_t k = 0; k < r.clip.frame_count; ++k) {
      const Vec2 ours = joint_positions(skeleton, r.clip.poses[k])[size_t(joint)];
      const Vec2 scaled = scaled_on_rig(r.motion, ours);
      const auto& p = played["frames"][k][column];
      worst = std::max(worst, glm::length(Vec2{p[0].get<double>(), p[1].get<double>()} - scaled));
    }
  }
  EXPECT_LT(worst, kStanceFootTolerance);
  EXPECT_FALSE(played["strokes"].empty()) << "the skinned mesh plays";
}

TEST(CharacterExport, TheRigKeepsItsOwnMeshSkinAndMaterials) {
  REQUIRE_RETARGETED(r);
  auto out = read_character_rig(r.glb);
  ASSERT_TRUE(out) << out.error().text();
  const tinygltf::Model& model = out->model;
  EXPECT_EQ(model.meshes.size(), r.rig.model.meshes.size());
  EXPECT_EQ(model.skins.size(), 1u);
  EXPECT_EQ(model.skins[0].joints, r.rig.model.skins[0].joints);
  ASSERT_EQ(model.materials.size(), 1u);
  EXPECT_EQ(model.materials[0].name, "skin");
  ASSERT_EQ(model.animations.size(), 1u);
  EXPECT_EQ(model.animations[0].name, "doodle");
  EXPECT_EQ(model.animations[0].channels.size(), r.motion.driven.size() + 1);
  EXPECT_EQ(model.nodes.back().name, "character");
}

// ---- The command line ----

int doodle(const std::string& arguments, std::string* err) {
  std::string out;
  return run_command(quoted(doodle_executable()) + " " + arguments, &out, err);
}

TEST(CharacterExport, TheCommandWritesTheRigAndRefusesWhatItCannot) {
  REQUIRE_FIXTURE(fixture_bytes());
  ASSERT_TRUE(fs::exists(doodle_executable())) << "no " << doodle_executable() << ": build the doodle target";
  const std::string dir = scratch_dir("character_command");
  const std::string example = quoted(source_path("examples/walk_and_flip.json"));
  const std::string rig = quoted(fixture_path());
  std::string err;
  ASSERT_EQ(doodle("export " + example + " -o " + quoted(dir + "/walk.glb") + " --character " + rig, &err), 0) << err;
  auto written = read_character_rig(read_file(dir + "/walk.glb"));
  ASSERT_TRUE(written) << written.error().text();
  ASSERT_EQ(written->model.animations.size(), 1u);
  EXPECT_EQ(written->model.animations[0].name, "doodle");

  EXPECT_EQ(doodle("export " + example + " -o " + quoted(dir + "/walk.bvh") + " --character " + rig, &err), 2);
  EXPECT_NE(err.find(".bvh"), std::string::npos) << err;
  EXPECT_EQ(doodle("export " + example + " -o " + quoted(dir + "/x.glb") + " --character", &err), 2);

  const std::string missing = dir + "/missing.glb";
  EXPECT_EQ(doodle("export " + example + " -o " + quoted(dir + "/x.glb") + " --character " + quoted(missing), &err), 1);
  EXPECT_NE(err.find("doodle: error: " + missing + ": cannot open file"), std::string::npos) << err;

  const std::string cut = dir + "/cut.glb";
  write_file(cut, fixture_bytes().substr(0, 5000));
  EXPECT_EQ(doodle("export " + example + " -o " + quoted(dir + "/x.glb") + " --character " + quoted(cut), &err), 1);
  EXPECT_NE(err.find("doodle: error: " + cut + ": glb: the header says"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir + "/x.glb")) << "a refused rig writes nothing";
}

}  // namespace
}  // namespace doodle::test
