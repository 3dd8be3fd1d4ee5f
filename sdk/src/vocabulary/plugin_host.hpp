// Loads motion plugins (shared modules) and collects what they register; refuses broken ones
// with a message naming the file and the reason.
#pragma once
#include <doodle/plugin.h>
#include <doodle/recognizer.hpp>
#include <doodle/vocabulary.hpp>

#include <cstdint>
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

// Finds <name>.so on the plugin search path: the module's path, or an error that says where it
// was looked for. `name` must be a valid name (is_valid_name).
Result<std::string> find_plugin_module(const std::string& name);
// Whether `path` (made canonical) lies directly in one of `folders` (canonical, as the search
// paths give them): how a bundled vocabulary or plugin is told from a user's.
bool lies_directly_in(const std::string& path, const std::vector<std::string>& folders);
// Whether a module lies in one of the bundled plugin folders (our own code).
bool is_bundled_plugin(const std::string& module_path);
// Loads a module found by find_plugin_module. Fails (in `errors`, where = the module) when it
// cannot be opened, lacks the entry symbol, is of another ABI major or a newer minor than `host`,
// has no init or its init refuses; each registration that is refused is listed and the others
// kept. Motions whose names are in `taken` are refused as duplicates.
PluginLoadResult load_plugin_file(const std::string& path, const std::vector<std::string>& taken,
                                  PluginAbi host = {});

}  // namespace doodle
