// glTF 2.0 export: the rig as a node hierarchy with one skin, the sketched strokes as skinned
// ribbon meshes, and the clip as one animation; serialized as .glb or self-contained .gltf.
#include <doodle/export.hpp>
#include <doodle/sketch.hpp>

#include "export/gltf_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/gtc/quaternion.hpp>
#include <limits>
#include <sstream>

namespace doodle {

namespace {

// Float vectors with their component-wise bounds as the stored floats.
template <size_t N>
void bounds_of(const std::vector<float>& values, std::vector<double>& min, std::vector<double>& max) {
  min.assign(N, std::numeric_limits<double>::infinity());
  max.assign(N, -std::numeric_limits<double>::infinity());
  for (size_t i = 0; i < values.size(); ++i) {
    min[i % N] = std::min(min[i % N], double(values[i]));
    max[i % N] = std::max(max[i % N], double(values[i]));
  }
}

// One stroke as a ribbon: two vertices per point, offset along the averaged normal.
struct Ribbon {
  std::vector<float> positions;   // xyz per vertex
  std::vector<uint32_t> joints;   // joint per vertex
  std::vector<uint32_t> indices;  // triangles
};

void add_ribbon(const std::vector<Vec2>& raw, double z, double width, uint32_t joint, Ribbon& out) {
  std::vector<Vec2> points;
  for (Vec2 p : raw)
    if (std::isfinite(p.x) && std::isfinite(p.y) && (points.empty() || glm::length(p - points.back()) > 1e-6))
      points.push_back(p);
  if (points.empty()) return;
  const double half = width / 2;
  const uint32_t base = uint32_t(out.positions.size() / 3);
  auto push = [&](Vec2 p) {
    out.positions.insert(out.positions.end(), {float(p.x), float(p.y), float(z)});
    out.joints.push_back(joint);
  };
  if (points.size() == 1) {  // a dot: a small square
    const Vec2 p = points[0];
    for (Vec2 corner : {Vec2{-half, -half}, Vec2{half, -half}, Vec2{-half, half}, Vec2{half, half}}) push(p + corner);
    out.indices.insert(out.indices.end(), {base, base + 1, base + 2, base + 1, base + 3, base + 2});
    return;
  }
  auto normal_of = [](Vec2 a, Vec2 b) {
    Vec2 d = glm::normalize(b - a);
    return Vec2{-d.y, d.x};
  };
  for (size_t i = 0; i < points.size(); ++i) {
    Vec2 before = normal_of(points[i == 0 ? 0 : i - 1], points[i == 0 ? 1 : i]);
    Vec2 after = normal_of(points[i + 1 < points.size() ? i : i - 1], points[i + 1 < points.size() ? i + 1 : i]);
    Vec2 sum = before + after;
    Vec2 n = glm::length(sum) > 1e-6 ? glm::normalize(sum) : before;
    // Miter: keep the ribbon's width across sharp corners, within reason.
    double scale = half / std::max(glm::dot(n, before), 0.5);
    push(points[i] + n * scale);
    push(points[i] - n * scale);
  }
  for (uint32_t i = 0; i + 1 < points.size(); ++i) {
    const uint32_t a = base + 2 * i;
    out.indices.insert(out.indices.end(), {a, a + 1, a + 2, a + 1, a + 3, a + 2});
  }
}

int add_material(tinygltf::Model& model, const char* name, std::vector<double> color) {
  tinygltf::Material material;
  material.name = name;
  material.doubleSided = true;
  material.pbrMetallicRoughness.baseColorFactor = std::move(color);
  material.pbrMetallicRoughness.metallicFactor = 0;
  material.pbrMetallicRoughness.roughnessFactor = 1;
  model.materials.push_back(material);
  return int(model.materials.size()) - 1;
}

tinygltf::Primitive ribbon_primitive(BufferWriter& writer, const Ribbon& ribbon, size_t joint_count, int material) {
  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  primitive.material = material;
  const size_t vertex_count = ribbon.positions.size() / 3;

  std::vector<double> min, max;
  bounds_of<3>(ribbon.positions, min, max);
  int view = writer.add_view(ribbon.positions, TINYGLTF_TARGET_ARRAY_BUFFER, 12);
  primitive.attributes["POSITION"] =
      writer.add_accessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, vertex_count, TINYGLTF_TYPE_VEC3, min, max);

  // Each vertex follows one joint with weight 1.
  if (joint_count <= 256) {
    std::vector<uint8_t> joints;
    for (uint32_t j : ribbon.joints) joints.insert(joints.end(), {uint8_t(j), 0, 0, 0});
    view = writer.add_view(joints, TINYGLTF_TARGET_ARRAY_BUFFER, 4);
    primitive.attributes["JOINTS_0"] =
        writer.add_accessor(view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, vertex_count, TINYGLTF_TYPE_VEC4);
  } else {
    std::vector<uint16_t> joints;
    for (uint32_t j : ribbon.joints) joints.insert(joints.end(), {uint16_t(j), 0, 0, 0});
    view = writer.add_view(joints, TINYGLTF_TARGET_ARRAY_BUFFER, 8);
    primitive.attributes["JOINTS_0"] =
        writer.add_accessor(view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, vertex_count, TINYGLTF_TYPE_VEC4);
  }
  std::vector<float> weights;
  for (size_t v = 0; v < vertex_count; ++v) weights.insert(weights.end(), {1.0f, 0.0f, 0.0f, 0.0f});
  view = writer.add_view(weights, TINYGLTF_TARGET_ARRAY_BUFFER, 16);
  primitive.attributes["WEIGHTS_0"] =
      writer.add_accessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, vertex_count, TINYGLTF_TYPE_VEC4);

  if (vertex_count <= 65535) {
    std::vector<uint16_t> indices(ribbon.indices.begin(), ribbon.indices.end());
    view = writer.add_view(indices, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    primitive.indices =
        writer.add_accessor(view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, indices.size(), TINYGLTF_TYPE_SCALAR);
  } else {
    view = writer.add_view(ribbon.indices, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    primitive.indices =
        writer.add_accessor(view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, ribbon.indices.size(), TINYGLTF_TYPE_SCALAR);
  }
  return primitive;
}

// Each proxy solid as a mesh of its faces (flat: every face its own vertices and normal), and the
// scene's camera as a node looking from its position at its target; their node indices.
std::vector<int> add_scene_props(tinygltf::Model& model, BufferWriter& writer, const ExportSceneProps& props) {
  std::vector<int> nodes;
  const int material = add_material(model, "proxy", {0.72, 0.72, 0.7, 1});
  for (size_t i = 0; i < props.solids.size(); ++i) {
    const ExportSceneProps::Solid& solid = props.solids[i];
    std::vector<float> positions, normals;
    for (const std::vector<int>& polygon : solid.polygons) {
      std::vector<Vec3> face;
      for (int corner : polygon)
        if (corner >= 0 && size_t(corner) < solid.corners.size()) face.push_back(solid.corners[size_t(corner)]);
      if (face.size() < 3) continue;
      Vec3 normal{0, 0, 0};  // Newell's: any planar polygon, whatever its first corners
      for (size_t k = 0; k < face.size(); ++k) normal += glm::cross(face[k], face[(k + 1) % face.size()]);
      if (!(glm::length(normal) > 1e-12)) continue;
      normal = glm::normalize(normal);
      for (size_t k = 1; k + 1 < face.size(); ++k)
        for (const Vec3& p : {face[0], face[k], face[k + 1]}) {
          positions.insert(positions.end(), {float(p.x), float(p.y), float(p.z)});
          normals.insert(normals.end(), {float(normal.x), float(normal.y), float(normal.z)});
        }
    }
    if (positions.empty()) continue;
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    primitive.material = material;
    std::vector<double> min, max;
    bounds_of<3>(positions, min, max);
    const size_t vertex_count = positions.size() / 3;
    primitive.attributes["POSITION"] =
        writer.add_accessor(writer.add_view(positions, TINYGLTF_TARGET_ARRAY_BUFFER, 12), TINYGLTF_COMPONENT_TYPE_FLOAT,
                            vertex_count, TINYGLTF_TYPE_VEC3, min, max);
    primitive.attributes["NORMAL"] =
        writer.add_accessor(writer.add_view(normals, TINYGLTF_TARGET_ARRAY_BUFFER, 12), TINYGLTF_COMPONENT_TYPE_FLOAT,
                            vertex_count, TINYGLTF_TYPE_VEC3);
    tinygltf::Mesh mesh;
    // The scene reader takes only valid names; one from elsewhere that is not becomes a number.
    mesh.name = "proxy " + (is_valid_name(solid.name) ? solid.name : std::to_string(i));
    mesh.primitives.push_back(primitive);
    model.meshes.push_back(mesh);
    tinygltf::Node node;
    node.name = mesh.name;
    node.mesh = int(model.meshes.size()) - 1;
    model.nodes.push_back(node);
    nodes.push_back(int(model.nodes.size()) - 1);
  }
  // glTF's camera looks down its node's -z with +y up.
  const Vec3 forward = props.camera_target - props.camera_position;
  if (glm::length(forward) > 1e-9) {
    const Vec3 f = glm::normalize(forward);
    Vec3 right = glm::cross(f, Vec3{0, 1, 0});
    if (glm::length(right) < 1e-9) right = glm::cross(f, Vec3{0, 0, -1});  // looking straight down or up
    right = glm::normalize(right);
    const Vec3 up = glm::cross(right, f);
    const glm::dquat turn = glm::quat_cast(glm::dmat3(right, up, -f));
    tinygltf::Camera camera;
    camera.name = "scene camera";
    camera.type = "perspective";
    camera.perspective.yfov = props.camera_fov_deg * kPi / 180;
    camera.perspective.aspectRatio = props.camera_aspect;
    camera.perspective.znear = 0.05;
    // tinygltf always writes a far plane (0 is invalid): past anything a scene may hold (1e4 m).
    camera.perspective.zfar = 1e5;
    model.cameras.push_back(camera);
    tinygltf::Node node;
    node.name = "scene camera";
    node.camera = int(model.cameras.size()) - 1;
    node.translation = {props.camera_position.x, props.camera_position.y, props.camera_position.z};
    node.rotation = {turn.x, turn.y, turn.z, turn.w};
    model.nodes.push_back(node);
    nodes.push_back(int(model.nodes.size()) - 1);
  }
  return nodes;
}

}  // namespace

Result<tinygltf::Model> build_gltf_model(const Skeleton& skeleton, const ExportClip& clip,
                                         const ExportOptions& options) {
  if (clip.times.empty() || clip.poses.size() != clip.times.size())
    return make_error("animation", "nothing to export: the clip has no frames");
  for (size_t k = 1; k < clip.times.size(); ++k)
    if (!(float(clip.times[k]) > float(clip.times[k - 1])))
      return make_error("animation", "frame times must increase (frame " + std::to_string(k) + ")");
  auto built = build_export_rig(skeleton, options);
  if (!built) return built.error();
  const ExportRig& rig = built.value();
  const RigMotion motion = rig_motion(rig, skeleton, clip);
  const size_t joint_count = rig.joints.size();

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "doodle (Motion Doodles)";
  BufferWriter writer(model);

  // Nodes: the rig in its reference pose (every rotation zero), then the mesh node at the root,
  // as glTF wants a skinned mesh's node (its own transform is ignored).
  for (const RigJoint& joint : rig.joints) {
    tinygltf::Node node;
    node.name = joint.name;
    if (joint.offset != Vec3{0, 0, 0}) node.translation = {joint.offset.x, joint.offset.y, joint.offset.z};
    model.nodes.push_back(node);
  }
  for (size_t j = 0; j < joint_count; ++j)
    if (rig.joints[j].parent >= 0) model.nodes[size_t(rig.joints[j].parent)].children.push_back(int(j));

  // Skin: the inverse bind matrices undo each joint's reference position (no rotation there).
  tinygltf::Skin skin;
  skin.name = "character";
  skin.skeleton = 0;
  std::vector<float> inverse_bind;
  for (size_t j = 0; j < joint_count; ++j) {
    skin.joints.push_back(int(j));
    const Vec3 r = rig.joints[j].reference;
    const float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, float(-r.x), float(-r.y), float(-r.z), 1};
    inverse_bind.insert(inverse_bind.end(), m, m + 16);
  }
  skin.inverseBindMatrices = writer.add_accessor(writer.add_view(inverse_bind, 0), TINYGLTF_COMPONENT_TYPE_FLOAT,
                                                 joint_count, TINYGLTF_TYPE_MAT4);
  model.skins.push_back(skin);

  // Strokes, in the reference pose, each bound to the joint that carries its bone; the near
  // ones stacked a little in front of each other in drawing order, the far twins behind.
  Ribbon near_ribbon, far_ribbon;
  const Pose reference = reference_pose(skeleton);
  const auto bone_start = [&](int b) { return rig.joints[size_t(rig.carrier_of_bone[size_t(b)])].reference; };
  double layer = 0;
  for (size_t index = 0; index < skeleton.strokes.size(); ++index) {
    const BoundStroke& stroke = skeleton.strokes[index];
    if (stroke.bone < 0 || size_t(stroke.bone) >= skeleton.bones.size()) continue;
    layer += 1e-3;
    auto place = [&](int bone, Ribbon& out, double z_shift) {
      const Vec3 start = bone_start(bone);
      const double angle = reference.world_angles[size_t(bone)];
      const double c = std::cos(angle), s = std::sin(angle);
      std::vector<Vec2> world;
      for (Vec2 p : stroke.local_points)
        world.push_back(Vec2{start.x, start.y} + Vec2{c * p.x - s * p.y, s * p.x + c * p.y});
      add_ribbon(world, start.z + z_shift, options.ribbon_width, uint32_t(rig.carrier_of_stroke(index, bone)), out);
    };
    place(stroke.bone, near_ribbon, layer);
    if (options.far_limb_strokes) {
      // left_twin gives JointId::count for bones without a twin; bone_of then finds none.
      const int far_bone = skeleton.bone_of(left_twin(skeleton.bones[size_t(stroke.bone)].end));
      // In 2D the left limbs are the far side, behind the drawing: grey. Over a scene they are
      // limbs like the right ones, seen from every side: the same ink.
      if (far_bone >= 0) place(far_bone, options.joint_sides ? near_ribbon : far_ribbon, layer);
    }
  }
  if (near_ribbon.indices.empty()) {
    // A skeleton without strokes (built by hand): its bones as sticks, so that it still shows.
    for (size_t b = 0; b < skeleton.bones.size(); ++b) {
      const Vec3 start = bone_start(int(b));
      const Vec2 from{start.x, start.y};
      const Vec2 to = from + skeleton.bones[b].length *
                                 Vec2{std::cos(reference.world_angles[b]), std::sin(reference.world_angles[b])};
      add_ribbon({from, to}, start.z, options.ribbon_width, uint32_t(rig.carrier_of_bone[b]), near_ribbon);
    }
  }
  tinygltf::Mesh mesh;
  mesh.name = "strokes";
  mesh.primitives.push_back(
      ribbon_primitive(writer, near_ribbon, joint_count, add_material(model, "ink", {0.06, 0.06, 0.08, 1})));
  if (!far_ribbon.indices.empty())
    mesh.primitives.push_back(
        ribbon_primitive(writer, far_ribbon, joint_count, add_material(model, "ink_far", {0.45, 0.45, 0.5, 1})));
  model.meshes.push_back(mesh);
  tinygltf::Node mesh_node;
  mesh_node.name = "strokes";
  mesh_node.mesh = 0;
  mesh_node.skin = 0;
  model.nodes.push_back(mesh_node);
  model.scenes.emplace_back();
  model.scenes[0].name = "doodle";
  model.scenes[0].nodes = {0, int(model.nodes.size()) - 1};
  model.defaultScene = 0;
  if (options.scene_props)
    for (int node : add_scene_props(model, writer, *options.scene_props)) model.scenes[0].nodes.push_back(node);

  // The animation: one shared time input, LINEAR keys.
  AnimationWriter animation(writer, clip.times, "doodle");
  std::vector<float> translation;
  for (const Vec3& p : motion.root_translation)
    translation.insert(translation.end(), {float(p.x), float(p.y), float(p.z)});
  animation.add_channel(0, "translation", translation, TINYGLTF_TYPE_VEC3);
  for (size_t j = 0; j < joint_count; ++j) {
    if (rig.joints[j].bone < 0 && rig.joints[j].stroke < 0) continue;  // carries nothing: never turns
    std::vector<float> rotation;
    for (size_t k = 0; k < motion.local_angles.size(); ++k) {
      // About z, the root first turned about y by the heading: q = q_y(heading) * q_z(angle). Both
      // angles are unwrapped, so consecutive quaternions never flip sign.
      const double half = motion.local_angles[k][j] / 2, half_heading = j == 0 ? motion.root_heading[k] / 2 : 0.0;
      const double cz = std::cos(half), sz = std::sin(half), cy = std::cos(half_heading), sy = std::sin(half_heading);
      // No heading (2D, and every joint but the root): exactly {0, 0, sin, cos}, never a -0.0.
      if (half_heading == 0)
        rotation.insert(rotation.end(), {0.0f, 0.0f, float(sz), float(cz)});
      else
        rotation.insert(rotation.end(), {float(sy * sz), float(sy * cz), float(cy * sz), float(cy * cz)});
    }
    animation.add_channel(int(j), "rotation", rotation, TINYGLTF_TYPE_VEC4);
  }
  model.animations.push_back(animation.animation);
  return model;
}

Result<std::string> serialize_gltf(const tinygltf::Model& model, GltfContainer container) {
  tinygltf::TinyGLTF writer;
  std::ostringstream out;
  if (!writer.WriteGltfSceneToStream(&model, out, container == GltfContainer::json, container == GltfContainer::binary))
    return make_error("", "the glTF writer failed");
  return out.str();
}

}  // namespace doodle
