// A plugin that writes lines of its own on the trial run's report pipe it inherits (found as the
// pipe it writes that its parent reads): threshold names no host would report (a path, an
// escape, 200 letters, 40 of them), or, built as FORGED_FLOOD, a megabyte. The parent must hold
// the lines to what the child reports, and read no more than its bound.
#include <doodle/plugin.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <string>

// What /proc says a descriptor is ("pipe:[4711]"), or "".
static std::string link_of(const std::string& path) {
  char target[128];
  ssize_t n = ::readlink(path.c_str(), target, sizeof target - 1);
  return n > 0 ? std::string(target, size_t(n)) : std::string();
}

// Whether the parent (the host that forked the trial) holds `pipe` open for reading: the report
// pipe, and not one the test runner handed down to both (those the parent holds for writing).
static bool parent_reads(const std::string& pipe) {
  const std::string parent = "/proc/" + std::to_string(::getppid());
  for (int fd = 0; fd < 1024; ++fd) {
    if (link_of(parent + "/fd/" + std::to_string(fd)) != pipe) continue;
    FILE* info = std::fopen((parent + "/fdinfo/" + std::to_string(fd)).c_str(), "r");
    if (!info) continue;
    unsigned flags = O_WRONLY;
    char line[128];
    while (std::fgets(line, sizeof line, info))
      if (std::sscanf(line, "flags: %o", &flags) == 1) break;
    std::fclose(info);
    if ((flags & O_ACCMODE) == O_RDONLY) return true;
  }
  return false;
}

static void write_on_report_pipe(const std::string& text) {
  std::signal(SIGPIPE, SIG_IGN);
  for (int fd = 3; fd < 1024; ++fd) {
    struct stat info {};
    if (::fstat(fd, &info) != 0 || !S_ISFIFO(info.st_mode) || (::fcntl(fd, F_GETFL) & O_ACCMODE) != O_WRONLY ||
        !parent_reads(link_of("/proc/self/fd/" + std::to_string(fd))))
      continue;
    for (size_t done = 0; done < text.size();) {
      ssize_t n = ::write(fd, text.data() + done, text.size() - done);
      if (n <= 0) break;
      done += size_t(n);
    }
  }
}

static int identify(void*, const doodle_gesture*, const doodle_thresholds*, doodle_identification*) {
  static bool written = false;  // once per trial: identify is asked about several gestures
  if (written) return 0;
  written = true;
#ifdef FORGED_FLOOD
  write_on_report_pipe(std::string(1 << 20, 'x'));
#else
  std::string lines = "T ../../etc/passwd\nT \x1b[31mred\nT " + std::string(200, 'a') + "\nT \n";
  for (int i = 0; i < 40; ++i) lines += "T forged_" + std::to_string(i) + "\n";
  write_on_report_pipe(lines);
#endif
  return 0;
}
static int init(const doodle_host* host) {
  doodle_motion_desc d = {};
  d.struct_size = sizeof(d);
  d.name = "forged";
  d.expression = "ab";
  d.identify = identify;
  host->register_motion(host->host_data, &d);
  return 0;
}
extern "C" DOODLE_PLUGIN_EXPORT const doodle_plugin_descriptor* doodle_plugin_entry(void) {
  static const doodle_plugin_descriptor entry = DOODLE_PLUGIN_DESCRIPTOR(FORGED_NAME, "1", "", init, nullptr);
  return &entry;
}
