// The editor's fallback when there is no display: render the bundled example headless and say
// where the result went.
#include "headless.hpp"

#include <filesystem>
#include <iostream>
#include <system_error>
#include <unistd.h>

namespace doodle::cli {

namespace {

std::filesystem::path executable_dir() {
  std::error_code error;
  auto self = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::path(".") : self.parent_path();
}

std::string find_example(const std::string& name) {
  std::vector<std::filesystem::path> candidates = {
      executable_dir() / ".." / "share" / "doodle" / "examples" / name,
#ifdef DOODLE_SOURCE_DIR
      std::filesystem::path(DOODLE_SOURCE_DIR) / "examples" / name,
#endif
      std::filesystem::path("examples") / name,
  };
  for (const auto& candidate : candidates) {
    std::error_code error;
    if (std::filesystem::is_regular_file(candidate, error)) return candidate.lexically_normal().string();
  }
  return "";
}

}  // namespace

int render_example_headless(const std::string& out_path) {
  const std::string example = find_example("walk_and_flip.json");
  Args args;
  if (example.empty())
    return report_error(args, "examples/walk_and_flip.json", "the bundled example is not installed");
  std::string out = out_path;
  if (out.empty()) out = find_on_path("ffmpeg").empty() ? "walk_and_flip_frames" : "walk_and_flip.mp4";
  std::cerr << "doodle: no display; rendering the example " << example << " to " << out << "\n";
  int status = render_sketch_file(args, example, out, RenderSettings{});
  if (status == kExitOk) std::cerr << "doodle: wrote " << out << "\n";
  return status;
}

}  // namespace doodle::cli
