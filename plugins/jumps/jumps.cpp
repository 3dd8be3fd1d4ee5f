// Jumps plugin: arcs over the jump line (jump with the feet together, leap with them apart),
// the one-legged hop and the tuck jump in place.
#include "../common/gesture_rules.hpp"

namespace {
using namespace doodle_rules;

int jump(void*, const doodle_gesture* g, const doodle_thresholds* t, doodle_identification* out) {
  return is_arc(g, t, out) && is_airborne(g, t) && g->feet_together;
}
int leap(void*, const doodle_gesture* g, const doodle_thresholds* t, doodle_identification* out) {
  return is_arc(g, t, out) && is_airborne(g, t) && !g->feet_together;
}
int hop(void*, const doodle_gesture* g, const doodle_thresholds* t, doodle_identification*) {
  return is_tall_inverted_v(g, t);
}
int tuck_jump(void*, const doodle_gesture* g, const doodle_thresholds* t, doodle_identification* out) {
  return is_up_down_in_place(g, t, /*high=*/true, out);
}

int init(const doodle_host* host) {
  static const doodle_motion_desc motions[] = {
      motion("jump", kArcExpression, 1, 5, jump, "an arc over the jump line taken with the feet together"),
      motion("leap", kArcExpression, 1, 5, leap, "an arc over the jump line taken with the feet apart"),
      motion("tuck_jump", kUpDownExpression, 0, 30, tuck_jump,
             "a straight stroke up over the jump line and back down in place"),
      motion("hop", kInvertedVExpression, 1, 8, hop, "a tall inverted V of two straight strokes"),
  };
  return register_all(host, motions);
}
}  // namespace

DOODLE_BUNDLED_PLUGIN("jumps", "jumps, leaps, hops and tuck jumps", init)
