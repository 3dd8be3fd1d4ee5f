// BVH export: the rig's hierarchy with reference-pose OFFSETs, then one line of channel values
// per frame (metres and degrees, y up), in the layout Blender's BVH importer reads.
#include <doodle/export.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace doodle {

namespace {

// Fixed six decimals, never "-0.000000".
std::string number(double value) {
  if (std::abs(value) < 5e-7) value = 0;
  char text[64];
  std::snprintf(text, sizeof text, "%.6f", value);
  return text;
}

std::string vector_text(Vec3 v) { return number(v.x) + " " + number(v.y) + " " + number(v.z); }

struct BvhWriter {
  const ExportRig& rig;
  bool turns_with_heading = false;  // 3D: the root turns about y first; a 2D root keeps ZXY as every joint
  std::vector<std::vector<int>> children;
  std::vector<int> channel_order;  // joints in the order their channels appear
  std::string out;

  void joint(int j, int depth) {
    const std::string indent(size_t(depth) * 2, ' ');
    const RigJoint& joint = rig.joints[size_t(j)];
    out += indent + (joint.parent < 0 ? "ROOT " : "JOINT ") + joint.name + "\n" + indent + "{\n";
    // The root's OFFSET is zero: its position channels are absolute, whichever way a reader
    // combines the two.
    out += indent + "  OFFSET " + vector_text(joint.parent < 0 ? Vec3{0, 0, 0} : joint.offset) + "\n";
    // In 3D the root turns by the heading about y, then about z: readers compose channels in
    // order. In 2D every joint keeps one order, ZXY, which readers that assume one order read too.
    const bool heading_first = joint.parent < 0 && turns_with_heading;
    out += indent + (joint.parent >= 0 ? "  CHANNELS 3 Zrotation Xrotation Yrotation\n"
                     : heading_first   ? "  CHANNELS 6 Xposition Yposition Zposition Yrotation Xrotation Zrotation\n"
                                       : "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n");
    channel_order.push_back(j);
    for (int child : children[size_t(j)]) this->joint(child, depth + 1);
    if (children[size_t(j)].empty()) {
      // A leaf's End Site continues its incoming bone a little, so that readers give it a length.
      Vec3 along = joint.offset;
      along.z = 0;
      const double length = std::sqrt(along.x * along.x + along.y * along.y);
      Vec3 tip = length > 1e-9 ? along * (std::max(0.2 * length, 0.01) / length) : Vec3{0, 0.05, 0};
      out += indent + "  End Site\n" + indent + "  {\n" + indent + "    OFFSET " + vector_text(tip) + "\n" + indent +
             "  }\n";
    }
    out += indent + "}\n";
  }
};

}  // namespace

Result<std::string> build_bvh(const Skeleton& skeleton, const ExportClip& clip, const ExportOptions& options) {
  if (clip.frame_count == 0 || clip.poses.size() < clip.frame_count || !(clip.fps > 0))
    return make_error("animation", "nothing to export: the clip has no frames");
  auto built = build_export_rig(skeleton, options);
  if (!built) return built.error();
  const ExportRig& rig = built.value();
  const RigMotion motion = rig_motion(rig, skeleton, clip);

  const bool heading = clip.headings.size() == clip.poses.size() && clip.placed_hips.size() == clip.poses.size();
  BvhWriter writer{rig, heading, std::vector<std::vector<int>>(rig.joints.size()), {}, "HIERARCHY\n"};
  for (size_t j = 1; j < rig.joints.size(); ++j) writer.children[size_t(rig.joints[j].parent)].push_back(int(j));
  writer.joint(0, 0);

  std::string& out = writer.out;
  char header[96];
  std::snprintf(header, sizeof header, "MOTION\nFrames: %zu\nFrame Time: %.8f\n", clip.frame_count, 1.0 / clip.fps);
  out += header;
  const double degrees = 180.0 / kPi;
  for (size_t k = 0; k < clip.frame_count; ++k) {
    out += vector_text(motion.root_translation[k]);
    for (int j : writer.channel_order) {
      const std::string angle = number(motion.local_angles[k][size_t(j)] * degrees);
      out += j != 0 || !writer.turns_with_heading ? " " + angle + " 0 0"
                                                  : " " + number(motion.root_heading[k] * degrees) + " 0 " + angle;
    }
    out += "\n";
  }
  return out;
}

}  // namespace doodle
