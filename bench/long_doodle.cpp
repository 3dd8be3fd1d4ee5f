// Long generated doodles for the benchmarks (long_doodle.hpp): generated doodles of 20 gestures
// laid one after the other, each starting where the last ended, 0.6 s later.
#include "long_doodle.hpp"

#include <map>
#include <utility>

#include "test_support.hpp"

namespace doodle::bench {
namespace {

MotionPoints generate_long_doodle(size_t points, test::InputProfile profile) {
  auto rng = test::seeded_rng(99);
  test::DoodleOptions options;
  options.profile = profile;
  MotionPoints all;
  double t_offset = 0, x_offset = 0;
  while (all.points.size() < points) {
    options.gestures = 20;
    auto doodle = test::generate_doodle(rng, options);
    MotionPoints part = flatten_motion(doodle.motion);
    if (part.points.empty()) break;
    double t_shift = t_offset - part.points.front().t, x_shift = x_offset - part.points.front().x;
    for (size_t start : part.stroke_starts) all.stroke_starts.push_back(all.points.size() + start);
    for (auto p : part.points) all.points.push_back({p.x + x_shift, p.y, p.t + t_shift});
    t_offset = all.points.back().t + 0.6;
    x_offset = all.points.back().x;
  }
  return all;
}

}  // namespace

const MotionPoints& long_doodle(size_t points, test::InputProfile profile) {
  static std::map<std::pair<size_t, test::InputProfile>, MotionPoints> cache;
  auto key = std::make_pair(points, profile);
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, generate_long_doodle(points, profile)).first;
  return it->second;
}

SketchFile long_sketch(size_t points) {
  const MotionPoints& doodle = long_doodle(points);
  SketchFile sketch;
  sketch.character.preset = "human";
  for (size_t s = 0; s < doodle.stroke_starts.size(); ++s) {
    size_t begin = doodle.stroke_starts[s];
    size_t end = s + 1 < doodle.stroke_starts.size() ? doodle.stroke_starts[s + 1] : doodle.points.size();
    sketch.motion.emplace_back(doodle.points.begin() + long(begin), doodle.points.begin() + long(end));
  }
  return sketch;
}

}  // namespace doodle::bench
