// `doodle bake --json FILE [--fps N]`: the animation's world-space joint positions frame by frame
// (replay timing), the schema of docs/contract.md; without --json a short summary per motion.
#include <iomanip>
#include <iostream>

#include "cli/scene_loading.hpp"

namespace doodle::cli {
namespace {

constexpr double kDefaultFps = 60;

int run(const Args& args) {
  int code = kExitOk;
  auto path = single_file_argument("bake", args, code);
  if (!path) return code;
  auto fps = positive_option("bake", args, "--fps", kDefaultFps, code);
  if (!fps) return code;
  auto sketch = read_sketch_or_report(args, *path, code);
  if (!sketch) return code;
  auto animated = animate_scene_or_report(args, *path, *sketch, code);
  if (!animated) return code;
  const Animation& animation = animated->animation;
  std::vector<BakedFrame> frames = bake(animation, *fps);
  if (auto finite = check_frames_finite(frames); !finite) return report_error(args, *path, finite.error().text());
  if (args.has("--json")) {
    std::cout << bake_to_json(animation, frames, *fps).dump() << "\n";
    return kExitOk;
  }
  std::cout << std::fixed << std::setprecision(2) << frames.size() << " frames at " << *fps << " fps, "
            << animation.duration() << " s\n";
  const auto& motions = animated->recognition.motions;
  int current = -2;
  for (const BakedFrame& frame : frames) {
    if (frame.motion == current) continue;
    current = frame.motion;
    Vec2 hip = frame.joints[size_t(JointId::hip)];
    std::cout << "  " << std::setw(6) << frame.t << "  "
              << (current >= 0 && size_t(current) < motions.size() ? motions[size_t(current)].type : std::string("(standing)"))
              << "  hip at " << hip.x << ", " << hip.y << "\n";
  }
  return kExitOk;
}

DOODLE_COMMAND({"bake", "bake --json FILE [--fps N]",
                "the animation's joint positions frame by frame (replay timing)", {"--fps"}, &run, {}});

}  // namespace
}  // namespace doodle::cli
