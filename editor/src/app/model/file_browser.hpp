// The Open and Save-as dialogs' file browser without ImGui: what a folder shows (".." first, then
// subfolders, then sketch files, each sorted), how the typed path field is read, recent files.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace doodle::editor {

struct FolderEntry {
  enum Kind { parent, folder, file };
  Kind kind = file;
  std::string name;  // as shown: "..", "walks", "jump.json"
  std::string path;  // absolute
};

struct FolderListing {
  std::string folder;                // absolute, lexically normal, no trailing '/' (except "/")
  std::vector<FolderEntry> entries;  // "..", folders, files
  std::string error;                 // why the folder could not be read; "" when it could
};

// Lists `folder`: a ".." entry (except at the root), its subfolders, then its files whose name
// ends in `extension` (any case). Hidden entries (a leading '.') are left out. Folders and files
// are each sorted by name, case-insensitively, with digit runs compared as numbers ("walk2"
// before "walk10"). A folder that cannot be read gives `error` and only the ".." entry.
FolderListing list_folder(const std::string& folder, const std::string& extension = ".json");

// The order list_folder sorts names in.
bool name_before(const std::string& a, const std::string& b);

// What the path field means, read against the folder being shown: `~` is $HOME, a relative path
// is inside `current_folder`; a path ending in '/' or naming an existing folder is a folder to
// show (file ""), anything else is a file name inside its folder (which may not exist yet).
struct TypedPath {
  std::string folder;  // absolute
  std::string file;    // a file name in folder, or "" for the folder itself
};
TypedPath interpret_typed_path(const std::string& typed, const std::string& current_folder);

// "walk" -> "walk.json"; a name that already has an extension is kept ("walk.sketch").
std::string with_default_extension(const std::string& file_name, const std::string& extension);

// The dialog's state: the folder shown (listed once when it changes, not every frame) and the
// path field. The UI binds `typed` to its text field and calls the methods on clicks and Enter.
class FileBrowser {
 public:
  // Shows the folder of `path` (a file or a folder; "" is the working folder). For Save as,
  // keep_file_name: entering another folder keeps the file name in the path field.
  void start(const std::string& path, bool keep_file_name, const std::string& extension = ".json");
  void enter(const std::string& folder);    // a click on a folder or ".."
  void pick(const std::string& file_path);  // a click on a file: it goes into the path field
  // The path field was edited: the listing follows it once it names an existing folder.
  void typed_changed();
  // Enter or the Open/Save button: a typed folder is entered and "" returned; otherwise the
  // file path chosen (for Save as with the extension added when the name has none).
  std::string submit();
  void refresh();  // lists the folder again
  const FolderListing& listing() const { return listing_; }
  const std::string& folder() const { return listing_.folder; }
  // The file the path field names in the shown folder ("" when it names a folder): the listing
  // highlights it.
  std::string selected_path() const;
  // A press on the entry `path` at `time` (seconds): true when it completes a double click, the
  // second press on that same entry within `double_click_seconds`. ImGui pairs any two presses
  // close in time and place, and a click that enters a folder puts another entry under the
  // pointer: a quick double click on that file would pair its first press with the folder's.
  bool press(const std::string& path, double time, double double_click_seconds);

  std::string typed;  // the path field

 private:
  void show(const std::string& folder);
  std::string extension_ = ".json";
  bool keep_file_name_ = false;
  FolderListing listing_;
  std::string last_press_;  // the entry of the last press that did not complete a double click
  double last_press_time_ = 0;
};

// Whether `path` lies inside `folder` (both made absolute and lexically normal; symbolic links
// in the folder's path are followed).
bool is_inside_folder(const std::string& path, const std::string& folder);
// A sketch of the bundled examples (the install's, or the source tree's): opened as a copy, never
// written to.
bool is_bundled_example(const std::string& path);
// Where a user's new files go by default: ~/Documents when it is there, else ~, else the working folder.
std::string user_documents_folder();

// Recent files, most recent first, without duplicates, at most `limit`.
std::vector<std::string> add_recent(std::vector<std::string> recent, const std::string& path, size_t limit = 10);
// The list kept in `list_file` (a JSON array of paths); empty when missing or unreadable.
std::vector<std::string> read_recent_files(const std::string& list_file);
// Writes it atomically (a temporary file beside it, then rename); false on failure.
bool write_recent_files(const std::string& list_file, const std::vector<std::string>& recent);

}  // namespace doodle::editor
