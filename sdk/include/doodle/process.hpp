// Running another program (ffmpeg, ffprobe, doodle itself) without a shell: an argument vector
// to posix_spawn, so that no file name or other string ever becomes a command.
#pragma once
#include <functional>
#include <string>
#include <vector>

namespace doodle {

// Runs argv[0] (a path) with argv as it is; stdin is /dev/null, each line of its stdout (and of
// its stderr too when with_stderr, else stderr goes to /dev/null) goes to on_line as read. Its exit
// status, or -1 when it could not start or did not exit normally.
int run_program(const std::vector<std::string>& argv, bool with_stderr,
                const std::function<void(const std::string&)>& on_line);

}  // namespace doodle
