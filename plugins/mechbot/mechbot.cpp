// Mech-bot plugin: the five-link character's own gaits (reverse knees, no arms). Each takes the
// drawing of the human motion it stands in for (the mech-bot vocabulary leaves those out, see
// docs/vocabulary.md, "The mech-bot's gaits"), through the same rule in ../common, so a drawing
// means one gesture whichever vocabulary reads it: a heavy march for the late-apex step, a quick
// low skitter for the early-apex one, a thruster hop for the tall inverted V, a crouch-and-spring
// jump for the stroke straight up over the jump line, a quake stomp for the one below it.
#include "../common/gesture_rules.hpp"

namespace {
using namespace doodle_rules;

int march(void*, const doodle_gesture* g, const doodle_thresholds* t, doodle_identification* out) {
  return is_late_apex_step(g, t, out);
}
int skitter(void*, const doodle_gesture* g, const doodle_thresholds* t, doodle_identification* out) {
  return is_early_apex_step(g, t, out);
}
int thruster_hop(void*, const doodle_gesture* g, const doodle_thresholds* t, doodle_identification*) {
  return is_tall_inverted_v(g, t);
}
int spring_jump(void*, const doodle_gesture* g, const doodle_thresholds* t, doodle_identification* out) {
  return is_up_down_in_place(g, t, /*high=*/true, out);
}
int quake_stomp(void*, const doodle_gesture* g, const doodle_thresholds* t, doodle_identification* out) {
  return is_up_down_in_place(g, t, /*high=*/false, out);
}

int init(const doodle_host* host) {
  // Priorities as the human motions they stand in for, so the other motions are asked in the
  // same order as in the human vocabulary.
  static const doodle_motion_desc motions[] = {
      motion("skitter", kArcExpression, 1, 20, skitter,
             "a low arc whose apex comes early (alpha < tiptoe_alpha): quick, low steps"),
      motion("march", kArcExpression, 1, 20, march,
             "a low arc whose apex comes late (alpha > stomp_alpha): a heavy step that settles"),
      motion("quake_stomp", kUpDownExpression, 0, 30, quake_stomp,
             "a straight stroke up and back down in place, below the jump line: a stomp that shakes the frame"),
      motion("thruster_hop", kInvertedVExpression, 1, 8, thruster_hop,
             "a tall inverted V of two straight strokes: both feet off on the thrusters"),
      motion("spring_jump", kUpDownExpression, 0, 30, spring_jump,
             "a straight stroke up over the jump line and back down in place: crouch deep, spring"),
  };
  return register_all(host, motions);
}
}  // namespace

DOODLE_BUNDLED_PLUGIN("mechbot", "the mech-bot's own gaits: march, skitter, thruster hop, spring jump, quake stomp",
                      init)
