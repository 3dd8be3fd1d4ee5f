// `doodle render` of a sketch over a scene (docs/scene.md), end to end on examples/figure1c.json:
// one frame per baked frame, each seen from the scene's camera with the character where `bake`
// places it (on the street, in the window as it flips through, on the roof), videos with the baked
// frames, and an onion still that shows the earlier poses; --camera and --skeleton refused.
#include <doodle/scene.hpp>
#include <doodle/scene_view.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "png_image.hpp"
#include "test_support.hpp"

namespace doodle {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 640, kHeight = 360, kFps = 10;
// The character's ink (SceneViewStyle::character, anti-aliased over the scene) is darker than this
// in every channel; the sky, the street and the lit proxies are not.
constexpr int kInkDarkest = 120;
// Two pictures differ at a pixel when a channel differs by more than this.
constexpr int kDifferent = 12;

using test::Image;
using test::load_png;

// The pixel of an image point (clamped into the picture).
const uint8_t* pixel(const Image& image, Vec2 at) {
  return image.at(std::clamp(int(at.x), 0, image.width - 1), std::clamp(int(at.y), 0, image.height - 1));
}

bool inked(const uint8_t* p) { return std::max({p[0], p[1], p[2]}) < kInkDarkest; }
bool differ(const uint8_t* a, const uint8_t* b) {
  return std::abs(a[0] - b[0]) > kDifferent || std::abs(a[1] - b[1]) > kDifferent || std::abs(a[2] - b[2]) > kDifferent;
}

Vec3 xyz(const nlohmann::json& p) { return {p[0].get<double>(), p[1].get<double>(), p[2].get<double>()}; }

class SceneRender : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(test::doodle_executable())) << "no " << test::doodle_executable();
    dir_ = test::scratch_folder(std::string("scene-render-") +
                                ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::string out, err;
    ASSERT_EQ(run({"bake", "--json", "--fps", std::to_string(kFps), example_}, &out, &err), 0) << err;
    bake_ = nlohmann::json::parse(out);
    auto scene = read_scene_file(test::source_path("examples/figure1c.scene.json"));
    ASSERT_TRUE(scene) << scene.error().text();
    camera_ = scene->camera;
  }
  void TearDown() override {
    std::error_code error;
    fs::remove_all(dir_, error);
  }
  int run(std::vector<std::string> arguments, std::string* out = nullptr, std::string* err = nullptr) {
    std::string ignored;
    arguments.insert(arguments.begin(), test::doodle_executable());
    std::string command;
    for (const std::string& a : arguments) command += "'" + a + "' ";
    return test::run_command(command, out ? out : &ignored, err);
  }
  static bool have(const std::string& tool) {
    std::string out;
    return test::run_command("command -v " + tool, &out) == 0;
  }
  // Where the middle of the character's body (between hip and neck) is drawn in frame k.
  Vec2 torso_pixel(size_t k) const {
    const auto& joints = bake_["frames"][k]["joints"];
    const Vec3 middle = (xyz(joints["hip"]) + xyz(joints["neck"])) / 2.0;
    return image_camera(kWidth, kHeight).world_to_pixel(camera_.project(middle), kWidth, kHeight);
  }
  // The first frame for which `pick` holds of its joints, or the frame count.
  template <class Pick>
  size_t first_frame(Pick pick) const {
    const auto& frames = bake_["frames"];
    for (size_t k = 0; k < frames.size(); ++k)
      if (pick(frames[k]["joints"])) return k;
    return frames.size();
  }
  std::string frame_file(size_t k) const {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04zu.png", k);
    return (dir_ / "frames" / name).string();
  }

  fs::path dir_;
  const std::string example_ = test::source_path("examples/figure1c.json");
  nlohmann::json bake_;
  SceneCamera camera_;
};

TEST_F(SceneRender, EachFrameShowsTheCharacterWhereBakePlacesItInTheScene) {
  std::string err;
  ASSERT_EQ(run({"render", example_, "-o", (dir_ / "frames").string() + "/", "--fps", std::to_string(kFps), "--size",
                 std::to_string(kWidth) + "x" + std::to_string(kHeight)},
                nullptr, &err),
            0)
      << err;
  const size_t frames = bake_["frames"].size();
  size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir_ / "frames")) files += entry.path().extension() == ".png";
  ASSERT_EQ(files, frames);

  // On the street at the start, through the window on the far side of the wall (which stands
  // 4 m along x; the camera sees the window almost edge-on, so the flip itself is mostly hidden),
  // and on the roof (standing over the building, which starts 9 m along x, both ankles 1.5 m up
  // and below the hip): the body is drawn there, and is not there in a frame where the character
  // is elsewhere.
  const size_t through_window = first_frame([](const nlohmann::json& j) { return j["hip"][0].get<double>() > 5.0; });
  const size_t on_roof = first_frame([](const nlohmann::json& j) {
    const double hip = j["hip"][1].get<double>();
    return j["hip"][0].get<double>() > 9.0 && hip > j["right_ankle"][1].get<double>() + 0.5 &&
           j["right_ankle"][1].get<double>() > 1.5 && j["left_ankle"][1].get<double>() > 1.5;
  });
  ASSERT_LT(through_window, frames) << "the example flips through the window";
  ASSERT_LT(on_roof, frames) << "the example lands on the roof";
  const Image last = load_png(frame_file(frames - 1));
  for (auto [k, what] : {std::pair{size_t(0), "on the street"}, std::pair{through_window, "through the window"},
                         std::pair{on_roof, "on the roof"}}) {
    SCOPED_TRACE(what);
    const Image image = load_png(frame_file(k));
    ASSERT_EQ(image.width, kWidth);
    ASSERT_EQ(image.height, kHeight);
    const Vec2 torso = torso_pixel(k);
    EXPECT_TRUE(inked(pixel(image, torso))) << "frame " << k << " at " << torso.x << ", " << torso.y;
    EXPECT_FALSE(inked(pixel(last, torso))) << "the last frame has the character elsewhere";
  }
}

TEST_F(SceneRender, AnMp4AndAGifHaveTheBakedFrames) {
  if (!have("ffmpeg") || !have("ffprobe")) DOODLE_SKIP_WITHOUT_TOOL("ffmpeg/ffprobe not installed");
  for (const char* name : {"figure1c.mp4", "figure1c.gif"}) {
    SCOPED_TRACE(name);
    const std::string video = (dir_ / name).string();
    std::string err, count;
    ASSERT_EQ(run({"render", example_, "-o", video, "--fps", std::to_string(kFps), "--size", "320x180"}, nullptr, &err),
              0)
        << err;
    test::run_command(
        "ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of "
        "default=noprint_wrappers=1:nokey=1 '" +
            video + "'",
        &count);
    EXPECT_EQ(std::stoul(count), bake_["frames"].size());
  }
}

TEST_F(SceneRender, AnOnionStillShowsTheEarlierPosesInTheScene) {
  const std::string size = std::to_string(kWidth) + "x" + std::to_string(kHeight);
  const std::string still = (dir_ / "still.png").string();
  std::string err;
  ASSERT_EQ(run({"render", example_, "--onion", "4", "-o", still, "--fps", std::to_string(kFps), "--size", size},
                nullptr, &err),
            0)
      << err;
  ASSERT_EQ(
      run({"render", example_, "-o", (dir_ / "frames").string() + "/", "--fps", std::to_string(kFps), "--size", size},
          nullptr, &err),
      0)
      << err;
  const size_t frames = bake_["frames"].size();
  const Image picture = load_png(still), last = load_png(frame_file(frames - 1));
  ASSERT_EQ(picture.width, kWidth);
  // The last pose solid where the last frame has it; the first ghost where the last frame has nothing.
  EXPECT_TRUE(inked(pixel(picture, torso_pixel(frames - 1))));
  EXPECT_TRUE(differ(pixel(picture, torso_pixel(0)), pixel(last, torso_pixel(0))))
      << "a ghost where the character started";
}

TEST_F(SceneRender, CameraAndSkeletonAreRefusedNamingTheOptionAndWhy) {
  const std::string frames = (dir_ / "frames").string() + "/";
  for (auto [option, why] : {std::pair{std::vector<std::string>{"--camera", "follow"}, "the scene's camera"},
                             std::pair{std::vector<std::string>{"--camera", "auto"}, "the scene's camera"},
                             std::pair{std::vector<std::string>{"--skeleton"}, "lines between its joints"}}) {
    SCOPED_TRACE(option[0] + (option.size() > 1 ? " " + option[1] : ""));
    std::vector<std::string> arguments = {"render", example_, "-o", frames, "--fps", std::to_string(kFps)};
    arguments.insert(arguments.end(), option.begin(), option.end());
    std::string err;
    EXPECT_EQ(run(arguments, nullptr, &err), 2) << err;
    const std::string first_line = err.substr(0, err.find('\n'));
    EXPECT_NE(first_line.find(option[0] + " does not apply"), std::string::npos) << err;
    EXPECT_NE(first_line.find("a sketch over a scene"), std::string::npos) << err;
    EXPECT_NE(first_line.find(why), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(dir_ / "frames")) << "nothing is rendered";
  }
}

}  // namespace
}  // namespace doodle
