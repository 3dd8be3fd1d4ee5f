// Shared by the export tests: a hand-built character with strokes and a clip that walks, bends
// every joint and turns one and a half times (no synthesis needed), the expected joints of any
// pose, a small glTF player that evaluates node world transforms from a loaded model, and the
// external tools (node, Khronos' validator, three.js) when they are installed.
#pragma once
#include <doodle/export.hpp>
#include <doodle/pipeline.hpp>
#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include "export/gltf_model.hpp"
#include "skeleton_fixtures.hpp"
#include "test_support.hpp"

namespace doodle::test {

// The preset human's proportions, with a rectangle outline per sketched bone (near side, torso,
// head) and a one-point annotation on the head.
inline Skeleton make_stroked_human() {
  Skeleton skeleton = make_preset_human();
  int index = 0;
  for (size_t b = 0; b < skeleton.bones.size(); ++b) {
    const std::string name = to_string(skeleton.bones[b].end);
    if (name.rfind("left_", 0) == 0) continue;
    const double l = skeleton.bones[b].length, w = 0.04;
    BoundStroke stroke;
    stroke.stroke = index++;
    stroke.bone = int(b);
    stroke.local_points = {{0, -w}, {l, -w}, {l, w}, {0, w}, {0, -w}};
    skeleton.strokes.push_back(stroke);
  }
  BoundStroke dot;
  dot.stroke = index;
  dot.bone = skeleton.bone_of(JointId::head_top);
  dot.is_link = false;
  dot.local_points = {{0.15, 0.05}};
  skeleton.strokes.push_back(dot);
  return skeleton;
}

// A pose at t of a clip of the given duration: the hip travels and bobs, every bone swings on
// its own phase, and the whole body turns 1.5 times (flips) over the clip.
inline Pose moving_pose(const Skeleton& skeleton, double t, double duration) {
  Pose pose;
  pose.hip = {0.8 * t, skeleton.hip_height + 0.1 * std::sin(3 * t)};
  const double u = duration > 0 ? std::clamp(t / duration, 0.0, 1.0) : 0.0;
  const double spin = -1.5 * 2 * kPi * u * u * (3 - 2 * u);
  for (size_t b = 0; b < skeleton.bones.size(); ++b)
    pose.world_angles.push_back(skeleton.bones[b].reference_angle + 0.6 * std::sin(2.1 * t + double(b)) + spin);
  return pose;
}

// A clip sampled like sample_clip does: t = k / fps, then the duration when it falls between.
inline ExportClip moving_clip(const Skeleton& skeleton, double fps = 60, double duration = 1.53) {
  ExportClip clip;
  clip.fps = fps;
  clip.duration = duration;
  clip.frame_count = size_t(std::floor(duration * fps + 1e-6)) + 1;
  for (size_t k = 0; k < clip.frame_count; ++k) clip.times.push_back(double(k) / fps);
  if (duration - clip.times.back() > 1e-4) clip.times.push_back(duration);
  for (double t : clip.times) clip.poses.push_back(moving_pose(skeleton, t, duration));
  return clip;
}

// Every bone's start in a pose (joint_positions gives the ends).
inline std::vector<Vec2> bone_starts(const Skeleton& skeleton, const Pose& pose) {
  auto ends = joint_positions(skeleton, pose);
  std::vector<Vec2> starts(skeleton.bones.size(), pose.hip);
  for (size_t b = 0; b < skeleton.bones.size(); ++b) {
    const Bone& bone = skeleton.bones[b];
    if (bone.parent < 0) continue;
    const Vec2 parent_end = ends[size_t(skeleton.bones[size_t(bone.parent)].end)];
    starts[b] = starts[size_t(bone.parent)] + bone.attach_fraction * (parent_end - starts[size_t(bone.parent)]);
  }
  return starts;
}

// Where the near strokes' points are in a pose (bone frame: x along the bone, y to its left).
inline std::vector<Vec2> stroke_points(const Skeleton& skeleton, const Pose& pose) {
  auto starts = bone_starts(skeleton, pose);
  std::vector<Vec2> points;
  for (const BoundStroke& stroke : skeleton.strokes) {
    if (stroke.bone < 0 || size_t(stroke.bone) >= skeleton.bones.size()) continue;
    const double a = pose.world_angles[size_t(stroke.bone)], c = std::cos(a), s = std::sin(a);
    for (Vec2 p : stroke.local_points)
      points.push_back(starts[size_t(stroke.bone)] + Vec2{c * p.x - s * p.y, s * p.x + c * p.y});
  }
  return points;
}

inline bool is_far_joint(const std::string& name) { return name.rfind("left_", 0) == 0; }

// ---- A minimal glTF player over a tinygltf::Model: LINEAR translation, slerp rotation. ----
class GltfPlayer {
 public:
  explicit GltfPlayer(const tinygltf::Model& model) : model_(model) {}

  std::vector<float> floats(int accessor_index) const {
    const tinygltf::Accessor& accessor = model_.accessors.at(size_t(accessor_index));
    const tinygltf::BufferView& view = model_.bufferViews.at(size_t(accessor.bufferView));
    const auto& data = model_.buffers.at(size_t(view.buffer)).data;
    const int components = tinygltf::GetNumComponentsInType(uint32_t(accessor.type));
    const size_t stride = view.byteStride ? view.byteStride : sizeof(float) * size_t(components);
    std::vector<float> out;
    for (size_t i = 0; i < accessor.count; ++i)
      for (int c = 0; c < components; ++c) {
        float value;
        std::memcpy(&value, data.data() + view.byteOffset + accessor.byteOffset + i * stride + size_t(c) * 4, 4);
        out.push_back(value);
      }
    return out;
  }

  double duration(int animation = 0) const {
    double end = 0;
    for (const auto& sampler : model_.animations.at(size_t(animation)).samplers)
      for (float t : floats(sampler.input)) end = std::max(end, double(t));
    return end;
  }

  // World matrices of every node at time t.
  std::vector<glm::dmat4> world(double t, int animation = 0) const {
    const size_t n = model_.nodes.size();
    std::vector<glm::dvec3> translation(n, glm::dvec3(0)), scale(n, glm::dvec3(1));
    std::vector<glm::dquat> rotation(n, glm::dquat(1, 0, 0, 0));
    for (size_t i = 0; i < n; ++i) {
      const auto& node = model_.nodes[i];
      if (node.translation.size() == 3)
        translation[i] = {node.translation[0], node.translation[1], node.translation[2]};
      if (node.rotation.size() == 4)
        rotation[i] = glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
      if (node.scale.size() == 3) scale[i] = {node.scale[0], node.scale[1], node.scale[2]};
    }
    const auto& anim = model_.animations.at(size_t(animation));
    for (const auto& channel : anim.channels) {
      const auto& sampler = anim.samplers.at(size_t(channel.sampler));
      const std::vector<float> times = floats(sampler.input), values = floats(sampler.output);
      size_t k = 0;
      while (k + 1 < times.size() && times[k + 1] <= t) ++k;
      const size_t k1 = std::min(k + 1, times.size() - 1);
      double u = k1 == k ? 0 : std::clamp((t - times[k]) / double(times[k1] - times[k]), 0.0, 1.0);
      const size_t node = size_t(channel.target_node);
      if (channel.target_path == "translation") {
        glm::dvec3 a(values[3 * k], values[3 * k + 1], values[3 * k + 2]);
        glm::dvec3 b(values[3 * k1], values[3 * k1 + 1], values[3 * k1 + 2]);
        translation[node] = a + (b - a) * u;
      } else if (channel.target_path == "rotation") {
        glm::dquat a(values[4 * k + 3], values[4 * k], values[4 * k + 1], values[4 * k + 2]);
        glm::dquat b(values[4 * k1 + 3], values[4 * k1], values[4 * k1 + 1], values[4 * k1 + 2]);
        rotation[node] = glm::normalize(glm::slerp(a, b, u));
      }
    }
    std::vector<int> parent(n, -1);
    for (size_t i = 0; i < n; ++i)
      for (int child : model_.nodes[i].children) parent[size_t(child)] = int(i);
    std::vector<glm::dmat4> world(n);
    std::vector<bool> done(n, false);
    std::function<void(size_t)> solve = [&](size_t i) {
      if (done[i]) return;
      glm::dmat4 local = glm::translate(glm::dmat4(1), translation[i]) * glm::mat4_cast(rotation[i]) *
                         glm::scale(glm::dmat4(1), scale[i]);
      if (parent[i] >= 0) {
        solve(size_t(parent[i]));
        world[i] = world[size_t(parent[i])] * local;
      } else {
        world[i] = local;
      }
      done[i] = true;
    };
    for (size_t i = 0; i < n; ++i) solve(i);
    return world;
  }

  int node(const std::string& name) const {
    for (size_t i = 0; i < model_.nodes.size(); ++i)
      if (model_.nodes[i].name == name) return int(i);
    return -1;
  }

 private:
  const tinygltf::Model& model_;
};

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

// A fresh folder for one test's files under the build tree.
inline std::string scratch_dir(const std::string& name) {
  std::string dir = binary_path("test-output/export/" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Where `npm install --prefix` put the node tools (scripts/setup.sh: <build>/node_tools), or
// DOODLE_NODE_TOOLS; "" when node or the package is missing.
inline std::string node_tools_with(const std::string& package) {
  const char* override_dir = std::getenv("DOODLE_NODE_TOOLS");
  std::string dir = override_dir ? override_dir : binary_path("node_tools");
  if (!std::filesystem::exists(dir + "/node_modules/" + package + "/package.json")) return "";
  if (run_command("node --version >/dev/null", nullptr) != 0) return "";
  return dir;
}

inline std::string quoted(const std::string& text) { return "'" + text + "'"; }

// Khronos' validator's report on one file (tools/validate_gltf.mjs; `tools` from node_tools_with),
// or null, with a test failure, when it could not run.
inline nlohmann::json validate_gltf(const std::string& tools, const std::string& file) {
  std::string out, err;
  const int status = run_command(
      "node " + quoted(source_path("tests/export/tools/validate_gltf.mjs")) + " " + quoted(tools) + " " + quoted(file),
      &out, &err);
  EXPECT_EQ(status, 0) << err;
  return status == 0 ? nlohmann::json::parse(out, nullptr, false) : nlohmann::json();
}

// A validator report with no errors and no warnings, of a file with one animation and a skin.
inline void expect_clean_report(const nlohmann::json& report) {
  ASSERT_TRUE(report.is_object());
  EXPECT_EQ(report["numErrors"], 0) << report["messages"].dump(2);
  EXPECT_EQ(report["numWarnings"], 0) << report["messages"].dump(2);
  EXPECT_EQ(report["info"]["animationCount"], 1);
  EXPECT_EQ(report["info"]["hasSkins"], true);
}

// three.js playing one file at t = k / fps for k < frames (tools/three_replay.mjs: joint names,
// their world positions per frame, skinned stroke vertices), or null, with a test failure.
inline nlohmann::json play_in_three(const std::string& tools, const std::string& file, double fps, size_t frames) {
  std::string out, err;
  const int status =
      run_command("node " + quoted(source_path("tests/export/tools/three_replay.mjs")) + " " + quoted(tools) + " " +
                      quoted(file) + " " + std::to_string(fps) + " " + std::to_string(frames),
                  &out, &err);
  EXPECT_EQ(status, 0) << err;
  return status == 0 ? nlohmann::json::parse(out, nullptr, false) : nlohmann::json();
}

}  // namespace doodle::test
