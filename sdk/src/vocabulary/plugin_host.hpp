// Loads motion plugins (shared modules) and collects what they register; refuses broken ones
// with a message naming the file and the reason.
#pragma once
#include <doodle/plugin.h>
#include <doodle/recognizer.hpp>
#include <doodle/vocabulary.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace doodle {

struct PluginLoadResult {
  std::vector<std::shared_ptr<const RegisteredMotion>> motions;
  std::vector<Diagnostic> errors;
  std::vector<PluginMessage> messages;  // what the plugin logged while it loaded, refused or not
  std::shared_ptr<LoadedPlugin> plugin; // set when init succeeded: deinit runs when it goes
  std::string path;  // the module that was loaded, empty when none
};

// A plugin ABI version. The host is the one this build of doodle has; the plugin host's tests
// pass another to load a module as a host of another minor would.
struct PluginAbi {
  uint32_t major = DOODLE_PLUGIN_ABI_MAJOR;
  uint32_t minor = DOODLE_PLUGIN_ABI_MINOR;
};

// A motion's name as a plugin or a rules file may register it: a lower_case identifier, under 64.
bool is_motion_name(const char* name);

// Finds <name>.so on the plugin search path: the module's path, or an error that says where it
// was looked for. `name` must be a valid name (is_valid_name).
Result<std::string> find_plugin_module(const std::string& name);
// Whether `path` (made canonical) lies directly in one of `folders` (canonical, as the search
// paths give them): how a bundled vocabulary or plugin is told from a user's.
bool lies_directly_in(const std::string& path, const std::vector<std::string>& folders);
// Whether a module lies in one of the bundled plugin folders (our own code).
bool is_bundled_plugin(const std::string& module_path);
// A module file opened once (read-only, close-on-exec, refused unless a regular file) for all that
// follows: its approval hashes the bytes of this descriptor (module_is_approved), and its trial
// child and dlopen load it as /proc/self/fd/N (load_plugin_module), so that a file replaced after it
// was checked (a probe swapped one between the hash and dlopen) is never what runs.
class ModuleFile {
 public:
  // Errors are located at `path`: "cannot open: ..." or "is not a regular file".
  static Result<ModuleFile> open(const std::string& path);
  ModuleFile(ModuleFile&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  ModuleFile& operator=(ModuleFile&& other) noexcept;
  ModuleFile(const ModuleFile&) = delete;
  ModuleFile& operator=(const ModuleFile&) = delete;
  ~ModuleFile();
  int fd() const { return fd_; }

 private:
  explicit ModuleFile(int fd) : fd_(fd) {}
  int fd_ = -1;
};
// plugin_is_approved for the module at `path` open as `fd`, its bytes hashed from the descriptor.
bool module_is_approved(const std::string& path, int fd);

// Loads a module found by find_plugin_module, once its trial run passed (run_plugin_trial). Fails (in `errors`, where = the module) when it
// cannot be opened, lacks the entry symbol, is of another ABI major or a newer minor than `host`,
// has no init or its init refuses, or its trial run crashed, hung or exited; each registration that is refused is listed and the others
// kept. Motions whose names are in `taken` are refused as duplicates.
// With `fd` (a ModuleFile's), the trial and the load read the module from it, not from `path`.
PluginLoadResult load_plugin_file(const std::string& path, const std::vector<std::string>& taken,
                                  PluginAbi host = {}, int fd = -1);

// "plugin 'x' (/path/x.so)": a plugin named by its file's stem (its name in vocabulary.json) and
// its module, as crash reports and trial refusals name it.
std::string plugin_label(const std::string& module_path);

// load_plugin_file without the trial run: what the trial child itself runs.
PluginLoadResult load_plugin_module(const std::string& path, const std::vector<std::string>& taken,
                                    PluginAbi host = {}, int fd = -1);

// How long a plugin's trial run (loading its module, init, and every motion's identify on a few
// test gestures) may take before it counts as hung and is stopped. Honest plugins take
// milliseconds; the limit only has to tell a loop from slow code.
constexpr double kPluginTrialSeconds = 2.0;

// Loads the module in a short-lived child process (fork) that runs init, every registered
// motion's identify on the trial gestures, and deinit, and reports each call, then its success,
// on a pipe.
// `refusal` is empty when it passed; else why the plugin is refused (where = the module): it
// crashed (the signal and the call), it hung (stopped after kPluginTrialSeconds) or it exited
// without reporting success. `unknown_thresholds`: names its motions asked for that recognition
// has no threshold of (a misspelling reads NaN), at most kMaxUnknownThresholds of them. A result
// is kept per (path, size, modification time) for the process.
struct PluginTrial {
  std::optional<Diagnostic> refusal;
  std::vector<std::string> unknown_thresholds;
};
constexpr size_t kMaxUnknownThresholds = 16;
PluginTrial run_plugin_trial(const std::string& path, PluginAbi host = {}, int fd = -1);

// In the trial child: announce every plugin call on `fd` (plugin_calls.cpp), and let crash
// signals kill the child plainly.
void report_plugin_calls_to(int fd);

}  // namespace doodle
