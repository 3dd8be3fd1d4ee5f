// A 2D animation placed in a 3D scene (paper 4.4, "3D motion synthesis"): the motion recognized in
// the gestures' planes plays along the route they make, the body turning smoothly to each
// gesture's direction of travel, feet left and right of the plane, the ground wherever the proxy
// surface under the gesture is. Also the whole path from a sketch with a scene to its 3D frames.
#pragma once
#include <doodle/pipeline.hpp>
#include <doodle/scene.hpp>

#include <array>
#include <nlohmann/json.hpp>
#include <vector>

namespace doodle {

// How the character stands in the scene over time (animation time, t = 0 at the first motion
// point): its heading (radians about +y, 0 facing +x) and the height of the ground under it.
struct ScenePlacement {
  struct Turn {
    double t0 = 0, t1 = 0, from = 0, to = 0;
  };
  double first_heading = 0;
  std::vector<Turn> turns;                      // in time order, each eased in and out
  std::vector<double> ground_t, ground_height;  // piecewise linear in time, level outside
  double heading(double t) const;
  double ground(double t) const;
};

// Headings: each motion's direction of travel along the route, reached from the last one at
// turn_rate_deg (mean; eased, so the peak is 1.5 times that) from the motion's start, or for a
// flight from its take-off (turning in the air drags no planted foot); a motion in place keeps
// the heading. Ground: a motion from one height to another (a leap onto a roof) rises
// or falls while both feet are off the ground, linearly in time, which keeps a flight a parabola.
ScenePlacement plan_placement(const Animation& animation, const std::vector<Motion>& motions,
                              const SceneDoodle& doodle, const SceneThresholds& thresholds, double in_place_max);

struct PlacedFrame {
  double t = 0;
  int motion = -1;
  std::array<Vec3, size_t(JointId::count)> joints{};
  Vec3 com{0, 0, 0};
};
// How far each joint sits to the character's right of its plane (left limbs negative): legs
// foot_offset, arms shoulder_offset, the body 0.
std::array<double, size_t(JointId::count)> joint_sides(const SceneThresholds& thresholds);
// Where a 2D pose's hip (`hip`, in the unrolled frame) is in the scene at time t, and the heading
// then: the root every placed joint hangs from.
struct PlacedRoot {
  Vec3 hip{0, 0, 0};
  double heading = 0;
};
PlacedRoot place_root(const ScenePlacement& placement, const SceneDoodle& doodle, double t, Vec2 hip);

// The baked 2D frames in the scene: a joint's offset from the hip along the plane turns with the
// heading, its height rides on the ground, right limbs go right of the plane and left limbs left.
std::vector<PlacedFrame> place_frames(const std::vector<BakedFrame>& frames, const ScenePlacement& placement,
                                      const SceneDoodle& doodle, const SceneThresholds& thresholds);
// An error naming the first placed frame (its time and motion) with a joint or centre of mass that
// is not a finite position within kFarthestPosition. Placement adds the route and the heading to
// frames check_frames_finite passed, so its results are checked again before they are drawn or printed.
Result<bool> check_placed_frames(const std::vector<PlacedFrame>& frames);
// `bake --json` in 3D: the 2D schema with [x, y, z] joints and com.
nlohmann::json placed_bake_to_json(const Animation& animation, const std::vector<PlacedFrame>& frames, double fps);
// Adds the scene to recognition_json_text's output: every motion's "scene" (start, end on the
// proxy surfaces, heading) and the top-level "scene" with the gestures' planes.
void add_scene_to_recognition_json(RecognitionJsonExtras& out, const std::vector<Motion>& motions, const SceneDoodle& doodle,
                                   const ScenePlacement& placement, double start_time);

// A sketch animated over its scene: back-projection, recognition in the planes, synthesis.
struct AnimatedInScene {
  AnimatedScene animated;  // recognition and the 2D animation of the unrolled doodle
  Scene scene;
  SceneDoodle doodle;
  ScenePlacement placement;
  std::vector<TimedStroke> drawn;  // the doodle as drawn over the camera's view (image coordinates)
  std::vector<PlacedFrame> frames(double fps) const;
};
// Fails as animate_scene does, and with back_project's located errors.
Result<AnimatedInScene> animate_in_scene(const SketchFile& sketch, const Scene& scene, const PluginPolicy& policy = {});

}  // namespace doodle
