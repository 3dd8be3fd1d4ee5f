// Which plugin call is running, and what a crash says about it. The plugin host marks every call
// into a plugin (loading its module, its entry, init, identify, deinit); a fatal-signal handler
// names the one that was running when the process died, and writes the editor's crash copy.
// Process-wide by nature: a signal handler has no other way to learn what was running.
#pragma once
#include <string>

namespace doodle {

// One call into a plugin, prepared before it runs so that a signal handler only copies bytes.
struct PluginCall {
  const char* plugin = "";  // "plugin 'x' (/path/x.so)"
  const char* call = "";    // "in identify of motion 'y'"
};

// The plugin call running on this thread, or null. Async-signal-safe.
const PluginCall* current_plugin_call() noexcept;

// Marks `call` as running on this thread while it lives; nested marks restore the outer one.
class PluginCallScope {
 public:
  explicit PluginCallScope(const PluginCall& call) noexcept;
  ~PluginCallScope();
  PluginCallScope(const PluginCallScope&) = delete;
  PluginCallScope& operator=(const PluginCallScope&) = delete;

 private:
  const PluginCall* previous_;
};

// Installs handlers of SIGSEGV, SIGBUS, SIGFPE, SIGILL and SIGABRT (on an alternate stack, so a
// plugin's runaway recursion is reported too) that, with only write(2)-like calls:
//   - when a plugin call was running, write one line on stderr naming it
//     ("doodle: error: plugin 'x' (/p/x.so) crashed with SIGSEGV in identify of motion 'y'");
//   - write the crash copy, if one is set (see set_crash_copy);
//   - re-raise the signal, so the process ends as it would have (status 128 + N in a shell).
// Idempotent.
void install_crash_report();

// What the crash handler writes before the process dies: `bytes` to `path` (through a temporary
// beside it, fsynced and renamed). The editor keeps its unsaved document here, updated after each
// edit, so that a crash costs no drawing. Replaces the previous copy; from any thread.
void set_crash_copy(const std::string& path, std::string bytes);
void clear_crash_copy();

// "SIGSEGV" for SIGSEGV and the other signals a crash raises, else "signal N".
std::string signal_name(int signal);

}  // namespace doodle
