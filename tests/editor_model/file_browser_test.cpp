// The Open and Save-as dialogs' browser, headless: a folder lists ".." first, then its subfolders,
// then its sketch files, sorted as a person expects; the typed path is read as a folder or a file;
// clicks and Enter move through folders; recent files stay short and survive a restart.
#include "app/model/file_browser.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace doodle::editor {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("doodle_browser_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void touch(const fs::path& file) { std::ofstream(file) << "{}\n"; }

std::vector<std::string> names(const FolderListing& listing) {
  std::vector<std::string> out;
  for (const auto& entry : listing.entries) out.push_back(entry.name);
  return out;
}

TEST(FileBrowser, ListsParentThenFoldersThenSketchFilesSorted) {
  fs::path dir = temp_dir("list");
  fs::create_directories(dir / "walks");
  fs::create_directories(dir / "Jumps");
  fs::create_directories(dir / ".hidden");
  touch(dir / "walk10.json");
  touch(dir / "walk2.json");
  touch(dir / "Flip.JSON");
  touch(dir / "notes.txt");
  touch(dir / ".autosave.json");
  fs::create_directory_symlink(dir / "walks", dir / "linked");

  FolderListing listing = list_folder(dir.string());
  EXPECT_TRUE(listing.error.empty()) << listing.error;
  EXPECT_EQ(listing.folder, dir.string());
  EXPECT_EQ(names(listing),
            (std::vector<std::string>{"..", "Jumps", "linked", "walks", "Flip.JSON", "walk2.json", "walk10.json"}));
  EXPECT_EQ(listing.entries[0].kind, FolderEntry::parent);
  EXPECT_EQ(listing.entries[0].path, dir.parent_path().string());
  EXPECT_EQ(listing.entries[2].kind, FolderEntry::folder);  // a link to a folder is a folder
  EXPECT_EQ(listing.entries[4].kind, FolderEntry::file);
  EXPECT_EQ(listing.entries[5].path, (dir / "walk2.json").string());
  fs::remove_all(dir);
}

TEST(FileBrowser, RootHasNoParentEntryAndAMissingFolderSaysWhy) {
  FolderListing root = list_folder("/");
  EXPECT_EQ(root.folder, "/");
  ASSERT_FALSE(root.entries.empty());
  EXPECT_NE(root.entries[0].kind, FolderEntry::parent);

  fs::path dir = temp_dir("missing");
  FolderListing missing = list_folder((dir / "gone").string());
  EXPECT_FALSE(missing.error.empty());
  ASSERT_EQ(missing.entries.size(), 1u);  // only "..": the way back out
  EXPECT_EQ(missing.entries[0].path, dir.string());
  fs::remove_all(dir);
}

TEST(FileBrowser, SortsNamesLikeAPerson) {
  EXPECT_TRUE(name_before("walk2", "walk10"));
  EXPECT_FALSE(name_before("walk10", "walk2"));
  EXPECT_TRUE(name_before("apple", "Banana"));
  EXPECT_TRUE(name_before("Banana", "cherry"));
  EXPECT_TRUE(name_before("a", "ab"));
  EXPECT_FALSE(name_before("same", "same"));
  EXPECT_NE(name_before("File", "file"), name_before("file", "File"));  // a strict order
}

TEST(FileBrowser, ReadsTheTypedPathAsAFolderOrAFile) {
  fs::path dir = temp_dir("typed");
  fs::create_directories(dir / "sub");
  EXPECT_EQ(interpret_typed_path("sub", dir.string()).folder, (dir / "sub").string());
  EXPECT_EQ(interpret_typed_path("sub", dir.string()).file, "");
  TypedPath file = interpret_typed_path("sub/new.json", dir.string());
  EXPECT_EQ(file.folder, (dir / "sub").string());
  EXPECT_EQ(file.file, "new.json");
  EXPECT_EQ(interpret_typed_path("..", (dir / "sub").string()).folder, dir.string());
  EXPECT_EQ(interpret_typed_path("not-yet/", dir.string()).file, "");  // a trailing '/' is a folder
  EXPECT_EQ(interpret_typed_path((dir / "x.json").string(), "/elsewhere").folder, dir.string());
  const char* home = std::getenv("HOME");
  if (home && *home) {
    EXPECT_EQ(interpret_typed_path("~/a.json", "/").folder, fs::path(home).lexically_normal().string());
  }
  EXPECT_EQ(with_default_extension("walk", ".json"), "walk.json");
  EXPECT_EQ(with_default_extension("walk.sketch", ".json"), "walk.sketch");
  fs::remove_all(dir);
}

TEST(FileBrowser, ClicksAndEnterMoveThroughFolders) {
  fs::path dir = temp_dir("browse");
  fs::create_directories(dir / "walks");
  touch(dir / "walks" / "slow.json");
  touch(dir / "top.json");

  FileBrowser open;
  open.start((dir / "top.json").string(), false);
  EXPECT_EQ(open.folder(), dir.string());
  EXPECT_EQ(open.selected_path(), (dir / "top.json").string());
  open.enter((dir / "walks").string());
  EXPECT_EQ(open.folder(), (dir / "walks").string());
  EXPECT_EQ(names(open.listing()), (std::vector<std::string>{"..", "slow.json"}));
  open.pick((dir / "walks" / "slow.json").string());
  EXPECT_EQ(open.submit(), (dir / "walks" / "slow.json").string());

  // Typing a folder and Enter enters it and chooses nothing yet.
  open.typed = dir.string();
  EXPECT_EQ(open.submit(), "");
  EXPECT_EQ(open.folder(), dir.string());
  // The listing follows the field as soon as it names a folder.
  open.typed = (dir / "walks").string() + "/sl";
  open.typed_changed();
  EXPECT_EQ(open.folder(), (dir / "walks").string());

  // Save as keeps the file name while moving between folders, and adds .json.
  FileBrowser save;
  save.start((dir / "untitled.json").string(), true);
  save.enter((dir / "walks").string());
  EXPECT_EQ(save.typed, (dir / "walks" / "untitled.json").string());
  save.typed = (dir / "walks" / "fast").string();
  EXPECT_EQ(save.submit(), (dir / "walks" / "fast.json").string());
  // A new file in the folder shows after a refresh.
  touch(dir / "walks" / "fast.json");
  save.refresh();
  EXPECT_EQ(names(save.listing()), (std::vector<std::string>{"..", "fast.json", "slow.json"}));
  fs::remove_all(dir);
}

TEST(FileBrowser, RecentFilesAreShortUniqueAndSurviveARestart) {
  std::vector<std::string> recent;
  for (int i = 0; i < 12; ++i) recent = add_recent(recent, "/sketches/s" + std::to_string(i) + ".json", 10);
  ASSERT_EQ(recent.size(), 10u);
  EXPECT_EQ(recent.front(), "/sketches/s11.json");
  recent = add_recent(recent, "/sketches/./s5.json", 10);  // again: moves to the front, once
  EXPECT_EQ(recent.front(), "/sketches/s5.json");
  EXPECT_EQ(std::count(recent.begin(), recent.end(), "/sketches/s5.json"), 1);
  EXPECT_EQ(recent.size(), 10u);

  fs::path dir = temp_dir("recent");
  std::string list = (dir / "doodle" / "recent.json").string();
  EXPECT_TRUE(read_recent_files(list).empty());
  ASSERT_TRUE(write_recent_files(list, recent));
  EXPECT_EQ(read_recent_files(list), recent);
  std::ofstream(list) << "not json";
  EXPECT_TRUE(read_recent_files(list).empty());
  fs::remove_all(dir);
}

TEST(FileBrowser, ADoubleClickIsTwoPressesOnTheSameEntry) {
  FileBrowser browser;
  // A press on sub/ enters it; 0.2 s later the first press of a double click on the file that
  // took its row: not a double click with the folder's, and the file's second press is one.
  EXPECT_FALSE(browser.press("/d/sub", 10.0, 0.5));
  EXPECT_FALSE(browser.press("/d/sub/copy.json", 10.2, 0.5));
  EXPECT_TRUE(browser.press("/d/sub/copy.json", 10.3, 0.5));
  // A third press starts again; presses too far apart are two clicks.
  EXPECT_FALSE(browser.press("/d/sub/copy.json", 10.4, 0.5));
  EXPECT_FALSE(browser.press("/d/sub/copy.json", 11.0, 0.5));
  EXPECT_TRUE(browser.press("/d/sub/copy.json", 11.4, 0.5));
}

}  // namespace
}  // namespace doodle::editor
