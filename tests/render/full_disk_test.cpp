// Every output of the command line on a full disk: a 64 KiB tmpfs (mounted in a private mount
// namespace with `unshare`, so nothing leaks) holds an earlier output; rendering or exporting over
// it fails with exit 1 and a message, and leaves the earlier file as it was and no temporary.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "test_support.hpp"

namespace doodle {
namespace {
namespace fs = std::filesystem;

struct FullDiskRun {
  int exit_code = -1;
  std::string listing;  // `ls -A` of the full disk afterwards
  std::string earlier;  // the earlier output's content afterwards
  std::string err;
  bool mounted = false;
};

// Runs `doodle ARGS -o DISK/NAME` on a full disk holding an earlier NAME ("earlier output").
// For a folder NAME, the earlier output is NAME/frame_0000.png.
FullDiskRun run_on_full_disk(const std::string& args, const std::string& name, bool folder) {
  fs::path disk = fs::temp_directory_path() / ("doodle-full-disk-" + std::to_string(::getpid()));
  fs::create_directories(disk);
  std::string earlier = folder ? name + "/frame_0000.png" : name;
  std::string script = "mount -t tmpfs -o size=64k tmpfs " + disk.string() + " || exit 99; cd " + disk.string() +
                       (folder ? " && mkdir " + name : std::string()) + " && printf 'earlier output' > " + earlier +
                       " && { " + test::doodle_executable() + " " + args + " -o " + disk.string() + "/" + name +
                       "; echo \"exit=$?\"; ls -A; ls -A " + (folder ? name : ".") + "; printf 'earlier=%s\\n' \"$(cat " +
                       earlier + ")\"; }";
  fs::path script_file = disk.string() + ".sh";
  std::ofstream(script_file) << script << "\n";
  FullDiskRun run;
  std::string out;
  int code = test::run_command("unshare -rm sh " + script_file.string(), &out, &run.err);
  fs::remove_all(disk);
  fs::remove(script_file);
  run.mounted = code != 99 && out.find("exit=") != std::string::npos;
  if (auto at = out.find("exit="); at != std::string::npos) run.exit_code = std::atoi(out.c_str() + at + 5);
  if (auto at = out.find("earlier="); at != std::string::npos) {
    run.earlier = out.substr(at + 8);
    if (!run.earlier.empty() && run.earlier.back() == '\n') run.earlier.pop_back();
  }
  run.listing = out;
  return run;
}

class FullDisk : public ::testing::TestWithParam<const char*> {};

TEST_P(FullDisk, FailsWithExit1AndKeepsTheEarlierOutput) {
  std::string name = GetParam();
  bool folder = name.find('.') == std::string::npos;
  bool render = folder || name.ends_with(".mp4") || name.ends_with(".gif");
  std::string example = test::source_path("examples/walk_and_flip.json");
  FullDiskRun run = run_on_full_disk(std::string(render ? "render" : "export") + " " + example +
                                         (render ? " --size 320x180" : ""),
                                     name, folder);
  if (!run.mounted) {
    if (test::tools_required()) FAIL() << "cannot mount a tmpfs with unshare: " << run.err;
    GTEST_SKIP() << "cannot mount a tmpfs with unshare here: " << run.err;
  }
  EXPECT_EQ(run.exit_code, 1) << run.listing << run.err;
  EXPECT_NE(run.err.find("doodle: error: "), std::string::npos) << run.err;
  EXPECT_EQ(run.earlier, "earlier output") << "the earlier output was replaced or removed";
  EXPECT_EQ(run.listing.find("partial"), std::string::npos) << "a temporary was left:\n" << run.listing;
  EXPECT_EQ(run.listing.find(".tmp"), std::string::npos) << "a temporary was left:\n" << run.listing;
}

// `vocab sheet` writes one picture per gesture (about 90 KB for the human): on a 64 KiB disk it
// fails and leaves neither a partial folder nor a staging one.
TEST(FullDiskSheet, AGestureSheetThatDoesNotFitLeavesNoFolder) {
  fs::path disk = fs::temp_directory_path() / ("doodle-full-disk-sheet-" + std::to_string(::getpid()));
  fs::create_directories(disk);
  std::string script = "mount -t tmpfs -o size=64k tmpfs " + disk.string() + " || exit 99; cd " + disk.string() +
                       " && { " + test::doodle_executable() + " vocab sheet human -o " + disk.string() +
                       "/sheet >/dev/null; echo \"exit=$?\"; ls -A; }";
  fs::path script_file = disk.string() + ".sh";
  std::ofstream(script_file) << script << "\n";
  std::string out, err;
  int code = test::run_command("unshare -rm sh " + script_file.string(), &out, &err);
  fs::remove_all(disk);
  fs::remove(script_file);
  if (code == 99 || out.find("exit=") == std::string::npos) {
    if (test::tools_required()) FAIL() << "cannot mount a tmpfs with unshare: " << err;
    GTEST_SKIP() << "cannot mount a tmpfs with unshare here: " << err;
  }
  EXPECT_NE(out.find("exit=1"), std::string::npos) << out << err;
  EXPECT_NE(err.find("doodle: error: "), std::string::npos) << err;
  EXPECT_EQ(out.find("sheet"), std::string::npos) << "a partial sheet or its staging folder was left:\n" << out;
}

INSTANTIATE_TEST_SUITE_P(EveryOutput, FullDisk, ::testing::Values("out.mp4", "out.gif", "frames", "out.glb", "out.gltf", "out.bvh"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (c == '.') c = '_';
                           return name;
                         });

}  // namespace
}  // namespace doodle
