// Export (docs/contract.md "Exported files"): an animation as a skinned glTF 2.0 scene (.glb/.gltf) or
// a BVH motion file. Pure stages: sample the clip, build the rig, build the model, serialize bytes.
#pragma once
#include <doodle/character.hpp>
#include <doodle/diagnostics.hpp>
#include <doodle/synthesis.hpp>

#include <array>
#include <glm/vec3.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace doodle {

using Vec3 = glm::dvec3;

// What of a scene a glTF export carries on request (`doodle export --with-scene`, docs/export.md):
// its proxies as meshes and its camera, so that a player shows the character among them and from
// where it was drawn. Filled in by the output job: the export stage reads no scene file.
struct ExportSceneProps {
  struct Solid {
    std::string name;
    std::vector<Vec3> corners;
    std::vector<std::vector<int>> polygons;  // faces as corner indices, counter-clockwise from outside
  };
  std::vector<Solid> solids;  // the ground (no corners) is left out: it has no edge to draw
  Vec3 camera_position{0, 1.6, 10}, camera_target{0, 1, 0};
  double camera_fov_deg = 50;  // vertical
  double camera_aspect = 16.0 / 9.0;
};

// Choices of the exporters. Defaults give the conventions of docs/contract.md.
struct ExportOptions {
  // z of the far (left) limbs: they sit behind the near ones for a viewer looking down -z.
  double far_limb_depth = -0.05;
  double ribbon_width = 0.008;  // metres: each sketched stroke becomes a ribbon this wide
  bool far_limb_strokes = true;  // also draw the right limbs' strokes on the far (left) limbs
  // 3D (a sketch over a scene): how far each joint sits to the character's right of its plane
  // (the rig's +z; left limbs negative), as placement puts them, in place of far_limb_depth.
  std::optional<std::array<double, size_t(JointId::count)>> joint_sides;
  // glTF only: the scene's proxies and camera beside the character (null: the character alone).
  const ExportSceneProps* scene_props = nullptr;
};

// The animation sampled for export: frames at bake's times t = k / fps (k < frame_count, the
// same count `bake` gives), then one more sample at the duration when it falls between frames
// so that a glTF animation spans the whole doodle.
struct ExportClip {
  double fps = 60;
  double duration = 0;
  size_t frame_count = 0;
  std::vector<double> times;
  std::vector<Pose> poses;  // per time
  // 3D (a sketch over a scene; empty in 2D): per time, the hip in the scene and the heading
  // (radians about +y, 0 facing +x), so that the rig turns and travels as placement places it.
  std::vector<Vec3> placed_hips;
  std::vector<double> headings;
};
ExportClip sample_clip(const Animation& animation, double fps);

// The joint hierarchy both formats share. Every joint rotates only about z; the root (hip) also
// translates and, in 3D, turns about y with the heading. A joint sits where a bone starts and rotates that bone ("carries" it), so its
// offsets from its parent are constant: the reference pose has every rotation at zero. Joints are
// the ones `bake` reports, named alike, plus the two hip sockets (right_hip, left_hip) where the
// thighs start: three bones leave the hip and one joint can carry only one of them; then one
// joint per annotation that follows with a lag (RigJoint::stroke), which its strokes are bound to.
struct RigJoint {
  std::string name;
  JointId id = JointId::count;  // JointId::count for the hip sockets and other helpers
  int parent = -1;              // index into ExportRig::joints; parents come first
  Vec3 offset{0, 0, 0};         // from the parent's origin in the reference pose (metres)
  Vec3 reference{0, 0, 0};      // world position in the reference pose
  int bone = -1;                // the skeleton bone this joint carries, -1 for none
  bool far = false;             // on a far (left) limb
  // A following annotation's joint ("follow_N", N its sketch stroke) at its pivot, a child of its
  // bone's carrier, turned by its lag (Pose::stroke_turns): its index in Skeleton::strokes; -1 others.
  int stroke = -1;
};
struct ExportRig {
  std::vector<RigJoint> joints;      // joints[0] is the hip
  std::vector<int> carrier_of_bone;  // per skeleton bone: the joint that carries it
  int find(const std::string& name) const;  // index of the joint, -1 when absent
  // The joint a stroke (index in Skeleton::strokes) is bound to on `bone`: its own joint when it
  // follows with a lag and `bone` is its own, else the bone's carrier.
  int carrier_of_stroke(size_t stroke, int bone) const;
};
// Fails when the skeleton's bones are inconsistent (a parent after its child, no bones).
Result<ExportRig> build_export_rig(const Skeleton& skeleton, const ExportOptions& options = {});

// Per sample of a clip: the hip's translation, the heading (the whole rig's turn about y, 0 in
// 2D) and every joint's rotation about z relative to its parent (radians), unwrapped over time so
// consecutive samples differ by less than pi. The root turns by the heading, then about z.
struct RigMotion {
  std::vector<Vec3> root_translation;          // per sample
  std::vector<double> root_heading;            // per sample
  std::vector<std::vector<double>> local_angles;  // [sample][joint]
};
RigMotion rig_motion(const ExportRig& rig, const Skeleton& skeleton, const ExportClip& clip);

// Forward kinematics of the rig: world position of every joint (tests and tools check exports
// with it against `bake`).
std::vector<Vec3> rig_world_positions(const ExportRig& rig, Vec3 root_translation,
                                      std::span<const double> local_angles, double heading = 0);

// glTF 2.0 (build_gltf_model, serialize_gltf) is built as tinygltf's model, declared in
// sdk/src/export/gltf_model.hpp: the export stage's own, so that no public header includes
// <tiny_gltf.h>. export_animation below gives its bytes.

// BVH: ROOT hip (OFFSET 0: its position channels are absolute) with channels Xposition
// Yposition Zposition Yrotation Xrotation Zrotation (the heading, then the turn about z: the
// order a BVH reader composes them in), every other joint Zrotation Xrotation
// Yrotation in degrees, OFFSETs of the reference pose, an End Site past every leaf; one motion
// line per frame of the clip (frame_count lines), Frame Time 1/fps.
Result<std::string> build_bvh(const Skeleton& skeleton, const ExportClip& clip, const ExportOptions& options = {});

// The file formats `doodle export` writes, by the output's extension (case-insensitive).
enum class ExportFormat { glb, gltf, bvh };
std::optional<ExportFormat> export_format_for_path(const std::string& path);
const char* supported_export_extensions();  // ".glb, .gltf, .bvh"

// Fails on a non-finite or far-off pose or placement ("animation: ..."): what export_clip checks
// before it builds anything.
Result<bool> check_export_clip(const ExportClip& clip);

// A sampled (and in 3D placed) clip as the file's bytes. Fails on a non-finite or far-off pose
// or placement, and as build_bvh and the glTF model do.
Result<std::string> export_clip(const Skeleton& skeleton, const ExportClip& clip, ExportFormat format,
                                const ExportOptions& options = {});
// The whole 2D export: sample the animation at fps and build the file's bytes.
Result<std::string> export_animation(const Animation& animation, ExportFormat format, double fps,
                                     const ExportOptions& options = {});

// ---- glTF characters (docs/export.md, "Your own character (glTF rig)") ----
// A third-party rigged humanoid (.glb/.gltf) driven by the clip: its bones mapped by name to
// these, each turned to point along our limb, the hips moved by our hip's motion scaled by leg
// length, and each leg solved so that its ankle lands on our (scaled) ankle.
enum class HumanBone {
  hips, spine, spine1, spine2, spine3, neck, neck1, head, head_end,
  right_thigh, right_shin, right_foot, right_toe,
  left_thigh, left_shin, left_foot, left_toe,
  right_upper_arm, right_forearm, right_hand,
  left_upper_arm, left_forearm, left_hand,
  count
};
const char* to_string(HumanBone bone);  // "hips", "right_thigh", ...
// The bones a rig must have to be driven: hips, spine, head, both thighs, shins and feet.
bool is_required_bone(HumanBone bone);

// What a rig file may cost before it is parsed (a hostile file stays bounded).
struct CharacterRigLimits {
  size_t max_bytes = 256u << 20;  // the whole .glb/.gltf
  size_t max_nodes = 100000;      // nodes, and joints of a skin
};

// The clip on the rig whose file bytes are `rig_bytes`, as .glb or .gltf bytes: the rig's own
// nodes, meshes, skin and materials plus one animation "doodle". Fails, located in the rig file
// ("nodes[12]: ...", "skins[0].joints: cannot map ..."), when the rig cannot be read, its bones
// cannot be mapped or its legs have no length; and for a .bvh format. The clip must pass
// check_export_clip first; a 3D placement (placed_hips) is not applied.
Result<std::string> export_clip_on_character(const Skeleton& skeleton, const ExportClip& clip, std::string_view rig_bytes,
                                             ExportFormat format, const CharacterRigLimits& limits = {});

}  // namespace doodle
