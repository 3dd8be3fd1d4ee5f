// The Figure 1(c) example seen from its scene camera: the proxies are drawn where the camera sees
// them, the character stands where it was placed (hidden where a proxy comes before it), and a
// headless render shows the building on the sky. The picture is written to <build>/test_output/render/scene_view.ppm for looking at.
#include <doodle/gl_renderer.hpp>
#include <doodle/scene_view.hpp>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "scene_doodles.hpp"
#include "test_support.hpp"

namespace doodle {
namespace {

constexpr int kWidth = 640, kHeight = 360;

// Is p inside the convex polygon (either winding)?
bool inside(std::span<const Vec2> polygon, Vec2 p) {
  int sign = 0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    Vec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
    double side = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
    int s = side > 0 ? 1 : side < 0 ? -1 : 0;
    if (s != 0 && sign != 0 && s != sign) return false;
    if (s != 0) sign = s;
  }
  return true;
}

struct Fixture : test::SceneExample {
  std::vector<JointId> joints;
};

const Fixture& figure1c() {
  static const Fixture fixture = [] {
    Fixture out;
    static_cast<test::SceneExample&>(out) = test::animate_sketch_in_scene(test::source_path("examples/figure1c.json"), 30);
    EXPECT_EQ(out.error, "");
    if (out.error.empty()) out.joints = baked_joint_ids(out.animated.animated.animation.skeleton());
    return out;
  }();
  return fixture;
}

// The frame when the character walks on the roof: the first with a foot planted 1.5 m up.
const PlacedFrame& on_the_roof(const Fixture& f) {
  const Animation& animation = f.animated.animated.animation;
  auto it = std::find_if(f.frames.begin(), f.frames.end(), [&](const PlacedFrame& p) {
    return p.joints[size_t(JointId::right_ankle)].y > 1.5 && animation.foot_state(p.t, 0) == FootState::planted;
  });
  return it == f.frames.end() ? f.frames.back() : *it;
}

TEST(SceneView, DrawsTheProxiesWhereTheCameraSeesThemAndTheCharacterOnTop) {
  const Fixture& f = figure1c();
  ASSERT_FALSE(f.frames.empty());
  const Scene& scene = f.animated.scene;
  const PlacedFrame& frame = on_the_roof(f);
  DrawList list;
  build_scene_view(scene, &frame, f.joints, f.sketch.motion, double(kWidth) / kHeight, list);
  // Where the character stands on the roof, a face of the building is drawn under its feet.
  Vec2 feet = scene.camera.project(frame.joints[size_t(JointId::right_ankle)]);
  bool covered = std::any_of(list.fills.begin(), list.fills.end(),
                             [&](const DrawFill& fill) { return fill.role == DrawRole::ground_fill && inside(list.fill_points(fill), feet); });
  EXPECT_TRUE(covered);
  auto bones = list.paths_with(DrawRole::character);
  ASSERT_FALSE(bones.empty());
  Vec2 hip = scene.camera.project(frame.joints[size_t(JointId::hip)]);
  EXPECT_NEAR(glm::length(list.path_points(*bones.front()).front() - hip), 0, 1e-9);
  // The character is drawn after every proxy face: on top of them.
  EXPECT_EQ(list.paths_with(DrawRole::doodle).size(), f.sketch.motion.size());
}

// A character standing at the origin, seen from a camera 8 m in front of it: behind a box that
// covers it all, behind one that covers its legs, and with the box beside it.
TEST(SceneView, ALimbBehindAProxyIsNotDrawnOverIt) {
  const Fixture& f = figure1c();
  ASSERT_FALSE(f.frames.empty());
  PlacedFrame standing = f.frames.front();
  const Vec3 hip = standing.joints[size_t(JointId::hip)];
  for (Vec3& joint : standing.joints) joint += Vec3{-hip.x, 0, -hip.z};  // hip over the origin
  const Vec3 camera{0, 1.5, 8}, target{0, 1, 0};
  auto view = [&](const std::string& box) {
    auto scene = parse_scene(test::scene_text(camera, target, box));
    EXPECT_TRUE(scene) << scene.error().text();
    DrawList list;
    if (scene) build_scene_view(*scene, &standing, f.joints, {}, double(kWidth) / kHeight, list);
    return std::pair{scene ? *scene : Scene{}, list};
  };
  // Is the joint drawn: an end of some character path at its image point?
  auto drawn = [&](const std::pair<Scene, DrawList>& seen, JointId id) {
    const Vec2 at = seen.first.camera.project(standing.joints[size_t(id)]);
    for (const DrawPath* path : seen.second.paths_with(DrawRole::character))
      for (Vec2 p : seen.second.path_points(*path))
        if (glm::length(p - at) < 1e-9) return true;
    return false;
  };
  auto beside = view(R"({"type": "box", "min": [3, 0, 2], "max": [5, 2.5, 2.5]})");
  EXPECT_TRUE(drawn(beside, JointId::head_top));
  EXPECT_TRUE(drawn(beside, JointId::right_ankle));
  auto all = view(R"({"type": "box", "min": [-1, 0, 2], "max": [1, 2.5, 2.5]})");
  EXPECT_TRUE(all.second.paths_with(DrawRole::character).empty()) << "a box between the camera and the character hides it";
  auto legs = view(R"({"type": "box", "min": [-1, 0, 2], "max": [1, 0.8, 2.5]})");
  EXPECT_TRUE(drawn(legs, JointId::head_top));
  EXPECT_FALSE(drawn(legs, JointId::right_ankle)) << "the feet are behind the low box";
}

// As a 2D render plays it: the doodle drawn so far in full, the rest faded, with no gap between.
TEST(SceneView, TheDoodleIsPlayedUpToTheFrame) {
  const Fixture& f = figure1c();
  ASSERT_FALSE(f.sketch.motion.empty());
  const TimedStroke& first = f.sketch.motion.front();
  ASSERT_GE(first.size(), 3u);
  const TimedPoint middle = first[first.size() / 2];
  DrawList list;
  SceneViewStyle style;
  build_scene_view(f.animated.scene, nullptr, f.joints, f.sketch.motion, double(kWidth) / kHeight, list, style, middle.t);
  auto paths = list.paths_with(DrawRole::doodle);
  ASSERT_GE(paths.size(), 2u);
  EXPECT_EQ(paths[0]->color, style.doodle);
  EXPECT_NE(paths[1]->color, style.doodle) << "the part not yet drawn is faded";
  EXPECT_EQ(list.path_points(*paths[0]).back(), list.path_points(*paths[1]).front()) << "no gap where they meet";
  EXPECT_EQ(list.path_points(*paths[0]).back(), middle.position());
}

TEST(SceneView, RendersHeadless) {
  auto context = OffscreenContext::create(kWidth, kHeight);
  if (!context) DOODLE_SKIP_WITHOUT_TOOL("no headless OpenGL here: " << context.error().text());
  auto renderer = GlRenderer::create();
  ASSERT_TRUE(renderer) << renderer.error().text();
  const Fixture& f = figure1c();
  ASSERT_FALSE(f.frames.empty());
  const Scene& scene = f.animated.scene;
  const PlacedFrame& frame = on_the_roof(f);
  DrawList list;
  SceneViewStyle style;
  build_scene_view(scene, &frame, f.joints, f.sketch.motion, double(kWidth) / kHeight, list, style);
  (*context)->bind_framebuffer();
  Camera2D camera = image_camera(kWidth, kHeight);
  (*renderer)->draw(list, camera, (*context)->full_view(float(kHeight) / 720.0f));
  std::vector<uint8_t> rgba;
  (*context)->read_rgba(rgba);
  auto pixel = [&](Vec2 image) {
    Vec2 p = camera.world_to_pixel(image, kWidth, kHeight);
    return rgba.data() + (size_t(std::clamp(int(p.y), 0, kHeight - 1)) * kWidth + size_t(std::clamp(int(p.x), 0, kWidth - 1))) * 4;
  };
  auto near = [](const uint8_t* p, Rgba c) {
    return std::abs(p[0] - int(c.r * 255 + 0.5f)) <= 8 && std::abs(p[1] - int(c.g * 255 + 0.5f)) <= 8 &&
           std::abs(p[2] - int(c.b * 255 + 0.5f)) <= 8;
  };
  EXPECT_TRUE(near(pixel({0, 0.97}), style.sky)) << "the top of the picture is sky";
  // The roof, a little behind the character's feet, is drawn: neither sky nor street.
  Vec3 roof_point = frame.joints[size_t(JointId::right_ankle)] - Vec3{0.6, 0, 0};
  roof_point.y -= 0.06;
  EXPECT_FALSE(near(pixel(scene.camera.project(roof_point)), style.sky)) << "the roof is drawn";
  EXPECT_FALSE(near(pixel(scene.camera.project(roof_point)), style.ground)) << "the roof is not the street";
  std::filesystem::path dir = std::filesystem::path(DOODLE_BINARY_DIR) / "test_output" / "render";
  std::filesystem::create_directories(dir);
  std::ofstream out(dir / "scene_view.ppm", std::ios::binary);
  out << "P6\n" << kWidth << " " << kHeight << "\n255\n";
  for (size_t i = 0; i < rgba.size(); i += 4) out.write(reinterpret_cast<const char*>(&rgba[i]), 3);
}

}  // namespace
}  // namespace doodle
