// glTF characters, reading and mapping: a third-party .glb/.gltf checked before anything uses an
// index of it (data is not code: no file it names is opened), and its bones found by name.
//
// [SECTION] Reading: the GLB container, the JSON's outside references, tinygltf, the indices
// [SECTION] Mapping: the naming conventions and the choice between them
#include "export/character_rig.hpp"

#include <doodle/json_text.hpp>
#include <doodle/printable_text.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <optional>

namespace doodle {

namespace {

// [SECTION] Reading

constexpr uint32_t kGlbMagic = 0x46546C67;      // "glTF"
constexpr uint32_t kGlbJsonChunk = 0x4E4F534A;  // "JSON"
constexpr size_t kGlbHeaderBytes = 12, kGlbChunkHeaderBytes = 8;
constexpr int kMostJsonDepth = 64;  // glTF nests a handful of levels; extras may add a few
// A node whose scale's product (its matrix's determinant) is within this of 0 cannot be undone:
// a collapsed node (a hidden widget, often), which the retarget must not need.
constexpr double kLeastDeterminant = 1e-12;

uint32_t read_u32(std::string_view bytes, size_t at) {
  uint32_t value;
  std::memcpy(&value, bytes.data() + at, 4);
  return value;  // glTF is little-endian, as every machine doodle builds for
}

std::string at(const char* array, size_t index) { return std::string(array) + "[" + std::to_string(index) + "]"; }

// The JSON text of a .glb (its first chunk), or the whole text of a .gltf.
Result<std::string_view> json_text_of(std::string_view bytes, bool& binary) {
  binary = bytes.size() >= 4 && read_u32(bytes, 0) == kGlbMagic;
  if (!binary) return bytes;
  if (bytes.size() < kGlbHeaderBytes + kGlbChunkHeaderBytes)
    return make_error("glb", "cut short: " + std::to_string(bytes.size()) + " bytes, not even a header");
  if (read_u32(bytes, 4) != 2) return make_error("glb", "version " + std::to_string(read_u32(bytes, 4)) + ", not 2");
  const size_t length = read_u32(bytes, 8);
  if (length != bytes.size())
    return make_error("glb", "the header says " + std::to_string(length) + " bytes, the file has " +
                                 std::to_string(bytes.size()) + " (cut short?)");
  const size_t json_length = read_u32(bytes, kGlbHeaderBytes);
  if (read_u32(bytes, kGlbHeaderBytes + 4) != kGlbJsonChunk) return make_error("glb", "the first chunk is not JSON");
  if (json_length > bytes.size() - kGlbHeaderBytes - kGlbChunkHeaderBytes)
    return make_error("glb", "the JSON chunk runs past the end of the file");
  return bytes.substr(kGlbHeaderBytes + kGlbChunkHeaderBytes, json_length);
}

// Only data: URIs and the GLB's own chunk are read: a file that names another file is refused
// before tinygltf would open it.
Result<bool> check_no_outside_files(const nlohmann::json& document) {
  if (!document.is_object()) return make_error("", "not a glTF document (the JSON is not an object)");
  for (const char* array : {"buffers", "images"}) {
    auto found = document.find(array);
    if (found == document.end() || !found->is_array()) continue;
    for (size_t i = 0; i < found->size(); ++i) {
      const auto& item = (*found)[i];
      if (!item.is_object() || !item.contains("uri")) continue;
      const auto& uri = item["uri"];
      if (!uri.is_string() || uri.get_ref<const std::string&>().rfind("data:", 0) != 0)
        return make_error(at(array, i) + ".uri",
                          "refers to another file: only data: URIs and a .glb's own chunk are read");
    }
  }
  return true;
}

// tinygltf's file system, refusing every file (check_no_outside_files already did; this is the
// second lock), and an image "loader" that keeps images as their bytes: doodle never decodes them.
bool no_file_exists(const std::string&, void*) { return false; }
std::string no_expansion(const std::string& path, void*) { return path; }
bool read_no_file(std::vector<unsigned char>*, std::string* err, const std::string& path, void*) {
  if (err) *err += "refused to read '" + printable_line(path) + "': only data: URIs are read\n";
  return false;
}
bool write_no_file(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "refused to write a file\n";
  return false;
}
bool keep_image_bytes(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
                      void*) {
  return true;
}

bool finite(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

template <class T>
bool index_ok(int index, const std::vector<T>& items) {
  return index >= 0 && size_t(index) < items.size();
}

// Every index a retarget or the writer follows, in range; a node's TRS or matrix finite.
Result<bool> check_indices(const tinygltf::Model& model) {
  for (size_t i = 0; i < model.bufferViews.size(); ++i) {
    const auto& view = model.bufferViews[i];
    if (!index_ok(view.buffer, model.buffers)) return make_error(at("bufferViews", i) + ".buffer", "no such buffer");
    const size_t size = model.buffers[size_t(view.buffer)].data.size();
    if (view.byteOffset > size || view.byteLength > size - view.byteOffset)
      return make_error(at("bufferViews", i), "runs past the end of its buffer");
  }
  for (size_t i = 0; i < model.accessors.size(); ++i)
    if (model.accessors[i].bufferView >= 0 && !index_ok(model.accessors[i].bufferView, model.bufferViews))
      return make_error(at("accessors", i) + ".bufferView", "no such buffer view");
  for (size_t i = 0; i < model.meshes.size(); ++i)
    for (size_t p = 0; p < model.meshes[i].primitives.size(); ++p) {
      const auto& primitive = model.meshes[i].primitives[p];
      const std::string where = at("meshes", i) + ".primitives[" + std::to_string(p) + "]";
      for (const auto& [name, accessor] : primitive.attributes)
        if (!index_ok(accessor, model.accessors))
          return make_error(where + ".attributes." + printable_line(name), "no such accessor");
      if (primitive.indices >= 0 && !index_ok(primitive.indices, model.accessors))
        return make_error(where + ".indices", "no such accessor");
      if (primitive.material >= 0 && !index_ok(primitive.material, model.materials))
        return make_error(where + ".material", "no such material");
    }
  for (size_t i = 0; i < model.skins.size(); ++i) {
    const auto& skin = model.skins[i];
    for (size_t j = 0; j < skin.joints.size(); ++j)
      if (!index_ok(skin.joints[j], model.nodes))
        return make_error(at("skins", i) + ".joints[" + std::to_string(j) + "]", "no such node");
    if (skin.inverseBindMatrices >= 0 && !index_ok(skin.inverseBindMatrices, model.accessors))
      return make_error(at("skins", i) + ".inverseBindMatrices", "no such accessor");
    if (skin.skeleton >= 0 && !index_ok(skin.skeleton, model.nodes))
      return make_error(at("skins", i) + ".skeleton", "no such node");
  }
  for (size_t i = 0; i < model.nodes.size(); ++i) {
    const auto& node = model.nodes[i];
    for (size_t c = 0; c < node.children.size(); ++c)
      if (!index_ok(node.children[c], model.nodes))
        return make_error(at("nodes", i) + ".children[" + std::to_string(c) + "]", "no such node");
    if (node.mesh >= 0 && !index_ok(node.mesh, model.meshes))
      return make_error(at("nodes", i) + ".mesh", "no such mesh");
    if (node.skin >= 0 && !index_ok(node.skin, model.skins))
      return make_error(at("nodes", i) + ".skin", "no such skin");
    if (!finite(node.translation) || !finite(node.rotation) || !finite(node.scale) || !finite(node.matrix))
      return make_error(at("nodes", i), "a transform that is not finite");
  }
  for (size_t i = 0; i < model.scenes.size(); ++i)
    for (size_t n = 0; n < model.scenes[i].nodes.size(); ++n)
      if (!index_ok(model.scenes[i].nodes[n], model.nodes))
        return make_error(at("scenes", i) + ".nodes[" + std::to_string(n) + "]", "no such node");
  return true;
}

// Each node's parent, refusing a node with two parents or one below itself; then the nodes in an
// order with parents first (every node exactly once: the hierarchy is a forest).
Result<bool> build_hierarchy(CharacterRig& rig) {
  const auto& nodes = rig.model.nodes;
  rig.parent.assign(nodes.size(), -1);
  for (size_t i = 0; i < nodes.size(); ++i)
    for (int child : nodes[i].children) {
      if (size_t(child) == i) return make_error(at("nodes", i) + ".children", "the node is its own child");
      if (rig.parent[size_t(child)] >= 0)
        return make_error(
            at("nodes", size_t(child)),
            "has two parents (nodes " + std::to_string(rig.parent[size_t(child)]) + " and " + std::to_string(i) + ")");
      rig.parent[size_t(child)] = int(i);
    }
  // Breadth first from the roots: a node in a cycle has a parent and is never reached.
  rig.order.clear();
  for (size_t i = 0; i < nodes.size(); ++i)
    if (rig.parent[i] < 0) rig.order.push_back(int(i));
  for (size_t k = 0; k < rig.order.size(); ++k)
    for (int child : nodes[size_t(rig.order[k])].children) rig.order.push_back(child);
  if (rig.order.size() != nodes.size()) {
    std::vector<bool> reached(nodes.size(), false);
    for (int n : rig.order) reached[size_t(n)] = true;
    const size_t first = size_t(std::find(reached.begin(), reached.end(), false) - reached.begin());
    return make_error(at("nodes", first), "is its own ancestor (a cycle in the node tree)");
  }
  return true;
}

// Rest transforms as translation, rotation, scale (a matrix decomposed), and in world space.
Result<bool> rest_transforms(CharacterRig& rig) {
  const auto& nodes = rig.model.nodes;
  const size_t n = nodes.size();
  rig.rest_translation.assign(n, glm::dvec3(0));
  rig.rest_scale.assign(n, glm::dvec3(1));
  rig.rest_rotation.assign(n, glm::dquat(1, 0, 0, 0));
  rig.rest_world.assign(n, glm::dmat4(1));
  rig.collapsed.assign(n, false);
  for (int index : rig.order) {
    const size_t i = size_t(index);
    const auto& node = nodes[i];
    glm::dmat4 local(1);
    if (node.matrix.size() == 16) {
      local = glm::make_mat4(node.matrix.data());
      const glm::dmat3 linear(local);
      const double det = glm::determinant(linear);
      rig.rest_translation[i] = glm::dvec3(local[3]);
      glm::dvec3 scale{glm::length(linear[0]), glm::length(linear[1]), glm::length(linear[2])};
      if (std::abs(det) > kLeastDeterminant) {
        if (det < 0) scale.x = -scale.x;  // a mirror, as glTF's TRS says it: a negative scale
        rig.rest_rotation[i] =
            glm::normalize(glm::quat_cast(glm::dmat3(linear[0] / scale.x, linear[1] / scale.y, linear[2] / scale.z)));
      } else {
        rig.collapsed[i] = true;
      }
      rig.rest_scale[i] = scale;
    } else {
      if (node.translation.size() == 3) rig.rest_translation[i] = glm::make_vec3(node.translation.data());
      if (node.scale.size() == 3) rig.rest_scale[i] = glm::make_vec3(node.scale.data());
      if (node.rotation.size() == 4) {
        const glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
        if (!(glm::length(q) > 0.5)) return make_error(at("nodes", i) + ".rotation", "not a unit quaternion");
        rig.rest_rotation[i] = glm::normalize(q);
      }
      const glm::dvec3 s = rig.rest_scale[i];
      rig.collapsed[i] = !(std::abs(s.x * s.y * s.z) > kLeastDeterminant);
      local = glm::translate(glm::dmat4(1), rig.rest_translation[i]) * glm::mat4_cast(rig.rest_rotation[i]) *
              glm::scale(glm::dmat4(1), rig.rest_scale[i]);
    }
    rig.rest_world[i] = rig.parent[i] < 0 ? local : rig.rest_world[size_t(rig.parent[i])] * local;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r)
        if (!std::isfinite(rig.rest_world[i][c][r]))
          return make_error(at("nodes", i), "its world transform is not finite");
  }
  return true;
}

}  // namespace

Result<CharacterRig> read_character_rig(std::string_view bytes, const CharacterRigLimits& limits) {
  if (bytes.size() > limits.max_bytes)
    return make_error(
        "", "too large (" + std::to_string(bytes.size()) + " bytes, at most " + std::to_string(limits.max_bytes) + ")");
  bool binary = false;
  auto json_text = json_text_of(bytes, binary);
  if (!json_text) return json_text.error();
  {
    auto document = parse_json_text(json_text.value(), kMostJsonDepth);
    if (!document) return document.error();
    if (auto outside = check_no_outside_files(document.value()); !outside) return outside.error();
    auto nodes = document->find("nodes");
    if (nodes != document->end() && nodes->is_array() && nodes->size() > limits.max_nodes)
      return make_error("nodes", "too many (" + std::to_string(nodes->size()) + ", at most " +
                                     std::to_string(limits.max_nodes) + ")");
    free_json(document.value());
  }

  CharacterRig rig;
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks({&no_file_exists, &no_expansion, &read_no_file, &write_no_file, nullptr});
  loader.SetImageLoader(&keep_image_bytes, nullptr);
  std::string err, warn;
  const bool loaded =
      binary ? loader.LoadBinaryFromMemory(&rig.model, &err, &warn,
                                           reinterpret_cast<const unsigned char*>(bytes.data()), unsigned(bytes.size()))
             : loader.LoadASCIIFromString(&rig.model, &err, &warn, bytes.data(), unsigned(bytes.size()), "");
  if (!loaded) {
    while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
    return make_error("", "not a glTF file tinygltf can read: " + printable_line(err.substr(0, err.find('\n'))));
  }
  if (auto indices = check_indices(rig.model); !indices) return indices.error();
  if (auto hierarchy = build_hierarchy(rig); !hierarchy) return hierarchy.error();
  if (auto rest = rest_transforms(rig); !rest) return rest.error();
  for (size_t s = 0; s < rig.model.skins.size(); ++s) {
    if (rig.model.skins[s].joints.size() > limits.max_nodes) return make_error(at("skins", s) + ".joints", "too many");
    if (rig.skin < 0 || rig.model.skins[s].joints.size() > rig.model.skins[size_t(rig.skin)].joints.size())
      rig.skin = int(s);
  }
  if (rig.skin < 0 || rig.model.skins[size_t(rig.skin)].joints.empty())
    return make_error("skins", "the file has no skin with joints: not a rigged character");
  return rig;
}

// [SECTION] Mapping

const char* to_string(HumanBone bone) {
  static constexpr const char* kNames[] = {
      "hips",          "spine",      "spine1",         "spine2",       "spine3",     "neck",
      "neck1",         "head",       "head_end",       "right_thigh",  "right_shin", "right_foot",
      "right_toe",     "left_thigh", "left_shin",      "left_foot",    "left_toe",   "right_upper_arm",
      "right_forearm", "right_hand", "left_upper_arm", "left_forearm", "left_hand"};
  static_assert(std::size(kNames) == size_t(HumanBone::count));
  return bone < HumanBone::count ? kNames[size_t(bone)] : "?";
}

bool is_required_bone(HumanBone bone) {
  switch (bone) {
    case HumanBone::hips:
    case HumanBone::spine:
    case HumanBone::head:
    case HumanBone::right_thigh:
    case HumanBone::right_shin:
    case HumanBone::right_foot:
    case HumanBone::left_thigh:
    case HumanBone::left_shin:
    case HumanBone::left_foot: return true;
    default: return false;
  }
}

namespace {

enum class Side { none, right, left };

// A bone name as the conventions compare it: lower case, without a `prefix:` (mixamorig:), with
// Rigify's DEF- noted and dropped, and its side (`.R`, `_L`, `Right...`, `right_...`) taken off.
struct NormalizedName {
  std::string base;
  Side side = Side::none;
  bool deform = false;  // Rigify's DEF- bones, preferred over a same-named metarig bone
};

bool is_separator(char c) { return c == '.' || c == '_' || c == '-' || c == ' '; }

NormalizedName normalize_name(const std::string& name) {
  NormalizedName out;
  std::string s;
  for (unsigned char c : name) s.push_back(char(std::tolower(c)));
  if (size_t colon = s.find_last_of(":|"); colon != std::string::npos) s.erase(0, colon + 1);
  if (s.rfind("def-", 0) == 0 || s.rfind("def_", 0) == 0) {
    out.deform = true;
    s.erase(0, 4);
  }
  for (auto [word, side] : {std::pair{"right", Side::right}, std::pair{"left", Side::left}})
    if (s.size() > std::strlen(word) && s.rfind(word, 0) == 0) {
      out.side = side;
      s.erase(0, std::strlen(word));
      while (!s.empty() && is_separator(s.front())) s.erase(0, 1);
      break;
    }
  if (out.side == Side::none && s.size() > 2 && is_separator(s[s.size() - 2]) && (s.back() == 'r' || s.back() == 'l')) {
    out.side = s.back() == 'r' ? Side::right : Side::left;
    s.resize(s.size() - 2);
  }
  out.base = s;
  return out;
}

// One naming convention: for each bone, the base names it goes by (side taken off).
struct Convention {
  const char* name;
  std::vector<std::pair<HumanBone, std::vector<const char*>>> bones;
};

// Sided bones are listed once, as the right one; the left twin is found the same way.
const std::vector<Convention>& human_bone_conventions() {
  using B = HumanBone;
  static const std::vector<Convention> conventions = {
      // Our own export (docs/export.md, "Conventions"): a joint node turns the bone that starts there.
      {"doodle",
       {{B::hips, {"hip"}},
        {B::spine, {"waist"}},
        {B::spine1, {"upper_back"}},
        {B::head, {"neck"}},
        {B::head_end, {"head_top"}},
        {B::right_thigh, {"hip"}},
        {B::right_shin, {"knee"}},
        {B::right_foot, {"ankle"}},
        {B::right_toe, {"ball"}},
        {B::right_upper_arm, {"shoulder"}},
        {B::right_forearm, {"elbow"}},
        {B::right_hand, {"wrist"}}}},
      {"Mixamo",
       {{B::hips, {"hips"}},
        {B::spine, {"spine"}},
        {B::spine1, {"spine1"}},
        {B::spine2, {"spine2"}},
        {B::neck, {"neck"}},
        {B::head, {"head"}},
        {B::head_end, {"headtop_end"}},
        {B::right_thigh, {"upleg"}},
        {B::right_shin, {"leg"}},
        {B::right_foot, {"foot"}},
        {B::right_toe, {"toebase"}},
        {B::right_upper_arm, {"arm"}},
        {B::right_forearm, {"forearm"}},
        {B::right_hand, {"hand"}}}},
      // Rigify's meta-rig and its generated DEF- bones share names: spine is the hips, spine.006 the head.
      {"Rigify",
       {{B::hips, {"spine", "hips", "pelvis"}},
        {B::spine, {"spine.001"}},
        {B::spine1, {"spine.002"}},
        {B::spine2, {"spine.003", "chest"}},
        {B::neck, {"spine.004", "neck"}},
        {B::neck1, {"spine.005"}},
        {B::head, {"spine.006", "head"}},
        {B::right_thigh, {"thigh"}},
        {B::right_shin, {"shin"}},
        {B::right_foot, {"foot"}},
        {B::right_toe, {"toe"}},
        {B::right_upper_arm, {"upper_arm"}},
        {B::right_forearm, {"forearm"}},
        {B::right_hand, {"hand"}}}},
  };
  return conventions;
}

// The left twin of a right bone (right_thigh -> left_thigh); the bone itself when unsided.
HumanBone left_of(HumanBone bone) {
  if (bone >= HumanBone::right_thigh && bone <= HumanBone::right_toe)
    return HumanBone(size_t(bone) + size_t(HumanBone::left_thigh) - size_t(HumanBone::right_thigh));
  if (bone >= HumanBone::right_upper_arm && bone <= HumanBone::right_hand)
    return HumanBone(size_t(bone) + size_t(HumanBone::left_upper_arm) - size_t(HumanBone::right_upper_arm));
  return bone;
}
bool is_sided(HumanBone bone) { return left_of(bone) != bone; }

// Every joint of the skin mapped by one convention: a DEF- bone wins over another of its name,
// else the first in the skin's order.
BoneMap map_by(const Convention& convention, const std::vector<int>& joints, const std::vector<NormalizedName>& names) {
  BoneMap map;
  map.node.fill(-1);
  map.convention = convention.name;
  std::array<bool, size_t(HumanBone::count)> deform{};
  for (size_t j = 0; j < joints.size(); ++j) {
    const NormalizedName& name = names[j];
    for (const auto& [bone, bases] : convention.bones) {
      if (is_sided(bone) != (name.side != Side::none)) continue;
      if (std::find_if(bases.begin(), bases.end(), [&](const char* b) { return name.base == b; }) == bases.end())
        continue;
      const HumanBone target = name.side == Side::left ? left_of(bone) : bone;
      int& slot = map.node[size_t(target)];
      if (slot < 0 || (name.deform && !deform[size_t(target)])) {
        slot = joints[j];
        deform[size_t(target)] = name.deform;
      }
    }
  }
  return map;
}

size_t count_required(const BoneMap& map) {
  size_t n = 0;
  for (size_t b = 0; b < size_t(HumanBone::count); ++b) n += is_required_bone(HumanBone(b)) && map.node[b] >= 0;
  return n;
}
size_t count_mapped(const BoneMap& map) {
  return size_t(std::count_if(map.node.begin(), map.node.end(), [](int n) { return n >= 0; }));
}

constexpr size_t kNamesShown = 8;       // of the rig's own, in a refusal
constexpr size_t kNameBytesShown = 64;  // of each: a hostile name cannot fill the terminal

// A node's name as a message shows it: clamped, control characters and bad UTF-8 escaped.
std::string shown_name(const CharacterRig& rig, int node) {
  return "'" + printable_line(rig.model.nodes[size_t(node)].name.substr(0, kNameBytesShown)) + "'";
}

}  // namespace

bool is_below(const CharacterRig& rig, int node, int ancestor) {
  // Bounded by the depth: build_hierarchy refused cycles.
  for (int n = rig.parent[size_t(node)]; n >= 0; n = rig.parent[size_t(n)])
    if (n == ancestor) return true;
  return false;
}

Result<BoneMap> map_human_bones(const CharacterRig& rig) {
  const std::string where = "skins[" + std::to_string(rig.skin) + "].joints";
  const std::vector<int>& joints = rig.model.skins[size_t(rig.skin)].joints;
  std::vector<NormalizedName> names;
  names.reserve(joints.size());
  for (int j : joints) names.push_back(normalize_name(rig.model.nodes[size_t(j)].name));

  std::optional<BoneMap> best;
  for (const Convention& convention : human_bone_conventions()) {
    BoneMap map = map_by(convention, joints, names);
    if (!best || count_required(map) > count_required(*best) ||
        (count_required(map) == count_required(*best) && count_mapped(map) > count_mapped(*best)))
      best = std::move(map);
  }
  std::string missing;
  for (size_t b = 0; b < size_t(HumanBone::count); ++b)
    if (is_required_bone(HumanBone(b)) && best->node[b] < 0)
      missing += std::string(missing.empty() ? "" : ", ") + to_string(HumanBone(b));
  if (!missing.empty()) {
    std::string shown;
    for (size_t j = 0; j < joints.size() && j < kNamesShown; ++j)
      shown += std::string(j ? ", " : "") + shown_name(rig, joints[j]);
    if (joints.size() > kNamesShown) shown += ", ...";
    return make_error(where, "cannot map the bones " + missing + " (closest convention: " + best->convention +
                                 "; the rig's bones include " + shown +
                                 "); doodle maps its own names, Mixamo's and Rigify's (docs/export.md)");
  }

  // Each bone hangs below the one before it in its chain; an optional one that does not is
  // dropped, a required one refused. Thighs and upper arms may hang elsewhere (Rigify's DEF-
  // bones hang from the rig's root): the retarget then carries them with the hips or the chest.
  BoneMap& map = *best;
  using B = HumanBone;
  const std::vector<std::pair<B, B>> chains = {{B::hips, B::spine},
                                               {B::spine, B::head},
                                               {B::right_thigh, B::right_shin},
                                               {B::right_shin, B::right_foot},
                                               {B::right_foot, B::right_toe},
                                               {B::left_thigh, B::left_shin},
                                               {B::left_shin, B::left_foot},
                                               {B::left_foot, B::left_toe},
                                               {B::head, B::head_end},
                                               {B::right_upper_arm, B::right_forearm},
                                               {B::right_forearm, B::right_hand},
                                               {B::left_upper_arm, B::left_forearm},
                                               {B::left_forearm, B::left_hand}};
  for (auto [above, below] : chains) {
    if (!map.has(above) || !map.has(below) || is_below(rig, map[below], map[above])) {
      if (!map.has(above) && !is_required_bone(below)) map.node[size_t(below)] = -1;
      continue;
    }
    if (is_required_bone(below))
      return make_error(at("nodes", size_t(map[below])), shown_name(rig, map[below]) + " (" + to_string(below) +
                                                             ") does not hang below " + shown_name(rig, map[above]) +
                                                             " (" + to_string(above) + ")");
    map.node[size_t(below)] = -1;
  }
  // The spine bones between hips and head, and an arm's start, below the ones before them.
  for (B bone : {B::spine1, B::spine2, B::spine3, B::neck, B::neck1})
    if (map.has(bone) && !(is_below(rig, map[bone], map[B::spine]) && is_below(rig, map[B::head], map[bone])))
      map.node[size_t(bone)] = -1;
  return map;
}

}  // namespace doodle
