// A recognized motion with the parameters that synthesis needs (paper 4.2 -> 4.3): what, where,
// how high and when, all taken from the drawing.
#pragma once
#include <doodle/geometry.hpp>

#include <string>
#include <vector>

namespace doodle {

enum class Direction { none, forward, backward };
const char* to_string(Direction direction);  // "none", "forward", "backward"

struct Motion {
  std::string type = "unknown";  // "walk", "front_flip", "stand", "unknown", ...
  Direction direction = Direction::none;
  std::string program;           // the staged keyframe program that animates it (vocabulary data)
  std::string plugin;            // the plugin that registered it
  double t0 = 0, t1 = 0;         // sketch times the gesture starts and ends
  Vec2 start{0, 0}, end{0, 0};   // where the feet leave and land (y = ground)
  Vec2 apex{0, 0};               // highest point of the gesture (sketch space)
  double t_apex = 0;             // sketch time of the apex
  double height = 0;             // apex height above the ground (swing foot for steps, COM for jumps)
  int rotations = 0;             // flips: loops drawn (one rotation each)
  int twists = 0;                // twisting moves
  size_t first_token = 0, last_token = 0;  // token span it came from
  bool feet_together = true;     // the feet were together when it began (jump vs leap)
  double confidence = 1;         // 0..1: how clear the margin to the next reading was (the
                                 // smallest margin of a deciding threshold, 1 when clear)
  std::string runner_up;         // the next reading's type ("" when no threshold was close)
  double ascent_time() const { return t_apex - t0; }
  double descent_time() const { return t1 - t_apex; }
  double duration() const { return t1 - t0; }
};

}  // namespace doodle
