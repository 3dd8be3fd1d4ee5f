// The 2D camera: a centre and a scale, fitted to the whole scene or following the character.
#include <doodle/render.hpp>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace doodle {

Vec2 Camera2D::world_to_pixel(Vec2 world, int width, int height) const {
  return {(world.x - center.x) * pixels_per_metre + width * 0.5,
          height * 0.5 - (world.y - center.y) * pixels_per_metre};
}

Vec2 Camera2D::pixel_to_world(Vec2 pixel, int width, int height) const {
  return {center.x + (pixel.x - width * 0.5) / pixels_per_metre,
          center.y + (height * 0.5 - pixel.y) / pixels_per_metre};
}

Bounds Camera2D::visible(int width, int height) const {
  Bounds bounds;
  bounds.add(pixel_to_world({0, 0}, width, height));
  bounds.add(pixel_to_world({double(width), double(height)}, width, height));
  return bounds;
}

Camera2D fit_camera(const Bounds& bounds, int width, int height, double margin_fraction) {
  Camera2D camera;
  if (bounds.empty() || width <= 0 || height <= 0) return camera;
  double margin = std::clamp(margin_fraction, 0.0, 0.45) * height;
  double usable_w = std::max(1.0, width - 2 * margin), usable_h = std::max(1.0, height - 2 * margin);
  Vec2 size = glm::max(bounds.size(), Vec2{0.25, 0.25});  // a point still gets a sensible zoom
  camera.pixels_per_metre = std::min(usable_w / size.x, usable_h / size.y);
  camera.center = bounds.center();
  return camera;
}

Camera2D follow_camera(const Camera2D& previous, const Bounds& subject, int width, int height, double view_height,
                       double dead_zone) {
  Camera2D camera = previous;
  if (width <= 0 || height <= 0 || !(view_height > 0)) return camera;
  camera.pixels_per_metre = height / view_height;
  double half_w = width * 0.5 / camera.pixels_per_metre;
  double zone = std::clamp(dead_zone, 0.0, 0.95) * half_w;
  if (!subject.empty()) {
    if (subject.max.x > camera.center.x + zone) camera.center.x = subject.max.x - zone;
    if (subject.min.x < camera.center.x - zone) camera.center.x = subject.min.x + zone;
  }
  // The ground sits a tenth of the view above the bottom edge, unless the subject flies higher.
  camera.center.y = 0.4 * view_height;
  if (!subject.empty()) {
    double top_room = camera.center.y + 0.45 * view_height;
    if (subject.max.y > top_room) camera.center.y += subject.max.y - top_room;
  }
  return camera;
}

}  // namespace doodle
