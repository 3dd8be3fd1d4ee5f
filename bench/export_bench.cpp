// Benchmark of glTF characters (docs/export.md, "Your own character (glTF rig)"): the committed
// Blender fixture (Rigify's meta-rig, 159 joints) driven by a 10 s clip of 600 frames that walks
// and swings every bone: the retarget alone (per frame), and the whole export from the rig's bytes.
#include <doodle/export.hpp>

#include <benchmark/benchmark.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "export/character_rig.hpp"
#include "skeleton_fixtures.hpp"

namespace {

constexpr double kFps = 60;
constexpr size_t kFrames = 600;

std::string fixture_bytes() {
  std::ifstream in(DOODLE_SOURCE_DIR "/tests/fixtures/rigs/rigify_metarig.glb", std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

// The preset human travelling at 0.8 m/s, every bone swinging on its own phase.
doodle::ExportClip swinging_clip(const doodle::Skeleton& skeleton) {
  doodle::ExportClip clip;
  clip.fps = kFps;
  clip.frame_count = kFrames;
  for (size_t k = 0; k < kFrames; ++k) {
    const double t = double(k) / kFps;
    doodle::Pose pose = doodle::reference_pose(skeleton);
    pose.hip.x += 0.8 * t;
    for (size_t b = 0; b < pose.world_angles.size(); ++b) pose.world_angles[b] += 0.4 * std::sin(2.1 * t + double(b));
    clip.times.push_back(t);
    clip.poses.push_back(pose);
  }
  clip.duration = clip.times.back();
  return clip;
}

void BM_RetargetRigify600Frames(benchmark::State& state) {
  const doodle::Skeleton skeleton = doodle::test::make_preset_human();
  const doodle::ExportClip clip = swinging_clip(skeleton);
  auto rig = doodle::read_character_rig(fixture_bytes());
  if (!rig) return state.SkipWithError(rig.error().text().c_str());
  auto bones = doodle::map_human_bones(rig.value());
  if (!bones) return state.SkipWithError(bones.error().text().c_str());
  for (auto _ : state) {
    auto motion = doodle::retarget_clip(rig.value(), bones.value(), skeleton, clip);
    if (!motion) state.SkipWithError(motion.error().text().c_str());
    benchmark::DoNotOptimize(motion);
  }
  state.SetItemsProcessed(state.iterations() * int64_t(kFrames));  // items: frames
}
BENCHMARK(BM_RetargetRigify600Frames)->Unit(benchmark::kMicrosecond);

void BM_ExportOnRigify600Frames(benchmark::State& state) {
  const doodle::Skeleton skeleton = doodle::test::make_preset_human();
  const doodle::ExportClip clip = swinging_clip(skeleton);
  const std::string rig = fixture_bytes();
  for (auto _ : state) {
    auto bytes = doodle::export_clip_on_character(skeleton, clip, rig, doodle::ExportFormat::glb);
    if (!bytes) state.SkipWithError(bytes.error().text().c_str());
    benchmark::DoNotOptimize(bytes);
  }
  state.SetItemsProcessed(state.iterations() * int64_t(kFrames));
}
BENCHMARK(BM_ExportOnRigify600Frames)->Unit(benchmark::kMillisecond);

}  // namespace
