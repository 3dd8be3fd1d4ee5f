// glTF characters (docs/export.md, "Your own character (glTF rig)"): a third-party rigged humanoid
// read and checked, and its bones mapped to ours. The export stage's own, so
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
// decomposed) and in world space.
struct CharacterRig {
  tinygltf::Model model;
  int skin = -1;            // the skin with the most joints (ties: the first)
  std::vector<int> parent;  // per node, -1 for a root
  std::vector<int> order;   // every node, parents before children
  std::vector<glm::dvec3> rest_translation, rest_scale;
  std::vector<glm::dquat> rest_rotation;
  std::vector<glm::dmat4> rest_world;
};

// Reads a .glb or .gltf held in memory. Fails, with the place ("nodes[12].children[0]: ..."),
// when: it is larger than limits.max_bytes or has more than limits.max_nodes nodes; the GLB
// header or chunks are cut short or malformed; the JSON is not JSON or nests too deeply; a buffer
// or image refers to another file (only data: URIs and the GLB's own chunk are read); tinygltf
// refuses it; an index (children, mesh, skin, skin joints, accessor, buffer view) is out of range;
// a node has two parents or is its own ancestor (a cycle); a transform is not finite or not
// invertible; no skin has joints.
Result<CharacterRig> read_character_rig(std::string_view bytes, const CharacterRigLimits& limits = {});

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
// a limb's bones do not hang one below the other (the shin below the thigh, ...).
Result<BoneMap> map_human_bones(const CharacterRig& rig);

}  // namespace doodle
