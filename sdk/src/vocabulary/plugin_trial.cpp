// A plugin's trial run: before a process trusts a module, a forked child loads it, runs its init,
// every registered motion's identify on a few test gestures and its deinit, and reports each call
// and then its success on a pipe. A crash, a hang or an exit without the report refuses the plugin, named
// with its module and the call that was running, and the parent never ran any of its code.
#include <doodle/plugin_calls.hpp>
#include <doodle/recognition_thresholds.hpp>

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <mutex>
#include <sstream>
#include <thread>

#include "vocabulary/plugin_host.hpp"

namespace doodle {
namespace {

constexpr char kPassed[] = "OK\n";
constexpr char kUnknownThreshold[] = "T ";  // a report line naming a threshold recognition lacks
// The most the parent reads of the report: a plugin can write on the pipe it inherits, and one that
// writes more is refused instead of read on until the deadline.
constexpr size_t kMaxReport = 1 << 16;

// A few ordinary words, as the recognizer would measure them: a walking step, a jump arc, a front
// flip (one loop at the top), a straight stroke along the ground. Every motion is asked about
// every one of them, whatever its expression: each plugin must answer any gesture.
std::vector<doodle_gesture> trial_gestures() {
  auto arc = [](const char* word, double length, double height, int loops, const char* previous) {
    doodle_gesture g{};
    g.struct_size = sizeof(doodle_gesture);
    g.word = word;
    g.t0 = 0, g.t1 = 0.2 + length, g.t_apex = 0.5 * g.t1;
    g.start_x = 0, g.end_x = length, g.apex_x = 0.5 * length, g.apex_y = height;
    g.height = height, g.length = length, g.alpha = 0.5, g.direction = 1;
    g.loops = loops, g.clockwise_loops = loops, g.clockwise_measure = loops;
    g.straight_tokens = height > 0 ? 0 : 1;
    g.pause_after = 0.1, g.feet_together = 1, g.previous = previous;
    g.turning_runs = height > 0 ? 1 : 0, g.turning = height > 0 ? 0.5 + loops : 0;
    return g;
  };
  return {arc("ab", 0.5, 0.15, 0, ""), arc("ab", 1.2, 0.8, 0, "walk"), arc("aab", 1.0, 1.1, 1, "jump"),
          arc("h", 0.4, 0.0, 0, "stand")};
}

// A threshold name as a message may show it: at most 64 of letters, digits, '_' and '-', any other
// byte a '?'. The name comes from a plugin's string in the child and from the pipe in the parent
// (where the plugin may have written lines of its own): neither is trusted to be short or printable.
std::string printable_threshold_name(std::string_view name) {
  std::string shown;
  for (size_t i = 0; i < name.size() && name[i] && i < 64; ++i)
    shown += std::isalnum(static_cast<unsigned char>(name[i])) || name[i] == '_' || name[i] == '-' ? name[i] : '?';
  return shown;
}

// Recognition's default thresholds, by name, as plugins read them; the names asked for that are
// not among them are kept, so that the loader can warn the plugin's author.
struct TrialThresholds {
  std::map<std::string, double, std::less<>> values;
  mutable std::set<std::string, std::less<>> unknown;
  static double get(const void* context, const char* name, double fallback) {
    if (!name) return fallback;
    const auto* self = static_cast<const TrialThresholds*>(context);
    auto it = self->values.find(std::string_view(name));
    if (it != self->values.end()) return it->second;
    if (self->unknown.size() < kMaxUnknownThresholds) self->unknown.insert(printable_threshold_name(name));
    return fallback;
  }
};

[[noreturn]] void run_trial_child(int report_fd, const std::string& path, PluginAbi host, int fd) {
  report_plugin_calls_to(report_fd);
  // What the plugin prints during its trial is not the user's business; its real run shows it.
  if (int null = ::open("/dev/null", O_WRONLY); null >= 0) {
    ::dup2(null, 1);
    ::dup2(null, 2);
  }
  PluginLoadResult loaded = load_plugin_module(path, {}, host, fd);  // fd: inherited across fork
  TrialThresholds thresholds;
  const RecognitionThresholds defaults;
  for (const RecognitionThresholdName& named : recognition_threshold_table())
    thresholds.values.emplace(named.name, named.of(defaults));
  const doodle_thresholds view{sizeof(doodle_thresholds), &thresholds, &TrialThresholds::get};
  for (const auto& motion : loaded.motions)
    for (const doodle_gesture& gesture : trial_gestures()) {
      doodle_identification out{sizeof(doodle_identification), gesture.height, gesture.loops, 0, 0, nullptr};
      motion->identify(motion->user, &gesture, &view, &out);
    }
  loaded = PluginLoadResult{};  // the last holder goes: deinit runs, as after a real load
  std::string unknown;
  for (const std::string& name : thresholds.unknown) unknown += kUnknownThreshold + name + "\n";
  if (!unknown.empty() && ::write(report_fd, unknown.data(), unknown.size()) != ssize_t(unknown.size())) ::_exit(1);
  ssize_t written = ::write(report_fd, kPassed, sizeof kPassed - 1);
  ::_exit(written == ssize_t(sizeof kPassed - 1) ? 0 : 1);
}

// The longest call text a refusal quotes: a plugin may forge the lines that announce its calls.
constexpr size_t kMaxCallText = 160;

// The last call the child announced ("in identify of motion 'y'"), or where it was otherwise.
std::string last_call(const std::string& report) {
  std::string call = "before its first call";
  std::istringstream lines(report);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("C ", 0) == 0) call = line.substr(2, kMaxCallText);
  return call;
}

// The thresholds the child reported its motions asked for and recognition lacks, held to what the
// child itself reports (printable_threshold_name, at most kMaxUnknownThresholds, each once): the
// plugin may have written lines of its own on the pipe.
std::vector<std::string> unknown_thresholds(const std::string& report) {
  std::set<std::string, std::less<>> names;
  std::istringstream lines(report);
  for (std::string line; std::getline(lines, line) && names.size() < kMaxUnknownThresholds;)
    if (line.rfind(kUnknownThreshold, 0) == 0) {
      std::string name = printable_threshold_name(std::string_view(line).substr(sizeof kUnknownThreshold - 1));
      if (!name.empty()) names.insert(std::move(name));
    }
  return {names.begin(), names.end()};
}

std::string seconds_text(double seconds) {
  std::ostringstream out;
  out << seconds;
  return out.str();
}

PluginTrial refused(Diagnostic why) { return {std::move(why), {}}; }

// Runs the trial.
PluginTrial run_trial(const std::string& path, PluginAbi host, int fd) {
  const std::string label = plugin_label(path);
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0)
    return refused(make_error(path, label + " could not be tried (no pipe: " + std::strerror(errno) + "), so it is not loaded"));
  pid_t child = ::fork();
  if (child < 0) {
    ::close(pipe_fds[0]);
    ::close(pipe_fds[1]);
    return refused(make_error(path, label + " could not be tried (fork: " + std::strerror(errno) + "), so it is not loaded"));
  }
  if (child == 0) {
    ::close(pipe_fds[0]);
    run_trial_child(pipe_fds[1], path, host, fd);
  }
  ::close(pipe_fds[1]);
  using clock = std::chrono::steady_clock;
  const auto deadline = clock::now() + std::chrono::duration<double>(kPluginTrialSeconds);
  auto ms_left = [&] {
    return int(std::chrono::duration_cast<std::chrono::milliseconds>(deadline - clock::now()).count());
  };
  std::string report;
  bool passed = false, flooded = false;
  while (!passed && !flooded) {
    int left = ms_left();
    if (left <= 0) break;
    pollfd readable{pipe_fds[0], POLLIN, 0};
    int ready = ::poll(&readable, 1, left);
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) break;
    char buffer[4096];
    ssize_t n = ::read(pipe_fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // end of file: the child closed it or died
    report.append(buffer, size_t(n));
    flooded = report.size() > kMaxReport;
    passed = !flooded && report.size() >= sizeof kPassed - 1 &&
             report.compare(report.size() - (sizeof kPassed - 1), sizeof kPassed - 1, kPassed) == 0;
  }
  ::close(pipe_fds[0]);
  // The child exits right after its report; one that closed the pipe and went on is waited for
  // until the deadline, then stopped.
  int status = 0;
  bool stopped = false;
  while (true) {
    pid_t done = ::waitpid(child, &status, WNOHANG);
    if (done == child) break;
    if (done < 0 && errno != EINTR) return refused(make_error(path, label + " could not be tried (waitpid failed)"));
    if (ms_left() <= 0 || flooded) {
      ::kill(child, SIGKILL);
      while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {}
      stopped = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  const std::string call = last_call(report);
  if (flooded)
    return refused(make_error(path, label + " wrote more than " + std::to_string(kMaxReport) +
                                        " bytes on its trial run's report pipe (stopped " + call +
                                        "), so it is not loaded"));
  if (stopped)
    return refused(make_error(path, label + " did not finish its trial run within " + seconds_text(kPluginTrialSeconds) +
                                " s (stopped " + call + "), so it is not loaded"));
  if (WIFSIGNALED(status))
    return refused(make_error(path, label + " crashed with " + signal_name(WTERMSIG(status)) + " " + call +
                                " during its trial run, so it is not loaded"));
  if (!passed || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return refused(make_error(path, label + " exited (status " +
                                        std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ") " + call +
                                        " during its trial run without finishing it, so it is not loaded"));
  return {std::nullopt, unknown_thresholds(report)};
}

}  // namespace

PluginTrial run_plugin_trial(const std::string& path, PluginAbi host, int fd) {
  // A module tried once is not tried again while it is the same file.
  struct stat info{};
  if ((fd >= 0 ? ::fstat(fd, &info) : ::stat(path.c_str(), &info)) != 0) return {};  // dlopen will say why
  std::ostringstream key;
  key << path << '\n' << info.st_dev << ':' << info.st_ino << '\n' << info.st_size << '\n' << info.st_mtim.tv_sec << '.' << info.st_mtim.tv_nsec << '\n'
      << host.major << '.' << host.minor;
  static std::mutex mutex;
  static std::map<std::string, PluginTrial> tried;
  {
    std::lock_guard lock(mutex);
    if (auto it = tried.find(key.str()); it != tried.end()) return it->second;
  }
  PluginTrial verdict = run_trial(path, host, fd);
  std::lock_guard lock(mutex);
  tried.emplace(key.str(), verdict);
  return verdict;
}

}  // namespace doodle
