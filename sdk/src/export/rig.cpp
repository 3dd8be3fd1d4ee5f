// The export rig shared by glTF and BVH: joints that carry bones with constant offsets, the
// animation sampled at bake's frame times, and the per-joint rotations about z that move the rig.
#include <doodle/export.hpp>

#include <cmath>

namespace doodle {

namespace {

constexpr double kTwoPi = 2 * kPi;

bool is_elbow(JointId id) { return id == JointId::right_elbow || id == JointId::left_elbow; }
JointId shoulder_of(JointId elbow) {
  return elbow == JointId::right_elbow ? JointId::right_shoulder : JointId::left_shoulder;
}
bool is_far(JointId id) {
  switch (id) {
    case JointId::left_shoulder: case JointId::left_elbow: case JointId::left_wrist:
    case JointId::left_knee: case JointId::left_ankle: case JointId::left_ball: case JointId::left_toe:
      return true;
    default:
      return false;
  }
}

// The name of a helper joint where a bone starts at a joint that already carries another bone.
std::string helper_name(JointId bone_end, bool starts_at_hip) {
  if (starts_at_hip && bone_end == JointId::right_knee) return "right_hip";
  if (starts_at_hip && bone_end == JointId::left_knee) return "left_hip";
  return std::string(to_string(bone_end)) + "_base";
}

Vec2 direction(double angle) { return {std::cos(angle), std::sin(angle)}; }

// a + 2 pi k closest to near.
double unwrap_near(double a, double near) { return a + kTwoPi * std::round((near - a) / kTwoPi); }

}  // namespace

int ExportRig::find(const std::string& name) const {
  for (size_t j = 0; j < joints.size(); ++j)
    if (joints[j].name == name) return int(j);
  return -1;
}

int ExportRig::carrier_of_stroke(size_t stroke, int bone) const {
  for (size_t j = 0; j < joints.size(); ++j)
    if (joints[j].stroke == int(stroke) && joints[size_t(joints[j].parent)].bone == bone) return int(j);
  return carrier_of_bone[size_t(bone)];
}

ExportClip sample_clip(const Animation& animation, double fps) {
  ExportClip clip;
  clip.fps = fps;
  clip.duration = animation.duration();
  // bake's own frame times, so that exported frames line up with `bake --fps` exactly.
  for (const BakedFrame& frame : bake(animation, fps)) clip.times.push_back(frame.t);
  clip.frame_count = clip.times.size();
  // Far enough past the last frame to stay strictly increasing once stored as a float.
  if (!clip.times.empty() && clip.duration - clip.times.back() > 1e-4) clip.times.push_back(clip.duration);
  clip.poses.resize(clip.times.size());
  for (size_t k = 0; k < clip.times.size(); ++k) animation.sample_into(clip.times[k], clip.poses[k]);
  return clip;
}

Result<ExportRig> build_export_rig(const Skeleton& skeleton, const ExportOptions& options) {
  const auto& bones = skeleton.bones;
  if (bones.empty()) return make_error("skeleton", "has no bones to export");
  for (size_t b = 0; b < bones.size(); ++b) {
    if (bones[b].parent >= int(b))
      return make_error("skeleton.bones[" + std::to_string(b) + "]", "its parent comes after it");
    if (!std::isfinite(bones[b].length) || !std::isfinite(bones[b].reference_angle) ||
        !std::isfinite(bones[b].attach_fraction))
      return make_error("skeleton.bones[" + std::to_string(b) + "]", "not a finite length, angle or attachment");
  }

  // The reference pose: where every bone starts and ends.
  const Pose reference = reference_pose(skeleton);
  const auto positions = joint_positions(skeleton, reference);
  std::vector<Vec2> starts(bones.size(), reference.hip);
  for (size_t b = 0; b < bones.size(); ++b)
    if (bones[b].parent >= 0) {
      const size_t p = size_t(bones[b].parent);
      starts[b] = starts[p] + bones[b].attach_fraction * bones[p].length * direction(bones[p].reference_angle);
    }

  ExportRig rig;
  rig.carrier_of_bone.assign(bones.size(), -1);
  std::vector<int> joint_of_id(size_t(JointId::count), -1);
  // z: in 2D the far limbs behind the near ones; in 3D every joint to its side of the plane, a
  // helper or shoulder on the side of the bone it carries.
  auto depth_of = [&](JointId side_of, bool far) {
    if (options.joint_sides) return side_of == JointId::count ? 0.0 : (*options.joint_sides)[size_t(side_of)];
    return far ? options.far_limb_depth : 0.0;
  };
  auto add_joint = [&](std::string name, JointId id, int parent, Vec2 at, bool far, JointId side_of) {
    RigJoint joint;
    joint.name = std::move(name);
    joint.id = id;
    joint.parent = parent;
    joint.far = far;
    joint.reference = {at.x, at.y, depth_of(side_of, far)};
    joint.offset = parent < 0 ? joint.reference : joint.reference - rig.joints[size_t(parent)].reference;
    rig.joints.push_back(joint);
    if (id != JointId::count) joint_of_id[size_t(id)] = int(rig.joints.size()) - 1;
    return int(rig.joints.size()) - 1;
  };
  add_joint(to_string(JointId::hip), JointId::hip, -1, reference.hip, false, JointId::hip);

  for (size_t b = 0; b < bones.size(); ++b) {
    const Bone& bone = bones[b];
    const bool far = is_far(bone.end);
    int start = -1;  // the joint at the bone's start, if one is there already
    if (bone.parent < 0) {
      start = 0;
    } else if (is_elbow(bone.end)) {
      // The upper arm starts at the shoulder, a point on a torso bone: a child of that bone's carrier.
      JointId shoulder = shoulder_of(bone.end);
      start = add_joint(to_string(shoulder), shoulder, rig.carrier_of_bone[size_t(bone.parent)], starts[b], far,
                        shoulder);
    } else if (std::abs(bone.attach_fraction - 1) < 1e-9) {
      start = joint_of_id[size_t(bones[size_t(bone.parent)].end)];
    } else {
      start = add_joint(helper_name(bone.end, false), JointId::count, rig.carrier_of_bone[size_t(bone.parent)],
                        starts[b], far, bone.end);
    }
    if (rig.joints[size_t(start)].bone >= 0)  // already carries a bone: a helper at the same place
      start = add_joint(helper_name(bone.end, bone.parent < 0), JointId::count, start, starts[b], far, bone.end);
    rig.joints[size_t(start)].bone = int(b);
    rig.carrier_of_bone[b] = start;
    add_joint(to_string(bone.end), bone.end, start, positions[size_t(bone.end)], far, bone.end);
  }
  // Following annotations: a joint at the pivot, after every joint the bake reports.
  for (size_t i = 0; i < skeleton.strokes.size(); ++i) {
    const BoundStroke& stroke = skeleton.strokes[i];
    if (!stroke.follows || stroke.bone < 0 || size_t(stroke.bone) >= bones.size()) continue;
    const size_t b = size_t(stroke.bone);
    const double c = std::cos(bones[b].reference_angle), s = std::sin(bones[b].reference_angle);
    const Vec2 pivot = starts[b] + Vec2{c * stroke.pivot.x - s * stroke.pivot.y, s * stroke.pivot.x + c * stroke.pivot.y};
    const int carrier = rig.carrier_of_bone[b];
    const int joint = add_joint("follow_" + std::to_string(stroke.stroke), JointId::count, carrier, pivot,
                                rig.joints[size_t(carrier)].far, JointId::count);
    rig.joints[size_t(joint)].reference.z = rig.joints[size_t(carrier)].reference.z;  // on its carrier's side
    rig.joints[size_t(joint)].offset.z = 0;
    rig.joints[size_t(joint)].stroke = int(i);
  }
  return rig;
}

RigMotion rig_motion(const ExportRig& rig, const Skeleton& skeleton, const ExportClip& clip) {
  RigMotion motion;
  const size_t n = rig.joints.size();
  motion.root_translation.reserve(clip.poses.size());
  motion.root_heading.reserve(clip.poses.size());
  motion.local_angles.reserve(clip.poses.size());
  const bool placed = clip.placed_hips.size() == clip.poses.size() && clip.headings.size() == clip.poses.size();
  std::vector<double> world(n, 0.0);
  for (size_t k = 0; k < clip.poses.size(); ++k) {
    const Pose& pose = clip.poses[k];
    motion.root_translation.push_back(placed ? clip.placed_hips[k] : Vec3{pose.hip.x, pose.hip.y, 0.0});
    motion.root_heading.push_back(placed ? clip.headings[k] : 0.0);
    std::vector<double> local(n, 0.0);
    for (size_t j = 0; j < n; ++j) {
      const RigJoint& joint = rig.joints[j];
      const double parent_world = joint.parent < 0 ? 0.0 : world[size_t(joint.parent)];
      if (joint.bone >= 0) {
        const size_t b = size_t(joint.bone);
        const double angle = b < pose.world_angles.size() ? pose.world_angles[b] : skeleton.bones[b].reference_angle;
        local[j] = angle - skeleton.bones[b].reference_angle - parent_world;
        // Continuous over time: the nearest turn to the previous sample (to 0 at the start).
        local[j] = unwrap_near(local[j], k == 0 ? 0.0 : motion.local_angles[k - 1][j]);
      } else if (joint.stroke >= 0) {
        local[j] = stroke_turn(pose, size_t(joint.stroke));  // within +-1.5 rad: no unwrapping
      }
      world[j] = parent_world + local[j];
    }
    motion.local_angles.push_back(std::move(local));
  }
  return motion;
}

std::vector<Vec3> rig_world_positions(const ExportRig& rig, Vec3 root_translation, std::span<const double> local_angles,
                                      double heading) {
  const size_t n = rig.joints.size();
  // The rig in the character's own frame (root at the origin), then turned about y by the heading.
  std::vector<Vec3> positions(n, Vec3{0, 0, 0});
  std::vector<double> world(n, 0.0);
  for (size_t j = 0; j < n; ++j) {
    const RigJoint& joint = rig.joints[j];
    const double angle = j < local_angles.size() ? local_angles[j] : 0.0;
    if (joint.parent < 0) {
      world[j] = angle;
      continue;
    }
    const size_t p = size_t(joint.parent);
    const double c = std::cos(world[p]), s = std::sin(world[p]);
    positions[j] = positions[p] + Vec3{c * joint.offset.x - s * joint.offset.y, s * joint.offset.x + c * joint.offset.y,
                                       joint.offset.z};
    world[j] = world[p] + angle;
  }
  const double c = std::cos(heading), s = std::sin(heading);
  for (Vec3& p : positions) p = root_translation + Vec3{c * p.x + s * p.z, p.y, -s * p.x + c * p.z};
  return positions;
}

}  // namespace doodle
