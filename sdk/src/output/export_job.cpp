// The export job: the animation sampled and built as glTF or BVH bytes (the export stage), in 3D
// placed in its scene first, then written by the one atomic writer, so that the file is complete
// or absent.
#include <doodle/export.hpp>
#include <doodle/files.hpp>
#include <doodle/output.hpp>

#include <functional>

namespace doodle {

namespace {

// What both exports share around making the bytes: the format, the target, the size, the
// cancellation and the atomic write.
Result<bool> write_export(const Animation& animation, const std::string& source, const std::string& out_path,
                          double fps, const JobControl& control,
                          const std::function<Result<std::string>(ExportFormat)>& make_bytes) {
  auto format = export_format_for_path(out_path);
  if (!format)
    return make_error(out_path,
                      std::string("cannot tell the format: OUT must end in one of ") + supported_export_extensions());
  if (auto replaceable = check_replaceable_file(out_path); !replaceable) return replaceable.error();
  if (auto size = check_output_size(animation, fps); !size) return make_error(source, size.error().text());
  if (!(fps > 0)) return make_error(source, "fps must be positive");
  auto bytes = make_bytes(*format);
  if (!bytes) return make_error(source, bytes.error().text());
  if (control.cancelled()) return make_error(out_path, "cancelled");
  if (auto written = write_file_atomically(out_path, bytes.value()); !written) return written.error();
  if (control.progress) control.progress(1, 1);
  return true;
}

}  // namespace

Result<bool> export_animation_file(const Animation& animation, const std::string& source, const std::string& out_path,
                                   double fps, const JobControl& control) {
  return write_export(animation, source, out_path, fps, control,
                      [&](ExportFormat format) { return export_animation(animation, format, fps); });
}

Result<bool> export_animation_file(const AnimatedInScene& scene, const std::string& source, const std::string& out_path,
                                   double fps, const JobControl& control) {
  const Animation& animation = scene.animated.animation;
  return write_export(animation, source, out_path, fps, control, [&](ExportFormat format) {
    // The clip at bake's times, each pose's root placed as place_frames places bake's frames.
    ExportClip clip = sample_clip(animation, fps);
    for (size_t k = 0; k < clip.times.size(); ++k) {
      const PlacedRoot root = place_root(scene.placement, scene.doodle, clip.times[k], clip.poses[k].hip);
      clip.placed_hips.push_back(root.hip);
      clip.headings.push_back(root.heading);
    }
    ExportOptions options;
    options.joint_sides = joint_sides(scene.animated.scene.vocabulary->scene_thresholds);
    return export_clip(animation.skeleton(), clip, format, options);
  });
}

}  // namespace doodle
