// Placing the animation of a back-projected doodle in its scene (docs/scene.md): headings and
// ground heights planned once as functions of time, then applied to every baked frame.
#include <doodle/json_text.hpp>
#include <doodle/placement.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

namespace doodle {
namespace {

// Flights are found by sampling the feet at this rate: fine enough that a landing is met within
// a few milliseconds, independent of the rate frames are baked at.
constexpr double kFootScanRate = 240;

double smoothstep(double f) { return f * f * (3 - 2 * f); }

Vec3 heading_vector(double angle) { return {std::cos(angle), 0, -std::sin(angle)}; }

double heading_angle(const Vec3& direction) { return std::atan2(-direction.z, direction.x); }

// The angle equal to `angle` modulo a full turn that is nearest to `near`.
double nearest_turn(double angle, double near) {
  return angle + 2 * kPi * std::round((near - angle) / (2 * kPi));
}

// The first and last moment of [t0, t1] at which neither foot is on the ground, if any.
std::optional<std::pair<double, double>> flight_of(const Animation& animation, double t0, double t1) {
  std::optional<std::pair<double, double>> flight;
  int samples = int(std::ceil((t1 - t0) * kFootScanRate));
  for (int i = 0; i <= samples; ++i) {
    double t = std::min(t1, t0 + i / kFootScanRate);
    if (animation.foot_state(t, 0) != FootState::air || animation.foot_state(t, 1) != FootState::air) continue;
    if (!flight) flight = std::pair{t, t};
    flight->second = t;
  }
  return flight;
}

double side_offset(JointId id, const SceneThresholds& thresholds) {
  const char* name = to_string(id);
  double sign = std::strncmp(name, "right_", 6) == 0 ? 1 : std::strncmp(name, "left_", 5) == 0 ? -1 : 0;
  bool arm = std::strstr(name, "shoulder") || std::strstr(name, "elbow") || std::strstr(name, "wrist");
  return sign * (arm ? thresholds.shoulder_offset : thresholds.foot_offset);
}

nlohmann::json xyz(const Vec3& p) { return {p.x, p.y, p.z}; }

}  // namespace

double ScenePlacement::heading(double t) const {
  auto after = std::upper_bound(turns.begin(), turns.end(), t, [](double value, const Turn& turn) { return value < turn.t0; });
  if (after == turns.begin()) return first_heading;
  const Turn& turn = *(after - 1);
  if (t >= turn.t1 || turn.t1 <= turn.t0) return turn.to;
  return turn.from + (turn.to - turn.from) * smoothstep((t - turn.t0) / (turn.t1 - turn.t0));
}

double ScenePlacement::ground(double t) const {
  if (ground_t.empty()) return 0;
  auto after = std::upper_bound(ground_t.begin(), ground_t.end(), t);
  size_t k = size_t(after - ground_t.begin());
  if (k == 0) return ground_height.front();
  if (k == ground_t.size()) return ground_height.back();
  double span = ground_t[k] - ground_t[k - 1];
  double f = span > 0 ? (t - ground_t[k - 1]) / span : 1;
  return ground_height[k - 1] + f * (ground_height[k] - ground_height[k - 1]);
}

ScenePlacement plan_placement(const Animation& animation, const std::vector<Motion>& motions,
                              const SceneDoodle& doodle, const SceneThresholds& thresholds, double in_place_max) {
  ScenePlacement plan;
  const double start = animation.start_time();
  const double rate = thresholds.turn_rate_deg * kPi / 180;
  bool have_heading = false;
  for (const Motion& motion : motions) {
    double t0 = std::max(0.0, motion.t0 - start), t1 = std::max(t0, motion.t1 - start);
    auto flight = flight_of(animation, t0, t1);
    // A flight turns in the air, where no planted foot is dragged round; others from their start.
    const double turn_start = flight ? flight->first : t0;
    if (std::abs(motion.end.x - motion.start.x) >= in_place_max) {
      double target = heading_angle(doodle.route_direction((motion.start.x + motion.end.x) / 2));
      if (!have_heading) {
        plan.first_heading = target;
        have_heading = true;
      } else {
        double from = plan.heading(turn_start);
        double to = nearest_turn(target, from);
        if (std::abs(to - from) > 1e-9) plan.turns.push_back({turn_start, turn_start + std::abs(to - from) / rate, from, to});
      }
    }
    double low = doodle.route_point(motion.start.x).y, high = doodle.route_point(motion.end.x).y;
    double ramp0 = flight ? flight->first : t0, ramp1 = flight ? flight->second : t1;
    double floor = plan.ground_t.empty() ? 0 : plan.ground_t.back();
    plan.ground_t.push_back(std::max(floor, ramp0));
    plan.ground_height.push_back(low);
    plan.ground_t.push_back(std::max(floor, ramp1));
    plan.ground_height.push_back(high);
  }
  if (!have_heading) plan.first_heading = heading_angle(doodle.route_direction(0));
  return plan;
}

std::array<double, size_t(JointId::count)> joint_sides(const SceneThresholds& thresholds) {
  std::array<double, size_t(JointId::count)> sides{};
  for (size_t j = 0; j < sides.size(); ++j) sides[j] = side_offset(JointId(j), thresholds);
  return sides;
}

PlacedRoot place_root(const ScenePlacement& placement, const SceneDoodle& doodle, double t, Vec2 hip) {
  PlacedRoot root;
  root.hip = doodle.route_point(hip.x);
  root.hip.y = placement.ground(t) + hip.y;
  root.heading = placement.heading(t);
  return root;
}

std::vector<PlacedFrame> place_frames(const std::vector<BakedFrame>& frames, const ScenePlacement& placement,
                                      const SceneDoodle& doodle, const SceneThresholds& thresholds) {
  std::vector<PlacedFrame> placed;
  placed.reserve(frames.size());
  const auto sides = joint_sides(thresholds);
  for (const BakedFrame& frame : frames) {
    PlacedFrame out;
    out.t = frame.t, out.motion = frame.motion;
    const Vec2 hip = frame.joints[size_t(JointId::hip)];
    const PlacedRoot root = place_root(placement, doodle, frame.t, hip);
    Vec3 ahead = heading_vector(root.heading);
    Vec3 right = glm::cross(ahead, Vec3{0, 1, 0});
    auto place = [&](Vec2 p, double side) {
      return root.hip + (p.x - hip.x) * ahead + Vec3{0, p.y - hip.y, 0} + side * right;
    };
    for (size_t j = 0; j < out.joints.size(); ++j) out.joints[j] = place(frame.joints[j], sides[j]);
    out.com = place(frame.com, 0);
    placed.push_back(out);
  }
  return placed;
}

Result<bool> check_placed_frames(const std::vector<PlacedFrame>& frames) {
  auto fine = [](const Vec3& p) { return within_farthest(p.x) && within_farthest(p.y) && within_farthest(p.z); };
  for (const PlacedFrame& frame : frames) {
    bool ok = fine(frame.com);
    for (const Vec3& joint : frame.joints) ok = ok && fine(joint);
    if (!ok) {
      std::ostringstream message;
      message << "the frame at t = " << frame.t << " s (motion " << frame.motion
              << ") places a joint off in the scene (not a finite position within " << size_t(kFarthestPosition)
              << " m of its origin)";
      return make_error("animation", message.str());
    }
  }
  return true;
}

nlohmann::json placed_bake_to_json(const Animation& animation, const std::vector<PlacedFrame>& frames, double fps) {
  std::vector<BakedFrame> flat(frames.size());
  nlohmann::json out = bake_to_json(animation, flat, fps);  // the 2D schema's keys, in its order
  // Out of memory is an error (std::bad_alloc), not an abort: free_json, then the copy returned.
  nlohmann::json returned;
  FreeJsonOnExit freed(out);
  const std::vector<JointId> ids = baked_joint_ids(animation.skeleton());
  nlohmann::json& list = out["frames"];
  for (size_t f = 0; f < frames.size(); ++f) {
    nlohmann::json& frame = list[f];
    frame["t"] = frames[f].t;
    frame["motion"] = frames[f].motion;
    for (JointId id : ids) frame["joints"][to_string(id)] = xyz(frames[f].joints[size_t(id)]);
    frame["com"] = xyz(frames[f].com);
  }
  returned.swap(out);
  return returned;
}

void add_scene_to_recognition_json(RecognitionJsonExtras& out, const std::vector<Motion>& motions, const SceneDoodle& doodle,
                                   const ScenePlacement& placement, double start_time) {
  if (out.motions.size() < motions.size()) out.motions.resize(motions.size());
  for (size_t i = 0; i < motions.size(); ++i) {
      const Motion& motion = motions[i];
      out.motions[i]["scene"] = {{"start", xyz(doodle.route_point(motion.start.x))},
                                    {"end", xyz(doodle.route_point(motion.end.x))},
                                    {"heading", xyz(heading_vector(placement.heading(std::max(0.0, motion.t1 - start_time))))}};
    }
  nlohmann::json planes = nlohmann::json::array();
  for (const ScenePlane& plane : doodle.planes)
    planes.push_back({{"first", plane.first}, {"last", plane.last}, {"start", xyz(plane.start)}, {"end", xyz(plane.end)},
                      {"direction", xyz(plane.direction)}, {"in_place", plane.in_place}});
  out.top["scene"] = {{"planes", std::move(planes)}};
}

std::vector<PlacedFrame> AnimatedInScene::frames(double fps) const {
  return place_frames(bake(animated.animation, fps), placement, doodle, animated.scene.vocabulary->scene_thresholds);
}

Result<AnimatedInScene> animate_in_scene(const SketchFile& sketch, const Scene& scene, const PluginPolicy& policy) {
  auto loaded = load_scene(sketch, policy);
  if (!loaded) return loaded.error();
  AnimatedInScene out;
  out.scene = scene;
  const SceneThresholds& thresholds = loaded->vocabulary->scene_thresholds;
  const double in_place_max = loaded->thresholds.in_place_max;
  auto doodle = back_project(scene, sketch.motion, thresholds, in_place_max);
  if (!doodle) return doodle.error();
  out.doodle = std::move(doodle.value());
  out.animated.scene = std::move(loaded.value());
  out.animated.scene.motion = out.doodle.unrolled;
  out.drawn = sketch.motion;
  out.animated.recognition =
      recognize(out.animated.scene.motion, *out.animated.scene.vocabulary, out.animated.scene.thresholds);
  auto animation = animate_recognition(out.animated.scene, out.animated.recognition);
  if (!animation) return animation.error();
  out.animated.animation = std::move(animation.value());
  out.placement = plan_placement(out.animated.animation, out.animated.recognition.motions, out.doodle, thresholds,
                                 in_place_max);
  return out;
}

}  // namespace doodle
