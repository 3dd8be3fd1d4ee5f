// Opening a bundled example opens an untitled copy (issue 15, item 7): Save asks where (the
// user's documents folder is suggested), and nothing is ever written into the examples folder.
#include "app/model/document.hpp"
#include "app/model/file_browser.hpp"

#include <doodle/vocabulary.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "test_support.hpp"

namespace doodle::editor {
namespace {

namespace fs = std::filesystem;

std::string bytes_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(ExampleCopy, AnExampleOpensAsAnUntitledCopyThatSaveDoesNotWriteBack) {
  fs::path example = fs::path(bundled_data_dir("examples")) / "walk_and_flip.json";
  ASSERT_TRUE(fs::exists(example)) << example;
  ASSERT_TRUE(is_bundled_example(example.string()));
  const std::string before = bytes_of(example);
  const auto mtime = fs::last_write_time(example);

  Document document;
  ASSERT_TRUE(document.open(example.string()));
  EXPECT_EQ(document.path(), "") << "untitled: Ctrl+S asks where";
  EXPECT_EQ(document.copied_from(), "walk_and_flip.json");
  EXPECT_EQ(document.title(), "untitled (copy of walk_and_flip.json) - doodle");
  EXPECT_FALSE(document.scene().recognition.motions.empty()) << "the example's doodle is there";
  EXPECT_FALSE(document.save()) << "no file name yet";
  // Even named on purpose, the examples folder is not written.
  document.apply(edit::ClearMotion{});
  EXPECT_FALSE(document.save_as(example.string()));
  EXPECT_FALSE(document.save_as((example.parent_path() / "mine.json").string()));
  EXPECT_FALSE(fs::exists(example.parent_path() / "mine.json"));
  EXPECT_EQ(bytes_of(example), before);
  EXPECT_EQ(fs::last_write_time(example), mtime);

  // Saved elsewhere, it is the user's file from then on.
  fs::path mine = fs::temp_directory_path() / ("doodle_example_copy_" + std::to_string(::getpid()) + ".json");
  ASSERT_TRUE(document.save_as(mine.string()));
  EXPECT_EQ(document.path(), mine.string());
  EXPECT_EQ(document.copied_from(), "");
  fs::remove(mine);
}

TEST(ExampleCopy, AFileOutsideTheExamplesOpensItself) {
  fs::path dir = fs::temp_directory_path() / ("doodle_example_copy_dir_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::path copy = dir / "walk_and_flip.json";
  fs::copy_file(fs::path(bundled_data_dir("examples")) / "walk_and_flip.json", copy,
                fs::copy_options::overwrite_existing);
  EXPECT_FALSE(is_bundled_example(copy.string()));
  Document document;
  ASSERT_TRUE(document.open(copy.string()));
  EXPECT_EQ(document.path(), copy.string());
  EXPECT_TRUE(document.save());
  fs::remove_all(dir);
}

TEST(ExampleCopy, InsideAFolderIsByPathComponents) {
  EXPECT_TRUE(is_inside_folder("/a/b/c.json", "/a/b"));
  EXPECT_TRUE(is_inside_folder("/a/b/../b/c.json", "/a/b/"));
  EXPECT_FALSE(is_inside_folder("/a/bc/c.json", "/a/b"));
  EXPECT_FALSE(is_inside_folder("/a/b", "/a/b"));
  EXPECT_FALSE(is_inside_folder("/a/c.json", "/a/b"));
}

}  // namespace
}  // namespace doodle::editor
