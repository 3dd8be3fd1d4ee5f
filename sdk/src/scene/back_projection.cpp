// Back-projection of a doodle drawn over the scene camera's view (paper 4.4): gestures are cut at
// pen lifts and at low points outside loops, their ends cast as rays onto walkable proxy surfaces,
// their other points onto the vertical plane through those ends, and the planes laid end to end
// so that the unchanged 2D recognizer reads the doodle in metres with every gesture travelling +x.
#include <doodle/scene.hpp>

#include <algorithm>
#include <cmath>

namespace doodle {
namespace {

// A low point is inside a loop when the pen path crosses itself around it; the crossing is
// looked for among this many points each side (a loop is drawn in far fewer), which keeps the
// work linear in the doodle.
constexpr size_t kLoopWindow = 512;
// More gestures than a doodle ever has (a gesture lasts a fraction of a second at least): each
// casts two rays against every solid, so a hostile zigzag is refused rather than ground through.
constexpr size_t kMaxGestures = 20000;
// A ray this nearly parallel to a gesture's plane meets it nowhere useful.
constexpr double kMinPlaneCosine = 1e-6;

std::string place(const MotionPoints& points, size_t index) {
  auto stroke = std::upper_bound(points.stroke_starts.begin(), points.stroke_starts.end(), index) - 1;
  return "motion[" + std::to_string(stroke - points.stroke_starts.begin()) + "][" + std::to_string(index - *stroke) + "]";
}

// Whether two segments cross or touch (a loop may close exactly on a drawn point). Segments on
// one line, a pen standing still included, close no loop.
bool segments_meet(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  auto side = [](Vec2 p, Vec2 q, Vec2 r) { return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x); };
  double d1 = side(c, d, a), d2 = side(c, d, b), d3 = side(a, b, c), d4 = side(a, b, d);
  if ((d1 == 0 && d2 == 0) || (d3 == 0 && d4 == 0)) return false;
  return d1 * d2 <= 0 && d3 * d4 <= 0;
}

// Does the path cross itself with one segment in [from, low) and the other in [low, to)?
bool inside_loop(const std::vector<TimedPoint>& p, size_t from, size_t low, size_t to) {
  from = std::max(from, low > kLoopWindow ? low - kLoopWindow : 0);
  to = std::min({to, low + kLoopWindow, p.size()});
  // Segments (i, i + 1) before the low point against (j - 1, j) after it, but for the two that
  // meet at the low point itself.
  for (size_t i = from; i < low; ++i)
    for (size_t j = low + 1; j < to; ++j)
      if (!(i + 1 == low && j == low + 1) &&
          segments_meet(p[i].position(), p[i + 1].position(), p[j - 1].position(), p[j].position()))
        return true;
  return false;
}

// The ends of the gestures of one pen-down stroke [first, last]: its ends and the low points the
// pen falls to and rises from by at least `rise` (image units) that are not inside a loop.
std::vector<size_t> gesture_ends(const std::vector<TimedPoint>& p, size_t first, size_t last, double rise) {
  std::vector<size_t> candidates;
  bool falling = false;
  size_t high = first, low = first;
  for (size_t i = first; i <= last; ++i) {
    if (!falling) {
      if (p[i].y > p[high].y) high = i;
      if (p[i].y < p[high].y - rise) falling = true, low = i;
    } else {
      if (p[i].y < p[low].y) low = i;
      if (p[i].y > p[low].y + rise) candidates.push_back(low), falling = false, high = i;
    }
  }
  std::vector<size_t> ends = {first};
  for (size_t k = 0; k < candidates.size(); ++k) {
    size_t next = k + 1 < candidates.size() ? candidates[k + 1] : last;
    if (!inside_loop(p, ends.back(), candidates[k], next + 1)) ends.push_back(candidates[k]);
  }
  if (ends.back() != last) ends.push_back(last);
  return ends;
}

Vec3 horizontal(Vec3 v) { return {v.x, 0, v.z}; }

}  // namespace

double ScenePlane::length() const { return glm::length(horizontal(end - start)); }

Vec3 SceneDoodle::route_point(double x) const {
  if (route_x.empty()) return {x, 0, 0};
  auto after = std::upper_bound(route_x.begin(), route_x.end(), x);
  size_t k = size_t(after - route_x.begin());
  if (k == 0) return route_corners.front() + (x - route_x.front()) * route_direction(x);
  if (k == route_x.size()) return route_corners.back() + (x - route_x.back()) * route_direction(x);
  double span = route_x[k] - route_x[k - 1];
  double f = span > 0 ? (x - route_x[k - 1]) / span : 0;
  return route_corners[k - 1] + f * (route_corners[k] - route_corners[k - 1]);
}

Vec3 SceneDoodle::route_direction(double x) const {
  // The piece holding x, or the nearest piece that has a length (in-place gestures have none).
  size_t pieces = route_x.size() > 1 ? route_x.size() - 1 : 0;
  size_t k = size_t(std::max<std::ptrdiff_t>(0, std::upper_bound(route_x.begin(), route_x.end(), x) - route_x.begin() - 1));
  k = std::min(k, pieces ? pieces - 1 : 0);
  for (size_t d = 0; d <= pieces; ++d)
    for (size_t piece : {k + d, k >= d ? k - d : pieces})
      if (piece < pieces) {
        Vec3 step = horizontal(route_corners[piece + 1] - route_corners[piece]);
        if (glm::length(step) > 1e-9) return glm::normalize(step);
      }
  return planes.empty() ? Vec3{1, 0, 0} : planes.front().direction;
}

Result<SceneDoodle> back_project(const Scene& scene, const std::vector<TimedStroke>& motion,
                                 const SceneThresholds& thresholds, double in_place_max) {
  const SceneCamera& camera = scene.camera;
  MotionPoints drawn = flatten_motion(motion);
  SceneDoodle out;
  out.unrolled = drawn;
  const double walkable_cos = std::cos(thresholds.walkable_deg * kPi / 180);
  const double edge_on_sin = std::sin(thresholds.edge_on_deg * kPi / 180);

  auto ground_hit = [&](size_t index) -> Result<RayHit> {
    auto hit = cast_ray(scene, camera.position, camera.ray_direction(drawn.points[index].position()));
    if (!hit) return make_error(place(drawn, index), "is over the sky: no proxy surface of the scene is under it");
    if (hit->normal.y < walkable_cos) {
      const ProxySolid& solid = scene.solids[hit->solid];
      return make_error(place(drawn, index), "lands on a steep face of " + solid.name + " (" + solid.where +
                                                 "): a gesture starts and ends on the ground, a roof or a ramp");
    }
    return hit.value();
  };

  double route_end = 0;
  for (size_t s = 0; s < drawn.stroke_starts.size(); ++s) {
    size_t first = drawn.stroke_starts[s];
    size_t last = s + 1 < drawn.stroke_starts.size() ? drawn.stroke_starts[s + 1] - 1 : drawn.points.size() - 1;
    std::vector<size_t> ends = gesture_ends(drawn.points, first, last, thresholds.valley_rise);
    if (ends.size() == 1) ends.push_back(ends.front());  // a single point: an in-place gesture
    if (out.planes.size() + ends.size() > kMaxGestures)
      return make_error(place(drawn, first), "more than " + std::to_string(kMaxGestures) +
                                                 " gestures: a doodle over a scene is cut into fewer");
    for (size_t g = 0; g + 1 < ends.size(); ++g) {
      auto start = ground_hit(ends[g]);
      if (!start) return start.error();
      auto end = ground_hit(ends[g + 1]);
      if (!end) return end.error();
      ScenePlane plane;
      plane.first = ends[g], plane.last = ends[g + 1];
      plane.start = start->point, plane.end = end->point;
      plane.start_solid = start->solid, plane.end_solid = end->solid;
      Vec3 travel = horizontal(plane.end - plane.start);
      // Figure 10a: a gesture that ends where it began (a stomp in place, not two slides) is drawn
      // in the plane facing the camera.
      plane.in_place = glm::length(travel) < in_place_max;
      plane.direction = plane.in_place ? glm::normalize(horizontal(camera.right())) : glm::normalize(travel);
      Vec3 sight = horizontal((plane.start + plane.end) / 2.0 - camera.position);
      if (!plane.in_place && glm::length(sight) > 0 &&
          std::abs(glm::dot(glm::normalize(sight), glm::cross(plane.direction, Vec3{0, 1, 0}))) < edge_on_sin)
        return make_error(place(drawn, plane.first),
                          "this gesture travels straight towards or away from the camera (within " +
                              std::to_string(int(thresholds.edge_on_deg)) +
                              " degrees of the view), so its height cannot be read from the drawing: draw it across the view");
      // A pen lift between strokes is a walk on the ground in the plan: the route goes on from
      // where the last stroke ended.
      if (out.route_corners.empty()) {
        plane.route_start = 0;
      } else if (g == 0) {
        plane.route_start = route_end + glm::length(horizontal(plane.start - out.route_corners.back()));
      } else {
        plane.route_start = route_end;
      }
      double length = plane.in_place ? 0 : plane.length();
      Vec3 normal = glm::cross(plane.direction, Vec3{0, 1, 0});
      for (size_t i = plane.first; i <= plane.last; ++i) {
        Vec3 ray = camera.ray_direction(drawn.points[i].position());
        double facing = glm::dot(normal, ray);
        double t = std::abs(facing) < kMinPlaneCosine ? -1 : glm::dot(normal, plane.start - camera.position) / facing;
        if (t <= 0)
          return make_error(place(drawn, i), "its ray never meets the gesture's plane in front of the camera");
        Vec3 q = camera.position + t * ray;
        double along = glm::dot(q - plane.start, plane.direction);
        double f = length > 0 ? std::clamp(along / length, 0.0, 1.0) : 0;
        double ground = plane.start.y + f * (plane.end.y - plane.start.y);
        out.unrolled.points[i].x = plane.route_start + along;
        out.unrolled.points[i].y = q.y - ground;
      }
      route_end = plane.route_start + length;
      out.route_x.push_back(plane.route_start);
      out.route_corners.push_back(plane.start);
      out.route_x.push_back(route_end);
      out.route_corners.push_back(plane.in_place ? Vec3{plane.start.x, plane.end.y, plane.start.z} : plane.end);
      out.planes.push_back(plane);
    }
  }
  return out;
}

}  // namespace doodle
