// Generated scribbles: drawings that are no gesture of the vocabulary (zigzags in the air, tangles
// turning sharply both ways, hatching, stars in one stroke), for tests that nothing becomes a motion.
#pragma once
#include <doodle/geometry.hpp>

#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace doodle::test {

enum class ScribbleKind { zigzag, tangle, hatching, star };
inline constexpr std::array<ScribbleKind, 4> kScribbleKinds = {ScribbleKind::zigzag, ScribbleKind::tangle,
                                                               ScribbleKind::hatching, ScribbleKind::star};
const char* scribble_name(ScribbleKind kind);

// How the scribble reaches the recognizer: its own sampling, apart from doodle_generator's profiles.
enum class ScribbleDevice {
  tablet,  // 200 Hz, sub-millimetre noise
  mouse,   // 60 Hz, positions on a pixel grid of 2-6 mm
  shaky    // 120 Hz, tremor (1-3 mm at 4-9 Hz) plus noise
};
inline constexpr std::array<ScribbleDevice, 3> kScribbleDevices = {ScribbleDevice::tablet, ScribbleDevice::mouse,
                                                                   ScribbleDevice::shaky};
const char* scribble_device_name(ScribbleDevice device);

struct Scribble {
  ScribbleKind kind = ScribbleKind::zigzag;
  ScribbleDevice device = ScribbleDevice::tablet;
  std::vector<TimedStroke> motion;  // one pen-down stroke
  std::string description;          // e.g. "zigzag of 9 corners, 1.2 m wide, from the ground"
};

// One scribble of `kind`: sizes from a hand's width to a couple of metres, drawn in the air (above
// the jump line's half, so no part of it is a step on the ground), sometimes started from or
// ended on the ground, at mean pen speeds of 0.8-3 m/s.
Scribble draw_scribble(std::mt19937_64& rng, ScribbleKind kind, ScribbleDevice device);

// `count` scribbles of every kind and device in turn, from `seed`.
std::vector<Scribble> scribble_corpus(uint64_t seed, int count);

}  // namespace doodle::test
