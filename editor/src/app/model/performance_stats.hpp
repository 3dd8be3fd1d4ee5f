// The editor's performance figures: frame times phase by phase, pointer-to-screen latency, CPU
// time, and the stats file that tests and benchmarks read (DOODLE_EDITOR_STATS), written off the
// main thread. No ImGui and no GL: what the window adds to the file is the host's (stats_file.cpp).
#pragma once
#include <doodle/files.hpp>

#include <array>
#include <condition_variable>
#include <cstdint>
#include <ctime>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

namespace doodle::editor {

class Document;

// Where a busy frame's time goes, in the order the main loop runs them: ImGui's GLFW and GL
// backends starting the frame (the window's size, focus and cursor, asked of the X server); the
// queued input, the shortcuts and the pen events (streaming recognition, live synthesis, the edit
// at pen-up); the document's clock and autosave; the panels (ImGui's widgets); the canvas scene;
// the GL drawing of scene and widgets; the swap.
enum class FramePhase { backend, input, tick, panels, scene, render, swap, count };
inline constexpr const char* kFramePhaseNames[] = {"backend", "input", "tick", "panels", "scene", "render", "swap"};
using FramePhaseMs = std::array<float, size_t(FramePhase::count)>;

struct PerformanceStats {
  std::vector<float> frame_ms;         // every rendered frame while drawing or animating (wall clock)
  std::vector<FramePhaseMs> phase_ms;  // the same frames, phase by phase
  // The same, CPU time of the main thread alone: a phase slow in wall time but not here waited
  // (for llvmpipe's threads, for a busy machine), one slow here ran our code that long.
  std::vector<FramePhaseMs> phase_cpu_ms;
  // The same, the main thread's time ready to run with no core free (the kernel's run queue): what
  // is neither here nor in the CPU time, the thread spent blocked (on llvmpipe, the X server, a lock).
  std::vector<FramePhaseMs> phase_queue_ms;
  std::vector<bool> frame_drawing;  // the same frames: the pen was down (or went down) in it
  float stats_write_ms = 0;         // the longest the loop spent on the stats file (between frames)
  std::vector<float> frame_cpu_ms;  // the same frames: CPU time of the whole process (llvmpipe included)
  std::vector<float> latency_ms;    // pointer event -> frame with that point swapped
  std::vector<float> recompute_ms;  // full recognition + synthesis after an edit
  uint64_t frames = 0, idle_waits = 0;
};

// The value below which a fraction p of `values` lies (nearest rank; 0 for none).
float percentile(std::vector<float> values, double p);

// CPU seconds of a clock (CLOCK_THREAD_CPUTIME_ID, CLOCK_PROCESS_CPUTIME_ID).
double cpu_seconds(clockid_t clock);
double process_cpu_seconds();
// Seconds the calling thread has waited on a run queue, ready with no core free, since it began
// (/proc/thread-self/schedstat, kept open per thread); 0 where the kernel does not say.
double runqueue_seconds();

// The figures of `stats` and of the document's last recompute and live drawing, as the stats
// file has them (docs/benchmarks.md reads them).
nlohmann::json performance_figures(const PerformanceStats& stats, const Document& document);

// Writes the stats file on a thread of its own: write_file_atomically fsyncs the file and its
// folder, which took 15 ms on a quiet disk and up to 700 ms beside a build, once a second in the
// middle of drawing. The newest text wins; what was posted last is on disk once this is gone.
class StatsWriter {
 public:
  explicit StatsWriter(std::string path) : path_(std::move(path)), thread_([this] { run(); }) {}
  ~StatsWriter() {
    {
      std::lock_guard lock(mutex_);
      done_ = true;
    }
    wake_.notify_one();
    thread_.join();
  }
  void post(std::string text) {
    {
      std::lock_guard lock(mutex_);
      pending_ = std::move(text);
      has_pending_ = true;
    }
    wake_.notify_one();
  }

 private:
  void run() {
    std::unique_lock lock(mutex_);
    while (true) {
      wake_.wait(lock, [this] { return has_pending_ || done_; });
      if (!has_pending_) return;
      std::string text = std::move(pending_);
      has_pending_ = false;
      lock.unlock();
      write_file_atomically(path_, text);  // figures only: a failure is not the user's
      lock.lock();
    }
  }
  std::string path_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::string pending_;
  bool has_pending_ = false, done_ = false;
  std::thread thread_;  // last: starts once the rest is ready
};

}  // namespace doodle::editor
