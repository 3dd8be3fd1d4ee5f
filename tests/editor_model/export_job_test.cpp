// File > Export's child process, headless: a document or output whose name holds shell syntax is
// only a name (no shell ever sees it), the export arrives, and a failure brings back the child's
// error line.
#include "app/model/export_job.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

#include "test_support.hpp"

namespace doodle::editor {
namespace {
namespace fs = std::filesystem;

TEST(ExportJob, AFileNameWithShellSyntaxIsOnlyAName) {
  fs::path dir = fs::temp_directory_path() / ("doodle-export-job-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto sketch = read_sketch_file(test::source_path("examples/walk_and_flip.json"));
  ASSERT_TRUE(sketch) << sketch.error().text();
  fs::path before = fs::current_path();
  fs::current_path(dir);  // where an injected "touch pwned" would leave its file
  std::string out = (dir / "a';touch pwned;'b $(touch pwned2).bvh").string();
  ExportOutcome outcome = run_export({test::doodle_executable(), "export", out}, *sketch, nullptr);
  fs::current_path(before);
  EXPECT_TRUE(outcome.ok) << outcome.output;
  EXPECT_TRUE(fs::exists(out)) << "the export arrives under its odd name";
  EXPECT_FALSE(fs::exists(dir / "pwned")) << "a shell ran the file name";
  EXPECT_FALSE(fs::exists(dir / "pwned2")) << "a shell ran the file name";
  fs::remove_all(dir);
}

TEST(ExportJob, AFailedExportSaysWhy) {
  auto sketch = read_sketch_file(test::source_path("examples/walk_and_flip.json"));
  ASSERT_TRUE(sketch) << sketch.error().text();
  ExportOutcome outcome = run_export({test::doodle_executable(), "export", "/nonexistent-folder/x.bvh"}, *sketch, nullptr);
  EXPECT_FALSE(outcome.ok);
  EXPECT_NE(outcome.output.find("/nonexistent-folder/x.bvh"), std::string::npos) << outcome.output;
}

}  // namespace
}  // namespace doodle::editor
