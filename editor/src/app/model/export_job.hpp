// File > Export in the editor's own process: each export runs the SDK's output job
// (doodle/output.hpp) on a worker thread of its own, on a copy of the document taken when it
// started, with progress, a Cancel, and its outcome kept for the main loop to show. No child
// process and no temporary copy of the document.
#pragma once
#include <doodle/output.hpp>
#include <doodle/sketch.hpp>

#include <atomic>
#include <functional>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace doodle::editor {

// What File > Export offers: a video (`doodle render`: .mp4, .gif, a folder of PNG frames) or an
// animation file (`doodle export`: .glb, .gltf, .bvh).
enum class ExportKind { video, animation_file };

struct ExportOutcome {
  bool ok = false;
  bool cancelled = false;
  std::string out_path;
  std::string message;  // "exported OUT", or what went wrong (located)
};

// The running exports, as the toolbar shows them.
struct ExportStatus {
  int running = 0;
  double fraction = -1;  // of the latest one that counts its steps; -1: none does
};

class ExportJobs {
 public:
  // `wake` is called from a worker whenever there is something new to show (progress, an
  // outcome): the editor wakes its idle loop with it. May be empty.
  explicit ExportJobs(std::function<void()> wake = {});
  // Cancels what still runs and waits for it.
  ~ExportJobs();
  ExportJobs(const ExportJobs&) = delete;
  ExportJobs& operator=(const ExportJobs&) = delete;

  // Starts exporting `sketch` (the document as it is now; `source` names it in errors) to
  // out_path, with the settings `doodle render` and `doodle export` use by default. Returns at once.
  void start(ExportKind kind, SketchFile sketch, const std::string& source, const std::string& out_path);
  // The same with the Export dialog's frame rate and size: `settings` for a render, settings.fps
  // for an animation file's samples.
  void start(ExportKind kind, SketchFile sketch, const std::string& source, const std::string& out_path,
             const RenderSettings& settings);
  ExportStatus status() const;
  // The outcomes of the exports that ended since the last call, in the order they ended.
  std::vector<ExportOutcome> take_outcomes();
  bool has_outcomes() const;
  void cancel_all();
  // Waits until every export started so far has ended. start() and wait() belong to one thread
  // (the editor's main loop); the rest may be called from any.
  void wait();

  // What a video export renders with: `doodle render`'s defaults (tests make it small).
  RenderSettings render_settings;

 private:
  struct Job {
    std::atomic<bool> cancel{false};
    double fraction = -1;  // guarded by mutex_
    bool done = false;     // guarded by mutex_
    std::thread thread;
  };
  void run(Job& job, ExportKind kind, const SketchFile& sketch, const std::string& source, const std::string& out_path,
           const RenderSettings& settings);

  std::function<void()> wake_;
  mutable std::mutex mutex_;
  std::list<Job> jobs_;  // stable addresses for the workers
  std::vector<ExportOutcome> outcomes_;
};

}  // namespace doodle::editor
