// Long generated doodles for the benchmarks: the recognizer's input, and sketch files to read.
#pragma once
#include <doodle/sketch.hpp>

#include <cstddef>

#include "doodle_generator.hpp"

namespace doodle::bench {

// A doodle of about `points` points, drawn with the mouse profile (60 Hz: the fewest points per
// metre, so the most work per point) or another. Generated once per size and profile: the
// benchmark function runs several times to pick its iteration count, and generating is slower
// than recognizing.
const MotionPoints& long_doodle(size_t points, test::InputProfile profile = test::InputProfile::mouse);

// The same doodle as a sketch file's motion strokes (the preset human), as the editor writes it.
SketchFile long_sketch(size_t points);

}  // namespace doodle::bench
