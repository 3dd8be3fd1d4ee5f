// The export child process: run_program (an argument vector), never popen or a shell line.
#include "app/model/export_job.hpp"

#include <doodle/process.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace doodle::editor {

ExportOutcome run_export(const ExportRequest& request, const SketchFile& sketch,
                         const std::function<void(double)>& on_progress) {
  namespace fs = std::filesystem;
  ExportOutcome outcome;
  // A private folder for the temporary: its name is ours, whatever the document is called.
  std::string pattern = (fs::temp_directory_path() / "doodle-export-XXXXXX").string();
  std::vector<char> folder(pattern.begin(), pattern.end());
  folder.push_back('\0');
  if (!::mkdtemp(folder.data())) {
    outcome.output = "cannot create a temporary folder for the export";
    return outcome;
  }
  fs::path temporary = fs::path(folder.data()) / "sketch.json";
  if (auto saved = save_sketch_file(temporary.string(), sketch); !saved) {
    outcome.output = saved.error().text();
  } else {
    std::vector<std::string> argv{request.doodle_executable, request.command, temporary.string(), "-o",
                                  request.out_path};
    if (request.command == "render") argv.push_back("--progress-lines");
    int status = run_program(argv, true, [&](const std::string& line) {
      int done = 0, total = 0;
      if (std::sscanf(line.c_str(), "progress %d/%d", &done, &total) == 2 && total > 0) {
        if (on_progress) on_progress(double(done) / total);
        return;
      }
      outcome.output += line;
    });
    outcome.ok = status == 0;
    if (status < 0 && outcome.output.empty()) outcome.output = "could not run " + request.doodle_executable;
  }
  std::error_code ignored;
  fs::remove_all(folder.data(), ignored);
  return outcome;
}

}  // namespace doodle::editor
