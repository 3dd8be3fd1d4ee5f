// The canvas's views: default, Fit, and kept across a resize.
#include "app/model/view_fit.hpp"

#include <algorithm>
#include <cmath>

namespace doodle::editor {

namespace {
constexpr double kViewHeight = 3.4, kLeftOfFeet = 0.9, kGroundAboveBottom = 0.35;
constexpr double kMinZoom = 20, kMaxZoom = 3000;  // pixels per metre, as the wheel allows
}  // namespace

Camera2D default_view(double width, double height) {
  Camera2D camera;
  double ppm = std::max(40.0, height / kViewHeight);
  camera.pixels_per_metre = ppm;
  camera.center = {width * 0.5 / ppm - kLeftOfFeet, height * 0.5 / ppm - kGroundAboveBottom};
  return camera;
}

Bounds content_bounds(const SceneState& scene) {
  Bounds bounds;
  for (const TimedPoint& p : scene.motion.points) bounds.add(p.position());
  const auto& skeleton = scene.character.skeleton;
  if (!skeleton) return bounds;
  double x0 = scene.motion.points.empty() ? 0 : scene.motion.points.front().x;
  bounds.add(Vec2{x0 - 0.3, 0});
  bounds.add(Vec2{x0 + 0.5, skeleton->height});
  if (scene.animation && !scene.recognition.motions.empty()) {
    Pose pose;
    scene.animation->sample_into(scene.animation->duration(), pose);
    for (Vec2 joint : joint_positions(*skeleton, pose))
      if (std::isfinite(joint.x) && std::isfinite(joint.y)) bounds.add(joint);
  }
  return bounds;
}

Camera2D fit_view(const Bounds& content, double width, double height) {
  Camera2D fallback = default_view(width, height);
  if (content.empty() || width <= 0 || height <= 0) return fallback;
  Bounds shown = fallback.visible(int(width), int(height));
  double margin = 0.04 * kViewHeight;
  if (content.min.x >= shown.min.x + margin && content.max.x <= shown.max.x - margin &&
      content.min.y >= shown.min.y + margin && content.max.y <= shown.max.y - margin)
    return fallback;
  Bounds with_ground = content;
  with_ground.add(Vec2{content.min.x, 0});
  Camera2D camera = fit_camera(with_ground, int(width), int(height));
  // Zoomed out for the width, the height has room to spare: the ground near the bottom, as in the
  // default view, rather than in the middle.
  double half_height = 0.5 * height / camera.pixels_per_metre;
  camera.center.y = std::min(with_ground.min.y, 0.0) - 0.1 * height / camera.pixels_per_metre + half_height;
  if (camera.pixels_per_metre > fallback.pixels_per_metre) {  // a small doodle far off: no closer than the default
    camera.pixels_per_metre = fallback.pixels_per_metre;
    camera.center.y = fallback.center.y;
  }
  camera.pixels_per_metre = std::clamp(camera.pixels_per_metre, kMinZoom, kMaxZoom);
  return camera;
}

Camera2D followed_view(const Camera2D& camera, double hip_x, double width) {
  Camera2D out = camera;
  double reach = 0.6 * width * 0.5 / camera.pixels_per_metre;
  double offset = hip_x - camera.center.x;
  if (offset > reach) out.center.x = hip_x - reach;
  if (offset < -reach) out.center.x = hip_x + reach;
  return out;
}

bool ground_in_view(const Camera2D& camera, double width, double height) {
  Bounds shown = camera.visible(int(width), int(height));
  return shown.min.y < 0 && shown.max.y > 0;
}

Camera2D resized_view(const Camera2D& camera, double old_width, double old_height, double width, double height) {
  if (old_width <= 0 || old_height <= 0 || width <= 0 || height <= 0) return camera;
  Camera2D out = camera;
  Vec2 bottom_left = camera.pixel_to_world({0, old_height}, int(old_width), int(old_height));
  out.pixels_per_metre = std::clamp(camera.pixels_per_metre * height / old_height, kMinZoom, kMaxZoom);
  out.center = bottom_left + Vec2{width * 0.5 / out.pixels_per_metre, height * 0.5 / out.pixels_per_metre};
  if (!ground_in_view(out, width, height))  // the ground a tenth of the view above the bottom
    out.center.y = height * 0.4 / out.pixels_per_metre;
  return out;
}

}  // namespace doodle::editor
