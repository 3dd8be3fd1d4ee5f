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
    // Recognition's own table first (sdk/src/recognition/recognition_thresholds.cpp).
    for (const RecognitionThresholdName& named : recognition_threshold_table()) {
      ThresholdInfo info;
      info.name = named.name, info.doc = named.doc, info.min = named.min, info.max = named.max;
      info.get = [&named](const Vocabulary& v) { return named.of(v.thresholds); };
      info.set = [&named](Vocabulary& v, double value) { named.of(v.thresholds) = value; };
      t.push_back(std::move(info));
    }
    auto character = [&](const char* name, double CharacterThresholds::*field, const char* doc, double lo, double hi) {
      t.push_back(make_threshold(name, field, doc, lo, hi, [](auto& v) -> auto& { return v.character_thresholds; }));
    };
    auto motion = [&](const char* name, double MotionLimits::*field, const char* doc, double lo, double hi) {
      t.push_back(make_threshold(name, field, doc, lo, hi, [](auto& v) -> auto& { return v.motion_limits; }));
    };
    auto scene = [&](const char* name, double SceneThresholds::*field, const char* doc, double lo, double hi) {
      t.push_back(make_threshold(name, field, doc, lo, hi, [](auto& v) -> auto& { return v.scene_thresholds; }));
    };
    using C = CharacterThresholds;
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
