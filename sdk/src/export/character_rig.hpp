// glTF characters (docs/export.md, "Your own character (glTF rig)"): a third-party rigged humanoid
// read and checked, its bones mapped to ours, retargeted and written. The export stage's own, so
// that no public header includes <tiny_gltf.h>; export.hpp offers export_clip_on_character.
#pragma once
#include <doodle/export.hpp>
#include <tiny_gltf.h>

#include <array>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace doodle {

// [SECTION] Reading
// A rig as read and checked: the model, one skin, every node's parent, a parents-first order of
// the nodes and each node's rest transform as translation, rotation and scale (a `matrix` is
// decomposed, a mirror as a negative scale) and in world space.
struct CharacterRig {
  tinygltf::Model model;
  int skin = -1;            // the skin with the most joints (ties: the first)
  std::vector<int> parent;  // per node, -1 for a root
  std::vector<int> order;   // every node, parents before children
  std::vector<glm::dvec3> rest_translation, rest_scale;
  std::vector<glm::dquat> rest_rotation;
  std::vector<glm::dmat4> rest_world;
  std::vector<bool> collapsed;  // per node: scaled to nothing, so nothing below it can be aimed
};

// Reads a .glb or .gltf held in memory. Fails, with the place ("nodes[12].children[0]: ..."),
// when: it is larger than limits.max_bytes or has more than limits.max_nodes nodes; the GLB
// header or chunks are cut short or malformed; the JSON is not JSON or nests too deeply; a buffer
// or image refers to another file (only data: URIs and the GLB's own chunk are read); tinygltf
// refuses it; an index (children, mesh, skin, skin joints, accessor, buffer view) is out of range;
// a node has two parents or is its own ancestor (a cycle); a transform is not finite; no skin
// has joints. A collapsed node (scale 0) is noted, refused only if the retarget needs it.
Result<CharacterRig> read_character_rig(std::string_view bytes, const CharacterRigLimits& limits = {});

// Whether `ancestor` is above `node` in the rig's node tree.
bool is_below(const CharacterRig& rig, int node, int ancestor);

// [SECTION] Mapping
// The bones a retarget drives or reads, in the order of HumanBone (export.hpp).
struct BoneMap {
  std::array<int, size_t(HumanBone::count)> node;  // node index per bone, -1 when unmapped
  std::string convention;                          // "doodle", "Mixamo", "Rigify"
  bool has(HumanBone bone) const { return node[size_t(bone)] >= 0; }
  int operator[](HumanBone bone) const { return node[size_t(bone)]; }
};

// Maps the skin's joints by the conventions of human_bone_conventions(): names compared
// case-insensitively, sides as `.R`/`_R`/`Right`/`right_` and the like, a `prefix:` (mixamorig:)
// and Rigify's `DEF-` dropped; the convention that maps the most required bones wins. Fails when a
// required bone (is_required_bone) is missing, naming those and a few of the rig's bones, or when
// a limb's bones do not hang one below the other (the shin below the thigh, ...). A thigh or an
// upper arm may hang anywhere.
Result<BoneMap> map_human_bones(const CharacterRig& rig);

// [SECTION] Retargeting
// The clip on the rig: per sample, the local rotation of every driven node and the hips' local
// translation; the whole rig turned to face +x and placed by the `character` root node it gets.
struct RetargetedClip {
  std::vector<int> driven;                         // nodes with rotation keys, parents first
  std::vector<std::vector<glm::dquat>> rotations;  // [driven][sample]
  std::vector<glm::dvec3> hips_translation;        // [sample], in the hips' parent's frame
  // Thighs and upper arms that do not hang below the hips or the chest (Rigify's DEF- bones):
  // moved with them, by translation keys in their parents' frames.
  std::vector<int> carried;
  std::vector<std::vector<glm::dvec3>> carried_translation;  // [carried][sample]
  // Skin joints that hang from none of the moved nodes, carried rigidly by the nearest spine bone.
  std::vector<int> passengers;
  std::vector<std::vector<glm::dvec3>> passenger_translation;  // [passenger][sample]
  std::vector<std::vector<glm::dquat>> passenger_rotation;     // [passenger][sample]
  glm::dquat facing{1, 0, 0, 0};                               // the root's turn: the rig's front to +x
  glm::dvec3 placement{0, 0, 0};                               // the root's translation
  double scale = 1;                                            // rig leg length / our leg length
  // Our point p shows at (origin_x + scale (p.x - origin_x), scale p.y) in the output: our motion
  // scaled about our reference hip's x; the rig's own hip width and depth across.
  double origin_x = 0;
};

// A pure stage: fails when the skeleton has no legs, the rig's legs have no length, or a pose is
// not finite.
Result<RetargetedClip> retarget_clip(const CharacterRig& rig, const BoneMap& bones, const Skeleton& skeleton,
                                     const ExportClip& clip);

// World positions of every rig node at one sample (the rig's rest pose where not driven), in the
// output's frame (after the root's turn and placement): what a player shows.
std::vector<glm::dvec3> retargeted_world_positions(const CharacterRig& rig, const BoneMap& bones,
                                                   const RetargetedClip& motion, size_t sample);

// [SECTION] Writing
// The rig's own nodes, meshes, skins, materials and the rest of its model, under a new root node
// `character` (the facing and placement; skinned mesh nodes move to the scene's root, where glTF
// wants them), with one animation `doodle`: LINEAR rotation keys for the driven nodes and
// translation keys for the hips at the clip's times. The rig's own animations are dropped.
Result<tinygltf::Model> build_character_model(const CharacterRig& rig, const BoneMap& bones,
                                              const RetargetedClip& motion, const ExportClip& clip);

}  // namespace doodle
