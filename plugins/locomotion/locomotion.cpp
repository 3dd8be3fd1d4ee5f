// Locomotion plugin: steps on the ground (walk, tip-toe, stomp, stiff walk, moonwalk, shuffle,
// slide, stomp in place), identified by the paper's arc height, step length and apex ratio.
#include "../common/gesture_rules.hpp"

namespace {
using namespace doodle_rules;

int walk(void*, const doodle_gesture* g, const doodle_thresholds* t, doodle_identification* out) {
  return is_arc(g, t, out) && is_low_step(g, t) && g->alpha >= tiptoe_alpha(t) && g->alpha <= stomp_alpha(t);
}
int tiptoe(void*, const doodle_gesture* g, const doodle_thresholds* t, doodle_identification* out) {
  return is_early_apex_step(g, t, out);
}
int stomp_walk(void*, const doodle_gesture* g, const doodle_thresholds* t, doodle_identification* out) {
  return is_late_apex_step(g, t, out);
}
int stiff_walk(void*, const doodle_gesture* g, const doodle_thresholds* t, doodle_identification*) {
  return is_low_step(g, t) && g->loops == 0 && is_inverted_v(g, t) && !is_lopsided_step(g, t);
}
// A loop needs room above the ground: one in a stroke lower than a step is a wobble of a shuffle
// (a shaky hand, or a mouse's pixel rows turning back by a pixel).
int moonwalk(void*, const doodle_gesture* g, const doodle_thresholds* t, doodle_identification* out) {
  if (!is_low_step(g, t) || g->loops < 1 || !has_figure_structure(g, t, out)) return 0;
  if (g->height <= threshold(t, "step_min_height")) {
    out->refusal = "its loop is lower than a step";
    return 0;
  }
  out->rotations = 0;
  return 1;
}
int shuffle(void*, const doodle_gesture* g, const doodle_thresholds* t, doodle_identification* out) {
  if (!is_along_ground(g, t) || g->length > threshold(t, "d_maxstep")) return 0;
  out->height = 0;
  return 1;
}
int slide(void*, const doodle_gesture* g, const doodle_thresholds* t, doodle_identification* out) {
  if (!is_along_ground(g, t) || g->length <= threshold(t, "d_maxstep")) return 0;
  out->height = 0;
  return 1;
}
int stomp_in_place(void*, const doodle_gesture* g, const doodle_thresholds* t, doodle_identification* out) {
  return is_up_down_in_place(g, t, /*high=*/false, out);
}

int init(const doodle_host* host) {
  static const doodle_motion_desc motions[] = {
      motion("tiptoe", kArcExpression, 1, 20, tiptoe, "a low arc whose apex comes early (alpha < tiptoe_alpha)"),
      motion("stomp_walk", kArcExpression, 1, 20, stomp_walk, "a low arc whose apex comes late (alpha > stomp_alpha)"),
      motion("walk", kArcExpression, 1, 10, walk, "a low arc (below the jump line, shorter than d_maxstep)"),
      motion("stomp_in_place", kUpDownExpression, 0, 30, stomp_in_place,
             "a straight stroke up and back down at the same place"),
      motion("stiff_walk", kInvertedVExpression, 1, 25, stiff_walk, "a low inverted V of two straight strokes"),
      motion("moonwalk", kCurlExpression, 1, 10, moonwalk, "a low arc with a loop at its top"),
      motion("shuffle", kGroundExpression, 1, 10, shuffle, "a short straight stroke along the ground"),
      motion("slide", kGroundExpression, 1, 10, slide, "a straight stroke along the ground longer than d_maxstep"),
  };
  return register_all(host, motions);
}
}  // namespace

DOODLE_BUNDLED_PLUGIN("locomotion", "steps on the ground: walks, shuffles, slides, stomps", init)
