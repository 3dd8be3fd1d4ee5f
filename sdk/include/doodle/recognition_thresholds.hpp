// The thresholds of recognition (the tokenizer's and identification's): their values, and their
// names, meanings and ranges, owned by the recognition stage that reads them.
#pragma once
#include <doodle/tokenizer.hpp>

#include <string>
#include <vector>

namespace doodle {

// The thresholds of recognition for one vocabulary; names match vocabulary.json "thresholds"
// (recognition_threshold_table below, which the vocabulary stage's table of all thresholds opens with).
struct RecognitionThresholds {
  TokenizerThresholds tokenizer;
  double h_walk = 0.40;           // jump line above the ground (metres, for the preset's legs)
  double d_maxstep = 1.00;        // longest walking step
  double stand_pause = 0.5;       // pen still this long: the character stands
  double hold_window = 0.1;       // the pen counts as held (for stand_pause) where it moves less
  double hold_radius = 0.004;     // than this in hold_window: the slow end of one stroke and the
                                  // slow start of the next are not part of the stand
  double tremor_window = 0.25;    // where a held pen trembles, its position averaged over this (s)
  double tiptoe_alpha = 0.35;     // apex ratio below this: tip-toe
  double stomp_alpha = 0.65;      // apex ratio above this: stomp walk
  double apex_band = 0.002;       // the apex is placed within the stretch around the highest point
                                  // within this of its height, dividing it as it divides the word
                                  // (a low arc's top is a long plateau of equal pixel rows on a
                                  // mouse: its first point is too early)
  double ground_tolerance = 0.08; // the pen within this of y = 0 counts as on the ground
  double min_clearance = 0.0;     // jumps whose start/end lack clearance get a vertical offset
  double loop_min_backtrack = 0.025; // a curl must turn back in x by this much to be a loop
  double loop_heading_back = 0.6;   // ... while heading back: backtrack >= this * the chord since
                                    // the pen was farthest (a retraced up-and-down stroke is not a loop)
  double loop_min_net_turning = 0.2; // a lone loop turns the pen net this much (turns) beyond the arc
  double base_max_against_deg = 90; // the loops' sense: an arc's own turning (start to end tangent)
                                    // seeming to turn against its travel by more than this is taken
                                    // the travel's way round (a steep arc's ends are half a turn apart)
  double corner_turn_deg = 50;      // a junction where the pen turns this much (over corner_reach
  double corner_reach = 0.02;       // metres each side) is a corner, even if the tokenizer split there
                                    // for another reason (the top of an inverted V), when both
  double nearly_straight_bow = 0.05; // sides bow less than this (|area| / chord^2)
  double corner_wide_turn_deg = 75; // a junction turning this much over corner_wide_reach each
  double corner_wide_reach = 0.03;  // metres of path each side, and corner_concentration of the
  double corner_concentration = 0.7; // turn between its sides' chords (at least 80 degrees for a V),
                                    // is a corner however its sides bow (a shaky or pixelated
                                    // inverted V): the tangent turns within a short stretch, where a
                                    // rounded step's top turns a little all the way along
  double top_corner_depth = 0.1;    // a sharp corner of the structure pass (sharp_turn_deg within
                                    // sharp_turn_reach, straight sides) no deeper than this * the
                                    // height below the apex is a corner of the top (where a shaky
                                    // V's tokens need not meet); tremor's kinks lie far lower
  double v_side_max_bow = 0.025;    // a low word whose sides, from its ends to its highest point,
                                    // bow less than this (area / chord^2) and run diagonal has a
                                    // corner at the top, however tremor rounded it (corpus C: a
                                    // shaky V's sides bow under this in 97 %, round steps' diagonal
                                    // halves 0.034 or more in 99 %)
  // The structure pass (words.cpp, measure_structure): the word's path walked with dividers.
  double structure_spacing = 0.01;   // the dividers' spacing (m)
  double sharp_turn_deg = 75;        // turning this much between the chords sharp_turn_reach before
  double sharp_turn_reach = 0.02;    // and after a point (m) is a sharp corner; the tangent is the chord twice that
  double sharp_turn_one_side_deg = 90;  // ... where both sides run nearly straight, or one for a turn this sharp
  double turning_run_deg = 45;       // turning one way this much before turning back is a run
  double knot_max_path = 0.03;       // sharp corners at most this much path apart (m) are one: the
                                     // knot a hesitating, trembling hand draws (corpus C's shaky
                                     // hand: tangles of 1-2 cm); a scribble's corners lie far apart
  double arc_max_sharp_corners = 1;  // an arc and its loops (steps, jumps, flips) are smooth: at most this many sharp corners
  double figure_max_sharp_corners = 3;  // a flat top, a dip or a low loop (butterfly, handspring, moonwalk): at most this many
  double curl_max_turning_runs = 5;  // loops, dips and flat tops turn back and forth at most this often
  double min_gesture_length = 0.08; // a lone token shorter than this that fits nothing is a tick, not a gesture
  // Live reading (recognizer.cpp, read_provisionally): when the pen comes down to the ground the
  // open word is read from the tokens so far, at up to this many points of each visit to it ...
  double provisional_attempts = 3;
  double provisional_end_tolerance = 0.35; // ... and it stands when the final word ends within this (s)
  double provisional_max_points = 4096;    // a tail longer than this is not read early (bounds the work)
  double step_min_height = 0.03;    // arcs lower than this are not steps (noise on a shuffle)
  double flat_top_fraction = 0.4;   // an airborne arc staying within flat_top_band of its height
  double flat_top_band = 0.05;      // below its (levelled) top for this fraction of its length has
                                    // a flat top (butterfly); a round top, however broad, stays
                                    // there for under a third
  double low_dip_fraction = 0.5;  // a junction lower than this * the arc before it (and * h_walk) ends a word
  double in_place_max = 0.15;     // words travelling less than this are done in place
  double word_pause = 0.25;       // a pause this long on the ground ends a word (shuffles)
};

// One named threshold of recognition: the name vocabulary.json and plugins use, what it means,
// the range a slider offers (loading accepts only values inside), and its field.
struct RecognitionThresholdName {
  const char* name;
  const char* doc;
  double min, max;
  double RecognitionThresholds::*field = nullptr;           // one of identification's
  double TokenizerThresholds::*tokenizer_field = nullptr;   // or else one of the tokenizer's
  double& of(RecognitionThresholds& thresholds) const {
    return field ? thresholds.*field : thresholds.tokenizer.*tokenizer_field;
  }
  double of(const RecognitionThresholds& thresholds) const {
    return field ? thresholds.*field : thresholds.tokenizer.*tokenizer_field;
  }
};
// Identification's thresholds, then the tokenizer's, in the order `vocab show` lists them.
const std::vector<RecognitionThresholdName>& recognition_threshold_table();

}  // namespace doodle
