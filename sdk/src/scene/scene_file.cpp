// Reader of scene files (docs/scene.md, "doodle-scene" version 1): the camera and the proxies
// (ground, boxes, ramps, walls with rectangular openings), each checked and named by its JSON
// place, then turned into the convex solids that rays are cast against.
#include <doodle/files.hpp>
#include <doodle/json_text.hpp>
#include <doodle/number_range.hpp>
#include <doodle/scene.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace doodle {
namespace {

using nlohmann::json;

constexpr NumberRange kFovRange{5, 150, "degrees"};
// A camera must see its target from somewhere, and not straight up or down (its image would have
// no "up" to draw arcs against).
constexpr double kMinCameraDistance = 0.01;
constexpr double kMaxViewSlopeDeg = 89;

// Corner order of a box: index = ix + 2 iy + 4 iz over the axes (a, up, c) of its frame; faces
// counter-clockwise seen from outside.
const std::vector<std::vector<int>> kBoxPolygons = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                                   {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
// A ramp: the low edge at -a, the high end at +a (corners 0-2 on the -c side, 3-5 on the +c side).
const std::vector<std::vector<int>> kRampPolygons = {{0, 1, 4, 3}, {1, 2, 5, 4}, {0, 3, 5, 2}, {0, 2, 1}, {3, 4, 5}};

struct Frame {
  Vec3 origin, along, across;  // along and across horizontal; up is the world's
  Vec3 at(double a, double y, double c) const { return origin + a * along + Vec3{0, y, 0} + c * across; }
};

// Faces from the polygons: a polygon's outward normal by the right-hand rule.
ProxySolid make_solid(std::string name, std::string where, std::vector<Vec3> corners,
                      const std::vector<std::vector<int>>& polygons) {
  ProxySolid solid{std::move(name), std::move(where), {}, std::move(corners), polygons};
  for (const auto& polygon : polygons) {
    const Vec3& p0 = solid.corners[size_t(polygon[0])];
    Vec3 normal = glm::normalize(glm::cross(solid.corners[size_t(polygon[1])] - p0, solid.corners[size_t(polygon[2])] - p0));
    solid.faces.push_back({normal, glm::dot(normal, p0)});
  }
  return solid;
}

// A box of the frame: a in [a0, a1], y in [y0, y1], c in [c0, c1].
ProxySolid frame_box(std::string name, std::string where, const Frame& frame, std::array<double, 2> a,
                     std::array<double, 2> y, std::array<double, 2> c) {
  std::vector<Vec3> corners;
  for (int i = 0; i < 8; ++i) corners.push_back(frame.at(a[size_t(i & 1)], y[size_t((i >> 1) & 1)], c[size_t((i >> 2) & 1)]));
  return make_solid(std::move(name), std::move(where), std::move(corners), kBoxPolygons);
}

struct Reader {
  const SceneLimits& limits;
  NumberRange coordinate{-limits.max_abs_coordinate, limits.max_abs_coordinate, "m"};
  NumberRange size{limits.min_size, 2 * limits.max_abs_coordinate, "m"};

  template <size_t N>
  Result<std::array<double, N>> numbers(const json& object, const char* key, const std::string& where,
                                        const NumberRange& range) {
    std::string place = where + "." + key;
    if (!object.contains(key)) return make_error(place, "missing");
    const json& value = object[key];
    if (!value.is_array() || value.size() != N)
      return make_error(place, "must be an array of " + std::to_string(N) + " numbers");
    std::array<double, N> out{};
    for (size_t k = 0; k < N; ++k) {
      auto number = read_number(value[k], range, place + "[" + std::to_string(k) + "]");
      if (!number) return number.error();
      out[k] = number.value();
    }
    return out;
  }

  Result<Vec3> point(const json& object, const char* key, const std::string& where) {
    auto xyz = numbers<3>(object, key, where, coordinate);
    if (!xyz) return xyz.error();
    return Vec3{(*xyz)[0], (*xyz)[1], (*xyz)[2]};
  }

  Result<double> number(const json& object, const char* key, const std::string& where, const NumberRange& range,
                        std::optional<double> fallback = std::nullopt) {
    if (!object.contains(key)) {
      if (fallback) return *fallback;
      return make_error(where + "." + key, "missing");
    }
    return read_number(object[key], range, where + "." + key);
  }

  Result<SceneCamera> camera(const json& root) {
    if (!root.contains("camera") || !root["camera"].is_object())
      return make_error("camera", "missing: a scene needs {\"position\", \"target\", \"fov\"}");
    const json& value = root["camera"];
    SceneCamera camera;
    auto position = point(value, "position", "camera");
    if (!position) return position.error();
    auto target = point(value, "target", "camera");
    if (!target) return target.error();
    auto fov = number(value, "fov", "camera", kFovRange);
    if (!fov) return fov.error();
    camera.position = *position, camera.target = *target, camera.fov_deg = *fov;
    Vec3 view = camera.target - camera.position;
    if (glm::length(view) < kMinCameraDistance) return make_error("camera.target", "is where the camera is");
    if (std::abs(glm::normalize(view).y) > std::sin(kMaxViewSlopeDeg * kPi / 180))
      return make_error("camera.target", "is straight above or below the camera: tilt the view so that up is up");
    return camera;
  }

  // [min, max] with max above min by at least min_size on every axis.
  Result<std::array<Vec3, 2>> bounds(const json& value, const std::string& where) {
    auto lo = point(value, "min", where);
    if (!lo) return lo.error();
    auto hi = point(value, "max", where);
    if (!hi) return hi.error();
    for (int k = 0; k < 3; ++k)
      if ((*hi)[k] - (*lo)[k] < limits.min_size)
        return make_error(where + ".max", std::string("must be above min in ") + "xyz"[k] + " (by at least " +
                                              std::to_string(limits.min_size) + " m)");
    return std::array<Vec3, 2>{*lo, *hi};
  }

  Result<bool> box(const json& value, const std::string& name, const std::string& where, Scene& scene) {
    auto b = bounds(value, where);
    if (!b) return b.error();
    auto [lo, hi] = *b;
    scene.solids.push_back(frame_box(name, where, Frame{{0, 0, 0}, {1, 0, 0}, {0, 0, 1}}, {lo.x, hi.x}, {lo.y, hi.y}, {lo.z, hi.z}));
    return true;
  }

  Result<bool> ramp(const json& value, const std::string& name, const std::string& where, Scene& scene) {
    auto b = bounds(value, where);
    if (!b) return b.error();
    auto [lo, hi] = *b;
    static const std::array<std::pair<const char*, Vec3>, 4> ways = {
        {{"+x", {1, 0, 0}}, {"-x", {-1, 0, 0}}, {"+z", {0, 0, 1}}, {"-z", {0, 0, -1}}}};
    std::string way = value.contains("rises_towards") && value["rises_towards"].is_string()
                          ? value["rises_towards"].get<std::string>() : "";
    auto found = std::find_if(ways.begin(), ways.end(), [&](const auto& w) { return way == w.first; });
    if (found == ways.end()) return make_error(where + ".rises_towards", "must be \"+x\", \"-x\", \"+z\" or \"-z\"");
    Vec3 along = found->second, across = glm::cross(along, Vec3{0, 1, 0});
    Vec3 centre{(lo.x + hi.x) / 2, lo.y, (lo.z + hi.z) / 2};
    double half_along = std::abs(glm::dot(hi - lo, along)) / 2, half_across = std::abs(glm::dot(hi - lo, across)) / 2;
    double rise = hi.y - lo.y;
    Frame frame{centre, along, across};
    std::vector<Vec3> corners = {frame.at(-half_along, 0, -half_across), frame.at(half_along, 0, -half_across),
                                 frame.at(half_along, rise, -half_across), frame.at(-half_along, 0, half_across),
                                 frame.at(half_along, 0, half_across), frame.at(half_along, rise, half_across)};
    scene.solids.push_back(make_solid(name, where, std::move(corners), kRampPolygons));
    return true;
  }

  // A wall from `from` to `to` (x, z on its base line), cut around its openings into boxes: the
  // breaks along the wall make columns, and each column keeps what no opening covers.
  Result<bool> wall(const json& value, const std::string& name, const std::string& where, Scene& scene) {
    auto from = numbers<2>(value, "from", where, coordinate);
    if (!from) return from.error();
    auto to = numbers<2>(value, "to", where, coordinate);
    if (!to) return to.error();
    auto base = number(value, "base", where, coordinate, 0.0);
    if (!base) return base.error();
    auto height = number(value, "height", where, size);
    if (!height) return height.error();
    auto thickness = number(value, "thickness", where, size);
    if (!thickness) return thickness.error();
    Vec3 start{(*from)[0], *base, (*from)[1]}, end{(*to)[0], *base, (*to)[1]};
    double length = glm::length(end - start);
    if (length < limits.min_size) return make_error(where + ".to", "is where the wall starts");
    Frame frame{start, (end - start) / length, {}};
    frame.across = glm::cross(frame.along, Vec3{0, 1, 0});

    struct Opening {
      std::array<double, 2> along, up;
    };
    std::vector<Opening> openings;
    if (value.contains("openings")) {
      const json& list = value["openings"];
      std::string place = where + ".openings";
      if (!list.is_array()) return make_error(place, "must be an array of {\"along\": [a0, a1], \"up\": [y0, y1]}");
      if (list.size() > limits.max_openings)
        return make_error(place, "more than " + std::to_string(limits.max_openings) + " openings");
      for (size_t i = 0; i < list.size(); ++i) {
        std::string at = place + "[" + std::to_string(i) + "]";
        if (!list[i].is_object()) return make_error(at, "must be an object {\"along\": [a0, a1], \"up\": [y0, y1]}");
        auto along = numbers<2>(list[i], "along", at, NumberRange{0, length, "m along the wall"});
        if (!along) return along.error();
        auto up = numbers<2>(list[i], "up", at, NumberRange{0, *height, "m above the wall's base"});
        if (!up) return up.error();
        if ((*along)[1] - (*along)[0] < limits.min_size) return make_error(at + ".along", "must run from a0 to a larger a1");
        if ((*up)[1] - (*up)[0] < limits.min_size) return make_error(at + ".up", "must run from y0 to a larger y1");
        for (size_t j = 0; j < openings.size(); ++j)
          if ((*along)[0] < openings[j].along[1] && openings[j].along[0] < (*along)[1] && (*up)[0] < openings[j].up[1] &&
              openings[j].up[0] < (*up)[1])
            return make_error(at, "overlaps openings[" + std::to_string(j) + "]");
        openings.push_back({*along, *up});
      }
    }
    std::vector<double> breaks = {0, length};
    for (const Opening& o : openings) breaks.insert(breaks.end(), o.along.begin(), o.along.end());
    std::sort(breaks.begin(), breaks.end());
    breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
    double half = *thickness / 2;
    for (size_t k = 0; k + 1 < breaks.size(); ++k) {
      double a0 = breaks[k], a1 = breaks[k + 1];
      std::vector<std::array<double, 2>> holes;
      for (const Opening& o : openings)
        if (o.along[0] <= a0 && o.along[1] >= a1) holes.push_back(o.up);
      std::sort(holes.begin(), holes.end());
      double y = 0;
      holes.push_back({*height, *height});
      for (const auto& hole : holes) {
        if (hole[0] - y >= limits.min_size) scene.solids.push_back(frame_box(name, where, frame, {a0, a1}, {y, hole[0]}, {-half, half}));
        y = std::max(y, hole[1]);
      }
      if (scene.solids.size() > limits.max_solids)
        return make_error(where, "cutting the openings makes more than " + std::to_string(limits.max_solids) + " pieces");
    }
    return true;
  }

  Result<bool> proxy(const json& value, const std::string& where, Scene& scene) {
    if (!value.is_object()) return make_error(where, "a proxy is an object with a \"type\"");
    if (!value.contains("type") || !value["type"].is_string())
      return make_error(where + ".type", "must be \"ground\", \"box\", \"ramp\" or \"wall\"");
    std::string type = value["type"].get<std::string>();
    std::string name = type;
    if (value.contains("name")) {
      if (!value["name"].is_string() || !is_valid_name(value["name"].get<std::string>()))
        return make_error(where + ".name", "must be a name (letters, digits, '_' and '-')");
      name = value["name"].get<std::string>();
    }
    if (type == "ground") {
      auto height = number(value, "height", where, coordinate, 0.0);
      if (!height) return height.error();
      scene.solids.push_back({name, where, {HalfSpace{{0, 1, 0}, *height}}, {}, {}});
      return true;
    }
    if (type == "box") return box(value, name, where, scene);
    if (type == "ramp") return ramp(value, name, where, scene);
    if (type == "wall") return wall(value, name, where, scene);
    return make_error(where + ".type", "\"" + type + "\" is not a proxy type (\"ground\", \"box\", \"ramp\" or \"wall\")");
  }
};

}  // namespace

Result<Scene> parse_scene(std::string_view text, const SceneLimits& limits) {
  if (text.size() > limits.max_bytes) return make_error("", "file too large (" + std::to_string(text.size()) + " bytes)");
  auto parsed = parse_json_text(text, limits.max_depth);
  if (!parsed) return parsed.error();
  const json& root = parsed.value();
  if (!root.is_object()) return make_error("", "a scene file is a JSON object");
  if (!root.contains("format") || root["format"] != "doodle-scene") return make_error("format", "must be \"doodle-scene\"");
  if (!root.contains("version")) return make_error("version", "missing (this reader reads version 1)");
  if (!root["version"].is_number_integer() || root["version"].get<long long>() != 1)
    return make_error("version", "unsupported version " + dump_json(root["version"]) + " (this reader reads 1)");
  Reader reader{limits};
  Scene scene;
  auto camera = reader.camera(root);
  if (!camera) return camera.error();
  scene.camera = *camera;
  if (!root.contains("proxies") || !root["proxies"].is_array())
    return make_error("proxies", "missing: a scene needs an array of proxies (a ground at least)");
  const json& proxies = root["proxies"];
  if (proxies.size() > limits.max_proxies)
    return make_error("proxies", "more than " + std::to_string(limits.max_proxies) + " proxies");
  for (size_t i = 0; i < proxies.size(); ++i) {
    auto added = reader.proxy(proxies[i], "proxies[" + std::to_string(i) + "]", scene);
    if (!added) return added.error();
    if (scene.solids.size() > limits.max_solids)
      return make_error("proxies[" + std::to_string(i) + "]", "more than " + std::to_string(limits.max_solids) + " solids in all");
  }
  for (const ProxySolid& solid : scene.solids)
    if (solid.inside(scene.camera.position))
      return make_error("camera.position", "is inside " + solid.name + " (" + solid.where + ")");
  return scene;
}

Result<Scene> read_scene_file(const std::string& path, const SceneLimits& limits) {
  auto text = read_text_file(path, limits.max_bytes, "scene file");
  if (!text) return text.error();
  auto scene = parse_scene(text.value(), limits);
  if (!scene) return make_error(path, scene.error().text());
  return scene;
}

}  // namespace doodle
