// `doodle export FILE -o OUT [--fps N]`: writes the animation as glTF 2.0 (.glb, or .gltf with the
// buffer embedded) or BVH, sampled at N frames per second (default 60, the same as `bake`, so
// that an export and a bake with the same --fps have their frames at the same times).
#include <doodle/export.hpp>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

#include "cli/scene_loading.hpp"

namespace doodle::cli {
namespace {

constexpr double kDefaultFps = 60;

// Writes bytes to a temporary beside path, then renames it over path: readers see the old file
// or the whole new one, never a part. "" or what went wrong.
std::string write_atomically(const std::string& path, const std::string& bytes) {
  std::string temporary = path + ".tmp-XXXXXX";
  int fd = mkstemp(temporary.data());
  if (fd < 0) return std::string("cannot create a file beside it: ") + std::strerror(errno);
  // mkstemp makes the file private; an export is an ordinary file like any other the user writes.
  const mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask);
  const char* data = bytes.data();
  size_t left = bytes.size();
  std::string problem;
  while (left > 0 && problem.empty()) {
    ssize_t n = ::write(fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) problem = std::string("cannot write: ") + std::strerror(errno);
    else data += n, left -= size_t(n);
  }
  if (problem.empty() && fsync(fd) != 0) problem = std::string("cannot write: ") + std::strerror(errno);
  if (close(fd) != 0 && problem.empty()) problem = std::string("cannot write: ") + std::strerror(errno);
  if (problem.empty() && std::rename(temporary.c_str(), path.c_str()) != 0)
    problem = std::string("cannot move the file into place: ") + std::strerror(errno);
  if (!problem.empty()) std::remove(temporary.c_str());
  return problem;
}

int run(const Args& args) {
  int code = kExitOk;
  for (const auto& [name, value] : args.options)
    if (name != "-o" && name != "--fps") return report_usage("export", "unknown option " + name);
  auto path = single_file_argument("export", args, code);
  if (!path) return code;
  const std::string out = args.get("-o");
  if (out.empty()) return report_usage("export", std::string("missing -o OUT (") + supported_export_extensions() + ")");
  auto format = export_format_for_path(out);
  if (!format)
    return report_usage("export", "cannot tell the format of '" + out + "': OUT must end in one of " +
                                      supported_export_extensions());
  auto fps = positive_option("export", args, "--fps", kDefaultFps, code);
  if (!fps) return code;

  auto sketch = read_sketch_or_report(args, *path, code);
  if (!sketch) return code;
  auto scene = animate_scene_or_report(args, *path, *sketch, code);
  if (!scene) return code;
  auto bytes = export_animation(scene->animation, *format, *fps);
  if (!bytes) return report_error(args, *path, bytes.error().text());
  if (std::string problem = write_atomically(out, bytes.value()); !problem.empty())
    return report_error(args, out, problem);
  return kExitOk;
}

DOODLE_COMMAND(Command{"export", "export FILE -o OUT [--fps N]",
                       "writes the animation as .glb/.gltf (skinned skeleton + animation) or .bvh",
                       {"-o", "--fps"}, &run, {}});

}  // namespace
}  // namespace doodle::cli
