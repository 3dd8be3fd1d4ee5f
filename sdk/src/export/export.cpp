// The export entry point: the output format by extension, and animation -> file bytes.
#include <doodle/export.hpp>

#include "export/gltf_model.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

namespace doodle {

std::optional<ExportFormat> export_format_for_path(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return std::nullopt;
  std::string extension = path.substr(dot);
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  if (extension == ".glb") return ExportFormat::glb;
  if (extension == ".gltf") return ExportFormat::gltf;
  if (extension == ".bvh") return ExportFormat::bvh;
  return std::nullopt;
}

const char* supported_export_extensions() { return ".glb, .gltf, .bvh"; }

Result<bool> check_export_clip(const ExportClip& clip) {
  // Non-finite numbers would make a .glb the validator refuses and a .bvh with "-nan".
  for (size_t i = 0; i < clip.poses.size(); ++i) {
    const Pose& pose = clip.poses[i];
    bool ok = within_farthest(pose.hip.x) && within_farthest(pose.hip.y);
    for (double angle : pose.world_angles) ok = ok && std::isfinite(angle);
    if (i < clip.placed_hips.size()) {
      const Vec3& hip = clip.placed_hips[i];
      ok = ok && within_farthest(hip.x) && within_farthest(hip.y) && within_farthest(hip.z);
    }
    if (i < clip.headings.size()) ok = ok && within_farthest(clip.headings[i]);
    if (!ok)
      return make_error("animation", "a non-finite or far-off pose at t = " + std::to_string(clip.times[i]) +
                                         " s: a plugin or keyframe program gave an impossible value");
  }
  return true;
}

Result<std::string> export_clip(const Skeleton& skeleton, const ExportClip& clip, ExportFormat format,
                                const ExportOptions& options) {
  if (auto checked = check_export_clip(clip); !checked) return checked.error();
  if (format == ExportFormat::bvh) return build_bvh(skeleton, clip, options);
  auto model = build_gltf_model(skeleton, clip, options);
  if (!model) return model.error();
  return serialize_gltf(model.value(), format == ExportFormat::glb ? GltfContainer::binary : GltfContainer::json);
}

Result<std::string> export_animation(const Animation& animation, ExportFormat format, double fps,
                                     const ExportOptions& options) {
  if (!(fps > 0)) return make_error("fps", "must be positive");
  return export_clip(animation.skeleton(), sample_clip(animation, fps), format, options);
}

}  // namespace doodle
