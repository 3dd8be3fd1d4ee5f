// Flips plugin: a jump arc with loops at its top, one rotation a loop; the loops' turning gives
// front (clockwise) or back flips, loops turning both ways a flip with a twist.
#include "../common/gesture_rules.hpp"

namespace {
using namespace doodle_rules;

bool flip_arc(const doodle_gesture* g, const doodle_thresholds* t, doodle_identification* out) {
  return is_airborne(g, t) && g->loops >= 1 && has_arc_structure(g, t, out) && is_grounded(g, t, out);
}

int front_flip(void*, const doodle_gesture* g, const doodle_thresholds* t, doodle_identification* out) {
  if (!flip_arc(g, t, out) || g->clockwise_loops != g->loops) return 0;
  out->rotations = g->loops;
  return 1;
}
int back_flip(void*, const doodle_gesture* g, const doodle_thresholds* t, doodle_identification* out) {
  if (!flip_arc(g, t, out) || g->clockwise_loops != 0) return 0;
  out->rotations = g->loops;
  return 1;
}
int flip_twist(void*, const doodle_gesture* g, const doodle_thresholds* t, doodle_identification* out) {
  if (!flip_arc(g, t, out) || g->clockwise_loops == 0 || g->clockwise_loops == g->loops) return 0;
  out->rotations = 1;
  out->twists = 1;
  return 1;
}

int init(const doodle_host* host) {
  static const doodle_motion_desc motions[] = {
      motion("front_flip", kCurlExpression, 1, 10, front_flip, "a jump arc with clockwise loops, one per rotation"),
      motion("back_flip", kCurlExpression, 1, 10, back_flip,
             "a jump arc with counter-clockwise loops, one per rotation"),
      motion("flip_twist", kCurlExpression, 0, 10, flip_twist, "a jump arc with two loops turning opposite ways"),
  };
  return register_all(host, motions);
}
}  // namespace

DOODLE_BUNDLED_PLUGIN("flips", "front and back flips (loop count = rotations) and the flip with a twist", init)
