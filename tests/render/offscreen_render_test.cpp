// Real headless renders: the scene is drawn with EGL + OpenGL 3.3 into pixels, and the tests check
// what a viewer would notice (paper background, dark ground line, the character where it stands,
// a dashed light-blue jump line, a different picture for a different pose). The frames are also
// written as PPM images to <build>/test_output/render/ for looking at.
#include <doodle/gl_renderer.hpp>
#include <gtest/gtest.h>

#include "render_fixture.hpp"
#include "test_support.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace doodle {
namespace {

using test::arc_doodle;
using test::standing_pose;
using test::stick_human;

constexpr int kWidth = 640, kHeight = 360;

struct Image {
  std::vector<uint8_t> rgba;
  int width = 0, height = 0;
  const uint8_t* at(int x, int y) const { return rgba.data() + (size_t(y) * width + x) * 4; }
  int luminance(int x, int y) const {
    const uint8_t* p = at(x, y);
    return (299 * p[0] + 587 * p[1] + 114 * p[2]) / 1000;
  }
  bool near_color(int x, int y, Rgba c, int tolerance = 6) const {
    const uint8_t* p = at(x, y);
    return std::abs(p[0] - int(c.r * 255 + 0.5f)) <= tolerance && std::abs(p[1] - int(c.g * 255 + 0.5f)) <= tolerance &&
           std::abs(p[2] - int(c.b * 255 + 0.5f)) <= tolerance;
  }
};

void write_ppm(const Image& image, const std::string& name) {
  std::filesystem::path dir = std::filesystem::path(DOODLE_BINARY_DIR) / "test_output" / "render";
  std::filesystem::create_directories(dir);
  std::ofstream out(dir / (name + ".ppm"), std::ios::binary);
  out << "P6\n" << image.width << " " << image.height << "\n255\n";
  for (size_t i = 0; i < image.rgba.size(); i += 4) out.write(reinterpret_cast<const char*>(&image.rgba[i]), 3);
}

// One context and renderer for the whole suite: creating a context costs 100 ms or more.
class OffscreenRender : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto t0 = std::chrono::steady_clock::now();
    auto context = OffscreenContext::create(kWidth, kHeight);
    if (!context) {
      failure_ = new std::string(context.error().text());
      return;
    }
    context_ = context->release();
    auto renderer = GlRenderer::create();
    if (!renderer) {
      failure_ = new std::string(renderer.error().text());
      return;
    }
    renderer_ = renderer->release();
    double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::printf("[ context  ] %s on %s, ready in %.0f ms\n", context_->platform().c_str(),
                context_->renderer().c_str(), ms);
  }
  static void TearDownTestSuite() {
    delete renderer_;
    delete context_;
    delete failure_;
    renderer_ = nullptr;
    context_ = nullptr;
    failure_ = nullptr;
  }
  void SetUp() override {
    if (failure_) DOODLE_SKIP_WITHOUT_TOOL("no headless OpenGL here: " << *failure_);
  }

  Image render(const DrawList& list, const Camera2D& camera, const std::string& name) {
    context_->bind_framebuffer();
    renderer_->draw(list, camera, context_->full_view(float(kHeight) / 720.0f * 2.0f));
    Image image;
    image.width = kWidth;
    image.height = kHeight;
    context_->read_rgba(image.rgba);
    write_ppm(image, name);
    return image;
  }

  static inline OffscreenContext* context_ = nullptr;
  static inline GlRenderer* renderer_ = nullptr;
  static inline std::string* failure_ = nullptr;
};

Camera2D test_camera() {
  Camera2D camera;
  camera.center = {1.0, 1.0};
  camera.pixels_per_metre = 150;  // 640x360 shows x -1.13..3.13, y -0.2..2.2
  return camera;
}

TEST_F(OffscreenRender, TheGroundLineIsDarkAndThePaperIsOffWhite) {
  SceneInput input;
  Camera2D camera = test_camera();
  input.visible = camera.visible(kWidth, kHeight);
  input.jump_line_height = 0;
  SceneStyle style;
  Image image = render(build_scene(input, style), camera, "ground_only");
  int ground_row = int(camera.world_to_pixel({0, 0}, kWidth, kHeight).y);
  for (int x = 10; x < kWidth; x += 50) {
    EXPECT_LT(image.luminance(x, ground_row), 90) << "ground line at x " << x;
    EXPECT_TRUE(image.near_color(x, 20, style.paper)) << "paper above the ground at x " << x;
    EXPECT_TRUE(image.near_color(x, kHeight - 5, style.ground_fill)) << "earth below at x " << x;
  }
  EXPECT_GT(image.luminance(5, 5), 235);
}

TEST_F(OffscreenRender, TheCharacterIsDrawnWhereItStandsAndNowhereElse) {
  Skeleton skeleton = stick_human();
  Pose pose = standing_pose(skeleton, {1.0, 0.9});
  SceneInput input;
  input.skeleton = &skeleton;
  input.pose = &pose;
  input.show_ground = false;
  input.jump_line_height = 0;
  Camera2D camera = test_camera();
  SceneStyle style;
  DrawList list = build_scene(input, style);
  Image image = render(list, camera, "character_standing");
  Bounds world = bounds_of(list);
  Vec2 top_left = camera.world_to_pixel({world.min.x, world.max.y}, kWidth, kHeight);
  Vec2 bottom_right = camera.world_to_pixel({world.max.x, world.min.y}, kWidth, kHeight);
  const double slack = 5;  // half a stroke width and the anti-aliasing
  int ink = 0, stray = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      if (image.near_color(x, y, style.paper, 2)) continue;
      bool inside = x >= top_left.x - slack && x <= bottom_right.x + slack && y >= top_left.y - slack &&
                    y <= bottom_right.y + slack;
      (inside ? ink : stray) += 1;
    }
  EXPECT_EQ(stray, 0);
  EXPECT_GT(ink, 1500);
  // The head's outline crosses the vertical through the hip near the top: dark ink there.
  Vec2 head_top = camera.world_to_pixel({1.0, 0.9 + 0.6 + 0.25}, kWidth, kHeight);
  int darkest = 255;
  for (int dy = -3; dy <= 3; ++dy) darkest = std::min(darkest, image.luminance(int(head_top.x), int(head_top.y) + dy));
  EXPECT_LT(darkest, 80);
}

TEST_F(OffscreenRender, ADifferentPoseGivesADifferentPicture) {
  Skeleton skeleton = stick_human();
  Pose standing = standing_pose(skeleton, {1.0, 0.9});
  Pose striding = standing;
  striding.world_angles[2] = -kPi / 2 + 0.45;  // right thigh forward
  striding.world_angles[3] = -kPi / 2 + 0.1;
  striding.world_angles[5] = -kPi / 2 - 0.4;   // left thigh back
  striding.world_angles[8] = -kPi / 2 - 0.5;   // right arm back
  striding.hip.y = 0.86;
  SceneInput input;
  input.skeleton = &skeleton;
  Camera2D camera = test_camera();
  input.visible = camera.visible(kWidth, kHeight);
  input.pose = &standing;
  Image a = render(build_scene(input), camera, "pose_standing");
  input.pose = &striding;
  Image b = render(build_scene(input), camera, "pose_striding");
  int different = 0;
  for (size_t i = 0; i < a.rgba.size(); i += 4) different += a.rgba[i] != b.rgba[i] || a.rgba[i + 1] != b.rgba[i + 1];
  EXPECT_GT(different, 500);
  // Only the character moved: the corners (paper, earth) are the same.
  EXPECT_EQ(std::vector<uint8_t>(a.at(0, 0), a.at(0, 0) + 4), std::vector<uint8_t>(b.at(0, 0), b.at(0, 0) + 4));
}

TEST_F(OffscreenRender, TheJumpLineIsLightBlueAndDashed) {
  SceneInput input;
  input.jump_line_height = 0.4;
  input.show_ground = false;
  Camera2D camera = test_camera();
  input.visible = camera.visible(kWidth, kHeight);
  SceneStyle style;
  Image image = render(build_scene(input, style), camera, "jump_line");
  int row = int(std::lround(camera.world_to_pixel({0, 0.4}, kWidth, kHeight).y - 0.5));
  int blue = 0, paper = 0, changes = 0;
  bool was_blue = false;
  for (int x = 0; x < kWidth; ++x) {
    bool is_blue = image.near_color(x, row, style.jump_line, 12);
    blue += is_blue;
    paper += image.near_color(x, row, style.paper, 3);
    if (x > 0 && is_blue != was_blue) ++changes;
    was_blue = is_blue;
  }
  EXPECT_GT(blue, kWidth / 3);
  EXPECT_GT(paper, kWidth / 6);
  EXPECT_GT(changes, 20);  // many dashes, not one line
}

TEST_F(OffscreenRender, TheDoodleShowsItsTokenColours) {
  auto doodle = arc_doodle(0, 2, 0.8, 0, 1.0);
  std::vector<Token> tokens = {Token{'a', 0, 50}, Token{'b', 50, 100}};
  SceneInput input;
  input.doodle = doodle;
  input.tokens = tokens;
  input.played_until = 1e9;
  Camera2D camera = test_camera();
  input.visible = camera.visible(kWidth, kHeight);
  SceneStyle style;
  Image image = render(build_scene(input, style), camera, "doodle_tokens");
  Vec2 rising = camera.world_to_pixel({doodle[20].x, doodle[20].y}, kWidth, kHeight);
  Vec2 falling = camera.world_to_pixel({doodle[80].x, doodle[80].y}, kWidth, kHeight);
  EXPECT_TRUE(image.near_color(int(rising.x), int(rising.y), style.token_a, 25));
  EXPECT_TRUE(image.near_color(int(falling.x), int(falling.y), style.token_b, 25));
}

TEST_F(OffscreenRender, AFrameWithReadbackIsFast) {
  Skeleton skeleton = stick_human();
  Pose pose = standing_pose(skeleton, {1.0, 0.9});
  auto doodle = arc_doodle(0, 2, 0.8, 0, 1.0);
  SceneInput input;
  input.skeleton = &skeleton;
  input.pose = &pose;
  input.doodle = doodle;
  Camera2D camera = test_camera();
  input.visible = camera.visible(kWidth, kHeight);
  DrawList list;
  std::vector<uint8_t> pixels;
  auto t0 = std::chrono::steady_clock::now();
  const int frames = 20;
  for (int i = 0; i < frames; ++i) {
    pose.hip.x = 1.0 + 0.01 * i;
    build_scene(input, {}, list);
    context_->bind_framebuffer();
    renderer_->draw(list, camera, context_->full_view());
    context_->read_rgba(pixels);
  }
  double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / frames;
  std::printf("[ timing   ] %.2f ms per %dx%d frame including readback\n", ms, kWidth, kHeight);
  EXPECT_LT(ms, 200);  // generous: sanitizer builds are slow
}

}  // namespace
}  // namespace doodle
