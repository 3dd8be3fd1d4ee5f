// Tokenizer (paper section 4.2, figure 8): time-stamped pen points in, tokens out, streaming.
// Segments on vertical direction changes, corners (Chetverikov-Szabo) and pauses; each segment
// becomes one of six tokens: curved rising 'a', curved falling 'b', straight 'e' (diagonal "/"),
// 'f' (diagonal "\"), 'g' (within 30 deg of vertical), 'h' (within 30 deg of horizontal).
#pragma once
#include <doodle/geometry.hpp>

#include <memory>
#include <span>
#include <vector>

namespace doodle {

// Every threshold of tokenization, named; defaults are the paper's where it gives one.
// Lengths are metres in sketch space.
struct TokenizerThresholds {
  double corner_min_distance = 0.04;   // Chetverikov-Szabo d_min
  double corner_max_distance = 0.12;   // d_max
  double corner_max_angle_deg = 150;   // alpha_max: opening angle at or below this is a corner
  double corner_speed_fraction = 0.35; // a corner where the pen is faster than this * max speed is dropped
  double straightness_ratio = 1.2;     // arc length / chord below this: straight
  double colinear_angle_deg = 15;      // neighbouring straight segments this close in angle merge
  double vertical_hysteresis = 0.015;  // metres the pen must travel against the vertical direction to turn
  double pause_radius = 0.015;         // the pen stays within this radius ...
  double pause_min_time = 0.12;        // ... for at least this long: a pause (segmentation point)
  double angle_rule_deg = 30;          // within this of vertical: g, of horizontal: h
  double min_segment_length = 0.02;    // shorter wiggles are absorbed into neighbours
  // Extensions beyond the paper's list (each explained where it is used in tokenizer.cpp):
  double resample_spacing = 0.01;      // corners and vertical turns are found on points this far
                                       // apart along the curve, so the input rate does not matter
  int corner_side_stride = 2;          // triangle sides end on every this-th sample (1: all; 2
                                       // halves the work and still tries every 2 cm)
  double corner_search_span = 1.5;     // triangle sides are searched along the curve up to this
                                       // many d_max of arc length (bounds the work on tight curls)
  double speed_window = 0.02;          // seconds each side over which the pen speed is averaged
  double speed_max_window = 0.3;       // the "max speed" a corner is compared with is the largest
                                       // within this many seconds each side of it: a robust max
                                       // that a uniformly slow loop does not fall below
  double curved_min_bow = 0.02;        // |area between a segment and its chord| / chord^2 at or
                                       // above this: curved, even when arc/chord says straight (a
                                       // low flat arc has arc/chord ~1.02 but bows ~0.025 per half)
  double curved_min_deviation = 0.004; // ... and its mean distance from the chord (|area| / chord)
                                       // reaches this, so millimetres of noise never curve a
                                       // short straight stroke
  bool merge_curved_across_corners = true;  // a corner between two curved segments going the same
                                            // vertical way is noise on a curl: they become one
  double ground_band = 0.06;           // a stroke along the ground (a shuffle or slide drawn
  double ground_flatness = 0.02;       // cursively into the next gesture) is split off where it
  double ground_run_length = 0.15;     // leaves the ground and where it lands: a stretch below
                                       // ground_band, level within ground_flatness, travelling
                                       // at least ground_run_length (the feet of arcs are shorter)
  double ground_snap = 0.06;           // ... and those splits yield to a corner or turn this near
  double ground_liftoff_rise = 0.004;  // the pen lifts off where it last was this near the floor
  int max_samples_per_edge = 10000;   // an absurd jump between two points gets no more samples
                                       // than this (keeps hostile coordinates linear)
  int pause_max_points = 4096;         // a stillness test looks at no more points than this (keeps
                                       // hostile input with frozen time stamps linear)
};

struct Token {
  char symbol = '?';           // a b e f g h
  size_t first = 0, last = 0;  // point indices (inclusive) into the motion points
  double t0 = 0, t1 = 0;
  Vec2 start{0, 0}, end{0, 0};
  double pause_after = 0;      // seconds the pen was still (or lifted) after this token
  bool corner_after = false;   // the segment ends at a kept corner
  bool pen_up_after = false;   // the pen was lifted after this token
  // Shape measures for identification (all from the token's own points):
  double arc_length = 0;       // along the pen path, metres
  double signed_area = 0;      // area between the path and its chord, > 0 counter-clockwise
  double max_y = 0;            // highest point of the token
  size_t apex = 0;             // index of that highest point (first one on ties)
  bool curved() const { return symbol == 'a' || symbol == 'b'; }
};

// Streaming: points go in one at a time, in amortized constant time each. Tokens that are
// finished never change; the open tail is provisional and may be re-segmented as points arrive.
class StreamingTokenizer {
 public:
  explicit StreamingTokenizer(const TokenizerThresholds& thresholds = {});
  // pen_down: true for the first point of a new pen-down stroke (the pen was lifted before it).
  void add_point(const TimedPoint& point, bool pen_down = false);
  // Room for this many points (batch callers know the count; saves regrowing the buffers).
  void reserve(size_t points);
  // The sketch is over: the tail becomes final.
  void finish();
  const std::vector<Token>& final_tokens() const;
  // Tokens of the open tail, as they would be if the sketch ended now. Costs about what the
  // undecided tail costs to decide (the recognizer's live reading asks at every touch-down).
  std::vector<Token> provisional_tokens() const;
  // Sketch time up to which everything is final.
  double final_time() const;
  // The points it tokenizes: the input, and where a mouse rested (a gap in time closed by a
  // small move, or by one at the pace the pen then went on at) a point held at the rest until
  // just before the move. The point after such a gap is taken only with the next add_point (or
  // finish), which shows whether the pen rested: points() may lag the input by one. Tokens index these;
  // input_index gives the input point a tokenizer point stands for, in_input_indices a token's
  // indices into the input (what `recognize --json` reports and a view of the input draws).
  const std::vector<TimedPoint>& points() const;
  size_t input_index(size_t point) const;
  Token in_input_indices(Token token) const;

 private:
  struct State;
  std::shared_ptr<State> state_;
};

// Batch form: the same result as streaming every point then finish().
std::vector<Token> tokenize(std::span<const TimedPoint> points, std::span<const size_t> stroke_starts,
                            const TokenizerThresholds& thresholds = {});

}  // namespace doodle
