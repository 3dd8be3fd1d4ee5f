// Drawing a scene sketch from its camera (docs/scene.md): proxy faces in painter's order, the
// ground below the horizon, the placed character and the doodle, all projected into the image.
#include <doodle/scene_view.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace doodle {
namespace {

// Faces are cut this far in front of the camera so that nothing behind it is projected.
constexpr double kNearDepth = 0.05;
// Bones are tested for being hidden in pieces this long (metres): fine enough that a limb
// reaching out of a window is cut near the window's edge.
constexpr double kVisibilityStep = 0.02;
// A piece counts as hidden only when a proxy surface is this much nearer the camera (metres), so
// that a foot on a roof or a hand touching a wall stays drawn.
constexpr double kHiddenMargin = 0.03;
// Light from above and in front; faces turned from it keep this much of their colour.
const Vec3 kLight = glm::normalize(Vec3{0.35, 1.0, 0.55});
constexpr float kAmbient = 0.55f;

// The bones drawn between placed joints (a mech-bot lacks the arms: pairs it lacks are skipped).
constexpr std::pair<JointId, JointId> kBones[] = {
    {JointId::hip, JointId::waist},           {JointId::waist, JointId::upper_back},
    {JointId::upper_back, JointId::neck},     {JointId::neck, JointId::head_top},
    {JointId::neck, JointId::right_shoulder}, {JointId::right_shoulder, JointId::right_elbow},
    {JointId::right_elbow, JointId::right_wrist}, {JointId::neck, JointId::left_shoulder},
    {JointId::left_shoulder, JointId::left_elbow}, {JointId::left_elbow, JointId::left_wrist},
    {JointId::hip, JointId::right_knee},      {JointId::right_knee, JointId::right_ankle},
    {JointId::right_ankle, JointId::right_toe}, {JointId::hip, JointId::left_knee},
    {JointId::left_knee, JointId::left_ankle}, {JointId::left_ankle, JointId::left_toe},
};

Rgba shaded(Rgba base, const Vec3& normal) {
  float light = kAmbient + (1 - kAmbient) * float(std::max(0.0, glm::dot(normal, kLight)));
  return {base.r * light, base.g * light, base.b * light, base.a};
}

// The polygon's part in front of the near plane (Sutherland-Hodgman against one plane).
std::vector<Vec3> in_front(const SceneCamera& camera, const std::vector<Vec3>& polygon) {
  std::vector<Vec3> out;
  auto depth = [&](const Vec3& p) { return glm::dot(p - camera.position, camera.forward()) - kNearDepth; };
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Vec3 &a = polygon[i], &b = polygon[(i + 1) % polygon.size()];
    double da = depth(a), db = depth(b);
    if (da >= 0) out.push_back(a);
    if ((da >= 0) != (db >= 0)) out.push_back(a + (b - a) * (da / (da - db)));
  }
  return out;
}

// Is the point seen from the camera, or does a proxy surface come before it?
bool seen(const Scene& scene, const Vec3& point) {
  const Vec3 to = point - scene.camera.position;
  const double distance = glm::length(to);
  if (distance < 1e-9) return true;
  auto hit = cast_ray(scene, scene.camera.position, to / distance);
  return !hit || hit->distance > distance - kHiddenMargin;
}

// The character's bones between its placed joints, each in the visible runs of its pieces.
void add_character(const Scene& scene, const PlacedFrame& frame, std::span<const JointId> joints, Rgba color,
                   float width, DrawRole role, DrawList& out) {
  const SceneCamera& camera = scene.camera;
  auto has = [&](JointId id) { return std::find(joints.begin(), joints.end(), id) != joints.end(); };
  std::vector<Vec2> run;
  auto flush = [&] {
    if (run.size() >= 2) out.add_path(run, color, width, role);
    run.clear();
  };
  for (const auto& [from, to] : kBones) {
    if (!has(from) || !has(to)) continue;
    const Vec3 a = frame.joints[size_t(from)], b = frame.joints[size_t(to)];
    const int pieces = std::max(1, int(std::ceil(glm::length(b - a) / kVisibilityStep)));
    for (int i = 0; i < pieces; ++i) {
      const Vec3 p0 = a + (b - a) * (double(i) / pieces), p1 = a + (b - a) * (double(i + 1) / pieces);
      double d0 = 0, d1 = 0;
      const Vec2 q0 = camera.project(p0, &d0), q1 = camera.project(p1, &d1);
      if (d0 <= kNearDepth || d1 <= kNearDepth || !seen(scene, (p0 + p1) / 2.0)) {
        flush();
        continue;
      }
      if (run.empty()) run.push_back(q0);
      run.push_back(q1);
    }
    flush();
  }
}

// The sky, the ground below the horizon and the proxy faces, far to near.
void add_proxies(const Scene& scene, double aspect, DrawList& out, const SceneViewStyle& style) {
  out.clear();
  out.background = style.sky;
  const SceneCamera& camera = scene.camera;
  // The ground plane fills the image below the horizon, where rays turn level.
  const Vec3 forward = camera.forward(), up = camera.up();
  const double horizon = std::clamp(-forward.y / (std::tan(camera.fov_deg * kPi / 360) * up.y), -2.0, 2.0);
  const double wide = aspect + 1;
  const Vec2 below[] = {{-wide, -2}, {wide, -2}, {wide, horizon}, {-wide, horizon}};
  if (std::any_of(scene.solids.begin(), scene.solids.end(), [](const ProxySolid& s) { return s.corners.empty(); }))
    out.add_fill(below, style.ground, DrawRole::ground_fill);

  struct Face {
    double distance;
    std::vector<Vec2> points;
    Rgba color;
  };
  std::vector<Face> faces;
  for (const ProxySolid& solid : scene.solids)
    for (size_t f = 0; f < solid.polygons.size(); ++f) {
      const HalfSpace& plane = solid.faces[f];
      std::vector<Vec3> corners;
      for (int index : solid.polygons[f]) corners.push_back(solid.corners[size_t(index)]);
      Vec3 centre{0, 0, 0};
      for (const Vec3& c : corners) centre += c / double(corners.size());
      if (glm::dot(plane.normal, camera.position) <= plane.offset) continue;  // turned away
      std::vector<Vec3> visible = in_front(camera, corners);
      if (visible.size() < 3) continue;
      Face face{glm::length(centre - camera.position), {}, shaded(style.proxy, plane.normal)};
      for (const Vec3& p : visible) face.points.push_back(camera.project(p));
      faces.push_back(std::move(face));
    }
  std::sort(faces.begin(), faces.end(), [](const Face& a, const Face& b) { return a.distance > b.distance; });
  for (const Face& face : faces) {
    out.add_fill(face.points, face.color, DrawRole::ground_fill);
    std::vector<Vec2> outline = face.points;
    outline.push_back(face.points.front());
    out.add_path(outline, style.outline, style.outline_width, DrawRole::ground);
  }
}

// Each stroke in two parts: drawn up to `played_until` (sketch time), faded after it; the parts
// share the point where they meet, so that the line has no gap.
void add_doodle(std::span<const TimedStroke> doodle, double played_until, DrawList& out, const SceneViewStyle& style) {
  const Rgba unplayed = mix(style.doodle, style.sky, style.unplayed_fade);
  std::vector<Vec2> played, rest;
  for (const TimedStroke& stroke : doodle) {
    played.clear();
    rest.clear();
    for (const TimedPoint& p : stroke) {
      if (p.t <= played_until) {
        played.push_back(p.position());
      } else {
        if (rest.empty() && !played.empty()) rest.push_back(played.back());
        rest.push_back(p.position());
      }
    }
    if (!played.empty()) out.add_path(played, style.doodle, style.doodle_width, DrawRole::doodle);
    if (!rest.empty()) out.add_path(rest, unplayed, style.doodle_width, DrawRole::doodle);
  }
}

}  // namespace

Camera2D image_camera(int width, int height) {
  (void)width;
  Camera2D camera;
  camera.center = {0, 0};
  camera.pixels_per_metre = height / 2.0;
  return camera;
}

void build_scene_view(const Scene& scene, const PlacedFrame* frame, std::span<const JointId> joints,
                      std::span<const TimedStroke> doodle, double aspect, DrawList& out, const SceneViewStyle& style,
                      double played_until) {
  add_proxies(scene, aspect, out, style);
  if (frame) add_character(scene, *frame, joints, style.character, style.character_width, DrawRole::character, out);
  add_doodle(doodle, played_until, out, style);
}

void build_scene_onion(const Scene& scene, std::span<const PlacedFrame> poses, std::span<const JointId> joints,
                       std::span<const TimedStroke> doodle, double aspect, DrawList& out, const SceneViewStyle& style) {
  add_proxies(scene, aspect, out, style);
  const size_t ghosts = poses.empty() ? 0 : poses.size() - 1;
  for (size_t i = 0; i < ghosts; ++i) {
    const float age = ghosts > 1 ? float(i) / float(ghosts - 1) : 1.0f;
    const Rgba ink = mix(style.ghost, style.sky,
                         style.ghost_fade_oldest + (style.ghost_fade_newest - style.ghost_fade_oldest) * age);
    add_character(scene, poses[i], joints, ink, style.ghost_width, DrawRole::ghost, out);
  }
  if (!poses.empty())
    add_character(scene, poses.back(), joints, style.character, style.character_width, DrawRole::character, out);
  add_doodle(doodle, std::numeric_limits<double>::infinity(), out, style);
}

}  // namespace doodle
