// The ImGui editor's entry point: a GLFW window with the canvas and the panels around it.
#pragma once
#include <string>

namespace doodle::editor {

struct EditorOptions {
  std::string file;          // opened at start ("" : a new document)
  std::string record_input;  // --record LOG: the session's input log, written at exit
  std::string replay_input;  // --replay LOG: input played into the document at start
};

// Runs until the window closes; returns the process exit status.
int run_editor(const EditorOptions& options);

}  // namespace doodle::editor
