// The render job: the animated scene's frames planned (FrameSequence), drawn with the GL renderer
// in an offscreen EGL context of the asked size, and handed to a frame sink; or one onion-skin
// still written atomically. Progress after every frame, cancellation checked between frames.
#include <doodle/files.hpp>
#include <doodle/gl_renderer.hpp>
#include <doodle/output.hpp>
#include <doodle/process.hpp>
#include <doodle/synthesis.hpp>

#include <cctype>
#include <filesystem>
#include <memory>
#include <optional>

#include "output/frame_sinks.hpp"

namespace doodle {

namespace {

std::string lower_extension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  for (auto& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

Diagnostic cancelled_at(const std::string& out_path) { return make_error(out_path, "cancelled"); }

// What every render shares: an offscreen GL context of the asked size with its renderer, and the
// frames' scene with the camera planned (borrowing the animated scene).
struct Drawing {
  std::unique_ptr<OffscreenContext> context;
  std::unique_ptr<GlRenderer> renderer;
  std::optional<FrameSequence> frames;
};

Result<std::unique_ptr<Drawing>> start_drawing(const AnimatedScene& scene, const std::string& source,
                                               const std::string& out_path, const RenderSettings& settings,
                                               CameraMode camera) {
  // A pose with impossible numbers (a broken plugin's program) is refused before anything is
  // drawn, as bake and export refuse it: a render of garbage is not a render.
  if (auto finite = check_frames_finite(bake(scene.animation, settings.fps)); !finite)
    return make_error(source, finite.error().text());
  auto drawing = std::make_unique<Drawing>();
  auto context = OffscreenContext::create(settings.width, settings.height);
  if (!context) return make_error(out_path, context.error().text());
  drawing->context = std::move(context.value());
  auto renderer = GlRenderer::create();
  if (!renderer) return make_error(out_path, renderer.error().text());
  drawing->renderer = std::move(renderer.value());

  AnimatedSceneView view;
  view.skeleton = &scene.scene.skeleton;
  view.duration = scene.animation.duration();
  view.start_time = scene.animation.start_time();
  view.sample_pose = [&scene](double t, Pose& pose) { scene.animation.sample_into(t, pose); };
  view.doodle = scene.scene.motion.points;
  view.stroke_starts = scene.scene.motion.stroke_starts;
  view.tokens = scene.recognition.tokens;
  view.motions = scene.recognition.motions;
  view.jump_line_height = scene.scene.thresholds.h_walk;
  FrameSettings frame_settings;
  frame_settings.width = settings.width;
  frame_settings.height = settings.height;
  frame_settings.fps = settings.fps;
  frame_settings.camera = camera;
  frame_settings.show_skeleton = settings.show_skeleton;
  drawing->frames.emplace(view, frame_settings);
  return drawing;
}

// One still, seen by a camera that holds every pose, written whole or not at all.
Result<bool> render_onion_still(const AnimatedScene& scene, const std::string& source, const std::string& out_path,
                                const RenderSettings& settings, const JobControl& control) {
  auto drawing = start_drawing(scene, source, out_path, settings, CameraMode::fit);
  if (!drawing) return drawing.error();
  Drawing& d = *drawing.value();
  DrawList list;
  d.frames->build_onion(settings.onion_ghosts, list);
  d.context->bind_framebuffer();
  d.renderer->draw(list, d.frames->camera(d.frames->count() - 1),
                   d.context->full_view(d.frames->settings().pixel_ratio()));
  std::vector<uint8_t> rgba;
  d.context->read_rgba(rgba);
  std::string png;
  if (!output::encode_png(rgba, settings.width, settings.height, png))
    return make_error(out_path, "cannot encode the PNG");
  if (control.cancelled()) return cancelled_at(out_path);
  if (auto written = write_file_atomically(out_path, png); !written) return written.error();
  if (control.progress) control.progress(1, 1);
  return true;
}

}  // namespace

Result<RenderOutput> render_output_kind(const std::string& out_path) {
  std::string extension = lower_extension(out_path);
  std::error_code error;
  if (extension == ".mp4") return RenderOutput::mp4;
  if (extension == ".gif") return RenderOutput::gif;
  if (extension.empty() || out_path.back() == '/' || std::filesystem::is_directory(out_path, error))
    return RenderOutput::png_folder;
  if (extension == ".png")  // a still, not an animation
    return make_error(out_path,
                      "an animation cannot go into one .png: name an .mp4, a .gif or a folder for PNG "
                      "frames, or add --onion N for one still with N ghost poses");
  return make_error(out_path,
                    "cannot render to '" + extension + "' files: name an .mp4, a .gif or a folder for PNG frames");
}

Result<bool> check_render_request(const std::string& out_path, const RenderSettings& settings) {
  if (settings.onion_ghosts > 0) {
    if (settings.camera == CameraMode::follow)
      return make_error("", "--onion draws one still of the whole motion: it cannot --camera follow");
    if (lower_extension(out_path) != ".png")
      return make_error("", "--onion draws one still: -o must name a .png file, not '" + out_path + "'");
    return true;
  }
  auto kind = render_output_kind(out_path);
  if (!kind) return kind.error();
  if (*kind == RenderOutput::mp4 && (settings.width % 2 || settings.height % 2))
    return make_error("", "an .mp4 needs an even width and height, not " + std::to_string(settings.width) + "x" +
                              std::to_string(settings.height));
  return true;
}

Result<bool> render_animation(const AnimatedScene& scene, const std::string& source, const std::string& out_path,
                              const RenderSettings& settings, const JobControl& control) {
  if (auto request = check_render_request(out_path, settings); !request) return request.error();
  if (settings.onion_ghosts > 0) return render_onion_still(scene, source, out_path, settings, control);
  if (auto size = check_output_size(scene.animation, settings.fps); !size)
    return make_error(source, size.error().text());
  RenderOutput kind = render_output_kind(out_path).value();
  std::string ffmpeg;
  if (kind != RenderOutput::png_folder) {
    ffmpeg = find_on_path("ffmpeg");
    if (ffmpeg.empty())
      return make_error(
          out_path, "ffmpeg is not on PATH; install it (apt-get install ffmpeg) or render PNG frames into a folder");
  }
  auto drawing = start_drawing(scene, source, out_path, settings, settings.camera);
  if (!drawing) return drawing.error();
  Drawing& d = *drawing.value();
  if (control.cancelled()) return cancelled_at(out_path);

  auto sink = kind == RenderOutput::png_folder
                  ? output::start_png_folder_sink(out_path, settings.width, settings.height)
                  : output::start_video_sink(ffmpeg, out_path, kind, settings.width, settings.height, settings.fps);
  if (!sink) return sink.error();
  FrameSequence& frames = *d.frames;
  DrawList list;
  std::vector<uint8_t> rgba;
  std::string failure;
  const View gl_view = d.context->full_view(frames.settings().pixel_ratio());
  for (int i = 0; i < frames.count() && failure.empty(); ++i) {
    frames.build(i, list);
    d.context->bind_framebuffer();
    d.renderer->draw(list, frames.camera(i), gl_view);
    d.context->read_rgba(rgba);
    failure = control.cancelled() ? "cancelled" : (*sink)->write(rgba);
    if (failure.empty() && control.progress) control.progress(i + 1, frames.count());
  }
  if (failure.empty()) failure = control.cancelled() ? "cancelled" : (*sink)->finish();
  if (!failure.empty()) {
    (*sink)->abandon();
    return make_error(out_path, failure);
  }
  return true;
}

}  // namespace doodle
