// Loads motion plugins (shared modules) and collects what they register; refuses broken ones
// with a message naming the file and the reason.
#pragma once
#include <doodle/recognizer.hpp>
#include <doodle/vocabulary.hpp>

#include <string>
#include <vector>

namespace doodle {

struct PluginLoadResult {
  std::vector<std::shared_ptr<const RegisteredMotion>> motions;
  std::vector<Diagnostic> errors;
  std::string path;  // the module that was loaded, empty when none
};

// Finds <name>.so on the plugin search path: the module's path, or an error that says where it
// was looked for. `name` must be a valid name (is_valid_name).
Result<std::string> find_plugin_module(const std::string& name);
// Whether `path` (made canonical) lies directly in one of `folders` (canonical, as the search
// paths give them): how a bundled vocabulary or plugin is told from a user's.
bool lies_directly_in(const std::string& path, const std::vector<std::string>& folders);
// Whether a module lies in one of the bundled plugin folders (our own code).
bool is_bundled_plugin(const std::string& module_path);
// Loads a module found by find_plugin_module. Motions whose names are in `taken` are refused as
// duplicates.
PluginLoadResult load_plugin_file(const std::string& path, const std::vector<std::string>& taken);

}  // namespace doodle
