// The glTF model of an export as tinygltf holds it, and its serialization: the export stage's
// own (and its tests'), so that the public export.hpp includes no third-party glTF header.
#pragma once
#include <doodle/export.hpp>
#include <tiny_gltf.h>

#include <string>

namespace doodle {

// glTF 2.0: one node per rig joint in the rig's hierarchy, one skin over them with inverse bind
// matrices of the reference pose, a root node holding the strokes' ribbon mesh (each vertex
// bound with weight 1 to the joint that carries its bone), and one animation "doodle" with
// LINEAR translation (hip) and rotation keys at the clip's times. Fails on an empty clip.
Result<tinygltf::Model> build_gltf_model(const Skeleton& skeleton, const ExportClip& clip,
                                         const ExportOptions& options = {});

enum class GltfContainer { binary, json };  // .glb, or .gltf with the buffer embedded as a data URI
Result<std::string> serialize_gltf(const tinygltf::Model& model, GltfContainer container);

}  // namespace doodle
