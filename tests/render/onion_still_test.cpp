// `doodle render FILE --onion N -o still.png` end to end: the still shows the character at many
// places along the motion (a plain frame shows it at one), and bad values of N or of OUT are usage
// errors that leave no file. Run without a shell (test::run_argv).
#include <doodle/render.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "png_image.hpp"
#include "test_support.hpp"

namespace doodle {
namespace {
namespace fs = std::filesystem;

using test::Image;
using test::load_png;

// Pixels of the character's ink, solid or ghost: greys (the doodle's token colours and the jump
// line are saturated) darker than the paper and the earth below the ground.
bool figure_pixel(const uint8_t* p) {
  int hi = std::max({p[0], p[1], p[2]}), lo = std::min({p[0], p[1], p[2]});
  return hi - lo <= 60 && hi < 228;
}

// How many of `bands` equal vertical strips of the picture hold the character's ink. The ground
// line (rows that are mostly dark) and a few rows around it do not count: it spans every strip.
int bands_with_figure(const Image& image, int bands) {
  std::vector<bool> ground_row(size_t(image.height), false);
  for (int y = 0; y < image.height; ++y) {
    int dark = 0;
    for (int x = 0; x < image.width; ++x) dark += figure_pixel(image.at(x, y));
    if (dark > image.width / 2)
      for (int d = -4; d <= 4; ++d)
        if (y + d >= 0 && y + d < image.height) ground_row[size_t(y + d)] = true;
  }
  std::vector<int> count(size_t(bands), 0);
  for (int y = 0; y < image.height; ++y) {
    if (ground_row[size_t(y)]) continue;
    for (int x = 0; x < image.width; ++x)
      if (figure_pixel(image.at(x, y))) ++count[size_t(x * bands / image.width)];
  }
  // A strip counts with a figure's worth of ink in it, not a stray anti-aliased edge.
  return int(std::count_if(count.begin(), count.end(), [&](int n) { return n > image.height / 4; }));
}

class OnionStill : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = test::scratch_folder("onion");
  }
  void TearDown() override {
    std::error_code error;
    fs::remove_all(dir, error);
  }
  int doodle(std::vector<std::string> arguments, std::string* output) {
    arguments.insert(arguments.begin(), test::doodle_executable());
    return test::run_argv(arguments, output, true);
  }
  fs::path dir;
  const std::string example = test::source_path("examples/walk_and_flip.json");
};

TEST_F(OnionStill, ShowsTheCharacterAllAlongTheMotionInOnePicture) {
  std::string out;
  const std::string still = (dir / "still.png").string();
  ASSERT_EQ(doodle({"render", example, "--onion", "8", "-o", still, "--size", "640x360"}, &out), 0) << out;
  Image onion = load_png(still);
  ASSERT_EQ(onion.width, 640) << "not a PNG of the asked size: " << still;
  ASSERT_EQ(onion.height, 360);

  // The same sketch as plain frames: its last frame shows the character once, at the end.
  const fs::path frames = dir / "frames";
  ASSERT_EQ(doodle({"render", example, "-o", frames.string(), "--fps", "1", "--camera", "fit", "--size", "640x360"}, &out), 0)
      << out;
  std::vector<fs::path> names;
  for (const auto& entry : fs::directory_iterator(frames)) names.push_back(entry.path());
  ASSERT_FALSE(names.empty());
  std::sort(names.begin(), names.end());
  Image plain = load_png(names.back());
  ASSERT_EQ(plain.width, 640);

  const int kBands = 8;
  int onion_bands = bands_with_figure(onion, kBands), plain_bands = bands_with_figure(plain, kBands);
  EXPECT_GE(onion_bands, 6) << "the ghosts do not spread along the motion in " << still;
  EXPECT_LE(plain_bands, 3) << "a plain frame shows the character in " << plain_bands << " strips";
  EXPECT_GT(onion_bands, plain_bands);
}

TEST_F(OnionStill, BadCountsAndOutputsAreUsageErrorsThatWriteNothing) {
  std::string out;
  for (std::string count : {"0", "-2", "65", "1000", "three", "2.5", ""}) {
    const std::string still = (dir / "still.png").string();
    EXPECT_EQ(doodle({"render", example, "--onion", count, "-o", still}, &out), 2) << "--onion '" << count << "': " << out;
    EXPECT_NE(out.find("--onion"), std::string::npos) << out;
    EXPECT_FALSE(fs::exists(still));
  }
  for (std::string name : {"still.gif", "still.mp4", "frames"}) {
    const std::string target = (dir / name).string();
    EXPECT_EQ(doodle({"render", example, "--onion", "4", "-o", target}, &out), 2) << name << ": " << out;
    EXPECT_NE(out.find(".png"), std::string::npos) << out;
    EXPECT_FALSE(fs::exists(target));
  }
  EXPECT_EQ(doodle({"render", example, "--onion", "4", "--camera", "follow", "-o", (dir / "x.png").string()}, &out), 2) << out;
  // Without --onion a .png is no place for an animation, and the message says what would be.
  EXPECT_EQ(doodle({"render", example, "-o", (dir / "x.png").string()}, &out), 2) << out;
  EXPECT_NE(out.find("--onion"), std::string::npos) << out;
}

// A failed still leaves an earlier file of that name as it was (the output is complete or absent).
TEST_F(OnionStill, AFailedStillLeavesTheEarlierFileUntouched) {
  const fs::path still = dir / "still.png";
  std::ofstream(still) << "an earlier still";
  std::ofstream(dir / "broken.json") << R"({"format": "motion-doodle", "version": 1, "motion": [[[0, 0, 1], [1, 0, 0]]]})";
  std::string out;
  EXPECT_EQ(doodle({"render", (dir / "broken.json").string(), "--onion", "4", "-o", still.string()}, &out), 1) << out;
  std::ifstream in(still);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "an earlier still");
  ASSERT_EQ(doodle({"render", test::source_path("examples/walk_and_flip.json"), "--onion", "2", "-o", still.string(),
                    "--size", "320x180"}, &out), 0) << out;
  EXPECT_EQ(load_png(still).width, 320) << "a good render replaces it";
}

}  // namespace
}  // namespace doodle
