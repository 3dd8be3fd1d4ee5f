// The export job: the animation sampled and built as glTF or BVH bytes (the export stage), in 3D
// placed in its scene first, then written by the one atomic writer, so that the file is complete
// or absent.
#include <doodle/export.hpp>
#include <doodle/files.hpp>
#include <doodle/output.hpp>

#include <functional>

namespace doodle {

namespace {

// What every export shares around making the bytes: the format, the target, the size, the
// cancellation and the atomic write. make_bytes locates its own errors (at the sketch, or at a
// character's rig file).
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
  if (!bytes) return bytes.error();
  if (control.cancelled()) return make_error(out_path, "cancelled");
  if (auto written = write_file_atomically(out_path, bytes.value()); !written) return written.error();
  if (control.progress) control.progress(1, 1);
  return true;
}

}  // namespace

Result<bool> export_animation_file(const Animation& animation, const std::string& source, const std::string& out_path,
                                   double fps, const JobControl& control) {
  return write_export(animation, source, out_path, fps, control, [&](ExportFormat format) -> Result<std::string> {
    auto bytes = export_animation(animation, format, fps);
    if (!bytes) return make_error(source, bytes.error().text());
    return bytes;
  });
}

Result<bool> export_character_file(const Animation& animation, const std::string& source, const std::string& rig_path,
                                   const std::string& out_path, double fps, const JobControl& control) {
  return write_export(animation, source, out_path, fps, control, [&](ExportFormat format) -> Result<std::string> {
    if (format == ExportFormat::bvh)
      return make_error(out_path, "a character rig (--character) is written only as .glb or .gltf, not .bvh");
    const CharacterRigLimits limits;
    auto rig = read_text_file(rig_path, limits.max_bytes, "glTF file");
    if (!rig) return rig.error();
    const ExportClip clip = sample_clip(animation, fps);
    if (auto checked = check_export_clip(clip); !checked) return make_error(source, checked.error().text());
    auto bytes = export_clip_on_character(animation.skeleton(), clip, rig.value(), format, limits);
    if (!bytes) return make_error(rig_path, bytes.error().text());
    return bytes;
  });
}

namespace {

// The scene's proxies (the ground, which has no outline, left out) and camera, for a glTF export.
ExportSceneProps scene_props_of(const Scene& scene) {
  ExportSceneProps props;
  for (const ProxySolid& solid : scene.solids)
    if (!solid.corners.empty() && !solid.polygons.empty())
      props.solids.push_back({solid.name, solid.corners, solid.polygons});
  props.camera_position = scene.camera.position;
  props.camera_target = scene.camera.target;
  props.camera_fov_deg = scene.camera.fov_deg;
  props.camera_aspect = double(RenderSettings{}.width) / double(RenderSettings{}.height);
  return props;
}

}  // namespace

Result<bool> export_animation_file(const AnimatedInScene& scene, const std::string& source, const std::string& out_path,
                                   double fps, const JobControl& control, bool with_scene) {
  const Animation& animation = scene.animated.animation;
  return write_export(animation, source, out_path, fps, control, [&](ExportFormat format) -> Result<std::string> {
    if (with_scene && format == ExportFormat::bvh)
      return make_error(out_path, "the scene (--with-scene) is written only into .glb or .gltf: a BVH holds no meshes");
    // The clip at bake's times, each pose's root placed as place_frames places bake's frames.
    ExportClip clip = sample_clip(animation, fps);
    for (size_t k = 0; k < clip.times.size(); ++k) {
      const PlacedRoot root = place_root(scene.placement, scene.doodle, clip.times[k], clip.poses[k].hip);
      clip.placed_hips.push_back(root.hip);
      clip.headings.push_back(root.heading);
    }
    ExportOptions options;
    options.joint_sides = joint_sides(scene.animated.scene.vocabulary->scene_thresholds);
    const ExportSceneProps props = scene_props_of(scene.scene);
    if (with_scene) options.scene_props = &props;
    auto bytes = export_clip(animation.skeleton(), clip, format, options);
    if (!bytes) return make_error(source, bytes.error().text());
    return bytes;
  });
}

}  // namespace doodle
