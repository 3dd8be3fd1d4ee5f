// Stage timing that adapts to the drawn time (docs/synthesis.md, "Stages that adapt to the drawn
// time"): a program's stages get their fractions of the drawn ascent, descent or duration, then
// stages too short to reach their key within the vocabulary's speed limits take time from those
// with time to spare (by `shrink` priority), drop `optional` keys, and as a last resort make their
// moves smaller, so that the motion still lasts exactly as long as its drawing.
#pragma once
#include "synthesis/rig.hpp"

#include <doodle/motion_limits.hpp>

#include <string>
#include <vector>

namespace doodle::synthesis {

// A key-to-key move of the interpolant peaks at about 1.5 times its mean speed (a cubic at rest at
// both ends: exactly 1.5), so a move at the limit must last 1.5 x path / limit. The same holds for
// the smoothstep blends of the feet into and out of flight.
constexpr double kPeakToMean = 1.5;

struct StagePlan {
  std::vector<double> ends;    // animation time at which each stage ends
  std::vector<Channels> keys;  // by side: the key each stage ends on (moves made smaller where compressed)
  std::vector<bool> kept;      // false where a stage's key was dropped
  bool compressed = false;     // keys dropped or moves made smaller
  std::vector<std::string> dropped;  // names of the stages whose keys were dropped
};

// Seconds the move from key `from` to key `to` (by side) takes at the speed limits: the fastest
// channel's turn and the longest joint path (stance: torso, head and arms with the root; flight:
// the whole free body, the root on its own parabola), times the interpolant's peak-to-mean speed.
double natural_time(const Rig& rig, const Channels& from, const Channels& to, RootMode root, double travel,
                    const MotionLimits& limits);

// Plans one motion's stages. start: its animation start time; ascent, descent: the drawn times
// (their sum is its duration); keys_by_side: each stage's key by side; previous: the key the body
// is on when the motion starts.
StagePlan plan_stages(const Rig& rig, const ProgramSpec& program, const std::vector<Channels>& keys_by_side,
                      const Channels& previous, double start, double ascent, double descent, double travel,
                      const MotionLimits& limits);

}  // namespace doodle::synthesis
