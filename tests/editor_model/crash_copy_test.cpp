// A plugin crash costs no drawing: the editor keeps its document serialized after every edit, the
// crash handler writes it to the autosave, and the next start offers it, last stroke included.
// The crash is a real one: test-plugins/fragile.so passes its trial and segfaults on a high arc.
#include <doodle/plugin_calls.hpp>
#include <doodle/recognizer.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "app/model/autosave.hpp"
#include "app/model/document.hpp"
#include "test_support.hpp"

namespace doodle::editor {
namespace {

namespace fs = std::filesystem;

TimedStroke arc(double x0, double x1, double height, double t0) {
  TimedStroke stroke;
  for (int i = 0; i <= 20; ++i)
    stroke.push_back({x0 + (x1 - x0) * i / 20.0, height * std::sin(kPi * i / 20.0), t0 + i * 0.03});
  return stroke;
}

// The document of the test: two strokes, the second drawn after the last periodic autosave.
void draw_first(Document& document) { document.apply(edit::AddMotionStroke{arc(0, 0.5, 0.1, 0)}); }
void draw_second(Document& document) { document.apply(edit::AddMotionStroke{arc(0.5, 1.0, 0.1, 1)}); }

class CrashCopy : public ::testing::Test {
 protected:
  void SetUp() override { user.add_vocabulary("mine", R"({"plugins": ["locomotion", "fragile"]})"); }
  test::ScratchUser user{"crash-copy"};
  SessionFiles files{(user.root / "session").string()};
};

// What the editor does, up to a plugin crash: draw, autosave on its interval, draw again, then
// recognize a gesture the plugin crashes on.
// `pen_down_at_once`: the next stroke's pen comes down in the frame after the edit, before the
// frame's update() handed the edit over and before the worker serialized it (the canvas asks for
// the crash copy at each pen-down).
[[noreturn]] void edit_then_crash_in_a_plugin(const SessionFiles& files, bool pen_down_at_once = false) {
  install_crash_report();
  Document document;
  Autosaver autosaver(files, 1e9);  // one periodic write only: the second stroke is the crash copy's
  draw_first(document);
  autosaver.update(document, 1.0);
  autosaver.flush();
  draw_second(document);
  if (pen_down_at_once) {
    autosaver.crash_copy_now(document);
  } else {
    autosaver.update(document, 2.0);
    autosaver.flush();  // the worker has serialized the crash copy (no periodic write is due)
  }
  PluginPolicy everything;
  everything.allow_all = true;
  auto mine = load_vocabulary("mine", everything);
  if (mine) recognize(flatten_motion({arc(0, 2, 4.0, 0)}), **mine, (*mine)->thresholds);
  std::_Exit(3);  // the plugin did not crash: the test fails on the exit status
}

TEST_F(CrashCopy, APluginCrashLeavesTheLastEditForRecovery) {
  for (bool pen_down_at_once : {false, true}) {
    SCOPED_TRACE(pen_down_at_once ? "the next pen-down came at once" : "a frame passed");
    SessionFiles files{(user.root / (pen_down_at_once ? "session-at-once" : "session")).string()};
    EXPECT_EXIT(edit_then_crash_in_a_plugin(files, pen_down_at_once), ::testing::KilledBySignal(SIGSEGV),
                "plugin 'fragile' \\(.*fragile.so\\) crashed with SIGSEGV in identify of motion 'fragile'");
    auto recovery = find_recovery(files);
    ASSERT_TRUE(recovery) << "nothing offered after the crash";
    Document expected;
    draw_first(expected);
    draw_second(expected);
    EXPECT_EQ(recovery->content, expected.content()) << "the recovered drawing is not the one that crashed";
  }
}

TEST_F(CrashCopy, WorkIsOnDiskBeforeANewPluginLoads) {
  Document document;
  Autosaver autosaver(files, 1e9);
  autosaver.update(document, 0.0);  // clean: nothing written
  draw_first(document);
  autosaver.save_now(document);
  EXPECT_EQ(autosaver.writes(), 1u);
  EXPECT_TRUE(fs::exists(autosaver.autosave_path()));
  draw_second(document);
  autosaver.save_now(document);  // whatever the interval
  EXPECT_EQ(autosaver.writes(), 2u);
  autosaver.clean_exit();
}

}  // namespace
}  // namespace doodle::editor
