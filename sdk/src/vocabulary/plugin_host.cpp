// dlopen-based plugin host: the ABI version is checked before anything else is touched; every
// registration is validated (name, expression, callback, duplicates) before it is accepted; what
// a plugin logs is kept for the vocabulary, and its deinit runs once nothing can call it any more.
// Every call into the plugin is marked (PluginCallScope), so a crash names the plugin and call.
#include "vocabulary/plugin_host.hpp"

#include <doodle/plugin_calls.hpp>
#include <doodle/printable_text.hpp>

#include <dlfcn.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>

namespace doodle {
namespace fs = std::filesystem;

namespace {

// A plugin is trusted code, but an honest one that logs in a loop must not fill the memory of a
// vocabulary that is kept for the whole session: a bound on what is kept of its messages.
constexpr size_t kMaxPluginMessages = 64;
constexpr size_t kMaxPluginMessageLength = 1000;

// What one plugin's init registers, while it runs.
struct Registration {
  std::string path;
  const std::vector<std::string>* taken;
  std::vector<std::shared_ptr<RegisteredMotion>> motions;
  std::vector<Diagnostic> errors;
  std::vector<PluginMessage> messages;
};

// A registered motion's identify as the plugin gave it, called through guarded_identify so that
// the call is marked while it runs.
struct GuardedMotion {
  doodle_identify_fn identify;
  void* user;
  std::string call_text;  // "in identify of motion 'y'"
  PluginCall call;
};

}  // namespace

// "plugin 'x' (/path/x.so)": how crash reports and trial refusals name a plugin, by the name the
// vocabulary gives it (its file's stem) and its module. Printable already (a newline in a plugin
// folder's name stays escaped): the crash handler writes it as it is, without escaping anything.
std::string plugin_label(const std::string& path) {
  return printable_line("plugin '" + fs::path(path).stem().string() + "' (" + path + ")");
}

// Owns the doodle_host handed to the plugin (its address is what the plugin may keep until deinit
// returns) and calls deinit once, when the last vocabulary, copy or motion holding it lets go.
struct LoadedPlugin {
  std::string name, path;
  const doodle_plugin_descriptor* entry = nullptr;
  doodle_host host{};
  std::mutex mutex;                    // log may be called from any thread
  Registration* loading = nullptr;     // while init runs: where registrations and messages go
  bool initialized = false;            // init returned 0: deinit is owed
  std::string label;                   // plugin_label(path), for the call marks
  PluginCall init_call, deinit_call;
  std::vector<std::unique_ptr<GuardedMotion>> guards;  // one per registered motion
  ~LoadedPlugin();
};

bool is_motion_name(const char* name) {
  if (!name || !*name) return false;
  for (const char* c = name; *c; ++c)
    if (!(std::islower(static_cast<unsigned char>(*c)) || std::isdigit(static_cast<unsigned char>(*c)) || *c == '_'))
      return false;
  return std::strlen(name) < 64;
}

namespace {

LoadedPlugin& plugin_of(void* host_data) { return *static_cast<LoadedPlugin*>(host_data); }

int guarded_identify(void* user, const doodle_gesture* gesture, const doodle_thresholds* thresholds,
                     doodle_identification* out) {
  const auto& guard = *static_cast<const GuardedMotion*>(user);
  PluginCallScope running(guard.call);
  return guard.identify(guard.user, gesture, thresholds, out);
}

// One line of bounded length: the CLI prints each message on one line.
std::string one_line(const char* text) {
  if (!text) return "(null message)";
  std::string line(text, strnlen(text, kMaxPluginMessageLength + 1));
  if (line.size() > kMaxPluginMessageLength) line = line.substr(0, kMaxPluginMessageLength) + "...";
  for (char& c : line)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  return line;
}

// Kept for the vocabulary while the plugin loads; afterwards (from identify or deinit) the
// vocabulary is in use and cannot take it, so it goes to stderr, where the CLI prints the others.
void add_message(LoadedPlugin& plugin, PluginMessage::Severity severity, const char* text) {
  PluginMessage message{plugin.name, plugin.path, severity, one_line(text)};
  std::lock_guard lock(plugin.mutex);
  if (!plugin.loading) {
    std::fprintf(stderr, "doodle: %s\n", printable_line(message.line()).c_str());
    return;
  }
  auto& kept = plugin.loading->messages;
  if (kept.size() < kMaxPluginMessages) kept.push_back(std::move(message));
  else if (kept.size() == kMaxPluginMessages)
    kept.push_back({plugin.name, plugin.path, PluginMessage::Severity::warning,
                    "more than " + std::to_string(kMaxPluginMessages) + " messages; the rest are dropped"});
}

int register_motion(void* host_data, const doodle_motion_desc* desc) {
  LoadedPlugin& plugin = plugin_of(host_data);
  std::lock_guard lock(plugin.mutex);
  if (!plugin.loading) {
    std::fprintf(stderr, "doodle: %s: register_motion after init returned: refused\n",
                 printable_line(plugin.path).c_str());
    return 1;
  }
  Registration& reg = *plugin.loading;
  auto refuse = [&](const std::string& why) {
    reg.errors.push_back(make_error(reg.path, why));
    return 1;
  };
  if (!desc) return refuse("registered a null motion");
  // Every field up to summary is there in every plugin of this major; later ones are read only
  // where the plugin's struct_size covers them.
  if (!DOODLE_HAS_FIELD(desc, doodle_motion_desc, summary))
    return refuse("motion description too small (struct_size " + std::to_string(desc->struct_size) +
                  ", at least " + std::to_string(sizeof(doodle_motion_desc)) + ")");
  if (!is_motion_name(desc->name))
    return refuse(std::string("motion name '") + (desc->name ? desc->name : "(null)") +
                  "' is not a lower_case identifier");
  std::string name = desc->name;
  auto taken = [&](const std::string& n) {
    if (std::find(reg.taken->begin(), reg.taken->end(), n) != reg.taken->end()) return true;
    return std::any_of(reg.motions.begin(), reg.motions.end(), [&](auto& m) { return m->name == n; });
  };
  if (taken(name)) return refuse("motion '" + name + "': duplicate name (another plugin registered it first)");
  if (!desc->identify) return refuse("motion '" + name + "': no identify callback");
  if (!desc->expression) return refuse("motion '" + name + "': no token expression");
  auto regex = TokenRegex::compile(desc->expression);
  if (!regex) return refuse("motion '" + name + "': " + regex.error().text());
  auto motion = std::make_shared<RegisteredMotion>();
  motion->name = name;
  motion->plugin = plugin.name;
  motion->expression = desc->expression;
  motion->program = desc->program && *desc->program ? desc->program : name;
  motion->summary = desc->summary ? desc->summary : "";
  motion->has_backward = desc->has_backward != 0;
  motion->priority = desc->priority;
  auto& guard = *plugin.guards.emplace_back(
      new GuardedMotion{desc->identify, desc->user, "in identify of motion '" + name + "'", {}});
  guard.call = PluginCall{plugin.label.c_str(), guard.call_text.c_str()};
  motion->identify = &guarded_identify;
  motion->user = &guard;
  motion->regex = std::move(regex.value());
  reg.motions.push_back(std::move(motion));
  return 0;
}

void log_message(void* host_data, const char* message) {
  add_message(plugin_of(host_data), PluginMessage::Severity::info, message);
}

void log_with_severity(const doodle_host* host, uint32_t severity, const char* message) {
  if (!host) return;
  // A severity from a newer header than this host's is shown as the plainest.
  add_message(plugin_of(host->host_data),
              severity == DOODLE_LOG_ERROR     ? PluginMessage::Severity::error
              : severity == DOODLE_LOG_WARNING ? PluginMessage::Severity::warning
                                               : PluginMessage::Severity::info,
              message);
}

const void* get_extension(const doodle_host* host, const char* id) {
  static const doodle_host_log log_extension{sizeof(doodle_host_log), &log_with_severity};
  if (!host || !id) return nullptr;
  if (std::strcmp(id, DOODLE_EXTENSION_LOG) == 0) return &log_extension;
  return nullptr;
}

std::string abi_text(uint32_t major, uint32_t minor) { return std::to_string(major) + "." + std::to_string(minor); }

// Refuses a plugin of another major or a newer minor. The minor of another major is never read:
// a descriptor of major 1 ends before it.
std::optional<Diagnostic> incompatible_abi(const std::string& path, const doodle_plugin_descriptor& entry,
                                           PluginAbi host) {
  std::string ours = "this doodle's is " + abi_text(host.major, host.minor);
  if (entry.abi_version != host.major)
    return make_error(path, "built for plugin ABI " + std::to_string(entry.abi_version) + ", " + ours +
                                ": a plugin loads only in a host of its major (rebuild it against this "
                                "doodle's doodle/plugin.h)");
  if (!doodle_plugin_abi_is_compatible(host.major, host.minor, entry.abi_version, entry.abi_minor))
    return make_error(path, "built for plugin ABI " + abi_text(entry.abi_version, entry.abi_minor) + ", " + ours +
                                ": it needs a newer doodle (a plugin loads in a host of its major with "
                                "the same minor or a newer one)");
  return std::nullopt;
}

}  // namespace

LoadedPlugin::~LoadedPlugin() {
  if (!initialized || !entry->deinit) return;
  PluginCallScope running(deinit_call);
  entry->deinit(&host);
}

std::string PluginMessage::line() const {
  const char* label = severity == Severity::error ? "error: " : severity == Severity::warning ? "warning: " : "";
  return "plugin " + plugin + ": " + label + text;
}

Result<ModuleFile> ModuleFile::open(const std::string& path) {
  // Non-blocking: a FIFO put where the module was would block the open until a writer came.
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (fd < 0) return make_error(path, std::string("cannot open: ") + std::strerror(errno));
  ModuleFile file(fd);
  struct stat info {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) return make_error(path, "is not a regular file");
  return file;
}

ModuleFile& ModuleFile::operator=(ModuleFile&& other) noexcept {
  std::swap(fd_, other.fd_);
  return *this;
}

ModuleFile::~ModuleFile() {
  if (fd_ >= 0) ::close(fd_);
}

namespace {

// dlopen of the module at `path`, from `fd` where one is given and /proc shows it (Linux): the
// bytes loaded are those the approval hashed, whatever the path names by now.
void* open_module(const std::string& path, int fd) {
  if (fd < 0) return dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  struct stat info {};
  if (::fstat(fd, &info) != 0) return nullptr;
  // dlopen knows a module by every name it was given, and "/proc/self/fd/N" names whatever N is
  // when it is next opened: once given, a name's descriptor stays open for the life of the process
  // (modules are never unloaded), one per module file, which is opened by it only once.
  static std::mutex mutex;
  static std::map<std::pair<dev_t, ino_t>, void*> loaded;
  std::lock_guard lock(mutex);
  if (auto it = loaded.find({info.st_dev, info.st_ino}); it != loaded.end()) return it->second;
  int held = ::fcntl(fd, F_DUPFD_CLOEXEC, 0);
  if (held < 0) return nullptr;
  std::string name = "/proc/self/fd/" + std::to_string(held);
  if (::access(name.c_str(), R_OK) != 0) {
    ::close(held);
    return dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);  // no /proc: the path, as before
  }
  void* handle = dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    ::close(held);  // a failed dlopen keeps no name
    return nullptr;
  }
  loaded.emplace(std::pair{info.st_dev, info.st_ino}, handle);
  return handle;
}

// dlerror's text with the descriptor's name the module was opened by (open_module) put back to
// the module's path, which is what the user knows.
std::string with_module_path(std::string why, const std::string& path) {
  const std::string fd_name = "/proc/self/fd/";
  for (size_t at = why.find(fd_name); at != std::string::npos; at = why.find(fd_name, at + path.size())) {
    size_t end = at + fd_name.size();
    while (end < why.size() && std::isdigit(static_cast<unsigned char>(why[end]))) ++end;
    why.replace(at, end - at, path);
  }
  return why;
}

}  // namespace

PluginLoadResult load_plugin_file(const std::string& path, const std::vector<std::string>& taken, PluginAbi host_abi,
                                  int fd) {
  PluginTrial trial = run_plugin_trial(path, host_abi, fd);
  if (trial.refusal) {
    PluginLoadResult result;
    result.errors.push_back(std::move(*trial.refusal));
    return result;
  }
  PluginLoadResult result = load_plugin_module(path, taken, host_abi, fd);
  if (result.plugin)
    for (const std::string& name : trial.unknown_thresholds)
      result.messages.push_back({result.plugin->name, path, PluginMessage::Severity::warning,
                                 "reads the threshold '" + name +
                                     "', which recognition does not have (`doodle vocab show` lists those it has): "
                                     "it gets the plugin's fallback"});
  return result;
}

PluginLoadResult load_plugin_module(const std::string& path, const std::vector<std::string>& taken, PluginAbi host_abi,
                                    int fd) {
  PluginLoadResult result;
  const std::string label = plugin_label(path);
  // Modules stay loaded for the life of the process: their callbacks are referenced by motions.
  void* handle = nullptr;
  {
    const PluginCall loading{label.c_str(), "while its module was loaded"};
    PluginCallScope running(loading);
    handle = open_module(path, fd);
  }
  if (!handle) {
    const char* why = dlerror();
    result.errors.push_back(make_error(path, "cannot load: " + (why ? with_module_path(why, path) : "unknown reason")));
    return result;
  }
  auto entry_fn = reinterpret_cast<doodle_plugin_entry_fn>(dlsym(handle, DOODLE_PLUGIN_ENTRY_SYMBOL));
  if (!entry_fn) {
    result.errors.push_back(make_error(path, "missing symbol " DOODLE_PLUGIN_ENTRY_SYMBOL " (not a doodle plugin)"));
    return result;
  }
  const doodle_plugin_descriptor* entry = nullptr;
  {
    const PluginCall entering{label.c_str(), "in " DOODLE_PLUGIN_ENTRY_SYMBOL};
    PluginCallScope running(entering);
    entry = entry_fn();
  }
  if (!entry) {
    result.errors.push_back(make_error(path, DOODLE_PLUGIN_ENTRY_SYMBOL "() returned null"));
    return result;
  }
  if (auto refused = incompatible_abi(path, *entry, host_abi)) {
    result.errors.push_back(std::move(*refused));
    return result;
  }
  if (!entry->init) {
    result.errors.push_back(make_error(path, "plugin has no init function"));
    return result;
  }
  auto plugin = std::make_shared<LoadedPlugin>();
  plugin->name = entry->name && *entry->name ? entry->name : fs::path(path).stem().string();
  plugin->path = path;
  plugin->entry = entry;
  plugin->label = label;
  plugin->init_call = PluginCall{plugin->label.c_str(), "in init"};
  plugin->deinit_call = PluginCall{plugin->label.c_str(), "in deinit"};
  plugin->host = doodle_host{sizeof(doodle_host), host_abi.major, host_abi.minor, plugin.get(),
                             &register_motion, &log_message, &get_extension};
  Registration reg;
  reg.path = path;
  reg.taken = &taken;
  plugin->loading = &reg;
  int status = 0;
  {
    PluginCallScope running(plugin->init_call);
    status = entry->init(&plugin->host);
  }
  {
    std::lock_guard lock(plugin->mutex);
    plugin->loading = nullptr;
  }
  result.messages = std::move(reg.messages);
  if (status != 0) {
    reg.errors.push_back(make_error(path, "plugin init refused to load (status " + std::to_string(status) + ")"));
    result.errors = std::move(reg.errors);
    return result;
  }
  plugin->initialized = true;
  for (auto& motion : reg.motions) {
    motion->loaded_plugin = plugin;
    result.motions.push_back(std::move(motion));
  }
  result.errors = std::move(reg.errors);
  result.plugin = std::move(plugin);
  result.path = path;
  return result;
}

Result<std::string> find_plugin_module(const std::string& name) {
  std::string searched;
  for (const auto& dir : plugin_search_path()) {
    fs::path candidate = fs::path(dir) / (name + ".so");
    std::error_code error;
    if (fs::is_regular_file(candidate, error)) return candidate.string();
    searched += (searched.empty() ? "" : ":") + dir;
  }
  return make_error(name + ".so", "plugin not found on the plugin path (" +
                                      (searched.empty() ? std::string("empty") : searched) + ")");
}

bool lies_directly_in(const std::string& path, const std::vector<std::string>& folders) {
  std::error_code error;
  fs::path parent = fs::weakly_canonical(fs::path(path), error).parent_path();
  return std::any_of(folders.begin(), folders.end(), [&](const std::string& folder) { return parent == fs::path(folder); });
}

bool is_bundled_plugin(const std::string& module_path) { return lies_directly_in(module_path, bundled_plugin_dirs()); }

}  // namespace doodle
