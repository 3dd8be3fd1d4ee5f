// What `doodle` prints, as a script or a terminal sees it: output that could not be written is an
// error (exit 1), never an empty success; JSON on stdout is valid UTF-8 whatever bytes a file name
// holds; a diagnostic on stderr stays one line; running out of memory is a message, not an abort.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <vector>

#include "test_support.hpp"

namespace doodle::test {
namespace {

namespace fs = std::filesystem;

std::string shell_quoted(const std::string& text) { return "'" + text + "'"; }

const char* kSketch = R"({"format": "motion-doodle", "version": 1, "character": {"preset": "human"},
  "motion": [[[0, 0, 0], [0.3, 0.2, 0.3], [0.6, 0, 0.6], [0.9, 0.2, 0.9], [1.2, 0, 1.2]]]})";

class CliOutput : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(doodle_executable())) << "build the doodle target";
    dir_ = scratch_folder("cli-output");
    sketch_ = (dir_ / "walk.json").string();
    std::ofstream(sketch_) << kSketch;
  }
  void TearDown() override {
    std::error_code error;
    fs::remove_all(dir_, error);
  }
  // `doodle ARGUMENTS` run by the shell (for its redirections); stderr in *err.
  int doodle(const std::string& arguments, std::string* out, std::string* err) {
    return run_command(shell_quoted(doodle_executable()) + " " + arguments, out, err);
  }
  // The commands that print to stdout, each with what it needs.
  std::vector<std::string> printing_commands() const {
    return {"bake --json " + shell_quoted(sketch_),
            "recognize --json " + shell_quoted(sketch_),
            "character --json " + shell_quoted(sketch_),
            "vocab show human --json",
            "vocab list",
            "vocab list --json",
            "recognize " + shell_quoted(sketch_),
            "--version"};
  }
  // Each printing command with stdout redirected so: exit 1, and stderr says why.
  void expect_every_printing_command_fails(const std::string& redirect, const std::string& why) {
    for (const std::string& command : printing_commands()) {
      std::string out, err;
      EXPECT_EQ(doodle(command + " " + redirect, &out, &err), 1) << command << ": " << err;
      EXPECT_NE(err.find("doodle: error: cannot write the output: " + why), std::string::npos)
          << command << ": " << err;
    }
  }
  fs::path dir_;
  std::string sketch_;
};

TEST_F(CliOutput, AFullDiskUnderStdoutIsExitOneAndSaysSo) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full here";
  expect_every_printing_command_fails(">/dev/full", "No space left on device");
}

TEST_F(CliOutput, AClosedStdoutIsExitOneAndSaysSo) { expect_every_printing_command_fails(">&-", "stdout is closed"); }

TEST_F(CliOutput, TheSameCommandsWithAWorkingStdoutStillSucceed) {
  for (const std::string& command : printing_commands()) {
    std::string out, err;
    EXPECT_EQ(doodle(command, &out, &err), 0) << command << ": " << err;
    EXPECT_FALSE(out.empty()) << command;
  }
}

// An error whose message quotes bytes that are not UTF-8 (a file name, the parser's last token)
// is still a JSON object on stdout, not an "internal error" with no JSON.
TEST_F(CliOutput, JsonOutputIsValidUtf8WhateverBytesTheInputHas) {
  std::string bad_name = (dir_ / "\xff\xfe.json").string();
  std::ofstream(bad_name) << "{";
  std::string bad_bytes = (dir_ / "bytes.json").string();
  std::ofstream(bad_bytes) << R"({"format":"motion-doodle","version":1,"character":{"preset":"hum)"
                           << "\xff\xfe"
                           << R"("},"motion":[]})";
  for (const std::string& file : {bad_name, bad_bytes}) {
    std::string out, err;
    EXPECT_EQ(doodle("recognize --json " + shell_quoted(file), &out, &err), 1) << err;
    EXPECT_EQ(err.find("internal error"), std::string::npos) << err;
    nlohmann::json error;
    ASSERT_NO_THROW(error = nlohmann::json::parse(out)) << out;
    EXPECT_TRUE(error["error"]["message"].is_string()) << out;
  }
}

// A newline or a control character in a file name does not split the message or reach the
// terminal raw: the error is one line, with the character escaped.
TEST_F(CliOutput, AnErrorIsOneLineWhateverTheFileNameHolds) {
  std::string name = (dir_ / "two\nlines\x1b[31m\xff.json").string();
  std::ofstream(name) << "{";
  std::string out, err;
  EXPECT_EQ(doodle("recognize " + shell_quoted(name), &out, &err), 1) << err;
  ASSERT_FALSE(err.empty());
  EXPECT_EQ(err.find('\n'), err.size() - 1) << err;
  EXPECT_EQ(err.find('\x1b'), std::string::npos) << err;
  EXPECT_NE(err.find("two\\nlines\\x1b[31m\\xff.json"), std::string::npos) << err;
}

// Out of memory is a message and exit 1, not an abort or an "internal error: std::bad_alloc": the
// JSON of an hour of standing still baked at 60 frames a second does not fit in 400 or 500 MB. (It once
// aborted: std::bad_alloc thrown again from nlohmann's destructor as it freed the frames built.)
TEST_F(CliOutput, RunningOutOfMemoryIsExitOneWithAMessage) {
#ifdef __SANITIZE_ADDRESS__
  // ASan reserves terabytes of address space for its shadow memory at start, which ulimit -v
  // refuses, so doodle would abort before it ran: the plain build is where this is seen.
  GTEST_SKIP() << "AddressSanitizer cannot start under ulimit -v";
#endif
  std::string pause = (dir_ / "pause.json").string();
  std::ofstream(pause) << R"({"format":"motion-doodle","version":1,"character":{"preset":"human"},
    "motion":[[[0,0,0],[0.3,0.2,0.3],[0.6,0,0.6]],[[0.6,0,3500]]]})";
  auto bake_under = [&](const char* limit, std::string* out, std::string* err) {
    return run_command(std::string("ulimit -v ") + limit + "; " + shell_quoted(doodle_executable()) + " bake --json " +
                           shell_quoted(pause),
                       out, err);
  };
  // Memory runs out at different places under different limits (without the reserve main()
  // keeps for unwinding, it once aborted in a destructor). The 210 000 frames alone take 80 MB.
  for (const char* limit : {"60000", "100000"}) {
    SCOPED_TRACE(limit);
    std::string out, err;
    EXPECT_EQ(bake_under(limit, &out, &err), 1) << err;
    EXPECT_NE(err.find("doodle: error: out of memory"), std::string::npos) << err;
    EXPECT_NE(out.find("out of memory"), std::string::npos) << "--json says it on stdout too";
  }
  // The text is written as it goes, not built as a document first (which took more than 500 MB
  // here): the longest doodle bake animates fits in 400 MB.
  std::string out, err;
  EXPECT_EQ(bake_under("400000", &out, &err), 0) << err;
  auto baked = nlohmann::json::parse(out, nullptr, false);
  ASSERT_FALSE(baked.is_discarded()) << out.substr(0, 200);
  EXPECT_EQ(baked["frames"].size(), 210001u);
}

// Hostile sketch files under a memory limit: one of millions of empty arrays is refused before it
// is parsed, and one that does not fit the DOM reader is "out of memory" with the file named. Both
// once aborted: std::bad_alloc thrown again from nlohmann's destructor as it freed what it had built.
TEST_F(CliOutput, AHostileSketchUnderAMemoryLimitIsExitOneWithItsFileNamed) {
#ifdef __SANITIZE_ADDRESS__
  GTEST_SKIP() << "AddressSanitizer cannot start under ulimit -v";
#endif
  std::string empties = (dir_ / "empties.json").string(), points = (dir_ / "points.json").string();
  {
    std::ofstream out(empties);
    out << R"({"format":"motion-doodle","version":1,"motion":[[])";
    for (int i = 1; i < 4000000; ++i) out << ",[]";
    out << "]}";
  }
  {
    std::ofstream out(points);  // no character, so the DOM reader reads it, to say so
    out << R"({"format":"motion-doodle","version":1,"motion":[[[0,0,0])";
    for (int i = 1; i < 3000000; ++i) out << ",[0,0,0]";
    out << "]]}";
  }
  for (auto [file, message] : {std::pair{empties, "4000001 strokes or other arrays holding no numbers"},
                               std::pair{points, "out of memory reading it"}}) {
    std::string out, err;
    int status = run_command(
        "ulimit -v 300000; " + shell_quoted(doodle_executable()) + " recognize --json " + shell_quoted(file), &out,
        &err);
    EXPECT_EQ(status, 1) << err;
    EXPECT_NE(err.find("doodle: error: " + file + ": " + message), std::string::npos) << err;
    EXPECT_NE(out.find(message), std::string::npos) << "--json says it on stdout too: " << out;
  }
}

// An output named where a FIFO, a device or a folder already is: render once replaced a FIFO
// named x.mp4 with its video (exit 0), and a folder named x.mp4 was found only after every frame.
// Each is refused, exit 1 with the output named, and left as it was.
TEST_F(CliOutput, AnOutputWhereAFifoOrAFolderIsIsRefusedAndLeftAlone) {
  std::vector<std::string> commands;
  for (const char* name : {"pipe.mp4", "pipe.gif", "pipe.glb", "pipe.bvh", "pipe.png"}) {
    std::string target = (dir_ / name).string();
    ASSERT_EQ(::mkfifo(target.c_str(), 0600), 0) << target;
    std::string ext = fs::path(name).extension().string();
    if (ext == ".glb" || ext == ".bvh")
      commands.push_back("export " + shell_quoted(sketch_) + " -o " + shell_quoted(target));
    else if (ext == ".png")
      commands.push_back("render --onion 2 --size 64x64 " + shell_quoted(sketch_) + " -o " + shell_quoted(target));
    else
      commands.push_back("render --size 64x64 " + shell_quoted(sketch_) + " -o " + shell_quoted(target));
  }
  std::string folder = (dir_ / "folder.mp4").string();
  fs::create_directory(folder);
  commands.push_back("render --size 64x64 " + shell_quoted(sketch_) + " -o " + shell_quoted(folder));
  commands.push_back("export " + shell_quoted(sketch_) + " -o /dev/null/x.glb");
  for (const std::string& command : commands) {
    std::string out, err;
    EXPECT_EQ(doodle(command, &out, &err), 1) << command << ": " << err;
    EXPECT_NE(err.find("doodle: error: "), std::string::npos) << command << ": " << err;
    EXPECT_EQ(err.find("internal error"), std::string::npos) << command << ": " << err;
  }
  for (const char* name : {"pipe.mp4", "pipe.gif", "pipe.glb", "pipe.bvh", "pipe.png"}) {
    struct stat st {};
    ASSERT_EQ(::lstat((dir_ / name).c_str(), &st), 0) << name;
    EXPECT_TRUE(S_ISFIFO(st.st_mode)) << name << " is no longer the FIFO";
  }
  EXPECT_TRUE(fs::is_directory(folder));
  EXPECT_TRUE(fs::is_empty(folder));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 7) << "no temporary is left";
}

}  // namespace
}  // namespace doodle::test
