// Blender as a real importer: its stock glTF and BVH importers read the exports, and its bones'
// heads follow the joints at every frame (tests/export/tools/blender_replay.py). Skips when
// Blender is not installed (Debian: apt-get install blender python3-numpy).
#include "export_test_support.hpp"

#include <nlohmann/json.hpp>

namespace doodle::test {
namespace {

bool have_blender() { return run_command("command -v blender >/dev/null", nullptr) == 0; }

// Worst x/y distance between Blender's bone heads and the expected joints over the clip's frames.
double worst_blender_error(const std::string& file, const Skeleton& skeleton, const ExportClip& clip) {
  const std::string json_path = file + ".json";
  std::string out, err;
  const int status = run_command("blender -b --factory-startup --python " +
                                     quoted(source_path("tests/export/tools/blender_replay.py")) + " -- " + quoted(file) +
                                     " " + std::to_string(int(clip.fps)) + " " + std::to_string(clip.frame_count) + " " +
                                     quoted(json_path) + " >/dev/null",
                                 &out, &err);
  EXPECT_EQ(status, 0) << err;
  if (status != 0) return 1e9;
  const auto played = nlohmann::json::parse(read_file(json_path));
  std::vector<std::string> bones = played["bones"];
  EXPECT_EQ(played["frames"].size(), clip.frame_count);
  double worst = 0;
  for (size_t k = 0; k < clip.frame_count && k < played["frames"].size(); ++k) {
    auto expected = joint_positions(skeleton, clip.poses[k]);
    for (JointId id : baked_joint_ids(skeleton)) {
      auto at = std::find(bones.begin(), bones.end(), to_string(id));
      EXPECT_NE(at, bones.end()) << to_string(id) << " is no bone in Blender";
      if (at == bones.end()) return 1e9;
      auto p = played["frames"][k][size_t(at - bones.begin())];
      worst = std::max(worst, glm::length(Vec2{p[0].get<double>(), p[1].get<double>()} - expected[size_t(id)]));
    }
  }
  return worst;
}

TEST(BlenderImport, GlbAndBvhBonesFollowTheJoints) {
  if (!have_blender()) GTEST_SKIP() << "Blender is not installed (apt-get install blender python3-numpy)";
  const std::string dir = scratch_dir("blender");
  const Skeleton skeleton = make_stroked_human();
  const ExportClip clip = moving_clip(skeleton, 30, 1.53);
  write_file(dir + "/walk.glb", serialize_gltf(build_gltf_model(skeleton, clip).value(), GltfContainer::binary).value());
  write_file(dir + "/walk.bvh", build_bvh(skeleton, clip).value());
  const double glb = worst_blender_error(dir + "/walk.glb", skeleton, clip);
  const double bvh = worst_blender_error(dir + "/walk.bvh", skeleton, clip);
  EXPECT_LT(glb, 1e-3);
  EXPECT_LT(bvh, 1e-3);
  RecordProperty("blender_glb_worst_joint_error_m", testing::PrintToString(glb));
  RecordProperty("blender_bvh_worst_joint_error_m", testing::PrintToString(bvh));
}

}  // namespace
}  // namespace doodle::test
