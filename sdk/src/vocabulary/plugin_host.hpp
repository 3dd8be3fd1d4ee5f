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

// Finds <name>.so on the plugin search path and loads it. Motions whose names are in `taken`
// are refused as duplicates.
PluginLoadResult load_plugin(const std::string& name, const std::vector<std::string>& taken);
// Loads a module by path (used by tests for deliberately broken plugins).
PluginLoadResult load_plugin_file(const std::string& path, const std::vector<std::string>& taken);

}  // namespace doodle
