// Shared 2D geometry types: metres, x right, y up, the ground is y = 0, time in seconds.
#pragma once
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <vector>

namespace doodle {

using Vec2 = glm::dvec2;

// One sample of the pen: position and the time it was sampled.
struct TimedPoint {
  double x = 0, y = 0, t = 0;
  Vec2 position() const { return {x, y}; }
  bool operator==(const TimedPoint&) const = default;
};

using Polyline = std::vector<Vec2>;
using TimedStroke = std::vector<TimedPoint>;

constexpr double kPi = 3.14159265358979323846;

}  // namespace doodle
