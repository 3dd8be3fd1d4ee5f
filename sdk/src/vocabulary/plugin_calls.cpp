// The running-plugin-call marker, the fatal-signal handler that reports it, and the crash copy
// that handler writes. Everything the handler touches is prepared beforehand: it only reads
// pointers and calls write, open, fsync, close, rename and raise (all async-signal-safe).
#include <doodle/plugin_calls.hpp>

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>

#include "vocabulary/plugin_host.hpp"

namespace doodle {
namespace {

// Per thread: a plugin called from a worker thread is named by the handler on that thread.
thread_local const PluginCall* running_call = nullptr;
// Set only in a plugin's trial child: every call is announced on this pipe before it runs, so the
// parent can say where the child died or hung.
int trial_report_fd = -1;

constexpr int kCrashSignals[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};

const char* crash_signal_name(int signal) {
  switch (signal) {
    case SIGSEGV: return "SIGSEGV";
    case SIGBUS: return "SIGBUS";
    case SIGFPE: return "SIGFPE";
    case SIGILL: return "SIGILL";
    case SIGABRT: return "SIGABRT";
    case SIGKILL: return "SIGKILL";
    case SIGTERM: return "SIGTERM";
    case SIGTRAP: return "SIGTRAP";
    case SIGSYS: return "SIGSYS";
  }
  return nullptr;
}

void write_all(int fd, const char* text, size_t size) {
  while (size > 0) {
    ssize_t n = ::write(fd, text, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    text += n;
    size -= size_t(n);
  }
}
void write_text(int fd, const char* text) { write_all(fd, text, std::strlen(text)); }

// Two slots, so a new copy is filled while the handler may still read the published one.
struct CrashCopy {
  std::string path, temporary, bytes;
};
CrashCopy crash_copies[2];
std::atomic<int> published_copy{-1};
std::mutex crash_copy_mutex;

void write_crash_copy() {
  int slot = published_copy.load();
  if (slot < 0) return;
  const CrashCopy& copy = crash_copies[slot];
  int fd = ::open(copy.temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) return;
  write_all(fd, copy.bytes.data(), copy.bytes.size());
  bool synced = ::fsync(fd) == 0;
  ::close(fd);
  if (synced && ::rename(copy.temporary.c_str(), copy.path.c_str()) == 0) {
    write_text(2, "doodle: the unsaved drawing was kept in ");
    write_text(2, copy.path.c_str());
    write_text(2, "; the next start offers it for recovery\n");
  }
}

void on_crash_signal(int signal) {
  if (const PluginCall* call = running_call) {
    const char* name = crash_signal_name(signal);
    write_text(2, "doodle: error: ");
    write_text(2, call->plugin);
    write_text(2, " crashed with ");
    write_text(2, name ? name : "a signal");
    write_text(2, " ");
    write_text(2, call->call);
    write_text(2, "\n");
  }
  write_crash_copy();
  // SA_RESETHAND put the default action back, and SA_NODEFER lets it act now.
  ::raise(signal);
}

}  // namespace

const PluginCall* current_plugin_call() noexcept { return running_call; }

PluginCallScope::PluginCallScope(const PluginCall& call) noexcept : previous_(running_call) {
  running_call = &call;
  if (trial_report_fd >= 0) {
    // One write of less than PIPE_BUF: the parent sees whole lines only.
    char line[512];
    int n = std::snprintf(line, sizeof line, "C %s\n", call.call);
    if (n > 0) write_all(trial_report_fd, line, std::min(size_t(n), sizeof line - 1));
  }
}

PluginCallScope::~PluginCallScope() { running_call = previous_; }

void report_plugin_calls_to(int fd) {
  trial_report_fd = fd;
  // The trial child dies by the plugin's own signal: the parent reads the status, and a crash
  // handler inherited from the editor must not write its document from here.
  for (int signal : kCrashSignals) ::signal(signal, SIG_DFL);
  published_copy.store(-1);
}

void install_crash_report() {
  static std::once_flag once;
  std::call_once(once, [] {
    // An alternate stack, so that a plugin that overflows its stack is still reported.
    static char* stack = static_cast<char*>(std::malloc(1 << 16));
    if (stack) {
      stack_t alternate{};
      alternate.ss_sp = stack;
      alternate.ss_size = 1 << 16;
      ::sigaltstack(&alternate, nullptr);
    }
    struct sigaction action {};
    action.sa_handler = &on_crash_signal;
    action.sa_flags = SA_RESETHAND | SA_NODEFER | SA_ONSTACK;
    sigemptyset(&action.sa_mask);
    for (int signal : kCrashSignals) ::sigaction(signal, &action, nullptr);
  });
}

void set_crash_copy(const std::string& path, std::string bytes) {
  std::lock_guard lock(crash_copy_mutex);
  int slot = published_copy.load() == 0 ? 1 : 0;
  crash_copies[slot] = CrashCopy{path, path + ".crash-tmp", std::move(bytes)};
  published_copy.store(slot);
}

void clear_crash_copy() {
  std::lock_guard lock(crash_copy_mutex);
  published_copy.store(-1);
}

std::string signal_name(int signal) {
  const char* name = crash_signal_name(signal);
  return name ? name : "signal " + std::to_string(signal);
}

}  // namespace doodle
