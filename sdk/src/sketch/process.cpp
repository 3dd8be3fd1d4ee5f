// run_program and FedProgram: posix_spawn with pipes, waited for; never popen or sh -c.
#include <doodle/process.hpp>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <filesystem>
#include <pthread.h>
#include <spawn.h>
#include <string_view>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace doodle {

namespace {

// Starts argv with the given descriptors as its stdin, stdout and stderr (-1: /dev/null). The
// error number of posix_spawn, 0 when it started.
int spawn(const std::vector<std::string>& argv, int in, int out, int err, pid_t& pid) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  auto route = [&](int fd, int target, int null_flags) {
    if (fd >= 0)
      posix_spawn_file_actions_adddup2(&actions, fd, target);
    else
      posix_spawn_file_actions_addopen(&actions, target, "/dev/null", null_flags, 0);
  };
  route(in, STDIN_FILENO, O_RDONLY);
  route(out, STDOUT_FILENO, O_WRONLY);
  route(err, STDERR_FILENO, O_WRONLY);
  std::vector<char*> c_argv;
  for (const auto& arg : argv) c_argv.push_back(const_cast<char*>(arg.c_str()));
  c_argv.push_back(nullptr);
  int spawned = posix_spawn(&pid, argv[0].c_str(), &actions, nullptr, c_argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return spawned;
}

int wait_for(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

int run_program(const std::vector<std::string>& argv, bool with_stderr,
                const std::function<void(const std::string&)>& on_line) {
  if (argv.empty()) return -1;
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return -1;
  pid_t pid = -1;
  int spawned = spawn(argv, -1, fds[1], with_stderr ? fds[1] : -1, pid);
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
  return wait_for(pid);
}

Result<std::unique_ptr<FedProgram>> FedProgram::start(const std::vector<std::string>& argv,
                                                      const std::string& stderr_path) {
  if (argv.empty()) return make_error("", "no program to start");
  int err = -1;
  if (!stderr_path.empty()) {
    err = ::open(stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
    if (err < 0) return make_error(stderr_path, std::string("cannot open: ") + std::strerror(errno));
  }
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    if (err >= 0) ::close(err);
    return make_error(argv[0], "cannot create a pipe to it");
  }
  std::unique_ptr<FedProgram> program(new FedProgram());
  int spawned = spawn(argv, fds[0], -1, err, program->pid_);
  ::close(fds[0]);
  if (err >= 0) ::close(err);
  if (spawned != 0) {
    ::close(fds[1]);
    program->pid_ = -1;
    return make_error(argv[0], std::string("cannot start: ") + std::strerror(spawned));
  }
  program->stdin_ = fds[1];
  return program;
}

FedProgram::~FedProgram() { finish(); }

bool FedProgram::write(const void* data, size_t size) {
  if (stdin_ < 0) return false;
  // A write to a pipe nobody reads raises SIGPIPE in the writing thread: blocked here, it stays
  // pending and is taken back below, so the write fails with EPIPE and nothing else happens.
  sigset_t pipe_signal, previous;
  sigemptyset(&pipe_signal);
  sigaddset(&pipe_signal, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_signal, &previous);
  bool was_pending = false;
  {
    sigset_t pending;
    sigpending(&pending);
    was_pending = sigismember(&pending, SIGPIPE);
  }
  const char* bytes = static_cast<const char*>(data);
  bool ok = true;
  while (size > 0) {
    ssize_t n = ::write(stdin_, bytes, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ok = false;
      break;
    }
    bytes += n;
    size -= size_t(n);
  }
  if (!ok && errno == EPIPE && !was_pending) {
    timespec no_wait{0, 0};
    while (sigtimedwait(&pipe_signal, nullptr, &no_wait) < 0 && errno == EINTR) {
    }
  }
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  return ok;
}

int FedProgram::finish() {
  if (stdin_ >= 0) ::close(stdin_);
  stdin_ = -1;
  if (pid_ > 0) status_ = wait_for(pid_);
  pid_ = -1;
  return status_;
}

std::string find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::string_view dirs = path ? path : "";
  while (true) {
    size_t colon = dirs.find(':');
    std::string_view dir = dirs.substr(0, colon);
    // An empty entry of PATH is the working directory, as the shell has it.
    std::filesystem::path candidate = std::filesystem::path(dir.empty() ? std::string_view(".") : dir) / name;
    struct stat info {};
    if (::stat(candidate.c_str(), &info) == 0 && S_ISREG(info.st_mode) && ::access(candidate.c_str(), X_OK) == 0)
      return candidate.string();
    if (colon == std::string_view::npos) return "";
    dirs.remove_prefix(colon + 1);
  }
}

}  // namespace doodle
