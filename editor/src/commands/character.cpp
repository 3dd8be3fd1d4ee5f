// `doodle character --json FILE`: infers the skeleton of the file's character (paper section 3).
#include <doodle/json_text.hpp>

#include <iostream>

#include "cli/scene_loading.hpp"

namespace doodle::cli {
namespace {

int run(const Args& args) {
  int code = kExitOk;
  auto path = single_file_argument("character", args, code);
  if (!path) return code;
  auto sketch = read_sketch_or_report(args, *path, code);
  if (!sketch) return code;
  auto scene = load_scene_or_report(args, *path, std::move(*sketch), code);
  if (!scene) return code;
  nlohmann::json out = skeleton_to_json(scene->skeleton);
  if (args.has("--json")) {
    std::cout << dump_json(out, 2) << "\n";
  } else {
    std::cout << "kind: " << out["kind"].get<std::string>() << "\n";
    for (const auto& link : out["links"])
      std::cout << "  stroke " << link["stroke"] << ": " << link["label"].get<std::string>() << "\n";
    for (const auto& [name, position] : out["joints"].items())
      std::cout << "  " << name << " at (" << position[0] << ", " << position[1] << ")\n";
  }
  return kExitOk;
}

DOODLE_COMMAND({"character", "character [--json] FILE", "infer the skeleton of FILE's character", {}, &run, {}});

}  // namespace
}  // namespace doodle::cli
