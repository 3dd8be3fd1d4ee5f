// The editor's fallback when there is no display: render the bundled example headless and say
// where the result went.
#include "headless.hpp"

#include <doodle/vocabulary.hpp>

#include <filesystem>
#include <iostream>
#include <system_error>

namespace doodle::cli {

namespace {

// The bundled example: installed beside the executable, or in the source tree of a build.
std::string find_example(const std::string& name) {
  std::string examples = bundled_data_dir("examples");
  if (examples.empty()) return "";
  std::filesystem::path candidate = std::filesystem::path(examples) / name;
  std::error_code error;
  return std::filesystem::is_regular_file(candidate, error) ? candidate.string() : "";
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
