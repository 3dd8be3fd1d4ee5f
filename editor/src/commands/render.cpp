// `doodle render FILE -o OUT [--fps N] [--size WxH] [--camera auto|fit|follow] [--skeleton]`:
// the animation rendered headless into an .mp4, a .gif or a folder of PNG frames, or with
// `--onion N -o OUT.png` one still with N ghost poses; a sketch over a scene is seen from the
// scene's camera (docs/scene.md), so --camera and --skeleton are refused for it. The work is the SDK's render job
// (doodle/output.hpp); this file reads the options, shows progress and turns an interrupt into
// the job's cancellation.
#include <doodle/output.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <unistd.h>

#include "cli/command.hpp"
#include "cli/scene_loading.hpp"

namespace doodle::cli {

namespace {

// Set by SIGINT/SIGTERM/SIGHUP: the job stops between frames and removes what it wrote.
std::atomic<bool> g_interrupted{false};
extern "C" void on_interrupt(int) { g_interrupted.store(true); }

// Progress on stderr: a bar when it is a terminal, or with --progress-lines "progress DONE/TOTAL"
// lines for a program reading them.
class ProgressBar {
 public:
  explicit ProgressBar(bool lines) : enabled_(lines || isatty(STDERR_FILENO)), lines_(lines) {}
  void update(int done, int total) {
    if (!enabled_) return;
    auto now = std::chrono::steady_clock::now();
    if (done < total && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    if (lines_) {
      std::fprintf(stderr, "progress %d/%d\n", done, total);
      std::fflush(stderr);
      return;
    }
    double seconds = std::chrono::duration<double>(now - start_).count();
    constexpr int kBar = 30;
    int filled = total > 0 ? done * kBar / total : kBar;
    std::fprintf(stderr, "\rrendering [%s%s] %d/%d frames, %.0f fps ", std::string(size_t(filled), '#').c_str(),
                 std::string(size_t(kBar - filled), '.').c_str(), done, total, seconds > 0 ? done / seconds : 0.0);
    if (done >= total) std::fputc('\n', stderr);
    std::fflush(stderr);
    shown_ = done < total;
  }
  void abort() {
    if (enabled_ && !lines_ && shown_) std::fputc('\n', stderr);
  }

 private:
  bool enabled_, lines_, shown_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_{};
};

// --onion N: whole numbers from 1 to kMaxOnionGhosts; more ghosts stop reading as poses and
// become a smear (and a typo of 1000 would spend minutes on it).
constexpr int kMaxOnionGhosts = 64;
std::optional<int> onion_option(const Args& args, int& exit_code) {
  std::string text = args.get("--onion");
  char* end = nullptr;
  long value = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || value < 1 || value > kMaxOnionGhosts) {
    exit_code = report_usage("render", "--onion must be a whole number of ghost poses from 1 to " +
                                           std::to_string(kMaxOnionGhosts) + ", not '" + text + "'");
    return std::nullopt;
  }
  return int(value);
}

int run(const Args& args) {
  int exit_code = kExitOk;
  auto file = single_file_argument("render", args, exit_code);
  if (!file) return exit_code;
  const std::string out = args.get("-o");
  if (out.empty()) return report_usage("render", "missing -o OUT (an .mp4, a .gif or a folder for PNG frames)");
  auto fps = positive_option("render", args, "--fps", 30, exit_code);
  if (!fps) return exit_code;
  RenderSettings settings;
  settings.fps = *fps;
  if (args.has("--size") && !parse_size(args.get("--size"), settings.width, settings.height))
    return report_usage("render", "--size must be WxH from 16x16 to 8192x8192, not '" + args.get("--size") + "'");
  if (args.has("--camera")) {
    auto camera = parse_camera_mode(args.get("--camera"));
    if (!camera) return report_usage("render", camera.error().text());
    settings.camera = *camera;
  }
  settings.show_skeleton = args.has("--skeleton");
  if (args.has("--onion")) {
    auto ghosts = onion_option(args, exit_code);
    if (!ghosts) return exit_code;
    settings.onion_ghosts = *ghosts;
  }
  if (auto request = check_render_request(out, settings); !request)
    return report_usage("render", request.error().text());

  auto sketch = read_sketch_or_report(args, *file, exit_code);
  if (!sketch) return exit_code;
  if (!sketch->scene.empty()) {
    // Refused rather than ignored: one who asked for them would otherwise not know why nothing changed.
    if (args.has("--camera"))
      return report_usage("render", "--camera does not apply to " + *file +
                                        ", a sketch over a scene: it is seen from the scene's camera (docs/scene.md)");
    if (args.has("--skeleton"))
      return report_usage("render", "--skeleton does not apply to " + *file +
                                        ", a sketch over a scene: its character is drawn as lines between its "
                                        "joints, with no strokes to draw the bones over");
  }
  // A sketch over a scene (3D) is seen from the scene's camera; others are 2D.
  std::optional<AnimatedInScene> in_scene;
  std::optional<AnimatedScene> scene;
  if (!sketch->scene.empty()) {
    in_scene = animate_in_scene_or_report(args, *file, *sketch, exit_code);
    if (!in_scene) return exit_code;
  } else {
    scene = animate_scene_or_report(args, *file, *sketch, exit_code);
    if (!scene) return exit_code;
  }

  ProgressBar progress(args.has("--progress-lines"));
  JobControl control;
  control.progress = [&](int done, int total) { progress.update(done, total); };
  control.cancel = &g_interrupted;
  auto previous_sigint = std::signal(SIGINT, on_interrupt);
  auto previous_sigterm = std::signal(SIGTERM, on_interrupt);
  auto previous_sighup = std::signal(SIGHUP, on_interrupt);
  auto rendered = in_scene ? render_animation(*in_scene, *file, out, settings, control)
                           : render_animation(*scene, *file, out, settings, control);
  std::signal(SIGINT, previous_sigint);
  std::signal(SIGTERM, previous_sigterm);
  std::signal(SIGHUP, previous_sighup);
  if (!rendered) {
    progress.abort();
    // docs/contract.md names an interrupted render so; the job says only that it was cancelled.
    if (g_interrupted) return report_error(args, out, "interrupted");
    return report_error(args, "", rendered.error().text());
  }
  return kExitOk;
}

DOODLE_COMMAND(Command{
    "render",
    "render FILE -o OUT [--fps N] [--size WxH] [--camera auto|fit|follow] [--skeleton] [--progress-lines] [--onion N]",
    "renders the animation headless: .mp4, .gif or a folder of PNG frames; with --onion N, OUT.png is one still with N "
    "ghost poses",
    {"-o", "--fps", "--size", "--camera", "--onion"},
    &run,
    {"--skeleton", "--progress-lines"}});

}  // namespace
}  // namespace doodle::cli
