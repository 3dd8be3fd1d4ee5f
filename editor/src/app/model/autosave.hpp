// Autosave and crash recovery. Every few seconds an unsaved document is written (atomically, on
// a worker thread so that a frame never waits for the disk) to <data>/autosave.json, where
// <data> is $XDG_DATA_HOME/doodle or ~/.local/share/doodle. A clean exit removes it and touches
// <data>/clean-exit; on start, an autosave newer than that marker is offered for recovery.
#pragma once
#include <condition_variable>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "app/model/content.hpp"

namespace doodle::editor {

class Document;

struct SessionFiles {
  std::string directory;
  std::string autosave() const { return directory + "/autosave.json"; }
  std::string clean_exit_marker() const { return directory + "/clean-exit"; }
  std::string recent_files() const { return directory + "/recent.json"; }  // File > Open Recent
};
SessionFiles default_session_files();  // from $XDG_DATA_HOME or $HOME

struct Recovery {
  DocumentContent content;
  std::string original_path;  // the file the session was editing ("" if untitled)
  double age_seconds = 0;     // how long ago it was written
};

// The autosave of a session that did not exit cleanly, if any.
std::optional<Recovery> find_recovery(const SessionFiles& files);
// The user declined (or took) the recovery: remove the autosave so it is not offered again.
void discard_recovery(const SessionFiles& files);

class Autosaver {
 public:
  explicit Autosaver(SessionFiles files, double interval_seconds = 2.0);
  ~Autosaver();
  Autosaver(const Autosaver&) = delete;
  Autosaver& operator=(const Autosaver&) = delete;

  // Called every frame with a steady clock: when the document changed since the last autosave and
  // the interval has passed, a copy goes to the writer. A clean document removes the autosave.
  void update(const Document& document, double now);
  void flush();       // waits until everything handed over is on disk
  void clean_exit();  // removes the autosave and touches the clean-exit marker
  uint64_t writes() const;
  std::string last_error() const;
  const SessionFiles& files() const { return files_; }
  double interval_seconds;

 private:
  void run();

  SessionFiles files_;
  uint64_t submitted_revision_ = 0;
  bool have_autosave_ = false;
  double last_submit_ = -1e300;
  mutable std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::optional<SketchFile> pending_;
  bool remove_pending_ = false;
  bool busy_ = false, stop_ = false;
  uint64_t writes_ = 0;
  std::string last_error_;
  std::thread worker_;
};

}  // namespace doodle::editor
