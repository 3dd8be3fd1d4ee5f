// on_full_disk: fork, unshare(CLONE_NEWUSER | CLONE_NEWNS), mount a tmpfs, run, report through a pipe.
#include "full_disk.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sched.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

namespace doodle::test {

namespace {

bool write_proc(const char* path, const std::string& text) {
  int fd = ::open(path, O_WRONLY);
  if (fd < 0) return false;
  bool ok = ::write(fd, text.data(), text.size()) == ssize_t(text.size());
  ::close(fd);
  return ok;
}

constexpr int kRefused = 99;  // the child's exit status when the namespaces or the mount were refused

}  // namespace

std::optional<std::string> on_full_disk(const std::function<std::string(const std::filesystem::path& disk)>& body,
                                        std::string* why_not) {
  namespace fs = std::filesystem;
  fs::path disk = fs::temp_directory_path() / ("doodle-full-disk-" + std::to_string(::getpid()));
  std::error_code error;
  fs::remove_all(disk, error);
  fs::create_directories(disk);
  int fds[2];
  if (::pipe(fds) != 0) return std::nullopt;
  uid_t uid = ::getuid();
  gid_t gid = ::getgid();
  pid_t child = ::fork();
  if (child == 0) {
    ::close(fds[0]);
    std::string report;
    int status = 0;
    // The child has one thread, as unshare(CLONE_NEWUSER) requires; root in its own namespace
    // may mount, and the mount goes with the namespace when the child ends.
    if (::unshare(CLONE_NEWUSER | CLONE_NEWNS) != 0 || !write_proc("/proc/self/setgroups", "deny") ||
        !write_proc("/proc/self/uid_map", "0 " + std::to_string(uid) + " 1") ||
        !write_proc("/proc/self/gid_map", "0 " + std::to_string(gid) + " 1") ||
        ::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0 ||
        ::mount("tmpfs", disk.c_str(), "tmpfs", 0, "size=64k") != 0) {
      report = std::string("cannot mount a tmpfs in a namespace of our own: ") + std::strerror(errno);
      status = kRefused;
    } else {
      report = body(disk);
    }
    size_t written = 0;
    while (written < report.size()) {
      ssize_t n = ::write(fds[1], report.data() + written, report.size() - written);
      if (n <= 0) break;
      written += size_t(n);
    }
    ::_exit(status);  // no atexit handlers or gtest teardown of the parent's state
  }
  ::close(fds[1]);
  std::string report;
  char buffer[4096];
  ssize_t n;
  while ((n = ::read(fds[0], buffer, sizeof buffer)) > 0 || (n < 0 && errno == EINTR))
    if (n > 0) report.append(buffer, size_t(n));
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  fs::remove_all(disk, error);
  if (child < 0 || (WIFEXITED(status) && WEXITSTATUS(status) == kRefused)) {
    if (why_not) *why_not = child < 0 ? "cannot fork" : report;
    return std::nullopt;
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)  // a crash is the test's failure, not a refusal
    return "the child ended abnormally (wait status " + std::to_string(status) + ")\n" + report;
  return report;
}

}  // namespace doodle::test
