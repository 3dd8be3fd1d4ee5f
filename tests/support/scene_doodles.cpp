// Projection of 3D gestures into a scene camera's image (and into a side view) for the tests.
#include "scene_doodles.hpp"

#include <cmath>
#include <functional>
#include <sstream>

namespace doodle::test {
namespace {

// The point of gesture g at fraction s in its vertical plane: along the travel, up.
struct PlanePoint {
  double along, up;
};

PlanePoint gesture_point(const SceneGesture& g, double s) {
  double along = 0, up = 0;
  if (g.loops > 0 && s > 0.3 && s < 0.7) {
    double phi = 2 * kPi * g.loops * (s - 0.3) / 0.4;
    along = 0.3 * std::sin(phi), up = 0.3 * (std::cos(phi) - 1);
  }
  return {along, up + g.bump * std::sin(kPi * s)};
}

// Draws every gesture through `emit(gesture, s, plane point)`, at `rate` points a second.
TimedStroke draw(const std::vector<SceneGesture>& gestures, double rate,
                 const std::function<Vec2(const SceneGesture&, double, PlanePoint)>& emit) {
  TimedStroke stroke;
  double t = 0;
  if (gestures.empty()) return stroke;
  Vec2 first = emit(gestures.front(), 0, {0, 0});
  stroke.push_back({first.x, first.y, t});
  for (const SceneGesture& g : gestures) {
    int n = std::max(4, int(g.duration * rate));
    for (int i = 1; i <= n; ++i) {
      double s = double(i) / n;
      t += 1 / rate;
      Vec2 p = emit(g, s, gesture_point(g, s));
      stroke.push_back({p.x, p.y, t});
    }
  }
  return stroke;
}

}  // namespace

TimedStroke draw_over_scene(const SceneCamera& camera, const std::vector<SceneGesture>& gestures, double rate) {
  return draw(gestures, rate, [&](const SceneGesture& g, double s, PlanePoint p) {
    Vec3 travel{g.end.x - g.start.x, 0, g.end.z - g.start.z};
    Vec3 way = glm::length(travel) > 0 ? glm::normalize(travel) : Vec3{1, 0, 0};
    Vec3 base = g.start + s * (g.end - g.start);
    return camera.project(base + p.along * way + Vec3{0, p.up, 0});
  });
}

TimedStroke draw_side_on(const std::vector<SceneGesture>& gestures, double rate) {
  // Gestures laid end to end along x, each as long as its travel in the plan.
  std::vector<double> offsets;
  double x = 0;
  for (const SceneGesture& g : gestures) {
    offsets.push_back(x);
    x += std::hypot(g.end.x - g.start.x, g.end.z - g.start.z);
  }
  return draw(gestures, rate, [&](const SceneGesture& g, double s, PlanePoint p) {
    size_t k = size_t(&g - gestures.data());
    double length = std::hypot(g.end.x - g.start.x, g.end.z - g.start.z);
    return Vec2{offsets[k] + s * length + p.along, p.up};
  });
}

std::string scene_text(const Vec3& position, const Vec3& target, const std::string& proxies, double fov) {
  std::ostringstream out;
  out << R"({"format": "doodle-scene", "version": 1, "camera": {"position": [)" << position.x << ", " << position.y
      << ", " << position.z << "], \"target\": [" << target.x << ", " << target.y << ", " << target.z
      << "], \"fov\": " << fov << R"(}, "proxies": [{"type": "ground"})" << (proxies.empty() ? "" : ", ") << proxies
      << "]}";
  return out.str();
}

SceneExample animate_sketch_in_scene(const std::string& path, double fps) {
  SceneExample out;
  auto read = read_sketch_file(path);
  if (!read) return out.error = read.error().text(), out;
  out.sketch = read.value();
  auto scene_path = resolve_scene_path(path, out.sketch.scene);
  if (!scene_path) return out.error = scene_path.error().text(), out;
  auto scene = read_scene_file(scene_path.value());
  if (!scene) return out.error = scene.error().text(), out;
  auto animated = animate_in_scene(out.sketch, scene.value());
  if (!animated) return out.error = animated.error().text(), out;
  out.animated = std::move(animated.value());
  out.frames = out.animated.frames(fps);
  return out;
}

}  // namespace doodle::test
