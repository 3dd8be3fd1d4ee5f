// The Export dialog's settings (issue 15, item 7): a document's defaults are its own name and
// folder, the format's extension follows the format, what cannot be exported is said, and the
// settings are remembered per document in the editor's settings file, which takes only what is
// valid from it.
#include "app/model/editor_settings.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace doodle::editor {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("doodle_export_settings_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(ExportSettings, ADocumentsDefaultsAreItsNameAndFolder) {
  fs::path dir = temp_dir("defaults");
  ExportSettings gif = default_export_settings((dir / "walk.json").string(), ExportFormat::gif, "/elsewhere");
  EXPECT_EQ(gif.name, "walk.gif");
  EXPECT_EQ(gif.folder, dir.string());
  EXPECT_EQ(gif.fps, 30);
  EXPECT_EQ(export_output_path(gif), (dir / "walk.gif").string());
  ExportSettings bvh = default_export_settings((dir / "walk.json").string(), ExportFormat::bvh, "/elsewhere");
  EXPECT_EQ(bvh.fps, 60) << "doodle export's default for animation files";
  ExportSettings untitled = default_export_settings("", ExportFormat::mp4, dir.string());
  EXPECT_EQ(export_output_path(untitled), (dir / "untitled.mp4").string());
}

TEST(ExportSettings, TheExtensionFollowsTheFormat) {
  ExportSettings settings = default_export_settings("/tmp/walk.json", ExportFormat::mp4, "/tmp");
  set_export_format(settings, ExportFormat::glb);
  EXPECT_EQ(settings.name, "walk.glb");
  set_export_format(settings, ExportFormat::png_frames);
  EXPECT_EQ(settings.name, "walk") << "a folder of frames";
  settings.name = "take2";
  set_export_format(settings, ExportFormat::gif);
  EXPECT_EQ(settings.name, "take2.gif");
  settings.name = "take3";  // typed without the extension: it is added to the path
  EXPECT_EQ(export_output_path(settings), "/tmp/take3.gif");
}

TEST(ExportSettings, WhatCannotBeExportedIsSaid) {
  fs::path dir = temp_dir("problems");
  ExportSettings ok = default_export_settings((dir / "walk.json").string(), ExportFormat::mp4, "");
  EXPECT_EQ(export_settings_problem(ok), "");
  auto problem = [&](auto change) {
    ExportSettings settings = ok;
    change(settings);
    return export_settings_problem(settings);
  };
  EXPECT_NE(problem([](ExportSettings& s) { s.name = ""; }), "");
  EXPECT_NE(problem([](ExportSettings& s) { s.name = "../up.mp4"; }), "");
  EXPECT_NE(problem([&](ExportSettings& s) { s.folder = (dir / "missing").string(); }), "");
  EXPECT_NE(problem([](ExportSettings& s) { s.folder = "relative"; }), "");
  EXPECT_NE(problem([](ExportSettings& s) { s.fps = 0; }), "");
  EXPECT_NE(problem([](ExportSettings& s) { s.width = 5; }), "");
  EXPECT_NE(problem([](ExportSettings& s) { s.width = 641; }).find("even"), std::string::npos);
  // An odd size is fine for a GIF, and glTF has no size at all.
  EXPECT_EQ(problem([](ExportSettings& s) {
              set_export_format(s, ExportFormat::gif);
              s.width = 641;
            }),
            "");
  EXPECT_EQ(problem([](ExportSettings& s) {
              set_export_format(s, ExportFormat::glb);
              s.width = 1;
            }),
            "");
}

TEST(EditorSettings, ExportSettingsAreRememberedPerDocument) {
  fs::path dir = temp_dir("remembered");
  std::string file = (dir / "config/doodle/editor.json").string();
  EditorSettings settings = read_editor_settings(file);
  EXPECT_FALSE(settings.guide_seen) << "a first run";
  ExportSettings walk = default_export_settings((dir / "walk.json").string(), ExportFormat::gif, "");
  walk.name = "walk-small.gif";
  walk.fps = 12;
  walk.width = 320, walk.height = 180;
  ExportSettings jump = default_export_settings((dir / "jump.json").string(), ExportFormat::bvh, "");
  settings.remember_export((dir / "walk.json").string(), walk);
  settings.remember_export((dir / "jump.json").string(), jump);
  settings.guide_seen = true;
  ASSERT_TRUE(write_editor_settings(file, settings));

  EditorSettings read = read_editor_settings(file);
  EXPECT_TRUE(read.guide_seen);
  ASSERT_TRUE(read.export_settings_of((dir / "walk.json").string()));
  EXPECT_EQ(*read.export_settings_of((dir / "walk.json").string()), walk);
  EXPECT_EQ(*read.export_settings_of((dir / "jump.json").string()), jump);
  EXPECT_EQ(read.export_settings_of((dir / "other.json").string()), nullptr);
  // Remembering again replaces, newest first, and the list is bounded.
  for (int i = 0; i < 60; ++i) read.remember_export((dir / ("d" + std::to_string(i) + ".json")).string(), jump);
  EXPECT_EQ(read.exports.size(), EditorSettings::kMaxDocuments);
  EXPECT_EQ(read.exports.front().first, (dir / "d59.json").string());
}

TEST(EditorSettings, OnlyWhatIsValidIsTakenAndABrokenFileIsKept) {
  fs::path dir = temp_dir("invalid");
  std::string file = (dir / "editor.json").string();
  std::ofstream(file) << R"({"guide_seen": true, "exports": [
      {"document": "/a.json", "export": {"format": "gif", "name": "../../etc/x", "folder": "/tmp"}},
      {"document": "relative.json", "export": {"format": "gif", "name": "x.gif", "folder": "/tmp"}},
      {"document": "/b.json", "export": {"format": "exe", "name": "x", "folder": "/tmp"}},
      {"document": "/c.json", "export": {"format": "gif", "name": "c.gif", "folder": "/tmp", "fps": 100000}}]})";
  EditorSettings settings = read_editor_settings(file);
  EXPECT_TRUE(settings.guide_seen);
  ASSERT_EQ(settings.exports.size(), 1u);
  EXPECT_EQ(settings.exports[0].first, "/c.json");
  EXPECT_EQ(settings.exports[0].second.fps, 30) << "an fps out of range is the default";

  std::ofstream(file, std::ios::trunc) << "{ not json";
  std::string problem;
  EditorSettings defaults = read_editor_settings(file, &problem);
  EXPECT_FALSE(defaults.guide_seen);
  EXPECT_NE(problem.find(".bad"), std::string::npos) << problem;
  EXPECT_TRUE(fs::exists(file + ".bad")) << "a broken settings file is kept, not overwritten";
}

}  // namespace
}  // namespace doodle::editor
