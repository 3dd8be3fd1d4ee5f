// Drawing the scene, its pure part: a character pose, the doodle and the ground as a DrawList of
// world-space shapes, the cameras that see them, SVG, and an animation's frames; no GL. The
// device part (the OpenGL 3.3 renderer, the headless EGL context) is doodle/gl_renderer.hpp.
#pragma once
#include <doodle/character.hpp>
#include <doodle/diagnostics.hpp>
#include <doodle/motion.hpp>
#include <doodle/recognizer.hpp>
#include <doodle/vocabulary.hpp>
#include <doodle/tokenizer.hpp>

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace doodle {

// ---------------------------------------------------------------------------------------------
// [SECTION] Draw list: what to draw, in world space (metres), no GL
// ---------------------------------------------------------------------------------------------

// Straight (not premultiplied) RGBA, each in [0, 1].
struct Rgba {
  float r = 0, g = 0, b = 0, a = 1;
  bool operator==(const Rgba&) const = default;
};
Rgba rgb_hex(uint32_t rrggbb, float alpha = 1);  // rgb_hex(0x2b2b33)
Rgba mix(Rgba from, Rgba to, float amount);       // amount 0: from, 1: to

// What a shape shows; lets tests and the editor find shapes without knowing the draw order.
enum class DrawRole : uint8_t {
  ground_fill, ground, jump_line,
  doodle, doodle_played, playhead, motion_marker,
  character_far, character, annotation_far, annotation,
  skeleton_bone, skeleton_joint,
  ghost_far, ghost,  // onion skin: earlier poses of the character (source: the ghost's index)
};
const char* to_string(DrawRole role);

// A polyline stroked with round caps and joins, `width` in reference pixels (see View). A path of
// one point is a dot. dash > 0 makes it dashed: dash pixels drawn, gap pixels left out, in a
// pattern anchored at world x = 0 so that it does not crawl when the camera moves.
struct DrawPath {
  uint32_t first = 0, count = 0;  // range in DrawList::points
  Rgba color;
  float width = 1;
  float dash = 0, gap = 0;
  DrawRole role = DrawRole::character;
  int source = -1;                // stroke, token, bone or motion index, by role; -1: none
};

// A filled convex polygon (drawn without outline), e.g. the ground below y = 0.
struct DrawFill {
  uint32_t first = 0, count = 0;  // range in DrawList::points, counter-clockwise or clockwise
  Rgba color;
  DrawRole role = DrawRole::ground_fill;
};

// Flat storage so that clear() and refilling a DrawList every frame allocates nothing once warm.
// Fills are drawn first, then paths, each in list order.
struct DrawList {
  Rgba background = rgb_hex(0xf7f4ec);
  std::vector<Vec2> points;
  std::vector<DrawPath> paths;
  std::vector<DrawFill> fills;

  void clear();
  // Appends a path/fill from points; returns its index. Empty input adds nothing and returns -1.
  int add_path(std::span<const Vec2> pts, Rgba color, float width, DrawRole role, int source = -1);
  int add_fill(std::span<const Vec2> pts, Rgba color, DrawRole role);
  std::span<const Vec2> path_points(const DrawPath& path) const;
  std::span<const Vec2> fill_points(const DrawFill& fill) const;
  std::vector<const DrawPath*> paths_with(DrawRole role) const;
};

// Axis-aligned bounds in world space.
struct Bounds {
  Vec2 min{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Vec2 max{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  bool empty() const { return !(min.x <= max.x && min.y <= max.y); }
  void add(Vec2 p);
  void add(const Bounds& other);
  Vec2 size() const { return empty() ? Vec2{0, 0} : max - min; }
  Vec2 center() const { return empty() ? Vec2{0, 0} : (min + max) * 0.5; }
};
Bounds bounds_of(const DrawList& list);  // every path and fill point (widths not included)

// Where each bone is in a pose: its start point and world angle. A root bone starts at the hip; a
// child at attach_fraction along its parent. Bones the pose has no angle for keep their reference
// angle. BoundStroke points map to the world as start + rotate(local, angle).
struct BoneFrame {
  Vec2 start{0, 0};
  Vec2 end{0, 0};
  double angle = 0;
  Vec2 to_world(Vec2 local) const;
};
std::vector<BoneFrame> bone_frames(const Skeleton& skeleton, const Pose& pose);

// Colours and widths of the scene; the defaults are the project's look (paper, ink, pastel tokens).
struct SceneStyle {
  Rgba paper = rgb_hex(0xf7f4ec);
  Rgba ink = rgb_hex(0x26262e);
  Rgba ink_far = rgb_hex(0x9c9ca8);           // the far (left) limbs, behind the body
  Rgba annotation_ink = rgb_hex(0x3d3550);
  Rgba ground = rgb_hex(0x3a3a40);
  Rgba ground_fill = rgb_hex(0xebe5d6);
  Rgba jump_line = rgb_hex(0x7fb3e6);
  Rgba doodle_neutral = rgb_hex(0x8a8f99);    // points outside every token
  Rgba skeleton = rgb_hex(0xd9534f);
  Rgba playhead = rgb_hex(0x26262e);
  // Token colours by symbol: a (curved rising), b (curved falling), e (/), f (\), g (|), h (-).
  Rgba token_a = rgb_hex(0x3b7dd8), token_b = rgb_hex(0xe8883a), token_e = rgb_hex(0x3aa66b);
  Rgba token_f = rgb_hex(0x9b59b6), token_g = rgb_hex(0xd64f6a), token_h = rgb_hex(0x2aa3a3);
  float unplayed_fade = 0.55f;  // the doodle not yet played is mixed this much towards the paper
  float character_width = 3.2f;
  float annotation_width = 2.6f;
  float doodle_width = 3.0f;
  float doodle_played_width = 4.0f;
  float ground_width = 2.5f;
  float jump_line_width = 2.0f;
  float jump_dash = 14.0f, jump_gap = 9.0f;
  float skeleton_width = 2.0f, skeleton_joint_size = 7.0f;
  float playhead_size = 14.0f;
  // Onion-skin ghosts: a cool grey apart from the ink, mixed towards the paper by an amount that
  // runs from ghost_fade_oldest (the first ghost) to ghost_fade_newest (the last); far limbs and
  // annotations fade ghost_far_fade of the rest of the way. Opaque colours, not translucency, so
  // that where a ghost's strokes cross they do not darken.
  Rgba ghost_ink = rgb_hex(0x56648a);
  float ghost_fade_oldest = 0.82f, ghost_fade_newest = 0.42f, ghost_far_fade = 0.45f;
  float ghost_width = 2.6f;
  Rgba token_color(char symbol) const;
};

enum class DoodleColoring { by_token, by_motion };

// Everything the scene shows. Spans and pointers are borrowed for the call only.
struct SceneInput {
  const Skeleton* skeleton = nullptr;  // null: no character
  const Pose* pose = nullptr;          // null: the character's reference pose
  std::span<const TimedPoint> doodle;  // motion points in drawing order (flatten_motion)
  std::span<const size_t> stroke_starts;  // where each pen-down stroke starts; none drawn across
  std::span<const Token> tokens;       // colour the doodle by token symbol
  std::span<const Motion> motions;     // by_motion colouring; their take-off/landing marks
  DoodleColoring coloring = DoodleColoring::by_token;
  // Sketch time played so far: the doodle up to it is highlighted, with a dot at that point.
  // -infinity: nothing played (no dot); +infinity: all played (no dot).
  double played_until = -std::numeric_limits<double>::infinity();
  double jump_line_height = 0.40;      // h_walk; <= 0: no jump line
  bool show_ground = true;
  bool show_skeleton = false;
  bool show_far_limbs = true;          // the duplicated left limbs, drawn lighter behind
  bool show_motion_markers = true;
  // Onion skin: earlier poses of the character, oldest first (see sample_onion_ghosts), drawn
  // behind the doodle and the character in ink that fades the older a ghost is.
  std::span<const Pose> ghosts;
  // The world region the ground and jump line must cover (usually the camera's view); empty:
  // the doodle and character with a generous margin.
  Bounds visible;
};

// The pure scene-building stage. Clears `out` and fills it (reusing its storage).
void build_scene(const SceneInput& input, const SceneStyle& style, DrawList& out);
DrawList build_scene(const SceneInput& input, const SceneStyle& style = {});

// What the camera should keep in view: the doodle, the character in the given poses (its strokes),
// the ground at y = 0 and the jump line.
Bounds scene_bounds(const SceneInput& input, std::span<const Pose> poses = {});

// Onion skin: `count` ghost poses at animation times evenly spaced over [0, until), the first at 0
// and none at `until` itself (where the solid pose stands), sampled into `ghosts` oldest first.
// Its storage is reused, so that an editor frame that draws them allocates nothing once warm.
void sample_onion_ghosts(const std::function<void(double t, Pose& pose)>& sample_pose, double until, int count,
                         std::vector<Pose>& ghosts);

// ---------------------------------------------------------------------------------------------
// [SECTION] Camera: world (metres, y up) to pixels
// ---------------------------------------------------------------------------------------------

// A uniform-scale 2D camera: `center` lands in the middle of the viewport.
struct Camera2D {
  Vec2 center{0, 0.9};
  double pixels_per_metre = 200;
  // Pixel coordinates with the origin at the viewport's top-left, y down (how images are read).
  Vec2 world_to_pixel(Vec2 world, int width, int height) const;
  Vec2 pixel_to_world(Vec2 pixel, int width, int height) const;
  Bounds visible(int width, int height) const;
};

// Fits `bounds` into the viewport leaving margin_fraction of its height on every side.
Camera2D fit_camera(const Bounds& bounds, int width, int height, double margin_fraction = 0.08);

// Follows a subject: the scale shows `view_height` metres, the camera moves horizontally only
// when the subject leaves the middle dead_zone fraction of the view (no jitter), and vertically
// keeps the ground near the bottom unless the subject rises above the view.
Camera2D follow_camera(const Camera2D& previous, const Bounds& subject, int width, int height,
                       double view_height, double dead_zone = 0.4);

// A label placed in the world (its baseline centred on `at`), for draw_list_svg.
struct SvgText {
  Vec2 at{0, 0};
  std::string text;
  Rgba color = rgb_hex(0x26262e);
  float size = 15;  // reference pixels, scaled by pixel_ratio like widths
};

// The draw list as an SVG document of width x height pixels seen through `camera`: fills, then
// paths (round caps, dashes), then the texts. Roles are kept as data-role attributes.
std::string draw_list_svg(const DrawList& list, const Camera2D& camera, int width, int height, float pixel_ratio = 1,
                          std::span<const SvgText> texts = {});

// One gesture example of a vocabulary (gestures.json) recognized and laid out for a picture of
// width x height pixels: the doodle by token, each motion's name above it, each token's letter.
struct GesturePicture {
  DrawList list;
  Camera2D camera;
  std::vector<SvgText> labels;
  Recognition recognition;
};
GesturePicture picture_of_gesture(const GestureExample& example, const Vocabulary& vocabulary, int width, int height);

// ---------------------------------------------------------------------------------------------
// [SECTION] Frames of an animation: the camera planned over the whole animation, one scene per frame
// ---------------------------------------------------------------------------------------------

// What an animation shows, borrowed for the FrameSequence's lifetime. The pose comes from a
// callback so that replayed (Animation::sample_into) and live animations both fit.
struct AnimatedSceneView {
  const Skeleton* skeleton = nullptr;
  double duration = 0;    // seconds of animation
  double start_time = 0;  // the sketch time that animation time 0 corresponds to
  std::function<void(double t, Pose& pose)> sample_pose;
  std::span<const TimedPoint> doodle;
  std::span<const size_t> stroke_starts;
  std::span<const Token> tokens;
  std::span<const Motion> motions;
  double jump_line_height = 0.40;
};

enum class CameraMode {
  automatic,  // fit while the character stays at least min_character_fraction of the view tall, else follow
  fit,        // one still camera showing the whole doodle and every pose
  follow,     // follows the character, scaled to its height
};
Result<CameraMode> parse_camera_mode(const std::string& text);  // "auto", "fit", "follow"

// Widths and dashes are given for a picture this many pixels high; a picture `height` pixels high
// draws them pixel_ratio_for_height times as wide (View::pixel_ratio), so that a video looks alike
// at any size.
constexpr int kReferencePictureHeight = 720;
inline float pixel_ratio_for_height(int height) {
  return height > 0 ? float(height) / float(kReferencePictureHeight) : 1.0f;
}

struct FrameSettings {
  int width = 1280, height = 720;
  double fps = 30;
  CameraMode camera = CameraMode::automatic;
  double min_character_fraction = 0.22;  // automatic: below this the still camera is too far away
  double margin_fraction = 0.08;
  SceneStyle style;
  bool show_skeleton = false;
  float pixel_ratio() const { return pixel_ratio_for_height(height); }
};

// Frames at t = 0, 1/fps, ... up to the duration, as `bake` has them: floor(duration * fps) + 1.
int frame_count(double duration, double fps);

// Plans the camera of every frame once (so a still camera fits every pose and a following one
// moves smoothly), then builds any frame's DrawList on demand.
class FrameSequence {
 public:
  FrameSequence(AnimatedSceneView scene, FrameSettings settings);
  int count() const { return int(cameras_.size()); }
  double time(int frame) const;  // animation time of the frame
  const Camera2D& camera(int frame) const { return cameras_[size_t(frame)]; }
  bool follows() const { return follows_; }
  // Clears `out` and fills it with the frame's scene (the frame index is clamped).
  void build(int frame, DrawList& out);
  // Clears `out` and fills it with one still of the whole animation: `ghosts` onion-skin poses
  // (sample_onion_ghosts over the duration) behind the last pose, solid, and the whole doodle
  // played. Seen by the last frame's camera: with CameraMode::fit that one holds every pose.
  void build_onion(int ghosts, DrawList& out);
  const FrameSettings& settings() const { return settings_; }

 private:
  SceneInput input_at(double t, const Pose& pose, const Camera2D& camera) const;
  AnimatedSceneView scene_;
  FrameSettings settings_;
  std::vector<Camera2D> cameras_;
  bool follows_ = false;
  Pose pose_;
};

}  // namespace doodle
