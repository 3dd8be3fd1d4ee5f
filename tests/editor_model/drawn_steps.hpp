// Walking steps as the editor's tests draw them: arcs end to end in one stroke at 120 Hz.
#pragma once
#include <doodle/geometry.hpp>

#include <cmath>

namespace doodle::editor::test {

// `count` steps of `step` metres, `height` high, `seconds` each. The pen reaches the step's
// middle (its apex) at `apex_time` of each step's time: 0.5 draws at an even speed.
inline TimedStroke drawn_steps(int count, double step = 0.6, double height = 0.15, double seconds = 0.5,
                               double apex_time = 0.5) {
  TimedStroke all;
  int n = int(seconds * 120);
  for (int k = 0; k < count; ++k)
    for (int i = k == 0 ? 0 : 1; i <= n; ++i) {
      double u = double(i) / n;
      double x = u < apex_time ? 0.5 * u / apex_time : 0.5 + 0.5 * (u - apex_time) / (1 - apex_time);
      all.push_back({step * (k + x), height * std::sin(kPi * x), seconds * (k + u)});
    }
  return all;
}

}  // namespace doodle::editor::test
