// Autosave on a worker thread, and finding the autosave a crashed session left behind.
#include "app/model/autosave.hpp"

#include <doodle/plugin_calls.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fcntl.h>
#include <fstream>
#include <sys/file.h>
#include <unistd.h>

#include "app/model/document.hpp"

namespace doodle::editor {

namespace fs = std::filesystem;

SessionFiles default_session_files() {
  SessionFiles files;
  if (const char* xdg = std::getenv("XDG_DATA_HOME"); xdg && *xdg) files.directory = std::string(xdg) + "/doodle";
  else if (const char* home = std::getenv("HOME"); home && *home) files.directory = std::string(home) + "/.local/share/doodle";
  else files.directory = (fs::temp_directory_path() / "doodle").string();
  return files;
}

std::unique_ptr<FileLock> FileLock::try_lock(const std::string& path) {
  int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
  if (fd < 0) return nullptr;
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    return nullptr;
  }
  return std::unique_ptr<FileLock>(new FileLock(fd));
}

FileLock::~FileLock() { ::close(fd_); }

namespace {

// The autosave form of a document: its file, and the path it was editing.
SketchFile autosave_file(const Document& document) {
  SketchFile file = to_file(document.content());
  nlohmann::json& editor = file.extra_top["editor"];
  if (!editor.is_object()) editor = nlohmann::json::object();
  editor["autosave"] = {{"path", document.path()}};
  return file;
}

std::string lock_path_of(const fs::path& autosave) {
  fs::path lock = autosave;
  return lock.replace_extension(".lock").string();
}

// Reads one orphaned autosave into a Recovery (the editor's own keys taken out of the file).
std::optional<Recovery> read_recovery(const fs::path& file) {
  std::error_code error;
  auto autosaved = fs::last_write_time(file, error);
  if (error) return std::nullopt;
  auto sketch = read_sketch_file(file.string());
  if (!sketch) return std::nullopt;
  Recovery recovery;
  nlohmann::json& extra = sketch->extra_top;
  if (auto editor = extra.find("editor"); editor != extra.end() && editor->is_object()) {
    if (auto session = editor->find("autosave"); session != editor->end() && session->is_object()) {
      if (session->contains("path") && (*session)["path"].is_string()) recovery.original_path = (*session)["path"];
      editor->erase("autosave");
    }
    if (editor->empty()) extra.erase("editor");
  }
  recovery.age_seconds = std::chrono::duration<double>(fs::file_time_type::clock::now() - autosaved).count();
  recovery.content = from_file(std::move(sketch.value()));
  recovery.autosave_path = file.string();
  return recovery;
}

}  // namespace

std::optional<Recovery> find_recovery(const SessionFiles& files, std::vector<std::string>* set_aside) {
  std::error_code error;
  std::vector<std::pair<fs::file_time_type, fs::path>> autosaves;
  for (const auto& entry : fs::directory_iterator(files.autosave_directory(), error))
    if (entry.path().extension() == ".json" && entry.is_regular_file(error))
      autosaves.emplace_back(entry.last_write_time(error), entry.path());
  std::sort(autosaves.begin(), autosaves.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for (const auto& [time, file] : autosaves) {
    std::shared_ptr<FileLock> lock = FileLock::try_lock(lock_path_of(file));
    if (!lock) continue;  // its editor is running: that work is not lost
    if (auto recovery = read_recovery(file)) {
      recovery->lock = std::move(lock);
      return recovery;
    }
    // Unreadable: kept aside for the user, never offered (or deleted).
    fs::path bad = file;
    bad += ".bad";
    fs::rename(file, bad, error);
    fs::remove(lock_path_of(file), error);
    if (set_aside) set_aside->push_back(bad.string());
  }
  return std::nullopt;
}

void discard_recovery(const Recovery& recovery) {
  std::error_code error;
  fs::remove(recovery.autosave_path, error);
  fs::remove(lock_path_of(recovery.autosave_path), error);
}

Autosaver::Autosaver(SessionFiles files, double interval) : interval_seconds(interval), files_(std::move(files)) {
  // This editor's own autosave, named so that no other process (nor this one later) shares it.
  static std::atomic<unsigned> sessions{0};
  std::string stem = files_.autosave_directory() + "/session-" + std::to_string(::getpid()) + "-" +
                     std::to_string(std::chrono::steady_clock::now().time_since_epoch().count() % 1000000007) + "-" +
                     std::to_string(sessions++);
  autosave_path_ = stem + ".json";
  lock_path_ = stem + ".lock";
  std::error_code error;
  fs::create_directories(files_.autosave_directory(), error);
  lock_ = FileLock::try_lock(lock_path_);
  if (!lock_) last_error_ = "cannot lock " + lock_path_ + ": autosaves may be offered to a second editor";
  worker_ = std::thread([this] { run(); });
}

Autosaver::~Autosaver() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  worker_.join();
  drop_crash_copy();
}

void Autosaver::drop_crash_copy() {
  std::lock_guard lock(mutex_);
  crash_pending_.reset();
  ++crash_generation_;
  clear_crash_copy();
  crash_copy_revision_.reset();
}

void Autosaver::hand_over_crash_copy(const Document& document) {
  if (crash_copy_revision_ == document.revision()) return;
  // Every edit, not every interval: the crash handler can only write bytes made beforehand.
  {
    std::lock_guard lock(mutex_);
    crash_pending_ = autosave_file(document);
    ++crash_generation_;
  }
  wake_.notify_all();
  crash_copy_revision_ = document.revision();
}

void Autosaver::crash_copy_now(const Document& document) {
  if (!document.dirty()) return;
  hand_over_crash_copy(document);
  std::unique_lock lock(mutex_);
  done_.wait(lock, [this] { return !crash_pending_ && !crash_busy_; });
}

void Autosaver::update(const Document& document, double now) {
  if (!document.dirty()) {
    if (crash_copy_revision_) drop_crash_copy();
    if (have_autosave_) {  // saved (or undone back to the saved state): nothing to recover
      std::lock_guard lock(mutex_);
      pending_.reset();
      remove_pending_ = true;
      have_autosave_ = false;
      submitted_revision_ = 0;
      wake_.notify_all();
    }
    return;
  }
  hand_over_crash_copy(document);
  if (document.revision() == submitted_revision_ || now - last_submit_ < interval_seconds) return;
  SketchFile file = autosave_file(document);
  {
    std::lock_guard lock(mutex_);
    pending_ = std::move(file);
    remove_pending_ = false;
  }
  wake_.notify_all();
  submitted_revision_ = document.revision();
  have_autosave_ = true;
  last_submit_ = now;
}

void Autosaver::run() {
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return stop_ || pending_ || remove_pending_ || crash_pending_; });
    if (!pending_ && !remove_pending_ && !crash_pending_ && stop_) return;
    if (crash_pending_) {
      SketchFile copy = std::move(*crash_pending_);
      crash_pending_.reset();
      const uint64_t generation = crash_generation_;
      busy_ = crash_busy_ = true;
      lock.unlock();
      std::string bytes = write_sketch(copy);
      lock.lock();
      busy_ = crash_busy_ = false;
      if (generation == crash_generation_) set_crash_copy(autosave_path_, std::move(bytes));
      done_.notify_all();
      continue;
    }
    std::optional<SketchFile> file = std::move(pending_);
    pending_.reset();
    bool remove = remove_pending_;
    remove_pending_ = false;
    busy_ = true;
    lock.unlock();
    std::string problem;
    std::error_code error;
    if (file) {
      fs::create_directories(files_.autosave_directory(), error);
      auto saved = save_sketch_file(autosave_path_, *file);
      if (!saved) problem = saved.error().text();
    } else if (remove) {
      fs::remove(autosave_path_, error);
    }
    lock.lock();
    busy_ = false;
    if (file) {
      ++writes_;
      last_error_ = problem;
    }
    done_.notify_all();
  }
}

void Autosaver::save_now(const Document& document) {
  last_submit_ = -1e300;
  update(document, 0);
  flush();
}

void Autosaver::flush() {
  std::unique_lock lock(mutex_);
  done_.wait(lock, [this] { return !pending_ && !remove_pending_ && !crash_pending_ && !busy_; });
}

void Autosaver::clean_exit() {
  drop_crash_copy();
  flush();
  std::error_code error;
  fs::remove(autosave_path_, error);
  fs::remove(lock_path_, error);
  lock_.reset();
  have_autosave_ = false;
}

uint64_t Autosaver::writes() const {
  std::lock_guard lock(mutex_);
  return writes_;
}

std::string Autosaver::last_error() const {
  std::lock_guard lock(mutex_);
  return last_error_;
}

}  // namespace doodle::editor
