// glTF characters (docs/export.md, "Your own character (glTF rig)"): the Rigify meta-rig that
// Blender exported (tests/fixtures/rigs, made by tools/make_rigify_fixture.py) read and mapped;
// hostile rig files refused with a place.
#include "export/character_rig.hpp"
#include "export_test_support.hpp"

#include <random>

namespace doodle::test {
namespace {

namespace fs = std::filesystem;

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
    tinygltf::Model model = rig.model;
    model.nodes[0].translation.clear();
    model.nodes[0].rotation.clear();
    model.nodes[0].scale.clear();
    model.nodes[0].matrix = std::vector<double>(16, 0.0);
    expect_refused(serialize(model), "nodes[0].matrix: cannot be undone");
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
    (void)map_human_bones(rig.value());
  }
  EXPECT_GT(refused, 0u);
}

}  // namespace
}  // namespace doodle::test
