// File > Export as a child `doodle render|export` run without a shell: the sketch is saved to a
// private temporary, the child gets an argument vector (no file name can become a command), and
// its "progress N/M" lines drive the progress bar.
#pragma once
#include <doodle/sketch.hpp>

#include <functional>
#include <string>
#include <vector>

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

// Runs argv[0] with argv as it is (posix_spawn, no shell), stdout and stderr read line by line;
// its exit status, or -1 when it could not start or did not exit normally.
int run_reading_lines(const std::vector<std::string>& argv, const std::function<void(const std::string&)>& on_line);

// Writes `sketch` to a temporary of its own, runs the export on it and removes it again.
// on_progress gets the fraction done (render only); it runs on the calling thread.
ExportOutcome run_export(const ExportRequest& request, const SketchFile& sketch,
                         const std::function<void(double)>& on_progress);

}  // namespace doodle::editor
