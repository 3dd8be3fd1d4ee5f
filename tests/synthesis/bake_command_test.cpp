// `doodle bake --json FILE [--fps N]` end to end (skipped when the executable was not built).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "test_support.hpp"

namespace doodle::test {
namespace {

bool have_doodle() { return std::filesystem::exists(doodle_executable()); }

TEST(BakeCommand, WritesContractJsonFrames) {
  if (!have_doodle()) GTEST_SKIP() << "build the doodle target for this test";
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
  }
}

TEST(BakeCommand, ReportsBadInputAndUsage) {
  if (!have_doodle()) GTEST_SKIP() << "build the doodle target for this test";
  std::string out, err;
  EXPECT_EQ(run_command(doodle_executable() + " bake --json /no/such/file.json", &out, &err), 1);
  EXPECT_TRUE(nlohmann::json::parse(out).contains("error"));
  EXPECT_NE(err.find("doodle: error: /no/such/file.json"), std::string::npos);
  EXPECT_EQ(run_command(doodle_executable() + " bake --json " + source_path("examples/walk_and_flip.json") + " --fps 0", &out, &err), 2);
  EXPECT_EQ(run_command(doodle_executable() + " bake", &out, &err), 2);
}

}  // namespace
}  // namespace doodle::test
