// Sketching over a 3D scene (paper 4.4, docs/scene.md): the scene file ("doodle-scene" version 1)
// with its camera and proxy geometry, rays cast against that geometry, and back-projection of a
// doodle drawn over the camera's view into the vertical planes of its gestures.
#pragma once
#include <doodle/diagnostics.hpp>
#include <doodle/geometry.hpp>
#include <doodle/scene_thresholds.hpp>
#include <doodle/sketch.hpp>

#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace doodle {

using Vec3 = glm::dvec3;  // metres; x right, y up, z towards the default viewer (glTF's frame)

// A pinhole camera. The doodle is drawn in its image coordinates (docs/contract.md "Sketching over
// a scene"): origin at the image centre, y up, one unit = half the image height, so x runs over
// [-aspect, aspect] whatever the window's size.
struct SceneCamera {
  Vec3 position{0, 1.6, 10}, target{0, 1, 0};
  double fov_deg = 50;  // vertical field of view
  // The unit ray direction through image point `image`.
  Vec3 ray_direction(Vec2 image) const;
  // The image point of `point` and its depth along the view axis (<= 0: behind the camera).
  Vec2 project(const Vec3& point, double* depth = nullptr) const;
  Vec3 forward() const;
  Vec3 right() const;
  Vec3 up() const;
};

// A half-space: points p with dot(normal, p) <= offset are on its inner side.
struct HalfSpace {
  Vec3 normal{0, 1, 0};
  double offset = 0;
};

// Every proxy becomes convex solids (a wall with openings, several boxes around them): the
// intersection of its half-spaces. `corners` outline it for drawing (none for the ground).
struct ProxySolid {
  std::string name;   // the proxy's "name" (or its type), for messages
  std::string where;  // its place in the file: "proxies[2]"
  std::vector<HalfSpace> faces;
  std::vector<Vec3> corners;
  std::vector<std::vector<int>> polygons;  // faces as corner indices, counter-clockwise from outside
  bool inside(const Vec3& point) const;
  // How deep `point` is inside (metres to the nearest face), 0 outside.
  double depth(const Vec3& point) const;
};

struct Scene {
  SceneCamera camera;
  std::vector<ProxySolid> solids;
};

// Bounds that keep a hostile scene file small; each is reported, never a crash.
struct SceneLimits {
  size_t max_bytes = 16u << 20;
  size_t max_proxies = 1024;
  size_t max_openings = 64;            // per wall
  size_t max_solids = 4096;            // after walls are cut around their openings
  double max_abs_coordinate = 1.0e4;   // metres
  double min_size = 0.001;             // metres: thinner boxes and walls are mistakes
  int max_depth = 32;                  // JSON nesting
};

// Parses a scene file's text; errors name the JSON place ("proxies[2].max: not above min in y").
Result<Scene> parse_scene(std::string_view text, const SceneLimits& limits = {});
// Reads and parses a file; errors are prefixed with the file name.
Result<Scene> read_scene_file(const std::string& path, const SceneLimits& limits = {});

// The first solid a ray from `origin` along unit `direction` enters (origin outside it).
struct RayHit {
  double distance = 0;
  Vec3 point{0, 0, 0}, normal{0, 1, 0};
  size_t solid = 0;
};
std::optional<RayHit> cast_ray(const Scene& scene, const Vec3& origin, const Vec3& direction);
// The deepest any solid holds `point` (0 when it is outside every solid) and which solid.
struct Penetration {
  double depth = 0;
  size_t solid = 0;
};
Penetration deepest_penetration(const Scene& scene, const Vec3& point);

// One gesture of a doodle located in the scene: its ends are where the rays through its first
// and last points meet walkable proxy surfaces; its points lie in the vertical plane through them.
struct ScenePlane {
  size_t first = 0, last = 0;      // indices into the drawn MotionPoints (inclusive)
  Vec3 start{0, 0, 0}, end{0, 0, 0};  // on proxy surfaces
  size_t start_solid = 0, end_solid = 0;
  Vec3 direction{1, 0, 0};         // horizontal unit vector: the plane's x axis, the way of travel
  bool in_place = false;           // start and end closer than in_place_max: the plane faces the camera
  double route_start = 0;          // unrolled x of `start`
  double length() const;           // horizontal distance start -> end
};

// A doodle back-projected into its gestures' planes and laid end to end along the route they make:
// `unrolled` is what the 2D recognizer reads (x along the route, y above the line from each
// gesture's start height to its end height); `route` maps unrolled x back into the scene.
struct SceneDoodle {
  MotionPoints unrolled;
  std::vector<ScenePlane> planes;
  std::vector<double> route_x;      // unrolled x of the route's corners, non-decreasing
  std::vector<Vec3> route_corners;  // the ground points there (plane ends, in order)
  // The route's ground point at unrolled x (interpolated between plane ends, straight on beyond
  // them) and its horizontal direction there.
  Vec3 route_point(double x) const;
  Vec3 route_direction(double x) const;
};

// Back-projection (paper 4.4). Gestures end at pen lifts and at low points of the drawing that are
// not inside a loop (the pen falls and rises by valley_rise around them). `in_place_max`: metres
// below which a gesture is in place (its plane then faces the camera, Figure 10a). Errors name the
// point ("motion[1][40]: ...") that is over the sky, lands on a steep face, or travels straight
// towards or away from the camera.
Result<SceneDoodle> back_project(const Scene& scene, const std::vector<TimedStroke>& motion,
                                 const SceneThresholds& thresholds, double in_place_max);

}  // namespace doodle
