// The ImGui editor's entry point: a GLFW window with the canvas and the panels around it.
#pragma once
#include <string>
#include <vector>

namespace doodle::editor {

struct EditorOptions {
  std::string file;                          // opened at start ("" : a new document)
  std::vector<std::string> export_commands;  // subcommands of this executable the Export menu may run
};

// Runs until the window closes; returns the process exit status.
int run_editor(const EditorOptions& options);

}  // namespace doodle::editor
