// Autosave on a worker thread, and finding the autosave a crashed session left behind.
#include "app/model/autosave.hpp"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>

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

std::optional<Recovery> find_recovery(const SessionFiles& files) {
  std::error_code error;
  if (!fs::exists(files.autosave(), error)) return std::nullopt;
  auto autosaved = fs::last_write_time(files.autosave(), error);
  if (error) return std::nullopt;
  if (fs::exists(files.clean_exit_marker(), error)) {
    auto clean = fs::last_write_time(files.clean_exit_marker(), error);
    if (!error && clean >= autosaved) return std::nullopt;
  }
  auto sketch = read_sketch_file(files.autosave());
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
  return recovery;
}

void discard_recovery(const SessionFiles& files) {
  std::error_code error;
  fs::remove(files.autosave(), error);
}

Autosaver::Autosaver(SessionFiles files, double interval)
    : interval_seconds(interval), files_(std::move(files)), worker_([this] { run(); }) {}

Autosaver::~Autosaver() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  worker_.join();
}

void Autosaver::update(const Document& document, double now) {
  if (!document.dirty()) {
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
  if (document.revision() == submitted_revision_ || now - last_submit_ < interval_seconds) return;
  SketchFile file = to_file(document.content());
  nlohmann::json& editor = file.extra_top["editor"];
  if (!editor.is_object()) editor = nlohmann::json::object();
  editor["autosave"] = {{"path", document.path()}};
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
    wake_.wait(lock, [this] { return stop_ || pending_ || remove_pending_; });
    if (!pending_ && !remove_pending_ && stop_) return;
    std::optional<SketchFile> file = std::move(pending_);
    pending_.reset();
    bool remove = remove_pending_;
    remove_pending_ = false;
    busy_ = true;
    lock.unlock();
    std::string problem;
    std::error_code error;
    if (file) {
      fs::create_directories(files_.directory, error);
      auto saved = save_sketch_file(files_.autosave(), *file);
      if (!saved) problem = saved.error().text();
    } else if (remove) {
      fs::remove(files_.autosave(), error);
    }
    lock.lock();
    busy_ = false;
    if (file) ++writes_;
    if (!problem.empty()) last_error_ = problem;
    done_.notify_all();
  }
}

void Autosaver::flush() {
  std::unique_lock lock(mutex_);
  done_.wait(lock, [this] { return !pending_ && !remove_pending_ && !busy_; });
}

void Autosaver::clean_exit() {
  flush();
  std::error_code error;
  fs::remove(files_.autosave(), error);
  fs::create_directories(files_.directory, error);
  std::ofstream(files_.clean_exit_marker(), std::ios::trunc) << "clean exit\n";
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
