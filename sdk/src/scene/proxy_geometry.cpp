// The scene's geometry: the camera's rays and projection, convex proxy solids (ray entry by
// clipping against each face, depth of a point inside), shared by back-projection and the tests.
#include <doodle/scene.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace doodle {
namespace {

constexpr Vec3 kWorldUp{0, 1, 0};
// A ray this nearly parallel to a face never crosses it (and cannot divide by it).
constexpr double kParallel = 1e-12;
// A ray must travel this far before its first hit: the camera's own position is no hit.
constexpr double kMinHitDistance = 1e-9;

double half_height_tan(const SceneCamera& camera) { return std::tan(camera.fov_deg * kPi / 360.0); }

}  // namespace

Vec3 SceneCamera::forward() const { return glm::normalize(target - position); }
Vec3 SceneCamera::right() const { return glm::normalize(glm::cross(forward(), kWorldUp)); }
Vec3 SceneCamera::up() const { return glm::cross(right(), forward()); }

Vec3 SceneCamera::ray_direction(Vec2 image) const {
  double scale = half_height_tan(*this);
  return glm::normalize(forward() + scale * (image.x * right() + image.y * up()));
}

Vec2 SceneCamera::project(const Vec3& point, double* depth) const {
  Vec3 v = point - position;
  double along = glm::dot(v, forward());
  if (depth) *depth = along;
  double scale = half_height_tan(*this) * along;
  if (std::abs(scale) < kParallel) return {0, 0};
  return {glm::dot(v, right()) / scale, glm::dot(v, up()) / scale};
}

bool ProxySolid::inside(const Vec3& point) const {
  return std::all_of(faces.begin(), faces.end(),
                     [&](const HalfSpace& face) { return glm::dot(face.normal, point) <= face.offset; });
}

double ProxySolid::depth(const Vec3& point) const {
  double nearest = std::numeric_limits<double>::infinity();
  for (const HalfSpace& face : faces) {
    double inward = face.offset - glm::dot(face.normal, point);
    if (inward <= 0) return 0;
    nearest = std::min(nearest, inward);
  }
  return faces.empty() ? 0 : nearest;
}

std::optional<RayHit> cast_ray(const Scene& scene, const Vec3& origin, const Vec3& direction) {
  std::optional<RayHit> best;
  for (size_t s = 0; s < scene.solids.size(); ++s) {
    // Clip the ray against every face (Cyrus-Beck): it is inside from t_enter to t_exit.
    double t_enter = -std::numeric_limits<double>::infinity(), t_exit = std::numeric_limits<double>::infinity();
    Vec3 enter_normal = kWorldUp;
    bool missed = false;
    for (const HalfSpace& face : scene.solids[s].faces) {
      double towards = glm::dot(face.normal, direction);
      double inward = face.offset - glm::dot(face.normal, origin);
      if (std::abs(towards) < kParallel) {
        if (inward < 0) missed = true;
        continue;
      }
      double t = inward / towards;
      if (towards < 0) {
        if (t > t_enter) t_enter = t, enter_normal = face.normal;
      } else {
        t_exit = std::min(t_exit, t);
      }
    }
    if (missed || t_enter > t_exit || t_enter < kMinHitDistance) continue;
    if (!best || t_enter < best->distance) best = RayHit{t_enter, origin + t_enter * direction, enter_normal, s};
  }
  return best;
}

Penetration deepest_penetration(const Scene& scene, const Vec3& point) {
  Penetration deepest;
  for (size_t s = 0; s < scene.solids.size(); ++s) {
    double depth = scene.solids[s].depth(point);
    if (depth > deepest.depth) deepest = {depth, s};
  }
  return deepest;
}

}  // namespace doodle
