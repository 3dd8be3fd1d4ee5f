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
  for (int i = 0; i <= 20; ++i)
    stroke.push_back({x0 + (x1 - x0) * i / 20.0, 0.1 * std::sin(kPi * i / 20.0), t0 + i * 0.02});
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
  discard_recovery(*recovery);
  recovery.reset();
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
  auto on_disk = read_sketch_file(autosaver.autosave_path());
  ASSERT_TRUE(on_disk) << on_disk.error().text();
  EXPECT_EQ(on_disk->motion, document.content().sketch.motion) << "the latest state is on disk after the interval";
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
    EXPECT_TRUE(fs::exists(autosaver.autosave_path()));
    EXPECT_FALSE(find_recovery(files)) << "a running editor's autosave is not a crashed session's";
    ASSERT_TRUE(document.save_as(saved.string()));
    autosaver.update(document, 2);  // saved: the autosave goes away
    autosaver.flush();
    EXPECT_FALSE(fs::exists(autosaver.autosave_path()));
    document.apply(edit::AddMotionStroke{line(0.5, 1.0, 1)});
    autosaver.update(document, 3);
    autosaver.flush();
    EXPECT_TRUE(fs::exists(autosaver.autosave_path()));
    autosaver.clean_exit();
    EXPECT_FALSE(fs::exists(autosaver.autosave_path()));
  }
  EXPECT_FALSE(find_recovery(files));
  fs::remove_all(files.directory);
  fs::remove(saved);
}

// Two editors: the second never offers the first one's live autosave (nor deletes it), and once
// the first dies (its lock gone with it) its work is offered, to one editor only.
TEST(Autosave, ASecondEditorLeavesTheFirstOnesWorkAloneUntilItDies) {
  SessionFiles files = temp_session("two");
  Document first_document;
  first_document.apply(edit::AddMotionStroke{line(0, 0.5, 0)});
  auto first = std::make_unique<Autosaver>(files, 0.0);
  first->update(first_document, 1);
  first->flush();

  Autosaver second(files, 0.0);
  EXPECT_FALSE(find_recovery(files)) << "the first editor is running";
  Document second_document;
  second_document.apply(edit::AddMotionStroke{line(2, 2.5, 0)});
  second.update(second_document, 1);
  second.flush();
  EXPECT_FALSE(find_recovery(files)) << "both are running";

  first_document.apply(edit::AddMotionStroke{line(0.5, 1.0, 1)});
  first->update(first_document, 2);  // the first keeps rewriting its own autosave
  first->flush();
  std::string first_path = first->autosave_path();
  first.reset();  // kill -9: no clean exit, the lock goes with the process
  auto recovery = find_recovery(files);
  ASSERT_TRUE(recovery);
  EXPECT_EQ(recovery->content, first_document.content()) << "the first editor's latest work";
  EXPECT_EQ(recovery->autosave_path, first_path);
  EXPECT_FALSE(find_recovery(files)) << "offered to one editor at a time";
  discard_recovery(*recovery);
  recovery.reset();
  EXPECT_FALSE(find_recovery(files));
  EXPECT_TRUE(fs::exists(second.autosave_path())) << "the second editor's autosave is untouched";
  fs::remove_all(files.directory);
}

TEST(Autosave, AnUnreadableAutosaveIsKeptAsideAndReported) {
  SessionFiles files = temp_session("bad");
  fs::create_directories(files.autosave_directory());
  std::string broken = files.autosave_directory() + "/session-1-2-3.json";
  std::ofstream(broken) << "{ \"format\": \"motion-doodle\", truncated";
  std::vector<std::string> set_aside;
  EXPECT_FALSE(find_recovery(files, &set_aside));
  ASSERT_EQ(set_aside.size(), 1u);
  EXPECT_EQ(set_aside[0], broken + ".bad");
  EXPECT_TRUE(fs::exists(broken + ".bad")) << "the bytes are kept for the user";
  fs::remove_all(files.directory);
}

TEST(Autosave, AWriteErrorIsReported) {
  SessionFiles files = temp_session("unwritable");
  Document document;
  Autosaver autosaver(files, 0.0);
  fs::create_directories(autosaver.autosave_path());  // a folder where the file should go
  document.apply(edit::AddMotionStroke{line(0, 0.5, 0)});
  autosaver.update(document, 1);
  autosaver.flush();
  EXPECT_NE(autosaver.last_error().find("is a directory"), std::string::npos) << autosaver.last_error();
  fs::remove_all(files.directory);
}

TEST(Autosave, DefaultLocationFollowsXdgDataHome) {
  ::setenv("XDG_DATA_HOME", "/tmp/doodle-xdg-test", 1);
  EXPECT_EQ(default_session_files().autosave_directory(), "/tmp/doodle-xdg-test/doodle/autosave");
  ::unsetenv("XDG_DATA_HOME");
  ::setenv("HOME", "/tmp/doodle-home-test", 1);
  EXPECT_EQ(default_session_files().autosave_directory(), "/tmp/doodle-home-test/.local/share/doodle/autosave");
}

}  // namespace
}  // namespace doodle::editor
