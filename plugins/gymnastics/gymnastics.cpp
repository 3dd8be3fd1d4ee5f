// Gymnastics plugin: the abstract tumbling gestures: a flat-topped jump arc is a butterfly, a
// jump arc with a dip (an "m") is a front handspring.
#include "../common/gesture_rules.hpp"

namespace {
using namespace doodle_rules;

int butterfly(void*, const doodle_gesture* g, const doodle_thresholds* t, doodle_identification* out) {
  if (!is_airborne(g, t) || !g->flat_top || g->loops != 0 || g->dips != 0 || !has_figure_structure(g, t, out)) return 0;
  // The flat top covers a share of the length: in place there is none to cover (a trembling
  // tuck jump's top wobbles over a few millimetres).
  if (is_in_place(g, t)) {
    out->refusal = "it goes up and down in place, with no flat top to fly along";
    return 0;
  }
  out->twists = 1;
  return 1;
}
int front_handspring(void*, const doodle_gesture* g, const doodle_thresholds* t, doodle_identification* out) {
  if (!is_airborne(g, t) || g->loops != 0 || g->dips < 1 || !has_figure_structure(g, t, out)) return 0;
  // One "m": a second dip is a zigzag, and an apex behind the take-off or past the landing is
  // a pen going back and forth, not a jump arc travelling over its dip.
  if (g->dips > 1 || g->alpha < 0 || g->alpha > 1) {
    out->refusal = g->dips > 1 ? "it dips more than once" : "its highest point is not between take-off and landing";
    return 0;
  }
  out->rotations = 1;
  return 1;
}

int init(const doodle_host* host) {
  static const doodle_motion_desc motions[] = {
      motion("butterfly", kCurlExpression, 0, 10, butterfly, "a jump arc with a flat top over much of its length"),
      motion("front_handspring", kCurlExpression, 1, 10, front_handspring, "a jump arc with a dip at its top (an m)"),
  };
  return register_all(host, motions);
}
}  // namespace

DOODLE_BUNDLED_PLUGIN("gymnastics", "butterfly and front handspring", init)
