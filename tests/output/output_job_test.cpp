// The SDK's output jobs alone (doodle/output.hpp), as the command line and the editor call them:
// progress frame by frame, cancellation that leaves no output and no earlier file damaged (for a
// sketch over a scene too), and a full disk that is an error with the earlier file untouched.
#include <doodle/output.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "full_disk.hpp"
#include "scene_doodles.hpp"
#include "test_support.hpp"

namespace doodle {
namespace {
namespace fs = std::filesystem;

class OutputJob : public ::testing::Test {
 protected:
  void SetUp() override {
    auto sketch = read_sketch_file(test::source_path("examples/walk_and_flip.json"));
    ASSERT_TRUE(sketch) << sketch.error().text();
    auto animated = animate_scene(sketch.value());
    ASSERT_TRUE(animated) << animated.error().text();
    scene_ = std::move(animated.value());
    dir_ = test::scratch_folder("output-job");
    settings_.width = 160;
    settings_.height = 90;
    settings_.fps = 10;
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The folder's entries by name, for "nothing else was left".
  static std::vector<std::string> listing(const fs::path& folder) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(folder)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
  static std::string content(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  // Skips where no headless OpenGL is (a render's context failed), fails elsewhere.
  static bool no_opengl(const Result<bool>& rendered) {
    return !rendered && rendered.error().message.find("EGL") != std::string::npos;
  }

  std::optional<AnimatedScene> scene_;
  fs::path dir_;
  RenderSettings settings_;
};

TEST_F(OutputJob, ARenderReportsEveryFrameInOrderUpToTheWhole) {
  std::vector<std::pair<int, int>> calls;
  JobControl control;
  control.progress = [&](int done, int total) { calls.emplace_back(done, total); };
  fs::path frames = dir_ / "frames";
  auto rendered = render_animation(*scene_, "walk_and_flip.json", frames.string(), settings_, control);
  if (no_opengl(rendered)) DOODLE_SKIP_WITHOUT_TOOL("no headless OpenGL: " + rendered.error().text());
  ASSERT_TRUE(rendered) << rendered.error().text();
  int expected = frame_count(scene_->animation.duration(), settings_.fps);
  ASSERT_EQ(int(calls.size()), expected);
  for (int i = 0; i < expected; ++i) EXPECT_EQ(calls[size_t(i)], std::make_pair(i + 1, expected));
  EXPECT_EQ(int(listing(frames).size()), expected);
}

TEST_F(OutputJob, AnExportReportsItsOneStep) {
  int calls = 0;
  JobControl control;
  control.progress = [&](int done, int total) {
    ++calls;
    EXPECT_EQ(done, total);
  };
  auto written =
      export_animation_file(scene_->animation, "walk_and_flip.json", (dir_ / "walk.bvh").string(), 60, control);
  ASSERT_TRUE(written) << written.error().text();
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(content(dir_ / "walk.bvh").rfind("HIERARCHY", 0), 0u);
}

TEST_F(OutputJob, ACancelledRenderLeavesTheEarlierFramesAndNothingElse) {
  fs::path frames = dir_ / "frames";
  fs::create_directories(frames);
  std::ofstream(frames / "frame_0000.png") << "earlier output";
  std::atomic<bool> cancel{false};
  JobControl control;
  control.cancel = &cancel;
  control.progress = [&](int done, int) {
    if (done == 2) cancel = true;  // from the job's own thread: the editor's Cancel comes from another
  };
  auto rendered = render_animation(*scene_, "walk_and_flip.json", frames.string(), settings_, control);
  if (no_opengl(rendered)) DOODLE_SKIP_WITHOUT_TOOL("no headless OpenGL: " + rendered.error().text());
  ASSERT_FALSE(rendered);
  EXPECT_EQ(rendered.error().text(), frames.string() + ": cancelled");
  EXPECT_EQ(content(frames / "frame_0000.png"), "earlier output");
  EXPECT_EQ(listing(frames), std::vector<std::string>{"frame_0000.png"});
  EXPECT_EQ(listing(dir_), std::vector<std::string>{"frames"}) << "a staging folder was left";
}

TEST_F(OutputJob, ACancelledRenderOfANewFolderLeavesNoFolder) {
  std::atomic<bool> cancel{true};  // cancelled before it began
  JobControl control;
  control.cancel = &cancel;
  auto rendered = render_animation(*scene_, "walk_and_flip.json", (dir_ / "frames").string(), settings_, control);
  if (no_opengl(rendered)) DOODLE_SKIP_WITHOUT_TOOL("no headless OpenGL: " + rendered.error().text());
  ASSERT_FALSE(rendered);
  EXPECT_TRUE(fs::is_empty(dir_)) << "a cancelled render left files behind";
}

TEST_F(OutputJob, ACancelledExportKeepsTheEarlierFile) {
  std::ofstream(dir_ / "walk.glb") << "earlier output";
  std::atomic<bool> cancel{true};
  JobControl control;
  control.cancel = &cancel;
  auto written =
      export_animation_file(scene_->animation, "walk_and_flip.json", (dir_ / "walk.glb").string(), 60, control);
  ASSERT_FALSE(written);
  EXPECT_EQ(written.error().message, "cancelled");
  EXPECT_EQ(content(dir_ / "walk.glb"), "earlier output");
  EXPECT_EQ(listing(dir_), std::vector<std::string>{"walk.glb"});
}

// The same jobs for a sketch over a scene (docs/scene.md): frame by frame progress, and a cancel
// that leaves nothing of the render and the earlier export as it was.
TEST_F(OutputJob, JobsOverASceneReportProgressAndCancelCleanly) {
  const test::SceneExample example = test::animate_sketch_in_scene(test::source_path("examples/figure1c.json"), 10);
  ASSERT_EQ(example.error, "");
  std::vector<std::pair<int, int>> calls;
  JobControl control;
  control.progress = [&](int done, int total) { calls.emplace_back(done, total); };
  const fs::path frames = dir_ / "frames";
  auto rendered = render_animation(example.animated, "figure1c.json", frames.string(), settings_, control);
  if (no_opengl(rendered)) DOODLE_SKIP_WITHOUT_TOOL("no headless OpenGL: " + rendered.error().text());
  ASSERT_TRUE(rendered) << rendered.error().text();
  const int expected = int(example.frames.size());
  ASSERT_EQ(int(calls.size()), expected);
  EXPECT_EQ(calls.back(), std::make_pair(expected, expected));
  EXPECT_EQ(int(listing(frames).size()), expected);

  std::atomic<bool> cancel{false};
  control.cancel = &cancel;
  control.progress = [&](int done, int) { cancel = done == 2; };
  rendered = render_animation(example.animated, "figure1c.json", (dir_ / "again").string(), settings_, control);
  ASSERT_FALSE(rendered);
  EXPECT_EQ(rendered.error().message, "cancelled");
  EXPECT_EQ(listing(dir_), std::vector<std::string>{"frames"}) << "a cancelled render left files behind";

  std::ofstream(dir_ / "figure1c.glb") << "earlier output";
  cancel = true;
  auto written =
      export_animation_file(example.animated, "figure1c.json", (dir_ / "figure1c.glb").string(), 60, control);
  ASSERT_FALSE(written);
  EXPECT_EQ(written.error().message, "cancelled");
  EXPECT_EQ(content(dir_ / "figure1c.glb"), "earlier output");
}

TEST_F(OutputJob, AnExportOntoAFullDiskIsAnErrorAndKeepsTheEarlierFile) {
  for (const char* name : {"walk.glb", "walk.gltf", "walk.bvh"}) {
    std::string why_not;
    auto report = test::on_full_disk(
        [&](const fs::path& disk) {
          std::ofstream(disk / name) << "earlier output";
          auto written = export_animation_file(scene_->animation, "walk_and_flip.json", (disk / name).string(), 600);
          std::string found = written ? "written" : "error: " + written.error().text();
          found += "\nearlier: " + content(disk / name);
          for (const auto& left : listing(disk)) found += "\nleft: " + left;
          return found;
        },
        &why_not);
    if (!report) {
      if (test::tools_required()) FAIL() << why_not;
      GTEST_SKIP() << why_not;
    }
    std::string left_only_earlier = std::string("\nleft: ") + name;
    EXPECT_EQ(report->rfind("error: ", 0), 0u) << name << ":\n" << *report;
    EXPECT_NE(report->find("earlier: earlier output\n"), std::string::npos) << name << ":\n" << *report;
    EXPECT_TRUE(report->ends_with(std::string("earlier output") + left_only_earlier)) << name << ":\n" << *report;
  }
}

}  // namespace
}  // namespace doodle
