// The draw list's storage, colours and bounds: the plain data the scene builder fills and the GL
// renderer (or a test) reads.
#include <doodle/render.hpp>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>

namespace doodle {

Rgba rgb_hex(uint32_t rrggbb, float alpha) {
  return Rgba{float((rrggbb >> 16) & 0xff) / 255.0f, float((rrggbb >> 8) & 0xff) / 255.0f,
              float(rrggbb & 0xff) / 255.0f, alpha};
}

Rgba mix(Rgba from, Rgba to, float amount) {
  auto lerp = [amount](float a, float b) { return a + (b - a) * amount; };
  return Rgba{lerp(from.r, to.r), lerp(from.g, to.g), lerp(from.b, to.b), lerp(from.a, to.a)};
}

const char* to_string(DrawRole role) {
  switch (role) {
    case DrawRole::ground_fill: return "ground_fill";
    case DrawRole::ground: return "ground";
    case DrawRole::jump_line: return "jump_line";
    case DrawRole::doodle: return "doodle";
    case DrawRole::doodle_played: return "doodle_played";
    case DrawRole::playhead: return "playhead";
    case DrawRole::motion_marker: return "motion_marker";
    case DrawRole::character_far: return "character_far";
    case DrawRole::character: return "character";
    case DrawRole::annotation_far: return "annotation_far";
    case DrawRole::annotation: return "annotation";
    case DrawRole::skeleton_bone: return "skeleton_bone";
    case DrawRole::skeleton_joint: return "skeleton_joint";
    case DrawRole::ghost_far: return "ghost_far";
    case DrawRole::ghost: return "ghost";
  }
  return "?";
}

void DrawList::clear() {
  points.clear();
  paths.clear();
  fills.clear();
}

int DrawList::add_path(std::span<const Vec2> pts, Rgba color, float width, DrawRole role, int source) {
  if (pts.empty()) return -1;
  DrawPath path;
  path.first = uint32_t(points.size());
  path.count = uint32_t(pts.size());
  path.color = color;
  path.width = width;
  path.role = role;
  path.source = source;
  points.insert(points.end(), pts.begin(), pts.end());
  paths.push_back(path);
  return int(paths.size()) - 1;
}

int DrawList::add_fill(std::span<const Vec2> pts, Rgba color, DrawRole role) {
  if (pts.size() < 3) return -1;
  DrawFill fill;
  fill.first = uint32_t(points.size());
  fill.count = uint32_t(pts.size());
  fill.color = color;
  fill.role = role;
  points.insert(points.end(), pts.begin(), pts.end());
  fills.push_back(fill);
  return int(fills.size()) - 1;
}

std::span<const Vec2> DrawList::path_points(const DrawPath& path) const {
  return std::span<const Vec2>(points).subspan(path.first, path.count);
}

std::span<const Vec2> DrawList::fill_points(const DrawFill& fill) const {
  return std::span<const Vec2>(points).subspan(fill.first, fill.count);
}

std::vector<const DrawPath*> DrawList::paths_with(DrawRole role) const {
  std::vector<const DrawPath*> found;
  for (const auto& path : paths)
    if (path.role == role) found.push_back(&path);
  return found;
}

void Bounds::add(Vec2 p) {
  min = glm::min(min, p);
  max = glm::max(max, p);
}

void Bounds::add(const Bounds& other) {
  if (other.empty()) return;
  add(other.min);
  add(other.max);
}

Bounds bounds_of(const DrawList& list) {
  Bounds bounds;
  for (const auto& path : list.paths)
    for (Vec2 p : list.path_points(path)) bounds.add(p);
  for (const auto& fill : list.fills)
    for (Vec2 p : list.fill_points(fill)) bounds.add(p);
  return bounds;
}

}  // namespace doodle
