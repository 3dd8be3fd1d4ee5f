// The render job: the animated scene's frames planned (FrameSequence), or in 3D seen from the
// scene's camera (build_scene_view), drawn with the GL renderer in an offscreen EGL context of the
// asked size and handed to a frame sink; or one onion-skin still written atomically. Progress
// after every frame, cancellation checked between frames.
#include <doodle/files.hpp>
#include <doodle/gl_renderer.hpp>
#include <doodle/output.hpp>
#include <doodle/process.hpp>
#include <doodle/scene_view.hpp>
#include <doodle/synthesis.hpp>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <functional>
#include <memory>

#include "output/frame_sinks.hpp"

namespace doodle {

namespace {

std::string lower_extension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  for (auto& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

Diagnostic cancelled_at(const std::string& out_path) { return make_error(out_path, "cancelled"); }

// What every render draws with: an offscreen GL context of the asked size and its renderer.
struct Device {
  std::unique_ptr<OffscreenContext> context;
  std::unique_ptr<GlRenderer> renderer;
};

Result<Device> start_device(const std::string& out_path, const RenderSettings& settings) {
  Device device;
  auto context = OffscreenContext::create(settings.width, settings.height);
  if (!context) return make_error(out_path, context.error().text());
  device.context = std::move(context.value());
  auto renderer = GlRenderer::create();
  if (!renderer) return make_error(out_path, renderer.error().text());
  device.renderer = std::move(renderer.value());
  return device;
}

// The 2D frames' scene with the camera planned (borrowing the animated scene). A pose with
// impossible numbers (a broken plugin's program) is refused before anything is drawn, as bake and
// export refuse it: a render of garbage is not a render.
Result<FrameSequence> plan_frames(const AnimatedScene& scene, const std::string& source, const RenderSettings& settings,
                                  CameraMode camera) {
  if (auto finite = check_frames_finite(bake(scene.animation, settings.fps)); !finite)
    return make_error(source, finite.error().text());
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
  return FrameSequence(view, frame_settings);
}

View full_view(const Device& device, const RenderSettings& settings) {
  return device.context->full_view(pixel_ratio_for_height(settings.height));
}

// One still, drawn and written whole or not at all.
Result<bool> write_still(Device& device, const DrawList& list, const Camera2D& camera, const std::string& out_path,
                         const RenderSettings& settings, const JobControl& control) {
  device.context->bind_framebuffer();
  device.renderer->draw(list, camera, full_view(device, settings));
  std::vector<uint8_t> rgba;
  device.context->read_rgba(rgba);
  std::string png;
  if (!output::encode_png(rgba, settings.width, settings.height, png))
    return make_error(out_path, "cannot encode the PNG");
  if (control.cancelled()) return cancelled_at(out_path);
  if (auto written = write_file_atomically(out_path, png); !written) return written.error();
  if (control.progress) control.progress(1, 1);
  return true;
}

// What every render checks before anything is planned or drawn: the request and, for an animation
// (not a still), its size and ffmpeg for a video. Gives ffmpeg's path, "" for a still or a folder
// of PNG frames.
Result<std::string> check_render(const Animation& animation, const std::string& source, const std::string& out_path,
                                 const RenderSettings& settings) {
  if (auto request = check_render_request(out_path, settings); !request) return request.error();
  // A FIFO, a device or a folder where the file would go is refused before the GL device starts
  // (the sink checks again when it opens): no frame is drawn for an output that cannot be written.
  // (An onion still's .png is no kind of frame output: it is a file too.)
  const auto kind = render_output_kind(out_path);
  const bool png_folder = kind && kind.value() == RenderOutput::png_folder;
  if (!png_folder)
    if (auto replaceable = check_replaceable_file(out_path); !replaceable) return replaceable.error();
  if (settings.onion_ghosts > 0) return std::string();
  if (auto size = check_output_size(animation, settings.fps); !size) return make_error(source, size.error().text());
  if (png_folder) return std::string();
  std::string ffmpeg = find_on_path("ffmpeg");
  if (ffmpeg.empty())
    return make_error(out_path,
                      "ffmpeg is not on PATH; install it (apt-get install ffmpeg) or render PNG frames into a folder");
  return ffmpeg;
}

// `count` frames, each built by `build` (which fills the list and gives its camera), drawn and
// handed to the sink OUT asks for; progress after every frame, cancellation between frames.
Result<bool> write_frames(Device& device, const std::string& ffmpeg, int count,
                          const std::function<Camera2D(int frame, DrawList& list)>& build, const std::string& out_path,
                          const RenderSettings& settings, const JobControl& control) {
  if (control.cancelled()) return cancelled_at(out_path);
  const RenderOutput kind = render_output_kind(out_path).value();
  auto sink = kind == RenderOutput::png_folder
                  ? output::start_png_folder_sink(out_path, settings.width, settings.height)
                  : output::start_video_sink(ffmpeg, out_path, kind, settings.width, settings.height, settings.fps);
  if (!sink) return sink.error();
  DrawList list;
  std::vector<uint8_t> rgba;
  std::string failure;
  const View gl_view = full_view(device, settings);
  for (int i = 0; i < count && failure.empty(); ++i) {
    const Camera2D camera = build(i, list);
    device.context->bind_framebuffer();
    device.renderer->draw(list, camera, gl_view);
    device.context->read_rgba(rgba);
    failure = control.cancelled() ? "cancelled" : (*sink)->write(rgba);
    if (failure.empty() && control.progress) control.progress(i + 1, count);
  }
  if (failure.empty()) failure = control.cancelled() ? "cancelled" : (*sink)->finish();
  if (!failure.empty()) {
    (*sink)->abandon();
    return make_error(out_path, failure);
  }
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
  auto ffmpeg = check_render(scene.animation, source, out_path, settings);
  if (!ffmpeg) return ffmpeg.error();
  const bool still = settings.onion_ghosts > 0;
  // A still is seen by a camera that holds every pose.
  auto frames = plan_frames(scene, source, settings, still ? CameraMode::fit : settings.camera);
  if (!frames) return frames.error();
  auto device = start_device(out_path, settings);
  if (!device) return device.error();
  FrameSequence& sequence = frames.value();
  if (still) {
    DrawList list;
    sequence.build_onion(settings.onion_ghosts, list);
    return write_still(device.value(), list, sequence.camera(sequence.count() - 1), out_path, settings, control);
  }
  return write_frames(
      device.value(), ffmpeg.value(), sequence.count(),
      [&](int i, DrawList& list) {
        sequence.build(i, list);
        return sequence.camera(i);
      },
      out_path, settings, control);
}

Result<bool> render_animation(const AnimatedInScene& scene, const std::string& source, const std::string& out_path,
                              const RenderSettings& settings, const JobControl& control) {
  const Animation& animation = scene.animated.animation;
  auto ffmpeg = check_render(animation, source, out_path, settings);
  if (!ffmpeg) return ffmpeg.error();
  const bool still = settings.onion_ghosts > 0;
  const std::vector<BakedFrame> baked = bake(animation, settings.fps);
  if (baked.empty()) return make_error(source, "nothing to render: the animation has no frames");
  if (auto finite = check_frames_finite(baked); !finite) return make_error(source, finite.error().text());
  const std::vector<PlacedFrame> placed =
      place_frames(baked, scene.placement, scene.doodle, scene.animated.scene.vocabulary->scene_thresholds);
  if (auto finite = check_placed_frames(placed); !finite) return make_error(source, finite.error().text());
  const std::vector<JointId> joints = baked_joint_ids(animation.skeleton());
  auto device = start_device(out_path, settings);
  if (!device) return device.error();
  const Camera2D camera = image_camera(settings.width, settings.height);
  const double aspect = double(settings.width) / settings.height;
  if (still) {
    // Ghosts evenly spaced in time before the last frame, as sample_onion_ghosts spaces the 2D ones.
    std::vector<PlacedFrame> poses;
    const size_t ghosts = size_t(settings.onion_ghosts), last = placed.size() - 1;
    for (size_t i = 0; i < ghosts && last > 0; ++i) poses.push_back(placed[i * last / ghosts]);
    poses.push_back(placed.back());
    DrawList list;
    build_scene_onion(scene.scene, poses, joints, scene.drawn, aspect, list);
    return write_still(device.value(), list, camera, out_path, settings, control);
  }
  return write_frames(
      device.value(), ffmpeg.value(), int(placed.size()),
      [&](int i, DrawList& list) {
        const PlacedFrame& frame = placed[size_t(i)];
        build_scene_view(scene.scene, &frame, joints, scene.drawn, aspect, list, {}, animation.start_time() + frame.t);
        return camera;
      },
      out_path, settings, control);
}

}  // namespace doodle
