// Stage 1 of character inference (paper 3.1): principal axes, projection intervals and oriented
// box of one link outline, plus the outline distance that the later stages measure contacts with.
#include <doodle/character.hpp>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace doodle {

namespace {

// Weight of each point: half the length of the two segments beside it. The pen samples by time,
// so a slowly drawn side of an outline has more points; weighting by arc length keeps the axes
// a property of the shape rather than of the drawing speed. The outline encloses its link, so
// the segment from the last point back to the first counts too.
std::vector<double> arc_length_weights(std::span<const Vec2> points) {
  const size_t n = points.size();
  std::vector<double> weights(n, 0.0);
  for (size_t i = 0; n > 1 && i < n; ++i) {
    size_t next = (i + 1) % n;
    double half = 0.5 * glm::length(points[next] - points[i]);
    weights[i] += half;
    weights[next] += half;
  }
  double total = 0;
  for (double w : weights) total += w;
  if (!(total > 0)) std::fill(weights.begin(), weights.end(), 1.0);  // all points coincide
  return weights;
}

}  // namespace

LinkAxes fit_link_axes(std::span<const Vec2> points) {
  LinkAxes axes;
  if (points.empty()) return axes;
  std::vector<double> weights = arc_length_weights(points);
  double total = 0;
  Vec2 mean{0, 0};
  for (size_t i = 0; i < points.size(); ++i) {
    mean += weights[i] * points[i];
    total += weights[i];
  }
  mean /= total;
  double sxx = 0, sxy = 0, syy = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    Vec2 d = points[i] - mean;
    sxx += weights[i] * d.x * d.x;
    sxy += weights[i] * d.x * d.y;
    syy += weights[i] * d.y * d.y;
  }
  // Closed form for the symmetric 2x2 eigenproblem: the major eigenvector's angle is half the
  // angle of (sxx - syy, 2 sxy). For an isotropic stroke atan2(0, 0) = 0 gives the x axis.
  double angle = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  axes.mean = mean;
  axes.major = {std::cos(angle), std::sin(angle)};
  axes.minor = {-axes.major.y, axes.major.x};
  axes.major_min = axes.minor_min = std::numeric_limits<double>::infinity();
  axes.major_max = axes.minor_max = -std::numeric_limits<double>::infinity();
  for (Vec2 p : points) {
    Vec2 d = p - mean;
    double u = glm::dot(d, axes.major), v = glm::dot(d, axes.minor);
    axes.major_min = std::min(axes.major_min, u);
    axes.major_max = std::max(axes.major_max, u);
    axes.minor_min = std::min(axes.minor_min, v);
    axes.minor_max = std::max(axes.minor_max, v);
  }
  return axes;
}

std::array<Vec2, 4> LinkAxes::box() const {
  // minor is major turned a quarter counter-clockwise, so this order runs counter-clockwise.
  return {mean + major * major_min + minor * minor_min, mean + major * major_max + minor * minor_min,
          mean + major * major_max + minor * minor_max, mean + major * major_min + minor * minor_max};
}

OutlineDistance distance_to_outline(std::span<const Vec2> outline, Vec2 point) {
  OutlineDistance result;
  if (outline.empty()) {
    result.signed_distance = std::numeric_limits<double>::infinity();
    return result;
  }
  double best = std::numeric_limits<double>::infinity();
  result.closest = outline[0];
  auto consider = [&](Vec2 a, Vec2 b) {
    Vec2 ab = b - a;
    double len2 = glm::dot(ab, ab);
    double t = len2 > 0 ? std::clamp(glm::dot(point - a, ab) / len2, 0.0, 1.0) : 0.0;
    Vec2 q = a + t * ab;
    double d2 = glm::dot(point - q, point - q);
    if (d2 < best) {
      best = d2;
      result.closest = q;
    }
  };
  bool inside = false;
  size_t n = outline.size();
  for (size_t i = 0; i < n; ++i) {
    Vec2 a = outline[i], b = outline[(i + 1) % n];
    if (i + 1 < n) consider(a, b);  // the closing segment is not ink: it only bounds the region
    if ((a.y > point.y) != (b.y > point.y)) {
      double x_cross = a.x + (point.y - a.y) / (b.y - a.y) * (b.x - a.x);
      if (x_cross > point.x) inside = !inside;
    }
  }
  if (n == 1) consider(outline[0], outline[0]);
  double distance = std::sqrt(best);
  result.signed_distance = inside && n >= 3 ? -distance : distance;
  return result;
}

}  // namespace doodle
