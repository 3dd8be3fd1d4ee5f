// Synthesis benchmarks: pose evaluation (Animation::sample_into at any t, target < 2 us), joint
// positions, baking a 60 s doodle at 60 fps, and building the animation of that doodle; the same
// with two annotations that follow with a lag (their table is built with the animation).
#include <benchmark/benchmark.h>
#include <doodle/synthesis.hpp>

#include <filesystem>
#include <fstream>

#include "skeleton_fixtures.hpp"

namespace {

using namespace doodle;

nlohmann::json load_programs() {
  nlohmann::json programs = nlohmann::json::object();
  for (const auto& entry : std::filesystem::directory_iterator(DOODLE_SOURCE_DIR "/vocabularies/human/programs")) {
    if (entry.path().extension() != ".json") continue;
    std::ifstream in(entry.path());
    programs[entry.path().stem().string()] = nlohmann::json::parse(in);
  }
  return programs;
}

Motion motion(const char* type, double x0, double x1, double t0, double t1, double height, int rotations = 0) {
  Motion m;
  m.type = type;
  m.t0 = t0, m.t1 = t1, m.t_apex = 0.5 * (t0 + t1);
  m.start = {x0, 0}, m.end = {x1, 0}, m.apex = {0.5 * (x0 + x1), height};
  m.height = height;
  m.rotations = rotations;
  m.direction = x1 > x0 ? Direction::forward : x1 < x0 ? Direction::backward : Direction::none;
  return m;
}

// A 60 s doodle: walks, jumps, flips, moonwalks, slides and stands over and over.
std::vector<Motion> sixty_second_doodle() {
  std::vector<Motion> motions;
  double x = 0, t = 0;
  auto add = [&](const char* type, double distance, double duration, double height, int rotations = 0) {
    motions.push_back(motion(type, x, x + distance, t, t + duration, height, rotations));
    x += distance, t += duration;
  };
  while (t < 60) {
    add("walk", 0.6, 0.5, 0.15);
    add("walk", 0.6, 0.5, 0.15);
    add("jump", 1.4, 0.9, 1.5);
    add("front_flip", 1.2, 1.2, 1.9, 1);
    add("moonwalk", -0.4, 0.7, 0.1);
    add("slide", 1.5, 0.9, 0);
    add("leap", 1.3, 0.8, 1.3);
    add("stand", 0, 0.8, 0);
  }
  return motions;
}

const Animation& doodle_animation() {
  static const Animation animation = [] {
    auto result = synthesize(test::make_preset_human(), sixty_second_doodle(), load_programs());
    if (!result) throw std::runtime_error(result.error().text());
    return *result;
  }();
  return animation;
}

// The preset human with a ponytail and a tail that follow with a lag (and an eye that does not).
Skeleton following_human() {
  Skeleton skeleton = test::make_preset_human();
  auto add = [&](JointId bone_end, std::vector<Vec2> points, bool follows) {
    BoundStroke stroke;
    stroke.stroke = int(skeleton.strokes.size());
    stroke.bone = skeleton.bone_of(bone_end);
    stroke.is_link = false;
    stroke.pivot = points.front();
    stroke.local_points = std::move(points);
    stroke.follows = follows;
    stroke.stiffness = kDefaultFollowStiffness;
    stroke.damping = kDefaultFollowDamping;
    skeleton.strokes.push_back(std::move(stroke));
  };
  add(JointId::head_top, {{0.28, 0.05}, {0.25, 0.15}, {0.15, 0.22}, {0.02, 0.24}}, true);
  add(JointId::waist, {{0.05, 0.1}, {0.0, 0.25}, {0.08, 0.35}}, true);
  add(JointId::head_top, {{0.2, -0.08}}, false);
  return skeleton;
}

const Animation& following_animation() {
  static const Animation animation = [] {
    auto result = synthesize(following_human(), sixty_second_doodle(), load_programs());
    if (!result) throw std::runtime_error(result.error().text());
    return *result;
  }();
  return animation;
}

void sample_poses(benchmark::State& state, const Animation& animation) {
  Pose pose = animation.sample(0);
  double t = 0, step = 0.0137;
  for (auto _ : state) {
    animation.sample_into(t, pose);
    benchmark::DoNotOptimize(pose.hip);
    t += step;
    if (t > animation.duration()) t -= animation.duration();
  }
}
void BM_SampleInto(benchmark::State& state) { sample_poses(state, doodle_animation()); }
BENCHMARK(BM_SampleInto);
void BM_SampleIntoFollowing(benchmark::State& state) { sample_poses(state, following_animation()); }
BENCHMARK(BM_SampleIntoFollowing);

void BM_JointsInto(benchmark::State& state) {
  const Animation& animation = doodle_animation();
  Pose scratch = animation.sample(0);
  std::array<Vec2, size_t(JointId::count)> joints;
  double t = 0, step = 0.0137;
  for (auto _ : state) {
    animation.joints_into(t, scratch, joints);
    benchmark::DoNotOptimize(joints);
    t += step;
    if (t > animation.duration()) t -= animation.duration();
  }
}
BENCHMARK(BM_JointsInto);

void BM_Bake60sAt60fps(benchmark::State& state) {
  const Animation& animation = doodle_animation();
  for (auto _ : state) benchmark::DoNotOptimize(bake(animation, 60));
  state.counters["frames"] = double(bake(animation, 60).size());
}
BENCHMARK(BM_Bake60sAt60fps)->Unit(benchmark::kMillisecond);

void BM_Synthesize60s(benchmark::State& state) {
  const Skeleton human = test::make_preset_human();
  const auto motions = sixty_second_doodle();
  const auto programs = load_programs();
  for (auto _ : state) benchmark::DoNotOptimize(synthesize(human, motions, programs));
  state.counters["motions"] = double(motions.size());
}
BENCHMARK(BM_Synthesize60s)->Unit(benchmark::kMillisecond);

void BM_Synthesize60sFollowing(benchmark::State& state) {
  const Skeleton human = following_human();
  const auto motions = sixty_second_doodle();
  const auto programs = load_programs();
  for (auto _ : state) benchmark::DoNotOptimize(synthesize(human, motions, programs));
}
BENCHMARK(BM_Synthesize60sFollowing)->Unit(benchmark::kMillisecond);

}  // namespace
