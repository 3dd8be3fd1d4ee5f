// The editor's performance figures as the stats file has them.
#include "app/model/performance_stats.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>

#include "app/model/document.hpp"

namespace doodle::editor {

float percentile(std::vector<float> values, double p) {
  if (values.empty()) return 0;
  size_t k = size_t(p * double(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + long(k), values.end());
  return values[k];
}

double cpu_seconds(clockid_t clock) {
  timespec now{};
  clock_gettime(clock, &now);
  return double(now.tv_sec) + double(now.tv_nsec) * 1e-9;
}
double process_cpu_seconds() { return cpu_seconds(CLOCK_PROCESS_CPUTIME_ID); }

double runqueue_seconds() {
  // Opened once a thread and never closed: the main loop reads it at every phase of a frame.
  thread_local const int fd = ::open("/proc/thread-self/schedstat", O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0;
  char text[128];
  ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
  if (n <= 0) return 0;
  text[n] = 0;
  unsigned long long running = 0, waiting = 0;  // nanoseconds on a core, and on a run queue
  if (std::sscanf(text, "%llu %llu", &running, &waiting) != 2) return 0;
  return double(waiting) * 1e-9;
}

namespace {

// A list of milliseconds as the stats file has it: the median, p95 and worst (and how many).
nlohmann::json spread(const std::vector<float>& values, bool with_count = true) {
  nlohmann::json out = {
      {"median", percentile(values, 0.5)}, {"p95", percentile(values, 0.95)}, {"worst", percentile(values, 1.0)}};
  if (with_count) out["count"] = values.size();
  return out;
}

}  // namespace

nlohmann::json performance_figures(const PerformanceStats& stats, const Document& document) {
  const PerformanceStats& s = stats;
  nlohmann::json out = {
      {"frames", s.frames},
      {"idle_waits", s.idle_waits},
      {"busy_frame_ms", spread(s.frame_ms)},
      {"busy_frame_cpu_ms", spread(s.frame_cpu_ms, false)},
      {"latency_ms", spread(s.latency_ms)},
      {"recompute_ms",
       {{"recognition", document.scene().recognition_ms}, {"synthesis", document.scene().synthesis_ms}}},
      {"motion_points", document.scene().motion.points.size()}};
  // The frames drawn while the pen was down, each phase over them, and the slowest of them phase by
  // phase: where a hitch while drawing comes from.
  std::vector<size_t> drawing;
  for (size_t k = 0; k < s.frame_ms.size() && k < s.phase_ms.size() && k < s.frame_drawing.size(); ++k)
    if (s.frame_drawing[k]) drawing.push_back(k);
  std::vector<float> drawing_ms;
  for (size_t k : drawing) drawing_ms.push_back(s.frame_ms[k]);
  out["drawing_frame_ms"] = spread(drawing_ms);
  out["drawing_frame_ms"]["over_50"] =
      std::count_if(drawing_ms.begin(), drawing_ms.end(), [](float ms) { return ms > 50; });
  auto by_phase = [&](const std::vector<FramePhaseMs>& per_frame) {
    nlohmann::json phases = nlohmann::json::object();
    for (size_t p = 0; p < size_t(FramePhase::count); ++p) {
      std::vector<float> values;
      for (size_t k : drawing)
        if (k < per_frame.size()) values.push_back(per_frame[k][p]);
      phases[kFramePhaseNames[p]] = spread(values, false);
    }
    return phases;
  };
  // The slowest drawing frame by a measure, with its phases in wall and main-thread CPU time and
  // the main thread's run-queue wait.
  auto slowest = [&](auto&& measure) {
    nlohmann::json worst = nlohmann::json::object();
    if (drawing.empty()) return worst;
    size_t k =
        *std::max_element(drawing.begin(), drawing.end(), [&](size_t a, size_t b) { return measure(a) < measure(b); });
    worst["ms"] = s.frame_ms[k];
    for (size_t p = 0; p < size_t(FramePhase::count); ++p) {
      worst["wall"][kFramePhaseNames[p]] = s.phase_ms[k][p];
      if (k < s.phase_cpu_ms.size()) worst["cpu"][kFramePhaseNames[p]] = s.phase_cpu_ms[k][p];
      if (k < s.phase_queue_ms.size()) worst["queue"][kFramePhaseNames[p]] = s.phase_queue_ms[k][p];
    }
    return worst;
  };
  auto thread_cpu = [&](size_t k) {
    float sum = 0;
    if (k < s.phase_cpu_ms.size())
      for (float ms : s.phase_cpu_ms[k]) sum += ms;
    return sum;
  };
  out["drawing_phase_ms"] = by_phase(s.phase_ms);
  out["drawing_phase_cpu_ms"] = by_phase(s.phase_cpu_ms);
  out["drawing_phase_queue_ms"] = by_phase(s.phase_queue_ms);
  out["worst_drawing_frame"] = slowest([&](size_t k) { return s.frame_ms[k]; });
  out["worst_drawing_frame_by_cpu"] = slowest(thread_cpu);
  out["stats_write_ms"] = s.stats_write_ms;
  // Sketch milliseconds from each gesture's end to the live animation playing it.
  std::vector<float> starts;
  for (double d : document.live_start_delays()) starts.push_back(float(1000 * d));
  out["live_start_ms"] = {{"count", starts.size()},
                          {"median", percentile(starts, 0.5)},
                          {"p90", percentile(starts, 0.9)},
                          {"worst", percentile(starts, 1.0)}};
  return out;
}

}  // namespace doodle::editor
