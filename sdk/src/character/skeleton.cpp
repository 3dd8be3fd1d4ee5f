// Stage 4 of character inference (paper 3.1 end, 3.2): bones from the labelled joints, the
// reference pose, strokes in bone frames and annotations bound to links; infer_skeleton runs all.
#include <doodle/character.hpp>

#include "character/hand_rest.hpp"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>

namespace doodle {

namespace {

constexpr double kUp = kPi / 2, kDown = -kPi / 2, kForward = 0;

std::string stroke_where(size_t stroke) { return "character.strokes[" + std::to_string(stroke) + "]"; }

Vec2 rotate(Vec2 v, double angle) {
  double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

Vec2 far_end(const LinkAxes& axes, Vec2 from) {
  return glm::length(axes.major_end_a() - from) >= glm::length(axes.major_end_b() - from) ? axes.major_end_a()
                                                                                          : axes.major_end_b();
}

// Bone starts for given end-joint positions (parents come first, so one pass suffices).
std::vector<Vec2> bone_starts(const Skeleton& skeleton, Vec2 hip,
                              const std::array<Vec2, size_t(JointId::count)>& positions) {
  std::vector<Vec2> starts(skeleton.bones.size(), hip);
  for (size_t b = 0; b < skeleton.bones.size(); ++b) {
    const Bone& bone = skeleton.bones[b];
    if (bone.parent < 0) continue;
    Vec2 parent_start = starts[size_t(bone.parent)];
    Vec2 parent_end = positions[size_t(skeleton.bones[size_t(bone.parent)].end)];
    starts[b] = parent_start + bone.attach_fraction * (parent_end - parent_start);
  }
  return starts;
}

// The bone a link stroke (and what is bound to that link) moves with. The torso's outline moves
// with its middle bone, which it surrounds.
JointId bone_end_of_link(LinkLabel label) {
  switch (label) {
    case LinkLabel::head: return JointId::head_top;
    case LinkLabel::torso: return JointId::upper_back;
    case LinkLabel::upper_arm: return JointId::right_elbow;
    case LinkLabel::lower_arm: return JointId::right_wrist;
    case LinkLabel::upper_leg: return JointId::right_knee;
    case LinkLabel::lower_leg: return JointId::right_ankle;
    case LinkLabel::foot: return JointId::right_ball;
  }
  return JointId::hip;
}

Result<bool> check_points(std::span<const Vec2> points, size_t stroke, size_t minimum, const char* what) {
  if (points.size() < minimum)
    return make_error(stroke_where(stroke), std::string(what) + " needs at least " + std::to_string(minimum) +
                                                " points, got " + std::to_string(points.size()));
  for (size_t k = 0; k < points.size(); ++k)
    if (!std::isfinite(points[k].x) || !std::isfinite(points[k].y))
      return make_error(stroke_where(stroke) + "[" + std::to_string(k) + "]", "not a finite coordinate");
  return true;
}

}  // namespace

int Skeleton::bone_of(JointId end) const {
  for (size_t b = 0; b < bones.size(); ++b)
    if (bones[b].end == end) return int(b);
  return -1;
}

std::array<Vec2, size_t(JointId::count)> joint_positions(const Skeleton& skeleton, const Pose& pose) {
  std::array<Vec2, size_t(JointId::count)> positions;
  positions.fill(pose.hip);  // joints the skeleton lacks (a mech-bot's arms) sit at the hip
  std::vector<Vec2> starts(skeleton.bones.size(), pose.hip);
  for (size_t b = 0; b < skeleton.bones.size(); ++b) {
    const Bone& bone = skeleton.bones[b];
    if (bone.parent >= 0) {
      Vec2 parent_start = starts[size_t(bone.parent)];
      Vec2 parent_end = positions[size_t(skeleton.bones[size_t(bone.parent)].end)];
      starts[b] = parent_start + bone.attach_fraction * (parent_end - parent_start);
    }
    double angle = b < pose.world_angles.size() ? pose.world_angles[b] : bone.reference_angle;
    positions[size_t(bone.end)] = starts[b] + bone.length * Vec2{std::cos(angle), std::sin(angle)};
  }
  // Shoulders end no bone: they are where the upper arms start.
  for (auto [elbow, shoulder] : {std::pair{JointId::right_elbow, JointId::right_shoulder},
                                 std::pair{JointId::left_elbow, JointId::left_shoulder}})
    if (int b = skeleton.bone_of(elbow); b >= 0) positions[size_t(shoulder)] = starts[size_t(b)];
  return positions;
}

double stroke_turn(const Pose& pose, size_t index) {
  return index < pose.stroke_turns.size() ? pose.stroke_turns[index] : 0.0;
}

Vec2 turned_point(const BoundStroke& stroke, Vec2 local, double turn) {
  if (turn == 0) return local;  // rigid strokes are drawn exactly as before
  return stroke.pivot + rotate(local - stroke.pivot, turn);
}

Polyline stroke_in_pose(const Skeleton& skeleton, const Pose& pose, const BoundStroke& stroke) {
  Polyline world;
  if (stroke.bone < 0 || size_t(stroke.bone) >= skeleton.bones.size()) return world;
  const size_t b = size_t(stroke.bone);
  const std::vector<Vec2> starts = bone_starts(skeleton, pose.hip, joint_positions(skeleton, pose));
  double angle = b < pose.world_angles.size() ? pose.world_angles[b] : skeleton.bones[b].reference_angle;
  const BoundStroke* first = skeleton.strokes.data();
  const bool own = std::less_equal<>{}(first, &stroke) && std::less<>{}(&stroke, first + skeleton.strokes.size());
  const double turn = own ? stroke_turn(pose, size_t(&stroke - first)) : 0.0;
  for (Vec2 local : stroke.local_points) world.push_back(starts[b] + rotate(turned_point(stroke, local, turn), angle));
  return world;
}

Result<bool> follow_annotations(Skeleton& skeleton, std::span<const StrokeFollow> follow) {
  const size_t links = size_t(link_count(skeleton.kind));
  for (size_t i = 0; i < follow.size(); ++i) {
    const std::string where = "character.follow[" + std::to_string(i) + "].stroke";
    const size_t stroke = follow[i].stroke;
    if (stroke < links)
      return make_error(where, "stroke " + std::to_string(stroke) + " is a link (the first " + std::to_string(links) +
                                   " strokes of a " + to_string(skeleton.kind) +
                                   " are its links): only an annotation follows with a lag");
    auto bound = std::find_if(skeleton.strokes.begin(), skeleton.strokes.end(),
                              [&](const BoundStroke& s) { return s.stroke == int(stroke); });
    if (bound == skeleton.strokes.end())
      return make_error(where, "no stroke " + std::to_string(stroke) + " in the character");
    bound->follows = true;
    bound->stiffness = follow[i].stiffness;
    bound->damping = follow[i].damping;
  }
  return true;
}

Pose reference_pose(const Skeleton& skeleton) {
  Pose pose;
  pose.hip = {0, skeleton.hip_height};
  for (const Bone& bone : skeleton.bones) pose.world_angles.push_back(bone.reference_angle);
  return pose;
}

Result<Skeleton> build_skeleton(CharacterKind kind, std::span<const Polyline> strokes,
                                std::span<const LinkAxes> axes, std::span<const LinkJoint> joints,
                                std::span<const LinkLabel> labels, const CharacterThresholds& thresholds) {
  const size_t n = labels.size();
  if (n != size_t(link_count(kind)) || axes.size() != n || strokes.size() < n)
    return make_error("character", std::string("a ") + to_string(kind) + " needs " +
                                       std::to_string(link_count(kind)) + " labelled links with their axes, got " +
                                       std::to_string(n) + " labels, " + std::to_string(axes.size()) +
                                       " axes and " + std::to_string(strokes.size()) + " strokes");
  if (!(0 < thresholds.waist_fraction && thresholds.waist_fraction < thresholds.upper_back_fraction &&
        thresholds.upper_back_fraction < 1 && 0 < thresholds.ball_fraction && thresholds.ball_fraction < 1))
    return make_error("thresholds", "need 0 < waist_fraction < upper_back_fraction < 1 and 0 < ball_fraction < 1");

  const bool human = kind == CharacterKind::human;
  std::array<int, 7> link_of;
  link_of.fill(-1);
  for (size_t i = 0; i < n; ++i) {
    int& slot = link_of[size_t(labels[i])];
    if (slot >= 0)
      return make_error(stroke_where(i), std::string("a second ") + to_string(labels[i]) + " (the first is stroke " +
                                             std::to_string(slot) + ")");
    slot = int(i);
  }
  std::vector<LinkLabel> expected = {LinkLabel::head, LinkLabel::torso, LinkLabel::upper_leg, LinkLabel::lower_leg,
                                     LinkLabel::foot};
  if (human) expected.insert(expected.end(), {LinkLabel::upper_arm, LinkLabel::lower_arm});
  for (LinkLabel label : expected)
    if (link_of[size_t(label)] < 0) return make_error("character", std::string("no ") + to_string(label) + " link");

  auto joint_between = [&](LinkLabel a, LinkLabel b, Vec2* out) -> bool {
    int la = link_of[size_t(a)], lb = link_of[size_t(b)];
    for (const LinkJoint& j : joints)
      if ((j.link_a == la && j.link_b == lb) || (j.link_a == lb && j.link_b == la)) {
        *out = j.position;
        return true;
      }
    return false;
  };
  Skeleton skeleton;
  skeleton.kind = kind;
  skeleton.link_labels.assign(labels.begin(), labels.end());
  skeleton.link_joints.assign(joints.begin(), joints.end());
  skeleton.link_axes.assign(axes.begin(), axes.end());
  auto& at = skeleton.sketched_joints;
  auto set_joint = [&](JointId id, Vec2 p) {
    at[size_t(id)] = p;
    skeleton.has_joint[size_t(id)] = true;
  };

  struct Needed {
    LinkLabel a, b;
    JointId id;
    const char* name;
  };
  std::vector<Needed> needed = {{LinkLabel::head, LinkLabel::torso, JointId::neck, "neck"},
                                {LinkLabel::torso, LinkLabel::upper_leg, JointId::hip, "hip"},
                                {LinkLabel::upper_leg, LinkLabel::lower_leg, JointId::right_knee, "knee"},
                                {LinkLabel::lower_leg, LinkLabel::foot, JointId::right_ankle, "ankle"}};
  if (human) {
    needed.push_back({LinkLabel::torso, LinkLabel::upper_arm, JointId::right_shoulder, "shoulder"});
    needed.push_back({LinkLabel::upper_arm, LinkLabel::lower_arm, JointId::right_elbow, "elbow"});
  }
  for (const Needed& need : needed) {
    Vec2 p;
    if (!joint_between(need.a, need.b, &p))
      return make_error("character", std::string("no ") + need.name + " joint between the " + to_string(need.a) +
                                         " and the " + to_string(need.b));
    set_joint(need.id, p);
  }
  auto axes_of = [&](LinkLabel label) -> const LinkAxes& { return axes[size_t(link_of[size_t(label)])]; };
  const Vec2 hip = at[size_t(JointId::hip)], neck = at[size_t(JointId::neck)];
  set_joint(JointId::waist, hip + thresholds.waist_fraction * (neck - hip));
  set_joint(JointId::upper_back, hip + thresholds.upper_back_fraction * (neck - hip));
  const LinkAxes& head_axes = axes_of(LinkLabel::head);
  if (head_axes.length() < thresholds.round_link_aspect * head_axes.width() &&
      glm::length(head_axes.mean - neck) > 0) {
    // A round head's axis points anywhere: its top is where the outline reaches farthest along
    // the line from the neck through the head's centre.
    Vec2 up = glm::normalize(head_axes.mean - neck);
    double reach = 0;
    for (Vec2 p : strokes[size_t(link_of[size_t(LinkLabel::head)])]) reach = std::max(reach, glm::dot(p - head_axes.mean, up));
    set_joint(JointId::head_top, head_axes.mean + reach * up);
  } else {
    set_joint(JointId::head_top, far_end(head_axes, neck));
  }
  const Vec2 ankle = at[size_t(JointId::right_ankle)];
  const Vec2 toe = far_end(axes_of(LinkLabel::foot), ankle);
  set_joint(JointId::right_toe, toe);
  set_joint(JointId::right_ball, ankle + thresholds.ball_fraction * (toe - ankle));

  auto add_bone = [&](JointId end, int parent, Vec2 start, double attach, double reference, LinkLabel link) {
    Bone bone;
    bone.end = end;
    bone.parent = parent;
    bone.attach_fraction = attach;
    Vec2 d = at[size_t(end)] - start;
    bone.length = glm::length(d);
    bone.sketched_angle = std::atan2(d.y, d.x);
    bone.reference_angle = reference;
    bone.link = link_of[size_t(link)];
    skeleton.bones.push_back(bone);
    return int(skeleton.bones.size()) - 1;
  };
  int waist = add_bone(JointId::waist, -1, hip, 1, kUp, LinkLabel::torso);
  int upper_back = add_bone(JointId::upper_back, waist, at[size_t(JointId::waist)], 1, kUp, LinkLabel::torso);
  int neck_bone = add_bone(JointId::neck, upper_back, at[size_t(JointId::upper_back)], 1, kUp, LinkLabel::torso);
  add_bone(JointId::head_top, neck_bone, neck, 1, kUp, LinkLabel::head);

  if (human) {
    // The shoulder starts on the torso line: the bone of the torso that holds it carries the arm.
    Vec2 spine = neck - hip;
    double t = std::clamp(glm::dot(at[size_t(JointId::right_shoulder)] - hip, spine) / glm::dot(spine, spine), 0.0, 1.0);
    const double bounds[] = {0, thresholds.waist_fraction, thresholds.upper_back_fraction, 1};
    int segment = t < bounds[1] ? 0 : t < bounds[2] ? 1 : 2;
    double attach = (t - bounds[segment]) / (bounds[segment + 1] - bounds[segment]);
    int parent = std::array{waist, upper_back, neck_bone}[size_t(segment)];
    Vec2 shoulder = hip + t * spine;
    set_joint(JointId::right_shoulder, shoulder);
    set_joint(JointId::right_wrist, far_end(axes_of(LinkLabel::lower_arm), at[size_t(JointId::right_elbow)]));
    int upper = add_bone(JointId::right_elbow, parent, shoulder, attach, kDown, LinkLabel::upper_arm);
    add_bone(JointId::right_wrist, upper, at[size_t(JointId::right_elbow)], 1, kDown, LinkLabel::lower_arm);
  }
  int thigh = add_bone(JointId::right_knee, -1, hip, 1, kDown, LinkLabel::upper_leg);
  int shin = add_bone(JointId::right_ankle, thigh, at[size_t(JointId::right_knee)], 1, kDown, LinkLabel::lower_leg);
  int ball = add_bone(JointId::right_ball, shin, ankle, 1, kForward, LinkLabel::foot);
  add_bone(JointId::right_toe, ball, at[size_t(JointId::right_ball)], 1, kForward, LinkLabel::foot);

  for (const Bone& bone : skeleton.bones)
    if (!(bone.length > 1e-9))
      return make_error(stroke_where(size_t(bone.link)), std::string("the ") + to_string(labels[size_t(bone.link)]) +
                                                              " gives the bone to " + to_string(bone.end) +
                                                              " no length; draw it longer");

  // Left limbs: the same bones again, after the right ones so that parents still come first.
  const size_t right_count = skeleton.bones.size();
  std::vector<int> left_index(right_count, -1);
  for (size_t b = 0; b < right_count; ++b) {
    JointId left = left_twin(skeleton.bones[b].end);
    if (left == JointId::count) continue;
    Bone copy = skeleton.bones[b];
    copy.end = left;
    if (copy.parent >= 0 && left_index[size_t(copy.parent)] >= 0) copy.parent = left_index[size_t(copy.parent)];
    left_index[b] = int(skeleton.bones.size());
    skeleton.bones.push_back(copy);
  }
  for (size_t id = 0; id < size_t(JointId::count); ++id)
    if (JointId left = left_twin(JointId(id)); left != JointId::count && skeleton.has_joint[id])
      set_joint(left, at[id]);

  // Strokes in the frames of their bones, as drawn.
  const std::vector<Vec2> starts = bone_starts(skeleton, hip, at);
  auto bind = [&](size_t stroke, int bone, bool is_link) {
    BoundStroke bound;
    bound.stroke = int(stroke);
    bound.bone = bone;
    bound.is_link = is_link;
    const Bone& b = skeleton.bones[size_t(bone)];
    for (Vec2 p : strokes[stroke]) bound.local_points.push_back(rotate(p - starts[size_t(bone)], -b.sketched_angle));
    skeleton.strokes.push_back(std::move(bound));
  };
  for (size_t i = 0; i < n; ++i) bind(i, skeleton.bone_of(bone_end_of_link(labels[i])), true);
  for (size_t k = n; k < strokes.size(); ++k) {
    if (strokes[k].empty()) return make_error(stroke_where(k), "an empty annotation stroke");
    // The closest link: the one some point of the annotation lies deepest in (or nearest to).
    int best = 0;
    Vec2 hang = strokes[k].front();  // that point: where the annotation hangs from the link
    double best_distance = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < n; ++i)
      for (Vec2 p : strokes[k]) {
        double d = distance_to_outline(strokes[i], p).signed_distance;
        if (d < best_distance) {
          best_distance = d;
          best = int(i);
          hang = p;
        }
      }
    skeleton.annotation_links.push_back(best);
    const int bone = skeleton.bone_of(bone_end_of_link(labels[size_t(best)]));
    bind(k, bone, false);
    skeleton.strokes.back().pivot =
        rotate(hang - starts[size_t(bone)], -skeleton.bones[size_t(bone)].sketched_angle);
  }

  // Reference pose: bones vertical, feet forward, the lowest point of the foot outline on y = 0.
  skeleton.hip_height = 0;
  const Pose standing = reference_pose(skeleton);
  auto extreme_y = [&](LinkLabel label, bool lowest) {
    double value = lowest ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
    for (Vec2 p : stroke_in_pose(skeleton, standing, skeleton.strokes[size_t(link_of[size_t(label)])]))
      value = lowest ? std::min(value, p.y) : std::max(value, p.y);
    return value;
  };
  skeleton.hip_height = -extreme_y(LinkLabel::foot, true);
  skeleton.height = skeleton.hip_height + extreme_y(LinkLabel::head, false);
  skeleton.leg_length = skeleton.bones[size_t(thigh)].length + skeleton.bones[size_t(shin)].length;
  return skeleton;
}

Result<Skeleton> infer_skeleton(CharacterKind kind, std::span<const Polyline> strokes,
                                const CharacterThresholds& thresholds) {
  const size_t n = size_t(link_count(kind));
  if (strokes.size() < n)
    return make_error("character.strokes", std::string("a ") + to_string(kind) + " is drawn with " +
                                               std::to_string(n) + " link strokes (then any annotations), got " +
                                               std::to_string(strokes.size()) + " strokes");
  std::vector<LinkAxes> axes;
  for (size_t i = 0; i < strokes.size(); ++i) {
    auto checked = check_points(strokes[i], i, i < n ? 3 : 1, i < n ? "a link" : "an annotation");
    if (!checked) return checked.error();
    if (i >= n) continue;
    axes.push_back(fit_link_axes(strokes[i]));
    if (!(axes.back().length() > 1e-9)) return make_error(stroke_where(i), "a link drawn as a single point");
  }
  std::span<const Polyline> links = strokes.first(n);
  std::vector<LinkJoint> joints = find_joints(links, axes, thresholds);
  auto labels = label_links(kind, int(n), joints, axes, thresholds);
  if (!labels) return labels.error();
  auto skeleton = build_skeleton(kind, strokes, axes, joints, *labels, thresholds);
  if (!skeleton) return skeleton;
  // Labelling may leave out a contact that came second at a crowded junction; a free end (the
  // hand, the toe) touching a link other than its own still closes a loop, as in find_joints.
  Vec2 lo{std::numeric_limits<double>::infinity()}, hi{-std::numeric_limits<double>::infinity()};
  for (const Polyline& link : links)
    for (Vec2 p : link) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  const double free_end_gap = thresholds.free_end_fraction * std::max(hi.x - lo.x, hi.y - lo.y);
  struct FreeEnd {
    JointId end;
    LinkLabel link, parent;
    const char* name;
  };
  std::vector<FreeEnd> free_ends = {{JointId::right_toe, LinkLabel::foot, LinkLabel::lower_leg, "toe"}};
  if (kind == CharacterKind::human)
    free_ends.push_back({JointId::right_wrist, LinkLabel::lower_arm, LinkLabel::upper_arm, "hand"});
  for (const FreeEnd& free : free_ends) {
    const Vec2 at = skeleton->sketched_joints[size_t(free.end)];
    for (size_t j = 0; j < n; ++j) {
      if ((*labels)[j] == free.link || (*labels)[j] == free.parent) continue;
      if (free.end == JointId::right_wrist && (*labels)[j] == LinkLabel::torso) {
        // A forearm bent back onto the body, as labelling allowed it.
        const auto& joint = skeleton->sketched_joints;
        const size_t lower = size_t(std::find(labels->begin(), labels->end(), LinkLabel::lower_arm) - labels->begin());
        if (character_detail::hand_rests_on_body(axes[j], axes[lower], joint[size_t(JointId::neck)],
                                                 joint[size_t(JointId::right_shoulder)],
                                                 joint[size_t(JointId::right_elbow)], at, thresholds))
          continue;
      }
      if (distance_to_outline(links[j], at).signed_distance <= free_end_gap)
        return make_error("character", std::string("could not identify the links: the ") + free.name +
                                           " touches stroke " + std::to_string(j) +
                                           ", which is not its neighbour; redraw with each free end (hand, toe, "
                                           "top of the head) clear of the other links");
    }
  }
  return skeleton;
}

}  // namespace doodle
