// dlopen-based plugin host: the ABI version is checked before anything else is touched; every
// registration is validated (name, expression, callback, duplicates) before it is accepted.
#include "vocabulary/plugin_host.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <mutex>

namespace doodle {
namespace fs = std::filesystem;
namespace {

struct Registration {
  std::string plugin_name;
  std::string path;
  const std::vector<std::string>* taken;
  std::vector<std::shared_ptr<const RegisteredMotion>> motions;
  std::vector<Diagnostic> errors;
};

bool valid_name(const char* name) {
  if (!name || !*name) return false;
  for (const char* c = name; *c; ++c)
    if (!(std::islower(static_cast<unsigned char>(*c)) || std::isdigit(static_cast<unsigned char>(*c)) || *c == '_'))
      return false;
  return std::strlen(name) < 64;
}

int register_motion(void* host_data, const doodle_motion_desc* desc) {
  auto& reg = *static_cast<Registration*>(host_data);
  auto refuse = [&](const std::string& why) {
    reg.errors.push_back(make_error(reg.path, why));
    return 1;
  };
  if (!desc) return refuse("registered a null motion");
  if (desc->struct_size < sizeof(doodle_motion_desc))
    return refuse("motion description too small (built against an older header?)");
  if (!valid_name(desc->name))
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
  motion->plugin = reg.plugin_name;
  motion->expression = desc->expression;
  motion->program = desc->program && *desc->program ? desc->program : name;
  motion->summary = desc->summary ? desc->summary : "";
  motion->has_backward = desc->has_backward != 0;
  motion->priority = desc->priority;
  motion->identify = desc->identify;
  motion->user = desc->user;
  motion->regex = std::move(regex.value());
  reg.motions.push_back(std::move(motion));
  return 0;
}

void log_message(void* host_data, const char* message) {
  auto& reg = *static_cast<Registration*>(host_data);
  (void)reg;
  (void)message;  // plugins' informational logs are not errors; the editor's log panel shows them later
}

}  // namespace

PluginLoadResult load_plugin_file(const std::string& path, const std::vector<std::string>& taken) {
  PluginLoadResult result;
  // Modules stay loaded for the life of the process: their callbacks are referenced by motions.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    result.errors.push_back(make_error(path, std::string("cannot load: ") + (why ? why : "unknown reason")));
    return result;
  }
  auto entry_fn = reinterpret_cast<doodle_plugin_entry_fn>(dlsym(handle, DOODLE_PLUGIN_ENTRY_SYMBOL));
  if (!entry_fn) {
    result.errors.push_back(make_error(path, "missing symbol " DOODLE_PLUGIN_ENTRY_SYMBOL " (not a doodle plugin)"));
    return result;
  }
  const doodle_plugin_descriptor* entry = entry_fn();
  if (!entry) {
    result.errors.push_back(make_error(path, DOODLE_PLUGIN_ENTRY_SYMBOL "() returned null"));
    return result;
  }
  if (entry->abi_version != DOODLE_PLUGIN_ABI_VERSION) {
    result.errors.push_back(make_error(path, "plugin ABI version " + std::to_string(entry->abi_version) +
                                                 ", this doodle needs " + std::to_string(DOODLE_PLUGIN_ABI_VERSION)));
    return result;
  }
  if (!entry->init) {
    result.errors.push_back(make_error(path, "plugin has no init function"));
    return result;
  }
  Registration reg;
  reg.plugin_name = entry->name && *entry->name ? entry->name : fs::path(path).stem().string();
  reg.path = path;
  reg.taken = &taken;
  doodle_host host{DOODLE_PLUGIN_ABI_VERSION, &reg, &register_motion, &log_message};
  if (int status = entry->init(&host); status != 0) {
    reg.errors.push_back(make_error(path, "plugin init refused to load (status " + std::to_string(status) + ")"));
    result.errors = std::move(reg.errors);
    return result;
  }
  result.motions = std::move(reg.motions);
  result.errors = std::move(reg.errors);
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
