// Autosave and crash recovery. Every few seconds an unsaved document is written (atomically, on
// a worker thread so that a frame never waits for the disk) to an autosave of this editor's own,
// <data>/autosave/session-<pid>-<n>.json (<data> is $XDG_DATA_HOME/doodle or
// ~/.local/share/doodle), beside a lock file the editor holds (flock) while it runs. A clean exit
// removes both. On start, an autosave whose lock nobody holds is a crashed session's and is
// offered for recovery; a second editor never offers (or deletes) a running one's autosave.
// After each edit the document is also kept serialized (by the worker, so an edit never waits for
// the serializer) as the process's crash copy (set_crash_copy in <doodle/plugin_calls.hpp>): a
// crash (a plugin's, say) writes it to this autosave from the signal handler, so the next start
// offers even the last stroke.
#pragma once
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/model/content.hpp"

namespace doodle::editor {

class Document;

struct SessionFiles {
  std::string directory;
  std::string autosave_directory() const { return directory + "/autosave"; }
  std::string recent_files() const { return directory + "/recent.json"; }  // File > Open Recent
};
SessionFiles default_session_files();  // from $XDG_DATA_HOME or $HOME

// An exclusive flock on a file, held until destroyed (or the process ends, however it ends).
class FileLock {
 public:
  // The lock, or nullptr when another process (or another FileLock) holds it or it cannot be made.
  static std::unique_ptr<FileLock> try_lock(const std::string& path);
  ~FileLock();
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  explicit FileLock(int fd) : fd_(fd) {}
  int fd_;
};

struct Recovery {
  DocumentContent content;
  std::string original_path;  // the file the session was editing ("" if untitled)
  double age_seconds = 0;     // how long ago it was written
  std::string autosave_path;  // the crashed session's autosave
  std::shared_ptr<FileLock> lock;  // held while offered, so no other editor offers it too
};

// The newest autosave of a session that is not running any more, if any. Autosaves that cannot
// be read are renamed to <name>.bad (kept, never offered again) and listed in set_aside.
std::optional<Recovery> find_recovery(const SessionFiles& files, std::vector<std::string>* set_aside = nullptr);
// The user declined (or took) the recovery: remove that autosave so it is not offered again.
void discard_recovery(const Recovery& recovery);

class Autosaver {
 public:
  explicit Autosaver(SessionFiles files, double interval_seconds = 2.0);
  ~Autosaver();
  Autosaver(const Autosaver&) = delete;
  Autosaver& operator=(const Autosaver&) = delete;

  // Called every frame with a steady clock: when the document changed since the last autosave and
  // the interval has passed, a copy goes to the writer. A clean document removes the autosave.
  void update(const Document& document, double now);
  // Writes the unsaved document now, whatever the interval, and waits until it is on disk: before
  // something that may crash (loading a plugin the user just approved).
  void save_now(const Document& document);
  void flush();       // waits until everything handed over is on disk
  // Makes the crash copy hold the document as it is now and waits for it (not for disk writes):
  // before plugins see new input, which they may crash on (a pen put down right after an edit).
  void crash_copy_now(const Document& document);
  void clean_exit();  // removes the autosave and touches the clean-exit marker
  uint64_t writes() const;
  std::string last_error() const;  // the last write error, "" after a write that succeeded
  const SessionFiles& files() const { return files_; }
  const std::string& autosave_path() const { return autosave_path_; }
  double interval_seconds;

 private:
  void run();
  void drop_crash_copy();  // the document is clean (or the editor is leaving): nothing to keep
  void hand_over_crash_copy(const Document& document);  // when it changed since the last one

  SessionFiles files_;
  std::string autosave_path_, lock_path_;
  std::unique_ptr<FileLock> lock_;
  uint64_t submitted_revision_ = 0;
  std::optional<uint64_t> crash_copy_revision_;  // the revision handed to the crash copy; none when clean
  std::optional<SketchFile> crash_pending_;       // for the worker to serialize into the crash copy
  uint64_t crash_generation_ = 0;  // bumped at each hand-over and clear: an older copy is not published
  bool have_autosave_ = false;
  double last_submit_ = -1e300;
  mutable std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::optional<SketchFile> pending_;
  bool remove_pending_ = false;
  bool busy_ = false, stop_ = false;
  bool crash_busy_ = false;  // the worker is serializing a crash copy
  uint64_t writes_ = 0;
  std::string last_error_;
  std::thread worker_;
};

}  // namespace doodle::editor
