// Doodles drawn over a scene's camera for the scene and placement tests: gestures given in 3D
// (ground point to ground point, a bump above the line between them, loops at the top) and
// projected into the camera's image, the way a user drawing over that view would draw them.
#pragma once
#include <doodle/placement.hpp>
#include <doodle/scene.hpp>

#include <string>
#include <vector>

namespace doodle::test {

struct SceneGesture {
  Vec3 start, end;       // where the gesture leaves and reaches the ground
  double bump = 0.25;    // height above the straight line start -> end at its middle (m)
  double duration = 0.5; // seconds
  int loops = 0;         // clockwise loops at the top (front flips)
};

// One pen-down stroke at `rate` Hz, starting with the first gesture's start point at t = 0.
TimedStroke draw_over_scene(const SceneCamera& camera, const std::vector<SceneGesture>& gestures, double rate = 60);
// The same gestures in a side view (x along the travel, y up, ground y = 0): what a 2D sketch of
// them looks like, for comparing heights read in perspective with those read side-on.
TimedStroke draw_side_on(const std::vector<SceneGesture>& gestures, double rate = 60);

// A scene file's text: a camera at `position` looking at `target`, a ground and `proxies` (JSON
// objects, comma-separated).
std::string scene_text(const Vec3& position, const Vec3& target, const std::string& proxies, double fov = 50);

// A sketch file with a scene, read, its scene resolved and read, animated in it and its frames
// placed at `fps`; `error` says what failed on the way (empty when nothing did).
struct SceneExample {
  SketchFile sketch;
  AnimatedInScene animated;
  std::vector<PlacedFrame> frames;
  std::string error;
};
SceneExample animate_sketch_in_scene(const std::string& path, double fps);

}  // namespace doodle::test
