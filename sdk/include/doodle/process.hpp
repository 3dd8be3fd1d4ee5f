// Running another program (ffmpeg, ffprobe) without a shell: an argument vector to posix_spawn,
// so that no file name or other string ever becomes a command. The one spawning path of doodle.
#pragma once
#include <doodle/diagnostics.hpp>

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <sys/types.h>
#include <vector>

namespace doodle {

// Runs argv[0] (a path) with argv as it is; stdin is /dev/null, each line of its stdout (and of
// its stderr too when with_stderr, else stderr goes to /dev/null) goes to on_line as read. Its exit
// status, or -1 when it could not start or did not exit normally.
int run_program(const std::vector<std::string>& argv, bool with_stderr,
                const std::function<void(const std::string&)>& on_line);

// A program fed through a pipe to its stdin (ffmpeg reading raw frames); its stdout goes to
// /dev/null and its stderr to `stderr_path` ("": /dev/null). Waited for when it goes.
class FedProgram {
 public:
  // Fails when argv is empty, the pipe or stderr_path cannot be opened, or argv[0] cannot start.
  static Result<std::unique_ptr<FedProgram>> start(const std::vector<std::string>& argv,
                                                   const std::string& stderr_path);
  ~FedProgram();
  FedProgram(const FedProgram&) = delete;
  FedProgram& operator=(const FedProgram&) = delete;

  // Every byte into its stdin; false once it stopped reading. Raises no SIGPIPE, even in a
  // process that has not ignored it (the editor), from any thread.
  bool write(const void* data, size_t size);
  // Closes its stdin and waits: its exit status, or -1 when it did not exit normally.
  int finish();

 private:
  FedProgram() = default;
  pid_t pid_ = -1;
  int stdin_ = -1;
  int status_ = -1;
};

// The path of an executable `name` in a folder on PATH, or "" when there is none.
std::string find_on_path(const std::string& name);

}  // namespace doodle
