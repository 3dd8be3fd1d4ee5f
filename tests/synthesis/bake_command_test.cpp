// `doodle bake --json FILE [--fps N]` end to end, and what `recognize --json` says synthesis did.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <doodle/geometry.hpp>

#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include "test_support.hpp"

namespace doodle::test {
namespace {

void require_doodle() { ASSERT_TRUE(std::filesystem::exists(doodle_executable())) << "build the doodle target"; }

TEST(BakeCommand, WritesContractJsonFrames) {
  require_doodle();
  std::string out, err;
  int status = run_command(doodle_executable() + " bake --json " + source_path("examples/walk_and_flip.json") + " --fps 30",
                           &out, &err);
  ASSERT_EQ(status, 0) << err;
  auto baked = nlohmann::json::parse(out);
  EXPECT_EQ(baked["fps"], 30);
  double duration = baked["duration"].get<double>();
  EXPECT_GT(duration, 0);
  ASSERT_EQ(baked["frames"].size(), size_t(std::floor(duration * 30 + 1e-6)) + 1);
  for (size_t i = 0; i < baked["frames"].size(); ++i) {
    const auto& frame = baked["frames"][i];
    EXPECT_NEAR(frame["t"].get<double>(), double(i) / 30, 1e-9);
    EXPECT_TRUE(frame["motion"].is_number_integer());
    for (const char* name : {"hip", "neck", "head_top", "right_knee", "right_ankle", "right_toe", "left_knee",
                             "left_ankle", "left_toe", "right_wrist", "left_wrist"})
      ASSERT_EQ(frame["joints"][name].size(), 2u) << name;
    ASSERT_EQ(frame["com"].size(), 2u);
  }
}

// The centre of mass in the frames rises to the height recognize reports for each jump drawn
// higher than the character can jump at least (lower arcs get the paper's vertical offset).
TEST(BakeCommand, CentreOfMassApexIsTheDrawnHeightOfEachFlight) {
  require_doodle();
  nlohmann::json stroke = nlohmann::json::array();
  for (int i = 0; i <= 200; ++i) {  // two tall jump arcs, 1.7 m and 1.5 m, drawn in 1 s each
    double u = (i % 100) / 100.0, arc = i < 100 ? 0 : 1;
    if (i == 200) u = 1, arc = 1;
    double height = arc == 0 ? 1.7 : 1.5;
    stroke.push_back({1.8 * (arc + u), height * std::sin(kPi * u), (arc + u) * 1.0});
  }
  nlohmann::json sketch = {{"format", "motion-doodle"}, {"version", 1}, {"character", {{"preset", "human"}}},
                           {"motion", {stroke}}};
  std::string file = (std::filesystem::temp_directory_path() / ("doodle-bake-com-" + std::to_string(::getpid()) + ".json")).string();
  std::ofstream(file) << sketch.dump();
  std::string baked_text, recognized_text, err;
  ASSERT_EQ(run_command(doodle_executable() + " bake --json " + file, &baked_text, &err), 0) << err;
  ASSERT_EQ(run_command(doodle_executable() + " recognize --json " + file, &recognized_text, &err), 0) << err;
  auto baked = nlohmann::json::parse(baked_text), motions = nlohmann::json::parse(recognized_text)["motions"];
  size_t flights = 0;
  for (size_t m = 0; m < motions.size(); ++m) {
    std::string type = motions[m]["type"];
    if (type != "jump" && type != "leap" && type != "front_flip" && type != "back_flip") continue;
    double top = -1;
    for (const auto& frame : baked["frames"])
      if (frame["motion"] == int(m)) top = std::max(top, frame["com"][1].get<double>());
    double height = motions[m]["height"];
    EXPECT_NEAR(top, height, 0.1 * height) << type << " " << m;
    ++flights;
  }
  std::filesystem::remove(file);
  EXPECT_EQ(flights, 2u);
}

// One jump arc 1.5 m long and high, drawn in `seconds`: recognize --json's motions.
nlohmann::json recognized_jump(double seconds) {
  nlohmann::json stroke = nlohmann::json::array();
  for (int i = 0; i <= 100; ++i) {
    double u = i / 100.0;
    stroke.push_back({1.5 * u, 1.5 * std::sin(kPi * u), seconds * u});
  }
  nlohmann::json sketch = {{"format", "motion-doodle"}, {"version", 1}, {"character", {{"preset", "human"}}},
                           {"motion", {stroke}}};
  std::string file = (std::filesystem::temp_directory_path() /
                      ("doodle-jump-" + std::to_string(::getpid()) + "-" + std::to_string(seconds) + ".json")).string();
  std::ofstream(file) << sketch.dump();
  std::string out, err;
  EXPECT_EQ(run_command(doodle_executable() + " recognize --json " + file, &out, &err), 0) << err;
  std::filesystem::remove(file);
  return nlohmann::json::parse(out)["motions"];
}

TEST(RecognizeCommand, SaysWhenAMotionWasCompressedToItsDrawnTimeAndWhatGravityItsFlightHas) {
  require_doodle();
  auto quick = recognized_jump(0.4), slow = recognized_jump(1.6);
  ASSERT_EQ(quick.size(), 1u);
  ASSERT_EQ(slow.size(), 1u);
  ASSERT_EQ(quick[0]["type"], "jump");
  ASSERT_EQ(slow[0]["type"], "jump");
  EXPECT_EQ(quick[0]["notes"], nlohmann::json::array({"compressed"}));
  EXPECT_FALSE(slow[0].contains("notes"));
  // Half a metre up and down in a fraction of 0.4 s is far more than the default range allows.
  EXPECT_GT(quick[0]["implied_gravity"].get<double>(), quick[0]["gravity"].get<double>());
  EXPECT_GT(slow[0]["gravity"].get<double>(), 0);
  EXPECT_DOUBLE_EQ(slow[0]["gravity"].get<double>(), slow[0]["implied_gravity"].get<double>());
}

TEST(BakeCommand, ReportsBadInputAndUsage) {
  require_doodle();
  std::string out, err;
  EXPECT_EQ(run_command(doodle_executable() + " bake --json /no/such/file.json", &out, &err), 1);
  EXPECT_TRUE(nlohmann::json::parse(out).contains("error"));
  EXPECT_NE(err.find("doodle: error: /no/such/file.json"), std::string::npos);
  EXPECT_EQ(run_command(doodle_executable() + " bake --json " + source_path("examples/walk_and_flip.json") + " --fps 0", &out, &err), 2);
  EXPECT_EQ(run_command(doodle_executable() + " bake", &out, &err), 2);
  // A frame rate is a plain decimal number from 0.01 to 1000: a subnormal one made an export's
  // BVH frame time inf (exit 0), and hex or spaces were taken as numbers by some commands.
  for (const char* fps : {"1e-320", "0.005", "0x10", "' 60'"})
    for (const char* command : {" bake --json ", " export -o /tmp/doodle-never-written.bvh "}) {
      EXPECT_EQ(run_command(doodle_executable() + command + source_path("examples/walk_and_flip.json") + " --fps " + fps,
                            &out, &err),
                2)
          << command << fps << ": " << err;
      EXPECT_NE(err.find("--fps must be a number from 0.01 to 1000"), std::string::npos) << err;
    }
  EXPECT_FALSE(std::filesystem::exists("/tmp/doodle-never-written.bvh"));
  EXPECT_EQ(run_command(doodle_executable() + " bake --json " + source_path("examples/walk_and_flip.json") + " --fps 0.5",
                        &out, &err),
            0)
      << err;
}

// A stray point days after the rest once asked for 600 million frames (std::bad_alloc, no file
// named) in bake and export and hung render: a located error now, from every output command.
TEST(BakeCommand, ADoodleSpanningDaysIsALocatedErrorNotAnAllocation) {
  require_doodle();
  std::string file = (std::filesystem::temp_directory_path() / ("doodle-late-" + std::to_string(::getpid()) + ".json")).string();
  std::ofstream(file) << R"({"format":"motion-doodle","version":1,"character":{"preset":"human"},
      "motion":[[[0,0,0],[0.15,0.1,0.15],[0.3,0.15,0.3],[0.45,0.1,0.45],[0.6,0,0.6]],[[0.6,0,9.9e6]]]})";
  for (std::string command : {"bake --json", "export -o /tmp/doodle-late.bvh", "render --size 64x64 -o /tmp/doodle-late-frames"}) {
    std::string out, err;
    EXPECT_EQ(run_command(doodle_executable() + " " + command + " " + file, &out, &err), 1) << command << ": " << err;
    EXPECT_NE(err.find(file + ": motion: the doodle spans"), std::string::npos) << command << ": " << err;
  }
  std::filesystem::remove(file);
}

// An hour's bake at --fps 1000 was 19 GB of JSON: bake, export and render refuse more frames x
// joints than an output may hold (exit 1, the frame count and the limit said, no file written),
// while an hour at the default rate still bakes. A rate over 1000 stays a usage error.
TEST(BakeCommand, AnOutputOfTooManyFramesIsRefusedWithTheFrameCount) {
  require_doodle();
  auto folder = std::filesystem::temp_directory_path() / ("doodle-frames-" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  std::string file = (folder / "hour.json").string();
  std::ofstream(file) << R"({"format":"motion-doodle","version":1,"character":{"preset":"human"},
      "motion":[[[0,0,0],[0.3,0.2,0.3],[0.6,0,0.6]],[[0.6,0,3500]]]})";
  const std::string glb = (folder / "hour.glb").string(), frames = (folder / "frames").string();
  for (std::string command : {std::string("bake --json"), "export -o " + glb, "render --size 64x64 -o " + frames}) {
    std::string out, err;
    EXPECT_EQ(run_command(doodle_executable() + " " + command + " --fps 1000 " + file, &out, &err), 1)
        << command << ": " << err;
    EXPECT_NE(err.find("doodle: error: " + file + ": --fps 1000 over "), std::string::npos) << command << ": " << err;
    EXPECT_NE(err.find("frames of 19 joints, more than the 5000000 joint positions an output may hold (at most 263157 frames)"),
              std::string::npos)
        << command << ": " << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << command << ": " << err;
  }
  EXPECT_FALSE(std::filesystem::exists(glb));
  EXPECT_FALSE(std::filesystem::exists(frames));
  std::string out, err;
  EXPECT_EQ(run_command(doodle_executable() + " bake --fps 1001 " + file, &out, &err), 2) << err;
  EXPECT_EQ(run_command(doodle_executable() + " bake " + file, &out, &err), 0) << err;
  EXPECT_NE(out.find("210001 frames at 60.00 fps"), std::string::npos) << out;
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace doodle::test
