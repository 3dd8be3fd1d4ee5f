// File > Export as a child `doodle render|export` run without a shell: the sketch is saved to a
// private temporary, the child gets an argument vector (no file name can become a command), and
// its "progress N/M" lines drive the progress bar.
#pragma once
#include <doodle/sketch.hpp>

#include <functional>
#include <string>

namespace doodle::editor {

struct ExportRequest {
  std::string doodle_executable;  // the running doodle (/proc/self/exe)
  std::string command;            // "render" or "export"
  std::string out_path;           // as the user typed it
};

struct ExportOutcome {
  bool ok = false;
  std::string output;  // what the child said (its error line when it failed)
};

// Writes `sketch` to a temporary of its own, runs the export on it and removes it again.
// on_progress gets the fraction done (render only); it runs on the calling thread.
ExportOutcome run_export(const ExportRequest& request, const SketchFile& sketch,
                         const std::function<void(double)>& on_progress);

}  // namespace doodle::editor
