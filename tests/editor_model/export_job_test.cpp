// File > Export, headless: the export runs in the editor's own process on a worker thread (no
// child, no temporary copy of the document), reports its progress and its outcome, a name with
// an apostrophe, spaces or shell syntax is only a name, Cancel leaves nothing, and a failure says why.
#include "app/model/export_job.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <mutex>
#include <thread>

#include "test_support.hpp"

namespace doodle::editor {
namespace {
namespace fs = std::filesystem;

SketchFile example_sketch() {
  auto sketch = read_sketch_file(test::source_path("examples/walk_and_flip.json"));
  EXPECT_TRUE(sketch) << sketch.error().text();
  return sketch ? sketch.value() : SketchFile{};
}

// A video export of the example to `out`, waited for: its one outcome.
ExportOutcome render_and_wait(ExportJobs& jobs, const std::string& out) {
  jobs.start(ExportKind::video, example_sketch(), "walk_and_flip.json", out);
  jobs.wait();
  std::vector<ExportOutcome> outcomes = jobs.take_outcomes();
  EXPECT_EQ(outcomes.size(), 1u);
  return outcomes.empty() ? ExportOutcome{} : outcomes[0];
}

TEST(ExportJob, AnExportRunsOnAWorkerThreadOfThisProcessAndReportsItsOutcome) {
  fs::path dir = test::scratch_folder("export-job");
  fs::path before = fs::current_path();
  fs::current_path(dir);  // where an injected "touch pwned" would leave its file
  std::string out = (dir / "it's a';touch pwned;'b $(touch pwned2).bvh").string();
  std::mutex mutex;
  std::vector<std::thread::id> woken_on;
  {
    ExportJobs jobs([&] {
      std::lock_guard lock(mutex);
      woken_on.push_back(std::this_thread::get_id());
    });
    jobs.start(ExportKind::animation_file, example_sketch(), "walk_and_flip.json", out);
    jobs.wait();
    std::vector<ExportOutcome> outcomes = jobs.take_outcomes();
    ASSERT_EQ(outcomes.size(), 1u);
    EXPECT_TRUE(outcomes[0].ok) << outcomes[0].message;
    EXPECT_EQ(outcomes[0].message, "exported " + out);
    EXPECT_EQ(jobs.status().running, 0);
    EXPECT_TRUE(jobs.take_outcomes().empty()) << "an outcome is handed over once";
  }
  fs::current_path(before);
  EXPECT_TRUE(fs::exists(out)) << "the export arrives under its odd name";
  EXPECT_FALSE(fs::exists(dir / "pwned")) << "a shell ran the file name";
  EXPECT_FALSE(fs::exists(dir / "pwned2")) << "a shell ran the file name";
  ASSERT_FALSE(woken_on.empty()) << "the editor was never woken to show the outcome";
  for (auto id : woken_on) EXPECT_NE(id, std::this_thread::get_id()) << "the export ran on the calling thread";
  fs::remove_all(dir);
}

TEST(ExportJob, ARenderReportsItsFramesAsItGoes) {
  fs::path dir = test::scratch_folder("export-job-render");
  std::string out = (dir / "frames of it's walk").string() + "/";
  std::mutex mutex;
  std::vector<double> fractions;
  ExportJobs* jobs_seen = nullptr;
  ExportJobs jobs([&] {
    std::lock_guard lock(mutex);
    if (jobs_seen) fractions.push_back(jobs_seen->status().fraction);
  });
  {
    std::lock_guard lock(mutex);
    jobs_seen = &jobs;
  }
  jobs.render_settings.width = 160;
  jobs.render_settings.height = 90;
  jobs.render_settings.fps = 10;
  ExportOutcome outcome = render_and_wait(jobs, out);
  if (!outcome.ok && outcome.message.find("EGL") != std::string::npos)
    DOODLE_SKIP_WITHOUT_TOOL("no headless OpenGL: " + outcome.message);
  ASSERT_TRUE(outcome.ok) << outcome.message;
  EXPECT_TRUE(fs::exists(fs::path(out) / "frame_0000.png"));
  std::lock_guard lock(mutex);
  ASSERT_GE(fractions.size(), 3u) << "progress came frame by frame";
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end() - 1)) << "progress went backwards";
  EXPECT_GT(fractions[fractions.size() - 2], 0.99) << "the last frame's progress is the whole";
  fs::remove_all(dir);
}

TEST(ExportJob, CancelStopsARenderAndLeavesNothing) {
  fs::path dir = test::scratch_folder("export-job-cancel");
  std::string out = (dir / "frames").string();
  ExportJobs* to_cancel = nullptr;
  ExportJobs jobs([&] {
    if (to_cancel) to_cancel->cancel_all();  // at the first frame: the user pressed Cancel
  });
  to_cancel = &jobs;
  jobs.render_settings.width = 160;
  jobs.render_settings.height = 90;
  ExportOutcome outcome = render_and_wait(jobs, out);
  if (!outcome.ok && outcome.message.find("EGL") != std::string::npos)
    DOODLE_SKIP_WITHOUT_TOOL("no headless OpenGL: " + outcome.message);
  EXPECT_FALSE(outcome.ok);
  EXPECT_TRUE(outcome.cancelled) << outcome.message;
  EXPECT_EQ(outcome.message, "export to " + out + " cancelled");
  EXPECT_TRUE(fs::is_empty(dir)) << "a cancelled render left files behind";
  fs::remove_all(dir);
}

TEST(ExportJob, AFailedExportSaysWhy) {
  ExportJobs jobs;
  jobs.start(ExportKind::animation_file, example_sketch(), "walk_and_flip.json", "/nonexistent-folder/x.bvh");
  jobs.wait();
  std::vector<ExportOutcome> outcomes = jobs.take_outcomes();
  ASSERT_EQ(outcomes.size(), 1u);
  EXPECT_FALSE(outcomes[0].ok);
  EXPECT_FALSE(outcomes[0].cancelled);
  EXPECT_NE(outcomes[0].message.find("/nonexistent-folder/x.bvh"), std::string::npos) << outcomes[0].message;
}

}  // namespace
}  // namespace doodle::editor
