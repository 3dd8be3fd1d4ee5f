// `doodle render` end to end: usage errors, a clear error without ffmpeg, one PNG per baked frame,
// and videos whose frame count and duration (ffprobe) match `doodle bake` at the same fps.
// Tests that need the whole pipeline skip (saying why) while `doodle bake` cannot animate yet.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "test_support.hpp"

namespace doodle {
namespace {

namespace fs = std::filesystem;
using test::doodle_executable;
using test::run_command;

std::string shell_quoted(const std::string& text) { return "'" + text + "'"; }

// A scratch folder per test, removed afterwards.
class RenderCli : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(doodle_executable())) << "no " << doodle_executable();
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("doodle-render-" + std::string(info->name()) + "-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    sketch_ = (dir_ / "walk.json").string();
    std::ofstream(sketch_) << walking_sketch();
  }
  void TearDown() override {
    std::error_code error;
    if (!dir_.empty()) fs::remove_all(dir_, error);
  }

  // Two low walking arcs, then the pen rests: a sketch any working pipeline animates.
  static std::string walking_sketch() {
    nlohmann::json stroke = nlohmann::json::array();
    double t = 0;
    for (int step = 0; step < 2; ++step) {
      for (int i = 0; i <= 40; ++i) {
        double u = i / 40.0;
        stroke.push_back({0.6 * step + 0.6 * u, 4 * 0.12 * u * (1 - u), t + 0.4 * u});
      }
      t += 0.4 + 0.01;
    }
    nlohmann::json sketch = {{"format", "motion-doodle"}, {"version", 1}, {"vocabulary", "human"},
                             {"character", {{"preset", "human"}}}, {"motion", {stroke}}};
    return sketch.dump();
  }

  int doodle(const std::string& arguments, std::string* err = nullptr) {
    std::string out;
    return run_command(shell_quoted(doodle_executable()) + " " + arguments, &out, err);
  }

  // Frames `bake` reports at this fps; skips the test while the pipeline cannot animate.
  size_t baked_frames(int fps) {
    std::string out, err;
    int status = run_command(shell_quoted(doodle_executable()) + " bake --json " + shell_quoted(sketch_) + " --fps " +
                                 std::to_string(fps), &out, &err);
    if (status != 0) return 0;
    auto json = nlohmann::json::parse(out, nullptr, false);
    if (json.is_discarded() || !json.contains("frames")) return 0;
    return json["frames"].size();
  }

  static bool have(const std::string& tool) {
    std::string out;
    return run_command("command -v " + tool, &out) == 0;
  }

  static std::string probe(const std::string& video, const std::string& entry) {
    std::string out;
    run_command("ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=" + entry +
                    " -of default=noprint_wrappers=1:nokey=1 " + shell_quoted(video), &out);
    return out;
  }

  fs::path dir_;
  std::string sketch_;
};

#define REQUIRE_PIPELINE(fps, frames)                                                     \
  size_t frames = baked_frames(fps);                                                      \
  ASSERT_GT(frames, 0u) << "`doodle bake` cannot animate the test sketch";

TEST_F(RenderCli, UsageErrorsExitWithTwo) {
  std::string err;
  EXPECT_EQ(doodle("render " + shell_quoted(sketch_), &err), 2);
  EXPECT_NE(err.find("-o"), std::string::npos) << err;
  EXPECT_EQ(doodle("render " + shell_quoted(sketch_) + " -o " + shell_quoted((dir_ / "x.avi").string()), &err), 2);
  EXPECT_NE(err.find(".avi"), std::string::npos) << err;
  EXPECT_EQ(doodle("render " + shell_quoted(sketch_) + " -o out.mp4 --size 12by10"), 2);
  EXPECT_EQ(doodle("render " + shell_quoted(sketch_) + " -o out.mp4 --size 641x360"), 2);
  EXPECT_EQ(doodle("render " + shell_quoted(sketch_) + " -o out.mp4 --fps -3"), 2);
  EXPECT_EQ(doodle("render " + shell_quoted(sketch_) + " -o out.mp4 --camera zoom"), 2);
  EXPECT_EQ(doodle("render -o out.mp4"), 2);
}

TEST_F(RenderCli, AMissingFileIsOneErrorLine) {
  std::string err;
  EXPECT_EQ(doodle("render " + shell_quoted((dir_ / "nothing.json").string()) + " -o " + shell_quoted((dir_ / "f").string()), &err), 1);
  EXPECT_EQ(err.rfind("doodle: error: ", 0), 0u) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
}

TEST_F(RenderCli, WithoutFfmpegAVideoIsAClearErrorBeforeAnyWork) {
  std::string out, err;
  std::string video = (dir_ / "x.mp4").string();
  int status = run_command("env PATH=/nonexistent " + shell_quoted(doodle_executable()) + " render " + shell_quoted(sketch_) +
                               " -o " + shell_quoted(video), &out, &err);
  EXPECT_EQ(status, 1);
  EXPECT_NE(err.find("ffmpeg"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(fs::exists(video));
}

TEST_F(RenderCli, AFolderGetsOnePngPerBakedFrame) {
  REQUIRE_PIPELINE(10, expected);
  fs::path frames = dir_ / "frames";
  fs::create_directories(frames);
  std::ofstream(frames / "frame_9999.png") << "stale";  // from an earlier, longer render
  std::string err;
  ASSERT_EQ(doodle("render " + shell_quoted(sketch_) + " -o " + shell_quoted(frames.string()) + " --fps 10 --size 320x180", &err), 0)
      << err;
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(frames)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  ASSERT_EQ(names.size(), expected);
  for (size_t i = 0; i < names.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04zu.png", i);
    EXPECT_EQ(names[i], name);
  }
  // A real PNG of the asked size: signature, then IHDR with big-endian width and height.
  std::ifstream png(frames / names.front(), std::ios::binary);
  std::vector<unsigned char> head(24);
  png.read(reinterpret_cast<char*>(head.data()), 24);
  EXPECT_EQ(std::string(head.begin() + 1, head.begin() + 4), "PNG");
  EXPECT_EQ((head[16] << 24) | (head[17] << 16) | (head[18] << 8) | head[19], 320);
  EXPECT_EQ((head[20] << 24) | (head[21] << 16) | (head[22] << 8) | head[23], 180);
}

// --progress-lines, for a program reading the render's progress: "progress DONE/TOTAL" lines, ending at TOTAL/TOTAL.
TEST_F(RenderCli, ProgressLinesCountTheFramesForAReadingProgram) {
  REQUIRE_PIPELINE(10, expected);
  fs::path frames = dir_ / "progress";
  std::string err;
  ASSERT_EQ(doodle("render " + shell_quoted(sketch_) + " -o " + shell_quoted(frames.string() + "/") +
                       " --fps 10 --size 160x90 --progress-lines", &err), 0)
      << err;
  std::istringstream lines(err);
  std::string line, last;
  size_t count = 0;
  while (std::getline(lines, line))
    if (line.rfind("progress ", 0) == 0) last = line, ++count;
  EXPECT_GE(count, 1u) << err;
  EXPECT_EQ(last, "progress " + std::to_string(expected) + "/" + std::to_string(expected));
}

TEST_F(RenderCli, AnMp4HasTheBakedFramesAtTheAskedRate) {
  if (!have("ffmpeg") || !have("ffprobe")) DOODLE_SKIP_WITHOUT_TOOL("ffmpeg/ffprobe not installed");
  REQUIRE_PIPELINE(10, expected);
  std::string video = (dir_ / "walk.mp4").string(), err;
  ASSERT_EQ(doodle("render " + shell_quoted(sketch_) + " -o " + shell_quoted(video) + " --fps 10 --size 320x180", &err), 0) << err;
  EXPECT_EQ(std::stoul(probe(video, "nb_read_frames")), expected);
  EXPECT_NEAR(std::stod(probe(video, "duration")), expected / 10.0, 0.051);
  EXPECT_FALSE(fs::exists(video + ".partial"));
}

TEST_F(RenderCli, AGifHasTheBakedFrames) {
  if (!have("ffmpeg") || !have("ffprobe")) DOODLE_SKIP_WITHOUT_TOOL("ffmpeg/ffprobe not installed");
  REQUIRE_PIPELINE(10, expected);
  std::string video = (dir_ / "walk.gif").string(), err;
  ASSERT_EQ(doodle("render " + shell_quoted(sketch_) + " -o " + shell_quoted(video) + " --fps 10 --size 320x180", &err), 0) << err;
  EXPECT_EQ(std::stoul(probe(video, "nb_read_frames")), expected);
}

// ffmpeg reads an output name as a URL ("a:b.gif" is protocol "a", "file:sub/x.gif" is sub/x.gif) or,
// from '-', as an option; for doodle OUT is a file name whatever it holds, and no partial is left.
TEST_F(RenderCli, AVideoNameThatLooksLikeAUrlOrAnOptionIsJustAFileName) {
  if (!have("ffmpeg") || !have("ffprobe")) DOODLE_SKIP_WITHOUT_TOOL("ffmpeg/ffprobe not installed");
  REQUIRE_PIPELINE(10, expected);
  fs::create_directories(dir_ / "file:sub");
  fs::create_directories(dir_ / "sub");  // where ffmpeg would write "file:sub/x.gif"
  for (const std::string name : {"a:b.gif", "file:sub/x.gif", "-y.gif"}) {
    std::string out, err;
    EXPECT_EQ(run_command("cd " + shell_quoted(dir_.string()) + " && " + shell_quoted(doodle_executable()) +
                              " render walk.json -o " + shell_quoted(name) + " --fps 10 --size 160x90",
                          &out, &err),
              0)
        << name << ": " << err;
    EXPECT_EQ(std::stoul("0" + probe((dir_ / name).string(), "nb_read_frames")), expected) << name;
  }
  for (const auto& entry : fs::recursive_directory_iterator(dir_))
    EXPECT_EQ(entry.path().filename().string().find(".partial"), std::string::npos) << entry.path();
}

}  // namespace
}  // namespace doodle
