// Benchmarks of the renderer at 1280x720 on the headless EGL context (llvmpipe here): building
// the draw list, drawing it, and a whole frame with the RGBA readback `doodle render` does, plus
// the cost of creating the context. Frames per second are reported as the `frames` rate.
#include <benchmark/benchmark.h>
#include <doodle/gl_renderer.hpp>

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>

#include "../tests/render/render_fixture.hpp"

namespace {

using namespace doodle;

constexpr int kWidth = 1280, kHeight = 720;

// A typical scene: the stick human mid-stride over a 20 s doodle of 2000 points in 40 tokens.
struct BenchScene {
  Skeleton skeleton = test::stick_human();
  Pose pose = test::standing_pose(skeleton, {4, 0.9});
  std::vector<TimedPoint> doodle;
  std::vector<Token> tokens;
  Camera2D camera;
  BenchScene() {
    for (int step = 0; step < 40; ++step) {
      auto arc = test::arc_doodle(0.2 * step, 0.2 * (step + 1), step % 5 == 4 ? 0.9 : 0.12, 0.5 * step, 0.49);
      size_t first = doodle.size();
      doodle.insert(doodle.end(), arc.begin(), arc.end());
      tokens.push_back(Token{step % 2 ? 'b' : 'a', first, doodle.size() - 1});
    }
    pose.world_angles[2] += 0.4;
    pose.world_angles[5] -= 0.4;
    Bounds bounds;
    for (const auto& p : doodle) bounds.add(p.position());
    bounds.add(Vec2{0, 1.9});
    camera = fit_camera(bounds, kWidth, kHeight);
  }
  SceneInput input(double played) const {
    SceneInput in;
    in.skeleton = &skeleton;
    in.pose = &pose;
    in.doodle = doodle;
    in.tokens = tokens;
    in.played_until = played;
    in.visible = camera.visible(kWidth, kHeight);
    return in;
  }
};

struct Gl {
  std::unique_ptr<OffscreenContext> context;
  std::unique_ptr<GlRenderer> renderer;
  std::string error;
  Gl() {
    auto c = OffscreenContext::create(kWidth, kHeight);
    if (!c) {
      error = c.error().text();
      return;
    }
    context = std::move(c.value());
    auto r = GlRenderer::create();
    if (!r) {
      error = r.error().text();
      return;
    }
    renderer = std::move(r.value());
  }
  ~Gl() {
    if (context) context->make_current();
    renderer.reset();
  }
};

Gl& shared_gl() {
  static Gl gl;
  return gl;
}

// First, so that its first iteration also pays for opening the EGL display (kept afterwards).
void BM_OffscreenContextCreate(benchmark::State& state) {
  for (auto _ : state) {
    auto context = OffscreenContext::create(kWidth, kHeight);
    if (!context) {
      state.SkipWithError(context.error().text().c_str());
      return;
    }
    auto renderer = GlRenderer::create();
    benchmark::DoNotOptimize(renderer.ok());
  }
  state.SetLabel("3.3 core context + FBO + shaders; the EGL display opens once per process");
}
BENCHMARK(BM_OffscreenContextCreate)->Iterations(5)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_BuildScene(benchmark::State& state) {
  BenchScene scene;
  DrawList list;
  double t = 0;
  for (auto _ : state) {
    build_scene(scene.input(t), {}, list);
    t += 0.033;
    benchmark::DoNotOptimize(list.points.data());
  }
  state.counters["frames"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BuildScene);

void BM_RenderFrame1280x720(benchmark::State& state) {
  const bool readback = state.range(0) != 0;
  Gl& gl = shared_gl();
  if (!gl.renderer) {
    state.SkipWithError(gl.error.c_str());
    return;
  }
  BenchScene scene;
  DrawList list;
  std::vector<uint8_t> pixels;
  double t = 0;
  for (auto _ : state) {
    build_scene(scene.input(t), {}, list);
    t += 0.033;
    gl.context->bind_framebuffer();
    gl.renderer->draw(list, scene.camera, gl.context->full_view());
    if (readback) gl.context->read_rgba(pixels);
    else glFinish();
  }
  state.counters["frames"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["segments"] = double(gl.renderer->last_segment_count());
  state.SetLabel(readback ? "build + draw + RGBA readback" : "build + draw (glFinish)");
}
BENCHMARK(BM_RenderFrame1280x720)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();


}  // namespace
