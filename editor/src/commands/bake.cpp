// `doodle bake --json FILE [--fps N]`: the animation's world-space joint positions frame by frame
// (replay timing), the schema of docs/contract.md; without --json a short summary per motion.
// A sketch drawn over a scene gives the same schema with [x, y, z] (docs/scene.md).
#include <doodle/json_text.hpp>

#include <iomanip>
#include <iostream>

#include "cli/scene_loading.hpp"

namespace doodle::cli {
namespace {

constexpr double kDefaultFps = 60;

// bake --json's text, a piece at a time as write_bake_json gives it.
void print_piece(std::string_view text) { std::cout.write(text.data(), std::streamsize(text.size())); }

void print_position(Vec2 p) { std::cout << p.x << ", " << p.y; }
void print_position(const Vec3& p) { std::cout << p.x << ", " << p.y << ", " << p.z; }

// Without --json: the frame count, then one line per motion played, where the hip is when it starts.
template <class Frame>
int print_summary(const std::vector<Frame>& frames, const std::vector<Motion>& motions, double fps, double duration,
                  const char* where) {
  std::cout << std::fixed << std::setprecision(2) << frames.size() << " frames at " << fps << " fps, " << duration
            << " s" << where << "\n";
  int current = -2;
  for (const Frame& frame : frames) {
    if (frame.motion == current) continue;
    current = frame.motion;
    std::cout << "  " << std::setw(6) << frame.t << "  "
              << (current >= 0 && size_t(current) < motions.size() ? motions[size_t(current)].type : std::string("(standing)"))
              << "  hip at ";
    print_position(frame.joints[size_t(JointId::hip)]);
    std::cout << "\n";
  }
  return kExitOk;
}

int bake_in_scene(const Args& args, const std::string& path, const SketchFile& sketch, double fps) {
  int code = kExitOk;
  auto animated = animate_in_scene_or_report(args, path, sketch, code);
  if (!animated) return code;
  const Animation& animation = animated->animated.animation;
  if (auto size = check_output_size(animation, fps); !size) return report_error(args, path, size.error().text());
  std::vector<BakedFrame> flat = bake(animation, fps);
  if (auto finite = check_frames_finite(flat); !finite) return report_error(args, path, finite.error().text());
  std::vector<PlacedFrame> frames = place_frames(flat, animated->placement, animated->doodle,
                                                 animated->animated.scene.vocabulary->scene_thresholds);
  if (auto placed = check_placed_frames(frames); !placed) return report_error(args, path, placed.error().text());
  if (!args.has("--json"))
    return print_summary(frames, animated->animated.recognition.motions, fps, animation.duration(), ", in the scene");
  write_bake_json(animation, frames, fps, print_piece);
  std::cout << "\n";
  return kExitOk;
}

int run(const Args& args) {
  int code = kExitOk;
  auto path = single_file_argument("bake", args, code);
  if (!path) return code;
  auto fps = positive_option("bake", args, "--fps", kDefaultFps, code);
  if (!fps) return code;
  auto sketch = read_sketch_or_report(args, *path, code);
  if (!sketch) return code;
  if (!sketch->scene.empty()) return bake_in_scene(args, *path, *sketch, *fps);
  auto animated = animate_scene_or_report(args, *path, *sketch, code);
  if (!animated) return code;
  const Animation& animation = animated->animation;
  if (auto size = check_output_size(animation, *fps); !size) return report_error(args, *path, size.error().text());
  std::vector<BakedFrame> frames = bake(animation, *fps);
  if (auto finite = check_frames_finite(frames); !finite) return report_error(args, *path, finite.error().text());
  if (!args.has("--json")) return print_summary(frames, animated->recognition.motions, *fps, animation.duration(), "");
  write_bake_json(animation, frames, *fps, print_piece);
  std::cout << "\n";
  return kExitOk;
}

DOODLE_COMMAND({"bake", "bake --json FILE [--fps N]",
                "the animation's joint positions frame by frame (replay timing)", {"--fps"}, &run, {}});

}  // namespace
}  // namespace doodle::cli
