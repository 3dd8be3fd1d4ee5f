// Rig of a skeleton: bone roles from the joints they end at, keyframe channels to world angles,
// forward kinematics and segment masses (standard anthropometric fractions, normalized).
#include "synthesis/rig.hpp"

#include <algorithm>
#include <cmath>

namespace doodle::synthesis {
namespace {

bool is_torso_joint(JointId joint) {
  return joint == JointId::waist || joint == JointId::upper_back || joint == JointId::neck || joint == JointId::head_top;
}

// Mass fraction of the bone ending at `joint` (torso mass is shared by the torso bones by length).
double mass_of(JointId joint) {
  switch (joint) {
    case JointId::head_top: return 0.08;
    case JointId::right_knee: case JointId::left_knee: return 0.10;
    case JointId::right_ankle: case JointId::left_ankle: return 0.045;
    case JointId::right_ball: case JointId::left_ball: return 0.012;
    case JointId::right_toe: case JointId::left_toe: return 0.003;
    case JointId::right_elbow: case JointId::left_elbow: return 0.028;
    case JointId::right_wrist: case JointId::left_wrist: return 0.022;
    default: return 0;
  }
}

int flex_at(JointId start) {
  switch (start) {
    case JointId::waist: return kWaist;
    case JointId::upper_back: return kUpperBack;
    case JointId::neck: return kNeck;
    default: return -1;
  }
}

}  // namespace

Result<Rig> build_rig(const Skeleton& skeleton) {
  Rig rig;
  if (skeleton.bones.size() > kMaxBones) return make_error("skeleton", "more than " + std::to_string(kMaxBones) + " bones");
  rig.kind = skeleton.kind;
  rig.knee_side = skeleton.kind == CharacterKind::mechbot ? -1 : 1;
  rig.bone_count = skeleton.bones.size();
  auto find = [&](JointId id) {
    for (size_t i = 0; i < skeleton.bones.size(); ++i)
      if (skeleton.bones[i].end == id) return int(i);
    return -1;
  };
  double torso_length = 0;
  rig.present[size_t(JointId::hip)] = true;
  for (size_t i = 0; i < rig.bone_count; ++i) {
    const Bone& bone = skeleton.bones[i];
    if (bone.parent >= int(i)) return make_error("skeleton.bones[" + std::to_string(i) + "]", "parent after child");
    rig.parent[i] = bone.parent;
    rig.end[i] = bone.end;
    rig.length[i] = std::max(0.0, bone.length);
    rig.attach[i] = bone.attach_fraction;
    rig.reference[i] = bone.reference_angle;
    rig.present[size_t(bone.end)] = true;
    rig.torso[i] = is_torso_joint(bone.end);
    JointId start = bone.parent < 0 ? JointId::hip : skeleton.bones[size_t(bone.parent)].end;
    rig.flex_channel[i] = rig.torso[i] ? flex_at(start) : -1;
    if (rig.torso[i] && bone.end != JointId::head_top) torso_length += rig.length[i];
  }
  for (size_t i = 0; i < rig.bone_count; ++i) {
    rig.mass[i] = mass_of(rig.end[i]);
    if (rig.torso[i] && rig.end[i] != JointId::head_top)
      rig.mass[i] = torso_length > 0 ? 0.48 * rig.length[i] / torso_length : 0;
  }
  rig.torso_top = find(JointId::neck);
  const JointId knee[2] = {JointId::right_knee, JointId::left_knee}, ankle[2] = {JointId::right_ankle, JointId::left_ankle};
  const JointId ball[2] = {JointId::right_ball, JointId::left_ball}, toe[2] = {JointId::right_toe, JointId::left_toe};
  const JointId elbow[2] = {JointId::right_elbow, JointId::left_elbow}, wrist[2] = {JointId::right_wrist, JointId::left_wrist};
  for (int side = 0; side < 2; ++side) {
    LegBones& leg = rig.legs[side];
    leg.thigh = find(knee[side]);
    leg.shin = find(ankle[side]);
    leg.foot = find(ball[side]);
    leg.toe = find(toe[side]);
    if (leg.foot < 0) std::swap(leg.foot, leg.toe);
    if (leg.thigh < 0 || leg.shin < 0 || leg.foot < 0)
      return make_error("skeleton", std::string("no ") + (side ? "left" : "right") + " leg (thigh, shin and foot bones)");
    leg.upper = rig.length[size_t(leg.thigh)];
    leg.lower = rig.length[size_t(leg.shin)];
    leg.foot_length = rig.length[size_t(leg.foot)];
    leg.toe_length = leg.toe >= 0 ? rig.length[size_t(leg.toe)] : 0;
    rig.arms[side] = {find(elbow[side]), find(wrist[side])};
  }
  rig.leg_length = skeleton.leg_length > 0 ? skeleton.leg_length : rig.legs[0].upper + rig.legs[0].lower;
  rig.hip_height = skeleton.hip_height > 0 ? skeleton.hip_height : rig.leg_length;
  rig.sole = std::max(0.0, rig.hip_height - rig.leg_length);
  double total = 0;
  for (size_t i = 0; i < rig.bone_count; ++i) total += rig.mass[i];
  if (total <= 0) return make_error("skeleton", "no bones with mass");
  for (size_t i = 0; i < rig.bone_count; ++i) rig.mass[i] /= total;
  rig.arm_clearance = arm_clearance(rig, skeleton);
  return rig;
}

namespace {

// The link stroke of `label` among the skeleton's bound strokes, or null.
const BoundStroke* link_stroke(const Skeleton& skeleton, LinkLabel label) {
  for (const BoundStroke& stroke : skeleton.strokes)
    if (stroke.is_link && stroke.stroke >= 0 && size_t(stroke.stroke) < skeleton.link_labels.size() &&
        skeleton.link_labels[size_t(stroke.stroke)] == label)
      return &stroke;
  return nullptr;
}

}  // namespace

double arm_clearance(const Rig& rig, const Skeleton& skeleton) {
  const BoundStroke* torso = link_stroke(skeleton, LinkLabel::torso);
  const BoundStroke* upper_arm = link_stroke(skeleton, LinkLabel::upper_arm);
  if (!torso || !upper_arm || rig.arms[0].upper < 0) return 0;
  // The arm's own outline is about this far either side of its bone: the joint must be at least
  // that far outside the torso's outline for the two drawings not to overlap there.
  double margin = size_t(upper_arm->stroke) < skeleton.link_axes.size()
                      ? 0.5 * skeleton.link_axes[size_t(upper_arm->stroke)].width()
                      : 0.0;
  Rig trial = rig;
  BoneAngles angles{};
  Pose pose;
  const Channels rest = rest_channels();
  for (double degrees = 0; degrees <= kMaxArmClearanceDeg; degrees += 1) {
    trial.arm_clearance = degrees * kDeg;
    keyframe_angles(trial, rest, 0, angles);
    pose.world_angles.assign(angles.begin(), angles.begin() + std::ptrdiff_t(rig.bone_count));
    Polyline outline = stroke_in_pose(skeleton, pose, *torso);
    auto joints = doodle::joint_positions(skeleton, pose);
    bool clear = true;
    for (JointId joint : {JointId::right_elbow, JointId::right_wrist})
      if (skeleton.bone_of(joint) >= 0)
        clear = clear && distance_to_outline(outline, joints[size_t(joint)]).signed_distance >= margin;
    if (clear) return trial.arm_clearance;
  }
  return kMaxArmClearanceDeg * kDeg;
}

void keyframe_angles(const Rig& rig, const Channels& ch, double pitch_deg, BoneAngles& angles) {
  const double pelvis = kPi / 2 - pitch_deg * kDeg;
  double top = pelvis;
  for (size_t i = 0; i < rig.bone_count; ++i) {
    int parent = rig.parent[i];
    if (rig.torso[i]) {
      double base = parent >= 0 && rig.torso[size_t(parent)] ? angles[size_t(parent)] : pelvis;
      angles[i] = base - (rig.flex_channel[i] >= 0 ? ch[size_t(rig.flex_channel[i])] * kDeg : 0);
      if (int(i) == rig.torso_top) top = angles[i];
    } else if (parent >= 0) {
      angles[i] = angles[size_t(parent)] + rig.reference[i] - rig.reference[size_t(parent)];
    } else {
      angles[i] = rig.reference[i] + pelvis - kPi / 2;
    }
  }
  for (int side = 0; side < 2; ++side) {
    const ArmBones& arm = rig.arms[side];
    if (arm.upper >= 0)
      angles[size_t(arm.upper)] = top - kPi + rig.arm_clearance + ch[limb_channel(side, kShoulder)] * kDeg;
    if (arm.lower >= 0 && arm.upper >= 0)
      angles[size_t(arm.lower)] = angles[size_t(arm.upper)] + ch[limb_channel(side, kElbow)] * kDeg;
    const LegBones& leg = rig.legs[side];
    double thigh = pelvis - kPi + ch[limb_channel(side, kHip)] * kDeg;
    double shin = thigh - ch[limb_channel(side, kKnee)] * kDeg;
    double foot = shin + kPi / 2 + ch[limb_channel(side, kAnkle)] * kDeg;
    if (rig.knee_side < 0) {
      // Reverse knees: the same ankle position as the human leg, knee bent the other way.
      Vec2 ankle = direction(thigh) * leg.upper + direction(shin) * leg.lower;
      auto ik = solve_two_link_ik({0, 0}, ankle, leg.upper, leg.lower, rig.knee_side);
      thigh = ik.upper_angle;
      shin = ik.lower_angle;
    }
    angles[size_t(leg.thigh)] = thigh;
    angles[size_t(leg.shin)] = shin;
    angles[size_t(leg.foot)] = foot;
    if (leg.toe >= 0) angles[size_t(leg.toe)] = foot + ch[limb_channel(side, kToe)] * kDeg;
  }
}

Vec2 free_ankle_offset(const Rig& rig, int leg, const BoneAngles& angles) {
  const LegBones& bones = rig.legs[size_t(leg)];
  return direction(angles[size_t(bones.thigh)]) * bones.upper + direction(angles[size_t(bones.shin)]) * bones.lower;
}

void forward_kinematics(const Rig& rig, Vec2 hip, const BoneAngles& angles, std::array<Vec2, kMaxBones>& starts,
                        std::array<Vec2, kMaxBones>& ends) {
  for (size_t i = 0; i < rig.bone_count; ++i) {
    int parent = rig.parent[i];
    Vec2 start = hip;
    if (parent >= 0) {
      const double a = rig.attach[i];
      start = a >= 1 ? ends[size_t(parent)] : starts[size_t(parent)] + (ends[size_t(parent)] - starts[size_t(parent)]) * a;
    }
    starts[i] = start;
    ends[i] = start + direction(angles[i]) * rig.length[i];
  }
}

void joint_positions(const Rig& rig, Vec2 hip, const BoneAngles& angles, JointArray& joints) {
  std::array<Vec2, kMaxBones> starts, ends;
  forward_kinematics(rig, hip, angles, starts, ends);
  joints.fill(hip);
  for (size_t i = 0; i < rig.bone_count; ++i) joints[size_t(rig.end[i])] = ends[i];
  // Shoulders that are no bone's end sit where the upper arm starts.
  const JointId shoulder[2] = {JointId::right_shoulder, JointId::left_shoulder};
  for (int side = 0; side < 2; ++side)
    if (rig.arms[side].upper >= 0 && !rig.present[size_t(shoulder[side])])
      joints[size_t(shoulder[side])] = starts[size_t(rig.arms[side].upper)];
}

Vec2 com_offset(const Rig& rig, const BoneAngles& angles) {
  std::array<Vec2, kMaxBones> starts, ends;
  forward_kinematics(rig, {0, 0}, angles, starts, ends);
  Vec2 com{0, 0};
  for (size_t i = 0; i < rig.bone_count; ++i) com += (starts[i] + ends[i]) * (0.5 * rig.mass[i]);
  return com;
}

double lowest_clearance(const Rig& rig, Vec2 hip, const BoneAngles& angles) {
  std::array<Vec2, kMaxBones> starts, ends;
  forward_kinematics(rig, hip, angles, starts, ends);
  double lowest = hip.y;
  for (size_t i = 0; i < rig.bone_count; ++i) {
    bool foot = false;
    for (const LegBones& leg : rig.legs) foot |= int(i) == leg.shin || int(i) == leg.foot || int(i) == leg.toe;
    lowest = std::min(lowest, ends[i].y - (foot ? rig.sole : 0.0));
  }
  return lowest;
}

}  // namespace doodle::synthesis
