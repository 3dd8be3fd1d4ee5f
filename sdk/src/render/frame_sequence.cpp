// Frames of an animation: the camera is planned over all frames first (one still shot that holds
// every pose, or a follow shot when that would make the character too small), then each frame's
// scene is built on demand with the doodle played up to that moment.
#include <doodle/render.hpp>

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace doodle {

Result<CameraMode> parse_camera_mode(const std::string& text) {
  if (text == "auto" || text == "automatic") return CameraMode::automatic;
  if (text == "fit") return CameraMode::fit;
  if (text == "follow") return CameraMode::follow;
  return make_error("--camera", "'" + text + "' is not a camera: auto, fit or follow");
}

int frame_count(double duration, double fps) {
  if (!(fps > 0) || !std::isfinite(duration) || duration < 0) return 1;
  return int(std::floor(duration * fps + 1e-9)) + 1;
}

FrameSequence::FrameSequence(AnimatedSceneView scene, FrameSettings settings)
    : scene_(std::move(scene)), settings_(std::move(settings)) {
  const int n = frame_count(scene_.duration, settings_.fps);
  const int w = settings_.width, h = settings_.height;
  cameras_.resize(size_t(n));

  // Where the character is in every frame, and where everything is over the whole animation.
  std::vector<Bounds> character(static_cast<size_t>(n));
  Bounds all;
  for (int i = 0; i < n; ++i) {
    SceneInput input;
    input.skeleton = scene_.skeleton;
    input.jump_line_height = 0;
    if (scene_.skeleton && scene_.sample_pose) {
      scene_.sample_pose(time(i), pose_);
      input.pose = &pose_;
    }
    character[size_t(i)] = scene_bounds(input);
    all.add(character[size_t(i)]);
  }
  SceneInput doodle_only;
  doodle_only.doodle = scene_.doodle;
  doodle_only.jump_line_height = scene_.jump_line_height;
  all.add(scene_bounds(doodle_only));

  Camera2D still = fit_camera(all, w, h, settings_.margin_fraction);
  // A wide doodle leaves height to spare: it goes above the scene, keeping the ground low in the
  // picture rather than floating in the middle over a band of earth.
  if (!all.empty()) {
    double half_view = 0.5 * h / still.pixels_per_metre,
           margin = settings_.margin_fraction * h / still.pixels_per_metre;
    still.center.y = all.min.y - margin + half_view;
  }
  double character_height = scene_.skeleton && scene_.skeleton->height > 0 ? scene_.skeleton->height : 1.75;
  follows_ = settings_.camera == CameraMode::follow ||
             (settings_.camera == CameraMode::automatic &&
              character_height * still.pixels_per_metre < settings_.min_character_fraction * h);
  if (!follows_) {
    std::fill(cameras_.begin(), cameras_.end(), still);
    return;
  }
  // The follow shot shows a few character heights and the jump line, whatever the doodle's size.
  double view_height = std::max(2.2 * character_height, 1.6 * scene_.jump_line_height + character_height);
  Camera2D camera;
  camera.center.x = character[0].empty() ? 0 : character[0].center().x;
  for (int i = 0; i < n; ++i) {
    camera = follow_camera(camera, character[size_t(i)], w, h, view_height);
    cameras_[size_t(i)] = camera;
  }
}

double FrameSequence::time(int frame) const {
  double t = settings_.fps > 0 ? frame / settings_.fps : 0;
  return std::clamp(t, 0.0, std::max(0.0, scene_.duration));
}

SceneInput FrameSequence::input_at(double t, const Pose& pose, const Camera2D& camera) const {
  SceneInput input;
  input.skeleton = scene_.skeleton;
  input.pose = scene_.skeleton && scene_.sample_pose ? &pose : nullptr;
  input.doodle = scene_.doodle;
  input.stroke_starts = scene_.stroke_starts;
  input.tokens = scene_.tokens;
  input.motions = scene_.motions;
  input.played_until = scene_.start_time + t;
  input.jump_line_height = scene_.jump_line_height;
  input.show_skeleton = settings_.show_skeleton;
  input.visible = camera.visible(settings_.width, settings_.height);
  return input;
}

void FrameSequence::build(int frame, DrawList& out) {
  frame = std::clamp(frame, 0, count() - 1);
  double t = time(frame);
  if (scene_.skeleton && scene_.sample_pose) scene_.sample_pose(t, pose_);
  build_scene(input_at(t, pose_, cameras_[size_t(frame)]), settings_.style, out);
}

void FrameSequence::build_onion(int ghosts, DrawList& out) {
  const int last = count() - 1;
  const double t = std::isfinite(scene_.duration) ? std::max(0.0, scene_.duration) : 0.0;  // the very end
  std::vector<Pose> ghost_poses;
  if (scene_.skeleton && scene_.sample_pose) {
    sample_onion_ghosts(scene_.sample_pose, t, ghosts, ghost_poses);
    scene_.sample_pose(t, pose_);
  }
  SceneInput input = input_at(t, pose_, cameras_[size_t(last)]);
  input.ghosts = ghost_poses;
  input.played_until = std::numeric_limits<double>::infinity();  // the whole doodle, and no playhead dot
  build_scene(input, settings_.style, out);
}

}  // namespace doodle
