// Autosave and crash recovery: an unsaved document reaches the autosave file within the interval,
// a session that ends without a clean exit is offered back, a clean exit or a save is not.
#include "app/model/autosave.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include "app/model/document.hpp"

namespace doodle::editor {
namespace {

namespace fs = std::filesystem;

SessionFiles temp_session(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("doodle_autosave_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return SessionFiles{dir.string()};
}

TimedStroke line(double x0, double x1, double t0) {
  TimedStroke stroke;
  for (int i = 0; i <= 20; ++i) stroke.push_back({x0 + (x1 - x0) * i / 20.0, 0.1 * std::sin(kPi * i / 20.0), t0 + i * 0.02});
  return stroke;
}

TEST(Autosave, CrashedSessionIsOfferedBackWithItsContentAndPath) {
  SessionFiles files = temp_session("crash");
  DocumentContent expected;
  {
    Document document;
    document.apply(edit::AddMotionStroke{line(0, 0.5, 0)});
    document.apply(edit::SetThreshold{"h_walk", 0.45});
    Autosaver autosaver(files, 0.0);
    autosaver.update(document, 1.0);
    autosaver.flush();
    EXPECT_EQ(autosaver.writes(), 1u);
    autosaver.update(document, 2.0);  // unchanged: nothing more to write
    autosaver.flush();
    EXPECT_EQ(autosaver.writes(), 1u);
    document.apply(edit::AddMotionStroke{line(0.5, 1.0, 1)});
    autosaver.update(document, 3.0);
    autosaver.flush();
    EXPECT_EQ(autosaver.writes(), 2u);
    EXPECT_TRUE(autosaver.last_error().empty()) << autosaver.last_error();
    expected = document.content();
    // The session "crashes": no clean_exit().
  }
  auto recovery = find_recovery(files);
  ASSERT_TRUE(recovery);
  EXPECT_EQ(recovery->content, expected);
  EXPECT_TRUE(recovery->original_path.empty());
  EXPECT_LT(recovery->age_seconds, 60);

  Document restored;
  restored.restore(recovery->content, recovery->original_path);
  EXPECT_EQ(restored.content(), expected);
  EXPECT_TRUE(restored.dirty()) << "restored work is not saved yet";
  EXPECT_NEAR(restored.threshold_value("h_walk"), 0.45, 1e-12);
  discard_recovery(files);
  EXPECT_FALSE(find_recovery(files));
  fs::remove_all(files.directory);
}

TEST(Autosave, WritesAtMostOncePerInterval) {
  SessionFiles files = temp_session("interval");
  Document document;
  Autosaver autosaver(files, 2.0);
  document.apply(edit::AddMotionStroke{line(0, 0.5, 0)});
  autosaver.update(document, 10.0);
  document.apply(edit::AddMotionStroke{line(0.5, 1.0, 1)});
  autosaver.update(document, 11.0);  // too soon
  autosaver.flush();
  EXPECT_EQ(autosaver.writes(), 1u);
  autosaver.update(document, 12.1);
  autosaver.flush();
  EXPECT_EQ(autosaver.writes(), 2u);
  auto recovery = find_recovery(files);
  ASSERT_TRUE(recovery);
  EXPECT_EQ(recovery->content, document.content()) << "the latest state is on disk after the interval";
  fs::remove_all(files.directory);
}

TEST(Autosave, CleanExitAndSavedDocumentsAreNotOffered) {
  SessionFiles files = temp_session("clean");
  fs::path saved = fs::path(files.directory + "_file.json");
  {
    Document document;
    Autosaver autosaver(files, 0.0);
    document.apply(edit::AddMotionStroke{line(0, 0.5, 0)});
    autosaver.update(document, 1);
    autosaver.flush();
    ASSERT_TRUE(find_recovery(files));
    ASSERT_TRUE(document.save_as(saved.string()));
    autosaver.update(document, 2);  // saved: the autosave goes away
    autosaver.flush();
    EXPECT_FALSE(find_recovery(files));
    document.apply(edit::AddMotionStroke{line(0.5, 1.0, 1)});
    autosaver.update(document, 3);
    autosaver.flush();
    auto recovery = find_recovery(files);
    ASSERT_TRUE(recovery);
    EXPECT_EQ(recovery->original_path, saved.string());
    autosaver.clean_exit();
  }
  EXPECT_FALSE(find_recovery(files));
  EXPECT_TRUE(fs::exists(files.clean_exit_marker()));
  // An autosave older than the clean-exit marker is stale.
  {
    Document document;
    document.apply(edit::AddMotionStroke{line(0, 0.5, 0)});
    Autosaver autosaver(files, 0.0);
    autosaver.update(document, 1);
    autosaver.flush();
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  { std::ofstream(files.clean_exit_marker()) << "clean exit\n"; }
  EXPECT_FALSE(find_recovery(files));
  fs::remove_all(files.directory);
  fs::remove(saved);
}

TEST(Autosave, DefaultLocationFollowsXdgDataHome) {
  ::setenv("XDG_DATA_HOME", "/tmp/doodle-xdg-test", 1);
  EXPECT_EQ(default_session_files().autosave(), "/tmp/doodle-xdg-test/doodle/autosave.json");
  ::unsetenv("XDG_DATA_HOME");
  ::setenv("HOME", "/tmp/doodle-home-test", 1);
  EXPECT_EQ(default_session_files().autosave(), "/tmp/doodle-home-test/.local/share/doodle/autosave.json");
}

}  // namespace
}  // namespace doodle::editor
