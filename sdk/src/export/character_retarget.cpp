// glTF characters, retargeting and writing: the clip's poses drive a mapped third-party rig (each
// bone aimed along our limb in its parent's frame, the legs solved so the ankles land on ours) and
// the rig's own model is written with one animation of those keys.
//
// [SECTION] The rig's frame: facing, size, the bones' ends
// [SECTION] Retargeting, one sample at a time
// [SECTION] Writing the model
#include <doodle/export.hpp>

#include "export/character_rig.hpp"
#include "export/gltf_model.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>

namespace doodle {

namespace {

using glm::dmat3;
using glm::dmat4;
using glm::dquat;
using glm::dvec3;
using B = HumanBone;

// [SECTION] The rig's frame: facing, size, the bones' ends

// A leg straightened at most this far of its full reach, so that the knee's side stays defined.
constexpr double kMostLegReach = 0.999999;
// Below this a direction or a length is taken as none (metres, or a unit vector's length).
constexpr double kTiny = 1e-9;
// Directions whose cosine is this close to -1 are opposite: the shortest turn has no one axis.
constexpr double kOpposite = 1e-12;
// Of the rig's own generator string, kept in ours (bounded: it comes from the file).
constexpr size_t kGeneratorBytesKept = 200;

dvec3 origin_of(const dmat4& m) { return dvec3(m[3]); }

dmat4 compose(const dvec3& t, const dquat& q, const dvec3& s) {
  return glm::translate(dmat4(1), t) * glm::mat4_cast(q) * glm::scale(dmat4(1), s);
}

// The shortest turn taking direction a onto b; about `fallback_axis` when they are opposite.
dquat turn_between(dvec3 a, dvec3 b, dvec3 fallback_axis) {
  a = glm::normalize(a);
  b = glm::normalize(b);
  const double c = glm::dot(a, b);
  if (c < -1 + kOpposite) {
    dvec3 axis = fallback_axis - glm::dot(fallback_axis, a) * a;
    if (glm::length(axis) < kTiny)
      axis = std::abs(a.x) < 0.9 ? glm::cross(a, dvec3(1, 0, 0)) : glm::cross(a, dvec3(0, 1, 0));
    return glm::angleAxis(kPi, glm::normalize(axis));
  }
  const dvec3 axis = glm::cross(a, b);
  return glm::normalize(dquat(1 + c, axis.x, axis.y, axis.z));
}

// What a driven node aims at, in our pose.
enum class Aim {
  chain,  // a point along our hip-to-head chain, at the fraction where the rig's next chain bone starts
  joint,  // one of our joints
  thigh,  // the knee a two-bone solve puts between the hip socket and our ankle
  shin,   // our ankle, from where the thigh put the knee
};

struct Driver {
  int node = -1;
  dvec3 end_local{0, 1, 0};  // where the bone ends, in its own rest frame
  Aim aim = Aim::joint;
  JointId joint = JointId::count;  // Aim::joint and shin: the target; thigh: the ankle
  JointId pole = JointId::count;   // thigh: our knee, the side the rig's knee bends to
  double fraction = 0;             // Aim::chain
  double lateral = 0;              // how far to the rig's right its limb hangs (metres)
  double upper = 0, lower = 0;     // thigh: the thigh's and the shin's lengths
  // A thigh or upper arm not below the hips or the chest: that node, which carries it, and its
  // origin in that node's rest frame (-1: it hangs below already).
  int carrier = -1;
  dvec3 carried_at{0, 0, 0};
};

// Everything a retarget needs from the rest pose, computed once.
struct RetargetPlan {
  dvec3 forward, up, right;  // the rig's own frame, in its world
  // Where our hip lands at rest: midway between the rig's hip sockets (the thighs' origins), so
  // that its legs reach as far below it as ours, scaled, below our hip.
  dvec3 anchor;
  dvec3 sockets_local;  // that midpoint in the hips' own frame
  Vec2 our_hip;         // our reference hip
  double scale = 1;
  std::vector<Driver> drivers;  // parents first
  std::vector<int> driver_of;   // per node, index into drivers or -1
  std::vector<int> needed;      // nodes to pose each sample (drivers and their ancestors), parents first
  // Skin joints that hang from none of the moved ones (Rigify's DEF- pelvis, breasts, clavicles
  // hang from the rig's root): carried rigidly by the nearest spine bone, so the skin stays whole.
  struct Passenger {
    int node = -1, carrier = -1;
    dmat4 relative{1};  // the node's rest transform in its carrier's rest frame
  };
  std::vector<Passenger> passengers;
  std::vector<JointId> our_chain;     // hip ... head_top, those our skeleton has
  std::vector<double> our_fractions;  // of our_chain, in the reference pose
};

dvec3 rest_position(const CharacterRig& rig, int node) { return origin_of(rig.rest_world[size_t(node)]); }

// Where a leaf bone ends: along its own +y (the axis glTF exporters of Blender and Maya lay bones
// along) by `length`.
dvec3 leaf_end(const CharacterRig& rig, int node, double length) {
  const dvec3 axis = dmat3(rig.rest_world[size_t(node)]) * dvec3(0, 1, 0);
  return rest_position(rig, node) + (glm::length(axis) > kTiny ? glm::normalize(axis) : dvec3(0, 1, 0)) * length;
}

Result<RetargetPlan> plan_retarget(const CharacterRig& rig, const BoneMap& bones, const Skeleton& skeleton) {
  RetargetPlan plan;
  const auto pos = [&](B bone) { return rest_position(rig, bones[bone]); };
  const auto node_at = [&](B bone) { return "nodes[" + std::to_string(bones[bone]) + "]"; };
  for (JointId id : {JointId::right_knee, JointId::right_ankle, JointId::left_knee, JointId::left_ankle})
    if (skeleton.bone_of(id) < 0) return make_error("", "the character has no legs to drive the rig with");

  // A mapped bone, or one above it, scaled to nothing has no direction to turn from.
  for (int bone : bones.node)
    for (int n = bone; n >= 0; n = rig.parent[size_t(n)])
      if (rig.collapsed[size_t(n)])
        return make_error("nodes[" + std::to_string(n) + "]", "scaled to nothing: the bones below it cannot be turned");
  plan.anchor = (pos(B::right_thigh) + pos(B::left_thigh)) / 2.0;
  plan.sockets_local = dvec3(glm::inverse(rig.rest_world[size_t(bones[B::hips])]) * glm::dvec4(plan.anchor, 1));
  plan.up = pos(B::head) - pos(B::hips);
  if (glm::length(plan.up) < kTiny) return make_error(node_at(B::head), "the head sits on the hips: no up");
  plan.up = glm::normalize(plan.up);
  dvec3 right = pos(B::right_thigh) - pos(B::left_thigh);
  right -= glm::dot(right, plan.up) * plan.up;
  if (glm::length(right) < kTiny)
    return make_error(node_at(B::right_thigh), "the thighs start at one place: no left and right");
  plan.right = glm::normalize(right);
  plan.forward = glm::cross(plan.up, plan.right);  // right-handed: forward x up = right, as ours (+x, +y, +z)

  // Sizes: the rig's leg (both averaged) over ours.
  double rig_leg = 0;
  for (auto [thigh, shin, foot] : {std::tuple{B::right_thigh, B::right_shin, B::right_foot},
                                   std::tuple{B::left_thigh, B::left_shin, B::left_foot}}) {
    const double upper = glm::length(pos(shin) - pos(thigh)), lower = glm::length(pos(foot) - pos(shin));
    if (upper < kTiny || lower < kTiny) return make_error(node_at(thigh), "a leg of no length");
    rig_leg += (upper + lower) / 2;
  }
  const double our_leg = skeleton.bones[size_t(skeleton.bone_of(JointId::right_knee))].length +
                         skeleton.bones[size_t(skeleton.bone_of(JointId::right_ankle))].length;
  if (!(our_leg > kTiny)) return make_error("", "the character's leg has no length");
  plan.scale = rig_leg / our_leg;

  const Pose reference = reference_pose(skeleton);
  const auto reference_joints = joint_positions(skeleton, reference);
  plan.our_hip = reference_joints[size_t(JointId::hip)];
  for (JointId id : {JointId::hip, JointId::waist, JointId::upper_back, JointId::neck, JointId::head_top})
    if (skeleton.has_joint[size_t(id)] || id == JointId::hip) plan.our_chain.push_back(id);
  double length = 0;
  plan.our_fractions.push_back(0);
  for (size_t i = 1; i < plan.our_chain.size(); ++i) {
    length +=
        glm::length(reference_joints[size_t(plan.our_chain[i])] - reference_joints[size_t(plan.our_chain[i - 1])]);
    plan.our_fractions.push_back(length);
  }
  if (!(length > kTiny)) return make_error("", "the character has no torso to drive the rig's spine with");
  for (double& f : plan.our_fractions) f /= length;

  const auto lateral_of = [&](B bone) { return glm::dot(pos(bone) - plan.anchor, plan.right); };
  const auto add = [&](int node, dvec3 end_world, Driver driver) {
    driver.node = node;
    driver.end_local = dvec3(glm::inverse(rig.rest_world[size_t(node)]) * glm::dvec4(end_world, 1));
    plan.drivers.push_back(driver);
  };

  // The spine: the rig's chain from the hips to the head's tip, bone by bone, aimed at our chain
  // at the same fraction of its length.
  std::vector<int> chain;
  for (B bone : {B::hips, B::spine, B::spine1, B::spine2, B::spine3, B::neck, B::neck1, B::head})
    if (bones.has(bone)) chain.push_back(bones[bone]);
  std::vector<dvec3> points;
  for (int n : chain) points.push_back(rest_position(rig, n));
  const double last = glm::length(points.back() - points[points.size() - 2]);
  points.push_back(bones.has(B::head_end) ? pos(B::head_end) : leaf_end(rig, bones[B::head], last));
  std::vector<double> fractions{0};
  double rig_length = 0;
  for (size_t i = 1; i < points.size(); ++i) fractions.push_back(rig_length += glm::length(points[i] - points[i - 1]));
  if (!(rig_length > kTiny)) return make_error(node_at(B::hips), "a spine of no length");
  for (size_t i = 0; i < chain.size(); ++i) {
    Driver driver;
    driver.aim = Aim::chain;
    driver.fraction = fractions[i + 1] / rig_length;
    add(chain[i], points[i + 1], driver);
  }

  // A limb's first bone that its rig hangs elsewhere moves with the body bone it starts on.
  const auto carry = [&](Driver& driver, int carrier) {
    if (is_below(rig, driver.node, carrier)) return;
    driver.carrier = carrier;
    driver.carried_at =
        dvec3(glm::inverse(rig.rest_world[size_t(carrier)]) * glm::dvec4(rest_position(rig, driver.node), 1));
  };
  int chest = bones[B::hips];  // the highest spine bone below the neck
  for (B bone : {B::spine, B::spine1, B::spine2, B::spine3})
    if (bones.has(bone)) chest = bones[bone];

  // The legs: the thigh and the shin solved together, the foot and the toe aimed along ours.
  const bool has_ball = skeleton.has_joint[size_t(JointId::right_ball)];
  for (auto [thigh, shin, foot, toe, knee, ankle, ball, tip] :
       {std::tuple{B::right_thigh, B::right_shin, B::right_foot, B::right_toe, JointId::right_knee,
                   JointId::right_ankle, JointId::right_ball, JointId::right_toe},
        std::tuple{B::left_thigh, B::left_shin, B::left_foot, B::left_toe, JointId::left_knee, JointId::left_ankle,
                   JointId::left_ball, JointId::left_toe}}) {
    Driver driver;
    driver.lateral = lateral_of(thigh);
    driver.upper = glm::length(pos(shin) - pos(thigh));
    driver.lower = glm::length(pos(foot) - pos(shin));
    driver.aim = Aim::thigh;
    driver.joint = ankle;
    driver.pole = knee;
    add(bones[thigh], pos(shin), driver);
    carry(plan.drivers.back(), bones[B::hips]);
    driver.aim = Aim::shin;
    add(bones[shin], pos(foot), driver);
    driver.aim = Aim::joint;
    const bool toe_driven = bones.has(toe) && has_ball && skeleton.has_joint[size_t(tip)];
    const dvec3 foot_end = bones.has(toe) ? pos(toe) : leaf_end(rig, bones[foot], driver.lower / 4);
    driver.joint = has_ball ? ball : tip;
    if (skeleton.has_joint[size_t(driver.joint)]) add(bones[foot], foot_end, driver);
    if (toe_driven) {
      driver.joint = tip;
      add(bones[toe], leaf_end(rig, bones[toe], glm::length(foot_end - pos(foot)) / 2), driver);
    }
  }

  // The arms, where both have them: upper arm to our elbow, forearm to our wrist; the hand follows.
  for (auto [upper, fore, hand, elbow, wrist] :
       {std::tuple{B::right_upper_arm, B::right_forearm, B::right_hand, JointId::right_elbow, JointId::right_wrist},
        std::tuple{B::left_upper_arm, B::left_forearm, B::left_hand, JointId::left_elbow, JointId::left_wrist}}) {
    if (!bones.has(upper) || !bones.has(fore) || !skeleton.has_joint[size_t(elbow)] ||
        !skeleton.has_joint[size_t(wrist)])
      continue;
    Driver driver;
    driver.lateral = lateral_of(upper);
    driver.joint = elbow;
    add(bones[upper], pos(fore), driver);
    carry(plan.drivers.back(), chest);
    driver.joint = wrist;
    const double forearm = glm::length(pos(fore) - pos(upper));
    add(bones[fore], bones.has(hand) ? pos(hand) : leaf_end(rig, bones[fore], forearm), driver);
  }

  // Parents first, and the nodes that must be posed to know where each driven one is.
  std::vector<int> rank(rig.model.nodes.size(), 0);
  for (size_t k = 0; k < rig.order.size(); ++k) rank[size_t(rig.order[k])] = int(k);
  std::sort(plan.drivers.begin(), plan.drivers.end(),
            [&](const Driver& a, const Driver& b) { return rank[size_t(a.node)] < rank[size_t(b.node)]; });
  plan.driver_of.assign(rig.model.nodes.size(), -1);
  std::vector<bool> needed(rig.model.nodes.size(), false);
  for (size_t d = 0; d < plan.drivers.size(); ++d) {
    plan.driver_of[size_t(plan.drivers[d].node)] = int(d);
    for (int n = plan.drivers[d].node; n >= 0 && !needed[size_t(n)]; n = rig.parent[size_t(n)])
      needed[size_t(n)] = true;
  }
  // A carried limb is posed after the body (its carrier may come later in the tree's order).
  std::vector<bool> carried(rig.model.nodes.size(), false);
  for (int n : rig.order) {
    const int d = plan.driver_of[size_t(n)];
    carried[size_t(n)] = (d >= 0 && plan.drivers[size_t(d)].carrier >= 0) ||
                         (rig.parent[size_t(n)] >= 0 && carried[size_t(rig.parent[size_t(n)])]);
  }
  for (bool later : {false, true})
    for (int n : rig.order)
      if (needed[size_t(n)] && carried[size_t(n)] == later) plan.needed.push_back(n);
  for (const Driver& driver : plan.drivers)
    if (driver.carrier >= 0 && carried[size_t(driver.carrier)])
      return make_error("nodes[" + std::to_string(driver.node) + "]", "hangs neither below the body nor beside it");

  std::vector<bool> moves(rig.model.nodes.size(), false), joint(rig.model.nodes.size(), false);
  for (int n : rig.model.skins[size_t(rig.skin)].joints) joint[size_t(n)] = true;
  for (int n : rig.order) {
    const int parent = rig.parent[size_t(n)];
    const bool inherited = parent >= 0 && moves[size_t(parent)];
    if (plan.driver_of[size_t(n)] >= 0 || inherited) {
      moves[size_t(n)] = true;
    } else if (joint[size_t(n)] && !needed[size_t(n)]) {
      RetargetPlan::Passenger passenger;
      passenger.node = n;
      double nearest = std::numeric_limits<double>::infinity();
      for (int c : chain)
        if (double d = glm::length(rest_position(rig, c) - rest_position(rig, n)); d < nearest) {
          nearest = d;
          passenger.carrier = c;
        }
      passenger.relative = glm::inverse(rig.rest_world[size_t(passenger.carrier)]) * rig.rest_world[size_t(n)];
      plan.passengers.push_back(passenger);
      moves[size_t(n)] = true;
    }
  }
  return plan;
}

// [SECTION] Retargeting, one sample at a time

// Our 2D point (metres, facing +x) in the rig's world: scaled about our reference hip, which
// lands on the rig's anchor, and `lateral` to the rig's right.
dvec3 rig_point(const RetargetPlan& plan, Vec2 p, double lateral) {
  return plan.anchor + plan.forward * (plan.scale * (p.x - plan.our_hip.x)) +
         plan.up * (plan.scale * (p.y - plan.our_hip.y)) + plan.right * lateral;
}

Vec2 our_chain_point(const RetargetPlan& plan, const std::array<Vec2, size_t(JointId::count)>& joints, double f) {
  const auto& g = plan.our_fractions;
  size_t i = 1;
  while (i + 1 < g.size() && g[i] < f) ++i;
  const double span = g[i] - g[i - 1];
  const double u = span > kTiny ? std::clamp((f - g[i - 1]) / span, 0.0, 1.0) : 1.0;
  const Vec2 a = joints[size_t(plan.our_chain[i - 1])], b = joints[size_t(plan.our_chain[i])];
  return a + (b - a) * u;
}

// The knee between hip socket `a` and ankle target `c`, bent towards `pole`.
dvec3 solve_knee(dvec3 a, dvec3 c, dvec3 pole, const Driver& leg, const RetargetPlan& plan) {
  const dvec3 forward = plan.forward;
  dvec3 axis = c - a;
  double d = glm::length(axis);
  axis = d > kTiny ? axis / d : -plan.up;
  d = std::clamp(d, std::abs(leg.upper - leg.lower) + kTiny, (leg.upper + leg.lower) * kMostLegReach);
  const double along = (leg.upper * leg.upper - leg.lower * leg.lower + d * d) / (2 * d);
  const double out = std::sqrt(std::max(leg.upper * leg.upper - along * along, 0.0));
  dvec3 bend = pole - a;
  bend -= glm::dot(bend, axis) * axis;
  if (glm::length(bend) < kTiny) bend = forward - glm::dot(forward, axis) * axis;
  return a + axis * along + glm::normalize(bend) * out;
}

// Every needed node's local and world transform at one pose; the drivers' rotations written.
void pose_sample(const CharacterRig& rig, const RetargetPlan& plan, const Pose& pose, const Skeleton& skeleton,
                 std::vector<dmat4>& world, std::vector<dquat>& rotations, std::vector<dvec3>& translations,
                 std::vector<dvec3>& passenger_translations, std::vector<dquat>& passenger_rotations,
                 dvec3& hips_translation, int hips) {
  const auto joints = joint_positions(skeleton, pose);
  const auto target = [&](JointId id, double lateral) { return rig_point(plan, joints[size_t(id)], lateral); };
  for (int index : plan.needed) {
    const size_t n = size_t(index);
    const int parent = rig.parent[n];
    const dmat4 parent_world = parent < 0 ? dmat4(1) : world[size_t(parent)];
    const int d = plan.driver_of[n];
    // The driven node's turn when its origin is at `translation` (in its parent's frame).
    const auto aim = [&](const dvec3& translation) {
      const Driver& driver = plan.drivers[size_t(d)];
      const dvec3 from = dvec3(parent_world * glm::dvec4(translation, 1));
      dvec3 end;
      switch (driver.aim) {
        case Aim::chain: end = rig_point(plan, our_chain_point(plan, joints, driver.fraction), 0); break;
        case Aim::joint: end = target(driver.joint, driver.lateral); break;
        case Aim::thigh:
          end =
              solve_knee(from, target(driver.joint, driver.lateral), target(driver.pole, driver.lateral), driver, plan);
          break;
        case Aim::shin: end = target(driver.joint, driver.lateral); break;
      }
      const dmat3 to_parent = glm::inverse(dmat3(parent_world));
      const dvec3 wanted = to_parent * (end - from);
      const dvec3 rest = rig.rest_rotation[n] * (rig.rest_scale[n] * driver.end_local);
      if (glm::length(wanted) < kTiny || glm::length(rest) < kTiny) return rig.rest_rotation[n];
      return turn_between(rest, wanted, to_parent * plan.right) * rig.rest_rotation[n];
    };
    dvec3 translation = rig.rest_translation[n];
    dquat rotation = rig.rest_rotation[n];
    if (index == hips) {
      // The hips placed so that their sockets' midpoint lands on our hip; their turn moves that
      // point, so turn and place twice (the turn hardly depends on where the hips are).
      const dvec3 sockets = dvec3(glm::inverse(parent_world) * glm::dvec4(target(JointId::hip, 0), 1));
      const auto place = [&](const dquat& q) { return sockets - q * (rig.rest_scale[n] * plan.sockets_local); };
      for (int pass = 0; pass < 2; ++pass) {
        translation = place(rotation);
        rotation = aim(translation);
      }
      translation = place(rotation);
      hips_translation = translation;
    } else if (d >= 0) {
      const Driver& driver = plan.drivers[size_t(d)];
      if (driver.carrier >= 0) {
        const dvec3 at = dvec3(world[size_t(driver.carrier)] * glm::dvec4(driver.carried_at, 1));
        translation = dvec3(glm::inverse(parent_world) * glm::dvec4(at, 1));
        translations[size_t(d)] = translation;
      }
      rotation = aim(translation);
    }
    if (d >= 0) rotations[size_t(d)] = rotation;
    world[n] = parent_world * compose(translation, rotation, rig.rest_scale[n]);
  }
  // Passengers: where their carrier takes them, in their (unmoved) parent's frame.
  for (size_t p = 0; p < plan.passengers.size(); ++p) {
    const auto& passenger = plan.passengers[p];
    const int parent = rig.parent[size_t(passenger.node)];
    const dmat4 local = (parent < 0 ? dmat4(1) : glm::inverse(rig.rest_world[size_t(parent)])) *
                        world[size_t(passenger.carrier)] * passenger.relative;
    const dvec3 scale = rig.rest_scale[size_t(passenger.node)];
    passenger_translations[p] = dvec3(local[3]);
    passenger_rotations[p] = glm::normalize(
        glm::quat_cast(dmat3(dvec3(local[0]) / scale.x, dvec3(local[1]) / scale.y, dvec3(local[2]) / scale.z)));
  }
}

bool finite(const dquat& q) {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}
bool finite(const dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

Result<RetargetedClip> retarget_clip(const CharacterRig& rig, const BoneMap& bones, const Skeleton& skeleton,
                                     const ExportClip& clip) {
  auto planned = plan_retarget(rig, bones, skeleton);
  if (!planned) return planned.error();
  const RetargetPlan& plan = planned.value();
  RetargetedClip out;
  out.scale = plan.scale;
  out.origin_x = plan.our_hip.x;
  // The root: the rig's frame onto ours (forward, up, right to +x, +y, +z), its anchor (between
  // the hip sockets) onto our scaled reference hip.
  out.facing = glm::normalize(glm::quat_cast(glm::transpose(dmat3(plan.forward, plan.up, plan.right))));
  out.placement = dvec3(plan.our_hip.x, plan.scale * plan.our_hip.y, 0) - out.facing * plan.anchor;
  for (const Driver& driver : plan.drivers) {
    out.driven.push_back(driver.node);
    if (driver.carrier >= 0) out.carried.push_back(driver.node);
  }
  out.carried_translation.assign(out.carried.size(), {});
  for (const auto& passenger : plan.passengers) out.passengers.push_back(passenger.node);
  out.passenger_translation.assign(plan.passengers.size(), {});
  out.passenger_rotation.assign(plan.passengers.size(), {});
  std::vector<dvec3> passenger_translations(plan.passengers.size());
  std::vector<dquat> passenger_rotations(plan.passengers.size());
  out.rotations.assign(plan.drivers.size(), {});
  for (auto& track : out.rotations) track.reserve(clip.poses.size());
  out.hips_translation.reserve(clip.poses.size());

  std::vector<dmat4> world(rig.model.nodes.size(), dmat4(1));
  std::vector<dquat> rotations(plan.drivers.size());
  std::vector<dvec3> translations(plan.drivers.size());
  for (size_t k = 0; k < clip.poses.size(); ++k) {
    dvec3 hips = rig.rest_translation[size_t(bones[B::hips])];
    pose_sample(rig, plan, clip.poses[k], skeleton, world, rotations, translations, passenger_translations,
                passenger_rotations, hips, bones[B::hips]);
    for (size_t p = 0; p < plan.passengers.size(); ++p) {
      dquat q = passenger_rotations[p];
      if (k > 0 && glm::dot(q, out.passenger_rotation[p].back()) < 0) q = -q;
      if (!finite(q) || !finite(passenger_translations[p]))
        return make_error("animation", "a pose the rig cannot take at t = " + std::to_string(clip.times[k]) + " s");
      out.passenger_rotation[p].push_back(q);
      out.passenger_translation[p].push_back(passenger_translations[p]);
    }
    if (!finite(hips))
      return make_error("animation", "a pose the rig cannot take at t = " + std::to_string(clip.times[k]) + " s");
    out.hips_translation.push_back(hips);
    for (size_t c = 0, d = 0; d < plan.drivers.size(); ++d)
      if (plan.drivers[d].carrier >= 0) out.carried_translation[c++].push_back(translations[d]);
    for (size_t d = 0; d < rotations.size(); ++d) {
      dquat q = rotations[d];
      // Continuous over time: the quaternion on the side of the previous one, so players turn the short way.
      if (k > 0 && glm::dot(q, out.rotations[d].back()) < 0) q = -q;
      if (!finite(q))
        return make_error("animation", "a pose the rig cannot take at t = " + std::to_string(clip.times[k]) + " s");
      out.rotations[d].push_back(q);
    }
  }
  return out;
}

std::vector<dvec3> retargeted_world_positions(const CharacterRig& rig, const BoneMap& bones,
                                              const RetargetedClip& motion, size_t sample) {
  std::vector<int> driven_of(rig.model.nodes.size(), -1);
  for (size_t d = 0; d < motion.driven.size(); ++d) driven_of[size_t(motion.driven[d])] = int(d);
  std::vector<int> carried_of(rig.model.nodes.size(), -1);
  for (size_t c = 0; c < motion.carried.size(); ++c) carried_of[size_t(motion.carried[c])] = int(c);
  std::vector<int> passenger_of(rig.model.nodes.size(), -1);
  for (size_t p = 0; p < motion.passengers.size(); ++p) passenger_of[size_t(motion.passengers[p])] = int(p);
  const dmat4 root = glm::translate(dmat4(1), motion.placement) * glm::mat4_cast(motion.facing);
  std::vector<dmat4> world(rig.model.nodes.size());
  std::vector<dvec3> positions(rig.model.nodes.size());
  for (int index : rig.order) {
    const size_t n = size_t(index);
    dvec3 t = index == bones[B::hips] ? motion.hips_translation[sample] : rig.rest_translation[n];
    if (carried_of[n] >= 0) t = motion.carried_translation[size_t(carried_of[n])][sample];
    dquat q = driven_of[n] >= 0 ? motion.rotations[size_t(driven_of[n])][sample] : rig.rest_rotation[n];
    if (passenger_of[n] >= 0) {
      t = motion.passenger_translation[size_t(passenger_of[n])][sample];
      q = motion.passenger_rotation[size_t(passenger_of[n])][sample];
    }
    world[n] = (rig.parent[n] < 0 ? root : world[size_t(rig.parent[n])]) * compose(t, q, rig.rest_scale[n]);
    positions[n] = origin_of(world[n]);
  }
  return positions;
}

// [SECTION] Writing the model

Result<tinygltf::Model> build_character_model(const CharacterRig& rig, const BoneMap& bones,
                                              const RetargetedClip& motion, const ExportClip& clip) {
  if (clip.times.empty() || motion.hips_translation.size() != clip.times.size())
    return make_error("animation", "nothing to export: the clip has no frames");
  for (size_t k = 1; k < clip.times.size(); ++k)
    if (!(float(clip.times[k]) > float(clip.times[k - 1])))
      return make_error("animation", "frame times must increase (frame " + std::to_string(k) + ")");
  tinygltf::Model model = rig.model;
  model.animations.clear();  // the rig's own clips are not ours to keep
  model.asset.generator =
      "doodle (Motion Doodles), retargeted onto " + rig.model.asset.generator.substr(0, kGeneratorBytesKept);

  // Animated nodes must be TRS in glTF: a matrix is replaced by its decomposition.
  std::vector<int> animated = motion.driven;
  animated.push_back(bones[B::hips]);
  animated.insert(animated.end(), motion.passengers.begin(), motion.passengers.end());
  for (int index : animated) {
    tinygltf::Node& node = model.nodes[size_t(index)];
    if (node.matrix.empty()) continue;
    node.matrix.clear();
    const dvec3 t = rig.rest_translation[size_t(index)], s = rig.rest_scale[size_t(index)];
    const dquat q = rig.rest_rotation[size_t(index)];
    node.translation = {t.x, t.y, t.z};
    node.rotation = {q.x, q.y, q.z, q.w};
    node.scale = {s.x, s.y, s.z};
  }

  // One scene: the new root `character` over the rig's, and the skinned meshes beside it (glTF
  // ignores a skinned mesh node's transforms; the validator warns unless it is a root).
  std::vector<int> roots;
  const int scene = model.defaultScene >= 0 && size_t(model.defaultScene) < model.scenes.size() ? model.defaultScene
                    : model.scenes.empty()                                                      ? -1
                                                                                                : 0;
  if (scene >= 0) {
    roots = model.scenes[size_t(scene)].nodes;
  } else {
    for (size_t n = 0; n < model.nodes.size(); ++n)
      if (rig.parent[n] < 0) roots.push_back(int(n));
  }
  std::vector<int> skinned;
  for (size_t n = 0; n < model.nodes.size(); ++n) {
    if (model.nodes[n].mesh < 0 || model.nodes[n].skin < 0) continue;
    skinned.push_back(int(n));
    if (rig.parent[n] >= 0) {
      auto& siblings = model.nodes[size_t(rig.parent[n])].children;
      siblings.erase(std::remove(siblings.begin(), siblings.end(), int(n)), siblings.end());
    }
    roots.erase(std::remove(roots.begin(), roots.end(), int(n)), roots.end());
  }
  tinygltf::Node character;
  character.name = "character";
  character.rotation = {motion.facing.x, motion.facing.y, motion.facing.z, motion.facing.w};
  character.translation = {motion.placement.x, motion.placement.y, motion.placement.z};
  character.children = roots;
  model.nodes.push_back(character);
  tinygltf::Scene only;
  only.name = scene >= 0 ? model.scenes[size_t(scene)].name : "character";
  only.nodes = {int(model.nodes.size()) - 1};
  only.nodes.insert(only.nodes.end(), skinned.begin(), skinned.end());
  model.scenes = {only};
  model.defaultScene = 0;

  // The animation: one shared time input, LINEAR keys.
  BufferWriter writer(model);
  AnimationWriter animation(writer, clip.times, "doodle");
  const auto as_floats = [](const std::vector<dvec3>& track) {
    std::vector<float> values;
    for (const dvec3& p : track) values.insert(values.end(), {float(p.x), float(p.y), float(p.z)});
    return values;
  };
  animation.add_channel(bones[B::hips], "translation", as_floats(motion.hips_translation), TINYGLTF_TYPE_VEC3);
  for (size_t c = 0; c < motion.carried.size(); ++c)
    animation.add_channel(motion.carried[c], "translation", as_floats(motion.carried_translation[c]),
                          TINYGLTF_TYPE_VEC3);
  const auto quaternions = [](const std::vector<dquat>& track) {
    std::vector<float> values;
    for (const dquat& q : track) values.insert(values.end(), {float(q.x), float(q.y), float(q.z), float(q.w)});
    return values;
  };
  for (size_t d = 0; d < motion.driven.size(); ++d)
    animation.add_channel(motion.driven[d], "rotation", quaternions(motion.rotations[d]), TINYGLTF_TYPE_VEC4);
  for (size_t p = 0; p < motion.passengers.size(); ++p) {
    animation.add_channel(motion.passengers[p], "translation", as_floats(motion.passenger_translation[p]),
                          TINYGLTF_TYPE_VEC3);
    animation.add_channel(motion.passengers[p], "rotation", quaternions(motion.passenger_rotation[p]),
                          TINYGLTF_TYPE_VEC4);
  }
  model.animations.push_back(animation.animation);
  return model;
}

Result<std::string> export_clip_on_character(const Skeleton& skeleton, const ExportClip& clip,
                                             std::string_view rig_bytes, ExportFormat format,
                                             const CharacterRigLimits& limits) {
  if (format == ExportFormat::bvh) return make_error("", "a character rig is written only as .glb or .gltf, not .bvh");
  auto rig = read_character_rig(rig_bytes, limits);
  if (!rig) return rig.error();
  auto bones = map_human_bones(rig.value());
  if (!bones) return bones.error();
  auto motion = retarget_clip(rig.value(), bones.value(), skeleton, clip);
  if (!motion) return motion.error();
  auto model = build_character_model(rig.value(), bones.value(), motion.value(), clip);
  if (!model) return model.error();
  return serialize_gltf(model.value(), format == ExportFormat::glb ? GltfContainer::binary : GltfContainer::json);
}

}  // namespace doodle
