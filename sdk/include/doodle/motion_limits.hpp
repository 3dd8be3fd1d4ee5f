// How fast a character's body may move when synthesis plays a program (docs/synthesis.md,
// "Stages that adapt to the drawn time"), and what gravity a flight may have: named thresholds of
// the vocabulary (threshold_table(), `doodle vocab show`), so a mech-bot may have its own.
#pragma once

namespace doodle {

struct MotionLimits {
  // A keyframe channel (a joint's angle) turns no faster than this at its peak (deg/s): a human
  // arm swings at 700-1000 deg/s in a fast natural move.
  double joint_speed = 800;
  // A joint of the body (wrist, toe, head) moves no faster than this at its peak relative to the
  // ground, flips' whole-body turn apart (m/s): a hand in a fast swing moves 10-15 m/s.
  double limb_speed = 9;
  // The gravity a flight may imply (m/s^2): the drawn flight time and apex height give one; inside
  // [gravity_min, gravity_max] the drawing wins, outside it the nearer bound does and the apex
  // height follows. Real gravity is 9.81; the default range is wide, for cartoon timing.
  double gravity_min = 2;
  double gravity_max = 60;
};

}  // namespace doodle
