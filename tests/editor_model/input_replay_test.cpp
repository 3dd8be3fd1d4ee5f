// The replay test: the input a user gave the editor, written as a log and played into a fresh
// document, redraws the same sketch, and the saved file gives `doodle recognize` the same motions
// as the editor showed.
#include "app/model/document.hpp"
#include "app/model/input_log.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "doodle_generator.hpp"
#include "test_support.hpp"

namespace doodle::editor {
namespace {
namespace fs = std::filesystem;

// Draws a generated doodle (pen lifts included) into the document as the canvas would.
void draw(Document& document, const test::GeneratedDoodle& doodle, double wall0) {
  document.set_mode(EditMode::motion);
  for (const TimedStroke& stroke : doodle.motion) {
    document.pen_down(stroke.front().position(), wall0 + stroke.front().t);
    for (size_t i = 1; i < stroke.size(); ++i) {
      document.pen_move(stroke[i].position(), wall0 + stroke[i].t);
      document.tick(1.0 / 60, wall0 + stroke[i].t);
    }
    document.pen_up(wall0 + stroke.back().t);
  }
}

std::vector<std::string> types(const Recognition& r) {
  std::vector<std::string> out;
  for (const auto& m : r.motions) out.push_back(m.type);
  return out;
}

TEST(InputReplay, ARecordedLogPlayedIntoTheEditorGivesWhatRecognizeGivesOnTheSavedFile) {
  auto rng = test::seeded_rng(31);
  for (int round = 0; round < 3; ++round) {
    test::DoodleOptions options;
    options.profile = round == 0 ? test::InputProfile::mouse : test::InputProfile::lifted;
    options.gestures = 5;
    auto doodle = test::generate_doodle(rng, options);

    Document drawn;
    draw(drawn, doodle, 500.0 + round);
    ASSERT_FALSE(drawn.scene().recognition.motions.empty());
    std::string log = write_input_log(drawn.input_events());

    auto events = parse_input_log(log);
    ASSERT_TRUE(events) << events.error().text();
    EXPECT_EQ(*events, drawn.input_events());
    Document replayed;
    replay_input(replayed, *events);
    EXPECT_EQ(replayed.content().sketch.motion, drawn.content().sketch.motion);
    EXPECT_EQ(types(replayed.scene().recognition), types(drawn.scene().recognition));

    fs::path file = fs::temp_directory_path() / ("doodle-replay-" + std::to_string(::getpid()) + ".json");
    ASSERT_TRUE(replayed.save_as(file.string())) << replayed.last_error();
    std::string out, err;
    ASSERT_EQ(test::run_command(test::doodle_executable() + " recognize --json " + file.string(), &out, &err), 0)
        << err;
    fs::remove(file);
    auto motions = nlohmann::json::parse(out)["motions"];
    const auto& shown = replayed.scene().recognition.motions;
    ASSERT_EQ(motions.size(), shown.size()) << out;
    for (size_t i = 0; i < shown.size(); ++i) {
      EXPECT_EQ(motions[i]["type"], shown[i].type) << i;
      EXPECT_NEAR(motions[i]["t0"].get<double>(), shown[i].t0, 1e-6) << i;
      EXPECT_NEAR(motions[i]["t1"].get<double>(), shown[i].t1, 1e-6) << i;
    }
  }
}

TEST(InputReplay, ABrokenLogNamesTheLine) {
  auto bad = parse_input_log("{\"e\": \"down\", \"t\": 1, \"x\": 0, \"y\": 0}\n{\"e\": \"jump\", \"t\": 2}\n");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().text(), "line 2: unknown event 'jump'");
  EXPECT_FALSE(parse_input_log("{\"e\": \"move\", \"t\": 1}"));
  EXPECT_FALSE(parse_input_log("not json"));
}

// What the sketch reader refuses, the replay refuses too: the editor must never save a file that
// `recognize` rejects (x = 1.2e6 did), nor hang on 1e300.
TEST(InputReplay, ValuesTheSketchReaderRefusesAreRefusedWithTheLine) {
  auto far = parse_input_log("{\"e\": \"down\", \"t\": 1, \"x\": 1.2e6, \"y\": 0}\n");
  ASSERT_FALSE(far);
  EXPECT_EQ(far.error().text().rfind("line 1: x is out of range", 0), 0u) << far.error().text();
  auto late = parse_input_log("{\"e\": \"down\", \"t\": 1, \"x\": 0, \"y\": 0}\n{\"e\": \"up\", \"t\": 1e300}\n");
  ASSERT_FALSE(late);
  EXPECT_EQ(late.error().text().rfind("line 2: t is out of range", 0), 0u) << late.error().text();
  auto backwards = parse_input_log("{\"e\": \"down\", \"t\": 2, \"x\": 0, \"y\": 0}\n{\"e\": \"up\", \"t\": 1}\n");
  ASSERT_FALSE(backwards);
  EXPECT_EQ(backwards.error().text(), "line 2: t goes backwards");
}

// Mutated replay logs for a bounded time: parsing returns events or a line-numbered error, and
// whatever parses replays into a document that saves a file the sketch reader accepts.
TEST(InputReplayFuzz, MutatedLogsNeverCrashAndNeverSaveWhatTheReaderRefuses) {
  auto rng = test::seeded_rng(20261218);
  std::string log;
  for (int i = 0; i <= 40; ++i) {
    double u = i / 40.0;
    std::string e = i == 0 ? "down" : i == 40 ? "up" : "move";
    log += "{\"e\": \"" + e + "\", \"t\": " + std::to_string(1 + 0.5 * u) + ", \"x\": " + std::to_string(0.6 * u) +
           ", \"y\": " + std::to_string(0.2 * std::sin(kPi * u)) + "}\n";
  }
  auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(test::fuzz_seconds(3));
  size_t runs = 0, replayed = 0;
  while (std::chrono::steady_clock::now() < deadline && runs < 5000) {
    auto events = parse_input_log(test::mutate(log, rng));
    ++runs;
    if (!events) {
      ASSERT_EQ(events.error().where.rfind("line ", 0), 0u) << events.error().text();
      continue;
    }
    Document document;
    replay_input(document, *events);
    auto again = parse_sketch(write_sketch(to_file(document.content())));
    ASSERT_TRUE(again) << again.error().text();
    ++replayed;
  }
  EXPECT_GT(runs, 100u);
  std::printf("fuzz: %zu mutated logs, %zu replayed\n", runs, replayed);
}

}  // namespace
}  // namespace doodle::editor
