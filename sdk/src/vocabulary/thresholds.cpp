// The named thresholds of a vocabulary: one table maps each name in vocabulary.json to its field,
// so loading, `vocab show`, the inspector's sliders and saving all use the same names.
#include <doodle/thresholds.hpp>

namespace doodle {

namespace {

// One table entry: `select` picks the threshold group inside a (const or mutable) Vocabulary.
template <class Group, class Select>
ThresholdInfo make_threshold(const char* name, double Group::*field, const char* doc, double lo, double hi,
                             Select select) {
  ThresholdInfo info;
  info.name = name, info.doc = doc, info.min = lo, info.max = hi;
  info.get = [field, select](const Vocabulary& v) { return select(v).*field; };
  info.set = [field, select](Vocabulary& v, double value) { select(v).*field = value; };
  return info;
}

}  // namespace

const std::vector<ThresholdInfo>& threshold_table() {
  static const std::vector<ThresholdInfo> table = [] {
    std::vector<ThresholdInfo> t;
    auto recognition = [&](const char* name, double RecognitionThresholds::*field, const char* doc, double lo, double hi) {
      t.push_back(make_threshold(name, field, doc, lo, hi, [](auto& v) -> auto& { return v.thresholds; }));
    };
    auto tokenizer = [&](const char* name, double TokenizerThresholds::*field, const char* doc, double lo, double hi) {
      t.push_back(make_threshold(name, field, doc, lo, hi, [](auto& v) -> auto& { return v.thresholds.tokenizer; }));
    };
    auto character = [&](const char* name, double CharacterThresholds::*field, const char* doc, double lo, double hi) {
      t.push_back(make_threshold(name, field, doc, lo, hi, [](auto& v) -> auto& { return v.character_thresholds; }));
    };
    auto motion = [&](const char* name, double MotionLimits::*field, const char* doc, double lo, double hi) {
      t.push_back(make_threshold(name, field, doc, lo, hi, [](auto& v) -> auto& { return v.motion_limits; }));
    };
    auto scene = [&](const char* name, double SceneThresholds::*field, const char* doc, double lo, double hi) {
      t.push_back(make_threshold(name, field, doc, lo, hi, [](auto& v) -> auto& { return v.scene_thresholds; }));
    };
    using R = RecognitionThresholds;
    using T = TokenizerThresholds;
    using C = CharacterThresholds;
    recognition("h_walk", &R::h_walk, "jump line: arcs higher than this are jumps (m)", 0.05, 2.0);
    recognition("d_maxstep", &R::d_maxstep, "longest walking step; longer arcs are jumps (m)", 0.2, 3.0);
    recognition("stand_pause", &R::stand_pause, "pen still this long brings a stand (s)", 0.1, 3.0);
    recognition("hold_window", &R::hold_window, "a held pen moves less than hold_radius in this (s)", 0.02, 1.0);
    recognition("hold_radius", &R::hold_radius, "a held pen moves less than this in hold_window (m)", 0.0005, 0.05);
    recognition("tremor_window", &R::tremor_window, "where a held pen trembles more than hold_radius, its position is averaged over this (s)", 0.0, 1.0);
    recognition("tiptoe_alpha", &R::tiptoe_alpha, "apex ratio below this: tip-toe", 0.05, 0.5);
    recognition("stomp_alpha", &R::stomp_alpha, "apex ratio above this: stomp walk", 0.5, 0.95);
    recognition("apex_band", &R::apex_band, "the apex is placed within the top that stays this near its height (m)", 0.0, 0.05);
    recognition("ground_tolerance", &R::ground_tolerance, "pen this close to y = 0 is on the ground (m)", 0.0, 0.5);
    recognition("min_clearance", &R::min_clearance, "jumps lacking this clearance get a vertical offset (m)", 0.0, 1.0);
    recognition("loop_min_backtrack", &R::loop_min_backtrack, "a curl turning back in x this much is a loop (m)", 0.005, 0.5);
    recognition("loop_heading_back", &R::loop_heading_back, "a loop's backtrack is at least this * its chord", 0.0, 1.0);
    recognition("loop_min_net_turning", &R::loop_min_net_turning, "a lone loop turns the pen net this much beyond the arc, or is none (turns)", 0.0, 1.0);
    recognition("base_max_against_deg", &R::base_max_against_deg, "an arc seeming to turn against its travel by more than this turns the travel's way (deg)", 0, 180);
    recognition("corner_turn_deg", &R::corner_turn_deg, "a junction turning this much is a corner (deg)", 10, 170);
    recognition("corner_reach", &R::corner_reach, "the turn at a junction is measured over this much path (m)", 0.005, 0.2);
    recognition("nearly_straight_bow", &R::nearly_straight_bow, "sides bowing less than this meet at a corner", 0.0, 0.3);
    recognition("corner_wide_turn_deg", &R::corner_wide_turn_deg, "a junction turning this much over corner_wide_reach, most of its sides' turn, is a corner however they bow (deg)", 10, 170);
    recognition("corner_wide_reach", &R::corner_wide_reach, "... measured over this much path each side (m)", 0.005, 0.3);
    recognition("corner_concentration", &R::corner_concentration, "... when that turn is at least this * the turn between its sides' chords", 0.0, 1.0);
    recognition("top_corner_depth", &R::top_corner_depth, "a sharp corner this near the apex (* height below it) is a corner of the top", 0.0, 1.0);
    recognition("structure_spacing", &R::structure_spacing, "the structure pass walks the path with dividers this far apart (m)", 0.002, 0.1);
    recognition("sharp_turn_deg", &R::sharp_turn_deg, "turning this much between chords sharp_turn_reach each side is a sharp corner (deg)", 10, 170);
    recognition("sharp_turn_reach", &R::sharp_turn_reach, "... chords this long (m)", 0.005, 0.2);
    recognition("sharp_turn_one_side_deg", &R::sharp_turn_one_side_deg, "a turn this sharp needs one straight side only (deg)", 10, 180);
    recognition("turning_run_deg", &R::turning_run_deg, "turning one way this much before turning back is a run (deg)", 5, 180);
    recognition("arc_max_sharp_corners", &R::arc_max_sharp_corners, "an arc (step, jump, flip) has at most this many sharp corners", 0, 20);
    recognition("figure_max_sharp_corners", &R::figure_max_sharp_corners, "a flat top, dip or low loop has at most this many sharp corners", 0, 20);
    recognition("curl_max_turning_runs", &R::curl_max_turning_runs, "loops, dips and flat tops turn back and forth at most this often", 0, 50);
    recognition("min_gesture_length", &R::min_gesture_length, "a lone token shorter than this fitting nothing is ignored (m)", 0.0, 0.5);
    recognition("provisional_attempts", &R::provisional_attempts, "points of each touch-down at which the open word is read live", 0.0, 100.0);
    recognition("provisional_end_tolerance", &R::provisional_end_tolerance, "a live reading stands when the final word ends within this (s)", 0.0, 1.0);
    recognition("provisional_max_points", &R::provisional_max_points, "a live reading looks at no longer tail than this (points)", 0.0, 100000.0);
    recognition("step_min_height", &R::step_min_height, "arcs lower than this are not steps (m)", 0.0, 0.3);
    recognition("flat_top_fraction", &R::flat_top_fraction, "a stretch near the (levelled) top this * length long makes a flat top", 0.1, 1.0);
    recognition("flat_top_band", &R::flat_top_band, "... staying within this * height of its levelled top", 0.005, 0.3);
    recognition("low_dip_fraction", &R::low_dip_fraction, "a junction lower than this * the arc before it ends a word", 0.0, 0.95);
    recognition("in_place_max", &R::in_place_max, "gestures travelling less than this are in place (m)", 0.0, 0.5);
    recognition("word_pause", &R::word_pause, "a pause this long ends a word (s)", 0.05, 2.0);
    tokenizer("corner_min_distance", &T::corner_min_distance, "corner detection d_min (m)", 0.005, 0.5);
    tokenizer("corner_max_distance", &T::corner_max_distance, "corner detection d_max (m)", 0.01, 1.0);
    tokenizer("corner_max_angle_deg", &T::corner_max_angle_deg, "opening angle at most this is a corner (deg)", 60, 175);
    tokenizer("corner_speed_fraction", &T::corner_speed_fraction, "corners faster than this * max speed are dropped", 0.05, 1.0);
    tokenizer("straightness_ratio", &T::straightness_ratio, "arc length / chord below this is straight", 1.0, 2.0);
    tokenizer("colinear_angle_deg", &T::colinear_angle_deg, "straight neighbours this close in angle merge (deg)", 0, 45);
    tokenizer("vertical_hysteresis", &T::vertical_hysteresis, "travel against the vertical direction before it turns (m)", 0.0, 0.2);
    tokenizer("pause_radius", &T::pause_radius, "pen within this radius ... (m)", 0.001, 0.1);
    tokenizer("ground_band", &T::ground_band, "a ground stroke runs below this height (m)", 0.0, 0.3);
    tokenizer("ground_flatness", &T::ground_flatness, "... level within this (m)", 0.001, 0.1);
    tokenizer("ground_liftoff_rise", &T::ground_liftoff_rise, "a ground run ends where the pen was last this near its floor (m)", 0.0, 0.1);
    tokenizer("ground_snap", &T::ground_snap, "a ground split this near another split is dropped (m)", 0.0, 0.5);
    tokenizer("ground_run_length", &T::ground_run_length, "... for at least this long: split where it starts and ends (m)", 0.03, 2.0);
    tokenizer("pause_min_time", &T::pause_min_time, "... this long is a pause (s)", 0.02, 1.0);
    tokenizer("angle_rule_deg", &T::angle_rule_deg, "within this of vertical: g, of horizontal: h (deg)", 5, 44);
    tokenizer("min_segment_length", &T::min_segment_length, "shorter segments are absorbed (m)", 0.0, 0.2);
    character("parallel_axes_deg", &C::parallel_axes_deg, "axes closer to parallel than this: joint at the midpoint (deg)", 0, 60);
    character("joint_merge_fraction", &C::joint_merge_fraction, "joints closer than this * height merge", 0, 0.3);
    character("waist_fraction", &C::waist_fraction, "waist joint along the torso from the hip", 0.05, 0.95);
    character("upper_back_fraction", &C::upper_back_fraction, "upper back joint along the torso from the hip", 0.05, 0.95);
    character("blend_axes_deg", &C::blend_axes_deg, "between parallel_axes_deg and this the joint blends midpoint to intersection (deg)", 0, 90);
    character("free_end_fraction", &C::free_end_fraction, "an axis end farther than this * sketch size from every link is free", 0, 0.5);
    character("contact_tie_fraction", &C::contact_tie_fraction, "ends about this close to two links join the one that reaches back", 0, 0.3);
    character("junction_fraction", &C::junction_fraction, "three links touching with joints within this * the shortest link meet at one junction, not a loop", 0, 2);
    character("hand_rest_fraction", &C::hand_rest_fraction, "a hand touching the torso this * its length below the shoulder, elbow clear of it, rests on the body", 0, 1);
    character("hand_rest_angle_deg", &C::hand_rest_angle_deg, "or, the elbow on the torso, a forearm crossing the torso axis at this angle or more (deg)", 0, 90);
    character("round_link_aspect", &C::round_link_aspect, "links with length/width below this are round (heads)", 1, 3);
    character("intersection_reach_fraction", &C::intersection_reach_fraction, "axis intersections farther than this * link length fall back to the midpoint", 0, 3);
    character("head_foot_separation_fraction", &C::head_foot_separation_fraction, "mech-bot: the foot end must reach this much lower than the head end", 0, 1);
    character("ball_fraction", &C::ball_fraction, "ball of the foot along the foot from the ankle", 0.05, 0.95);
    using M = MotionLimits;
    motion("joint_speed", &M::joint_speed, "synthesis turns a joint no faster than this at its peak (deg/s)", 100, 5000);
    motion("limb_speed", &M::limb_speed, "synthesis moves a wrist, toe or head no faster than this at its peak (m/s)", 1, 50);
    motion("gravity_min", &M::gravity_min, "flights implying less gravity than this use it, the apex following (m/s^2)", 0.5, 50);
    motion("gravity_max", &M::gravity_max, "flights implying more gravity than this use it, the apex following (m/s^2)", 5, 1000);
    using S = SceneThresholds;
    scene("scene_valley_rise", &S::valley_rise, "3D: the pen falls and rises this much (half image heights) around a gesture's end", 0.001, 0.2);
    scene("scene_edge_on_deg", &S::edge_on_deg, "3D: a gesture travelling within this of the view direction is refused (deg)", 1, 45);
    scene("scene_walkable_deg", &S::walkable_deg, "3D: surfaces sloping more than this are not ground (deg)", 5, 80);
    scene("scene_turn_rate_deg", &S::turn_rate_deg, "3D: the body turns to a new heading at this mean rate (deg/s)", 30, 2000);
    scene("scene_foot_offset", &S::foot_offset, "3D: feet this far left and right of the gesture's plane (m)", 0, 0.5);
    scene("scene_shoulder_offset", &S::shoulder_offset, "3D: arms this far left and right of the gesture's plane (m)", 0, 0.5);
    return t;
  }();
  return table;
}

const ThresholdInfo* find_threshold(const std::string& name) {
  for (const auto& info : threshold_table())
    if (info.name == name) return &info;
  return nullptr;
}

std::map<std::string, double> threshold_values(const Vocabulary& vocabulary) {
  std::map<std::string, double> values;
  for (const auto& info : threshold_table()) values[info.name] = info.get(vocabulary);
  return values;
}

const std::vector<ThresholdOrder>& threshold_orders() {
  static const std::vector<ThresholdOrder> orders = {
      {"step_min_height", "h_walk", "a step is higher than a stroke along the ground and lower than the jump line"},
      {"in_place_max", "d_maxstep", "a step travels farther than a gesture done in place"},
      {"corner_min_distance", "corner_max_distance", "a corner's sides are at least the shorter and at most the longer"},
      {"parallel_axes_deg", "blend_axes_deg", "the blend runs from the parallel limit up to its own"},
      {"gravity_min", "gravity_max", "a flight's gravity lies between the least and the most"},
  };
  return orders;
}

std::vector<const ThresholdOrder*> misordered_thresholds(const Vocabulary& vocabulary) {
  std::vector<const ThresholdOrder*> misordered;
  for (const ThresholdOrder& order : threshold_orders()) {
    const ThresholdInfo* lower = find_threshold(order.lower);
    const ThresholdInfo* upper = find_threshold(order.upper);
    if (lower && upper && lower->get(vocabulary) > upper->get(vocabulary)) misordered.push_back(&order);
  }
  return misordered;
}

}  // namespace doodle
