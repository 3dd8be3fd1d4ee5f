// The named thresholds of recognition: each name in vocabulary.json (and in a plugin's request)
// mapped to its field, with its meaning and range. The vocabulary stage's table of all thresholds
// opens with these, so loading, `vocab show`, the inspector's sliders and saving use one list.
#include <doodle/recognition_thresholds.hpp>

namespace doodle {

const std::vector<RecognitionThresholdName>& recognition_threshold_table() {
  using R = RecognitionThresholds;
  using T = TokenizerThresholds;
  static const std::vector<RecognitionThresholdName> table = {
      {"h_walk", "jump line: arcs higher than this are jumps (m)", 0.05, 2.0, &R::h_walk},
      {"d_maxstep", "longest walking step; longer arcs are jumps (m)", 0.2, 3.0, &R::d_maxstep},
      {"stand_pause", "pen still this long brings a stand (s)", 0.1, 3.0, &R::stand_pause},
      {"hold_window", "a held pen moves less than hold_radius in this (s)", 0.02, 1.0, &R::hold_window},
      {"hold_radius", "a held pen moves less than this in hold_window (m)", 0.0005, 0.05, &R::hold_radius},
      {"tremor_window", "where a held pen trembles more than hold_radius, its position is averaged over this (s)", 0.0, 1.0, &R::tremor_window},
      {"tiptoe_alpha", "apex ratio below this: tip-toe", 0.05, 0.5, &R::tiptoe_alpha},
      {"stomp_alpha", "apex ratio above this: stomp walk", 0.5, 0.95, &R::stomp_alpha},
      {"apex_band", "the apex is placed within the top that stays this near its height (m)", 0.0, 0.05, &R::apex_band},
      {"ground_tolerance", "pen this close to y = 0 is on the ground (m)", 0.0, 0.5, &R::ground_tolerance},
      {"min_clearance", "jumps lacking this clearance get a vertical offset (m)", 0.0, 1.0, &R::min_clearance},
      {"loop_min_backtrack", "a curl turning back in x this much is a loop (m)", 0.005, 0.5, &R::loop_min_backtrack},
      {"loop_heading_back", "a loop's backtrack is at least this * its chord", 0.0, 1.0, &R::loop_heading_back},
      {"loop_min_net_turning", "a lone loop turns the pen net this much beyond the arc, or is none (turns)", 0.0, 1.0, &R::loop_min_net_turning},
      {"base_max_against_deg", "an arc seeming to turn against its travel by more than this turns the travel's way (deg)", 0, 180, &R::base_max_against_deg},
      {"corner_turn_deg", "a junction turning this much is a corner (deg)", 10, 170, &R::corner_turn_deg},
      {"corner_reach", "the turn at a junction is measured over this much path (m)", 0.005, 0.2, &R::corner_reach},
      {"nearly_straight_bow", "sides bowing less than this meet at a corner", 0.0, 0.3, &R::nearly_straight_bow},
      {"v_side_max_bow", "a low word whose sides (ends to highest point) bow less than this and run diagonal has a corner at its top", 0.0, 0.3, &R::v_side_max_bow},
      {"corner_wide_turn_deg", "a junction turning this much over corner_wide_reach, most of its sides' turn, is a corner however they bow (deg)", 10, 170, &R::corner_wide_turn_deg},
      {"corner_wide_reach", "... measured over this much path each side (m)", 0.005, 0.3, &R::corner_wide_reach},
      {"corner_concentration", "... when that turn is at least this * the turn between its sides' chords", 0.0, 1.0, &R::corner_concentration},
      {"top_corner_depth", "a sharp corner this near the apex (* height below it) is a corner of the top", 0.0, 1.0, &R::top_corner_depth},
      {"structure_spacing", "the structure pass walks the path with dividers this far apart (m)", 0.002, 0.1, &R::structure_spacing},
      {"sharp_turn_deg", "turning this much between chords sharp_turn_reach each side is a sharp corner (deg)", 10, 170, &R::sharp_turn_deg},
      {"sharp_turn_reach", "... chords this long (m)", 0.005, 0.2, &R::sharp_turn_reach},
      {"sharp_turn_one_side_deg", "a turn this sharp needs one straight side only (deg)", 10, 180, &R::sharp_turn_one_side_deg},
      {"turning_run_deg", "turning one way this much before turning back is a run (deg)", 5, 180, &R::turning_run_deg},
      {"knot_max_path", "sharp corners at most this much path apart are one knot (a hesitating, trembling hand) (m)", 0.0, 0.2, &R::knot_max_path},
      {"arc_max_sharp_corners", "an arc (step, jump, flip) has at most this many sharp corners", 0, 20, &R::arc_max_sharp_corners},
      {"figure_max_sharp_corners", "a flat top, dip or low loop has at most this many sharp corners", 0, 20, &R::figure_max_sharp_corners},
      {"curl_max_turning_runs", "loops, dips and flat tops turn back and forth at most this often", 0, 50, &R::curl_max_turning_runs},
      {"min_gesture_length", "a lone token shorter than this fitting nothing is ignored (m)", 0.0, 0.5, &R::min_gesture_length},
      {"provisional_attempts", "points of each touch-down at which the open word is read live", 0.0, 100.0, &R::provisional_attempts},
      {"provisional_end_tolerance", "a live reading stands when the final word ends within this (s)", 0.0, 1.0, &R::provisional_end_tolerance},
      {"provisional_max_points", "a live reading looks at no longer tail than this (points)", 0.0, 100000.0, &R::provisional_max_points},
      {"step_min_height", "arcs lower than this are not steps (m)", 0.0, 0.3, &R::step_min_height},
      {"flat_top_fraction", "a stretch near the (levelled) top this * length long makes a flat top", 0.1, 1.0, &R::flat_top_fraction},
      {"flat_top_band", "... staying within this * height of its levelled top", 0.005, 0.3, &R::flat_top_band},
      {"low_dip_fraction", "a junction lower than this * the arc before it ends a word", 0.0, 0.95, &R::low_dip_fraction},
      {"in_place_max", "gestures travelling less than this are in place (m)", 0.0, 0.5, &R::in_place_max},
      {"word_pause", "a pause this long ends a word (s)", 0.05, 2.0, &R::word_pause},
      {"corner_min_distance", "corner detection d_min (m)", 0.005, 0.5, nullptr, &T::corner_min_distance},
      {"corner_max_distance", "corner detection d_max (m)", 0.01, 1.0, nullptr, &T::corner_max_distance},
      {"corner_max_angle_deg", "opening angle at most this is a corner (deg)", 60, 175, nullptr, &T::corner_max_angle_deg},
      {"corner_speed_fraction", "corners faster than this * max speed are dropped", 0.05, 1.0, nullptr, &T::corner_speed_fraction},
      {"straightness_ratio", "arc length / chord below this is straight", 1.0, 2.0, nullptr, &T::straightness_ratio},
      {"colinear_angle_deg", "straight neighbours this close in angle merge (deg)", 0, 45, nullptr, &T::colinear_angle_deg},
      {"vertical_hysteresis", "travel against the vertical direction before it turns (m)", 0.0, 0.2, nullptr, &T::vertical_hysteresis},
      {"pause_radius", "pen within this radius ... (m)", 0.001, 0.1, nullptr, &T::pause_radius},
      {"ground_band", "a ground stroke runs below this height (m)", 0.0, 0.3, nullptr, &T::ground_band},
      {"ground_flatness", "... level within this (m)", 0.001, 0.1, nullptr, &T::ground_flatness},
      {"ground_liftoff_rise", "a ground run ends where the pen was last this near its floor (m)", 0.0, 0.1, nullptr, &T::ground_liftoff_rise},
      {"ground_snap", "a ground split this near another split is dropped (m)", 0.0, 0.5, nullptr, &T::ground_snap},
      {"ground_run_length", "... for at least this long: split where it starts and ends (m)", 0.03, 2.0, nullptr, &T::ground_run_length},
      {"pause_min_time", "... this long is a pause (s)", 0.02, 1.0, nullptr, &T::pause_min_time},
      {"angle_rule_deg", "within this of vertical: g, of horizontal: h (deg)", 5, 44, nullptr, &T::angle_rule_deg},
      {"min_segment_length", "shorter segments are absorbed (m)", 0.0, 0.2, nullptr, &T::min_segment_length},
  };
  return table;
}

}  // namespace doodle
