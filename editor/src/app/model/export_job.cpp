// The editor's exports: the SDK's render and export jobs on worker threads, in process.
#include "app/model/export_job.hpp"

#include <doodle/pipeline.hpp>

namespace doodle::editor {

namespace {

// The defaults of `doodle render` and `doodle export`, so that File > Export writes what the
// command line writes for the saved document.
constexpr double kExportFps = 60;

}  // namespace

ExportJobs::ExportJobs(std::function<void()> wake) : wake_(std::move(wake)) {}

ExportJobs::~ExportJobs() {
  cancel_all();
  wait();
}

void ExportJobs::start(ExportKind kind, SketchFile sketch, const std::string& source, const std::string& out_path) {
  RenderSettings settings = render_settings;
  settings.fps = kind == ExportKind::video ? render_settings.fps : kExportFps;
  start(kind, std::move(sketch), source, out_path, settings);
}

void ExportJobs::start(ExportKind kind, SketchFile sketch, const std::string& source, const std::string& out_path,
                       const RenderSettings& settings) {
  std::lock_guard lock(mutex_);
  // Threads of exports that ended are joined here, so that a long session keeps none of them.
  for (auto it = jobs_.begin(); it != jobs_.end();) {
    if (it->done) {
      it->thread.join();
      it = jobs_.erase(it);
    } else {
      ++it;
    }
  }
  Job& job = jobs_.emplace_back();
  job.thread = std::thread([this, &job, kind, sketch = std::move(sketch), source, out_path, settings] {
    run(job, kind, sketch, source, out_path, settings);
  });
}

void ExportJobs::run(Job& job, ExportKind kind, const SketchFile& sketch, const std::string& source,
                     const std::string& out_path, const RenderSettings& settings) {
  JobControl control;
  control.cancel = &job.cancel;
  control.progress = [&](int done, int total) {
    {
      std::lock_guard lock(mutex_);
      job.fraction = total > 0 ? double(done) / total : -1;
    }
    if (wake_) wake_();
  };
  ExportOutcome outcome;
  outcome.out_path = out_path;
  // Loaded as the command line loads the saved file (the vocabulary's values, replay timing).
  auto scene = animate_scene(sketch);
  Result<bool> written = scene.ok() ? Result<bool>(true) : Result<bool>(scene.error());
  if (scene) {
    written = kind == ExportKind::video
                  ? render_animation(*scene, source, out_path, settings, control)
                  : export_animation_file(scene->animation, source, out_path, settings.fps, control);
  }
  outcome.ok = written.ok();
  outcome.cancelled = !written.ok() && job.cancel.load();
  outcome.message = written.ok()        ? "exported " + out_path
                    : outcome.cancelled ? "export to " + out_path + " cancelled"
                                        : "export to " + out_path + " failed: " + written.error().text();
  {
    std::lock_guard lock(mutex_);
    outcomes_.push_back(std::move(outcome));
    job.done = true;
  }
  if (wake_) wake_();
}

ExportStatus ExportJobs::status() const {
  std::lock_guard lock(mutex_);
  ExportStatus status;
  for (const Job& job : jobs_) {
    if (job.done) continue;
    ++status.running;
    if (job.fraction >= 0) status.fraction = job.fraction;
  }
  return status;
}

std::vector<ExportOutcome> ExportJobs::take_outcomes() {
  std::lock_guard lock(mutex_);
  std::vector<ExportOutcome> taken;
  taken.swap(outcomes_);
  return taken;
}

bool ExportJobs::has_outcomes() const {
  std::lock_guard lock(mutex_);
  return !outcomes_.empty();
}

void ExportJobs::cancel_all() {
  std::lock_guard lock(mutex_);
  for (Job& job : jobs_) job.cancel.store(true);
}

void ExportJobs::wait() {
  // Joined without the lock, which the workers take to finish; only this thread (the one that
  // starts exports) removes jobs, so the list's nodes stay put meanwhile.
  std::vector<std::thread*> running;
  {
    std::lock_guard lock(mutex_);
    for (Job& job : jobs_)
      if (job.thread.joinable()) running.push_back(&job.thread);
  }
  for (std::thread* thread : running) thread->join();
  std::lock_guard lock(mutex_);
  jobs_.remove_if([](const Job& job) { return job.done && !job.thread.joinable(); });
}

}  // namespace doodle::editor
