// Generated motion doodles for tests: gesture sequences drawn the way people draw them (sizes,
// pen speeds, hesitations, lifted pens, devices), with the motions and token words they should give.
#pragma once
#include <doodle/geometry.hpp>
#include <doodle/motion.hpp>
#include <doodle/tokenizer.hpp>

#include <array>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace doodle::test {

// Every row of docs/vocabulary.md.
enum class GestureKind {
  walk, tiptoe, stomp_walk, stiff_walk, moonwalk, shuffle, slide, stomp_in_place, tuck_jump, hop,
  jump, leap, front_flip, back_flip, flip_twist, butterfly, front_handspring, stand
};
inline constexpr std::array<GestureKind, 18> kGestureKinds = {
    GestureKind::walk,       GestureKind::tiptoe,         GestureKind::stomp_walk, GestureKind::stiff_walk,
    GestureKind::moonwalk,   GestureKind::shuffle,        GestureKind::slide,      GestureKind::stomp_in_place,
    GestureKind::tuck_jump,  GestureKind::hop,            GestureKind::jump,       GestureKind::leap,
    GestureKind::front_flip, GestureKind::back_flip,      GestureKind::flip_twist, GestureKind::butterfly,
    GestureKind::front_handspring, GestureKind::stand};

const char* gesture_name(GestureKind kind);       // the motion type name: "walk", ..., "stand"
bool has_backward_variant(GestureKind kind);      // as the vocabulary's "backward variant" column
bool is_walking_step(GestureKind kind);           // walk, tiptoe, stomp_walk, stiff_walk, moonwalk

// How the doodle reaches the tokenizer.
enum class InputProfile {
  tablet,     // 200 Hz pen, sub-millimetre noise
  mouse,      // 60 Hz, positions quantized to screen pixels of 3-6 mm
  shaky,      // 120 Hz, low-frequency wobble (1.5-3 mm, 3-7 Hz) plus jitter
  hesitant,   // 120 Hz, most junctions have a short stop (0.05-0.3 s)
  hovering,   // 120 Hz, junctions 1-5 cm above the ground line
  lifted,     // 120 Hz, the pen is often lifted between gestures (0.06-0.35 s)
  everything  // 60 Hz pixels, wobble, stops, hovering junctions and lifts together
};
inline constexpr std::array<InputProfile, 7> kInputProfiles = {
    InputProfile::tablet,   InputProfile::mouse,  InputProfile::shaky,     InputProfile::hesitant,
    InputProfile::hovering, InputProfile::lifted, InputProfile::everything};
const char* profile_name(InputProfile profile);

// What a profile does to the ideal drawing; conditions_for() gives each profile's.
struct InputConditions {
  double rate_hz = 200;                 // samples per second while the pen is down
  double pixel = 0;                     // positions rounded to this grid (metres; 0: off)
  double pixel_max = 0;                 // when > pixel: the grid is drawn from [pixel, pixel_max]
  double wobble = 0;                    // low-frequency hand wobble amplitude (metres)
  double jitter = 0;                    // gaussian noise per sample (metres, sigma)
  double hesitation_probability = 0.1;  // a junction gets a short stop (0.05-0.3 s)
  double hover_max = 0;                 // junction heights drawn from [0.01, hover_max] (0: on y = 0)
  double lift_probability = 0;          // the pen is lifted at a junction
};
InputConditions conditions_for(InputProfile profile);

// The character the sizes are chosen for (the preset human).
struct HumanScale {
  double h_walk = 0.40;
  double d_maxstep = 1.00;
  double stand_pause = 0.5;
};

// One drawn gesture and what recognition should make of it.
struct ExpectedGesture {
  GestureKind kind = GestureKind::walk;  // what was drawn
  std::string type;        // the motion recognition should report: for an arc drawn as jump or leap
                           // it is "leap" after a walking step or a leap, else "jump"
  Direction direction = Direction::forward;  // none for stand, stomp_in_place, tuck_jump
  double t0 = 0, t1 = 0;   // sketch times the gesture's drawing starts and ends (pauses excluded)
  Vec2 start{0, 0}, end{0, 0};  // where the feet leave and land (y = 0)
  double height = 0;       // apex above the ground
  int rotations = 0;       // flips and handsprings: one per rotation (flip_twist: 1, with 2 loops)
  int loops = 0;           // loops drawn
  std::string word;        // the tokens it should give ("" for stand)
};

struct DoodleOptions {
  InputProfile profile = InputProfile::tablet;
  std::optional<InputConditions> conditions;  // replaces the profile's conditions
  size_t gestures = 6;                  // generate_doodle: how many
  std::vector<GestureKind> kinds;       // generate_doodle draws from these (empty: all)
  double backward_probability = 0.3;    // of gestures that have a backward variant
  int loops = 0;                        // flips: loops per flip (0: 1-3 at random)
  HumanScale scale;
};

struct GeneratedDoodle {
  std::vector<TimedStroke> motion;       // pen-down strokes, t non-decreasing
  std::vector<ExpectedGesture> gestures;
  InputProfile profile = InputProfile::tablet;
  std::string words() const;             // expected words joined with ' ' (stand as '.')
};

// A random doodle of options.gestures gestures.
GeneratedDoodle generate_doodle(std::mt19937_64& rng, const DoodleOptions& options);
// The given gestures in order (direction none: forward).
GeneratedDoodle draw_gestures(std::mt19937_64& rng, const std::vector<std::pair<GestureKind, Direction>>& gestures,
                              const DoodleOptions& options);
// One gesture from a standing start.
GeneratedDoodle draw_gesture(std::mt19937_64& rng, GestureKind kind, Direction direction,
                             const DoodleOptions& options = {});

// The token word of each gesture: a token belongs to the gesture whose [t0, t1] holds its middle
// time (or the nearest one).
std::vector<std::string> words_by_gesture(const GeneratedDoodle& doodle, const std::vector<Token>& tokens);

}  // namespace doodle::test
