// The export child process: posix_spawn with pipes, never popen or a shell line.
#include "app/model/export_job.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace doodle::editor {

int run_reading_lines(const std::vector<std::string>& argv, const std::function<void(const std::string&)>& on_line) {
  if (argv.empty()) return -1;
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return -1;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDERR_FILENO);
  std::vector<char*> c_argv;
  for (const auto& arg : argv) c_argv.push_back(const_cast<char*>(arg.c_str()));
  c_argv.push_back(nullptr);
  pid_t pid = -1;
  int spawned = posix_spawn(&pid, argv[0].c_str(), &actions, nullptr, c_argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  if (spawned != 0) {
    ::close(fds[0]);
    return -1;
  }
  if (FILE* stream = ::fdopen(fds[0], "r")) {
    char buffer[512];
    while (std::fgets(buffer, sizeof buffer, stream)) on_line(buffer);
    std::fclose(stream);
  } else {
    ::close(fds[0]);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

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
    int status = run_reading_lines(argv, [&](const std::string& line) {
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
