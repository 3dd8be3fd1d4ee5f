// The skeleton as the `doodle character --json` object of docs/contract.md, so that the CLI, the
// editor and tests print one and the same form.
#include <doodle/character.hpp>

#include <nlohmann/json.hpp>

namespace doodle {

nlohmann::json skeleton_to_json(const Skeleton& skeleton) {
  using nlohmann::json;
  json out = json::object();
  out["kind"] = to_string(skeleton.kind);
  json links = json::array();
  for (size_t i = 0; i < skeleton.link_labels.size(); ++i)
    links.push_back({{"stroke", i}, {"label", to_string(skeleton.link_labels[i])}});
  out["links"] = links;

  // docs/contract.md names the joints of the sketched side without the "right_" the skeleton uses.
  const std::pair<const char*, JointId> contract_joints[] = {
      {"neck", JointId::neck},         {"shoulder", JointId::right_shoulder}, {"elbow", JointId::right_elbow},
      {"hip", JointId::hip},           {"knee", JointId::right_knee},         {"ankle", JointId::right_ankle}};
  json joints = json::object();
  for (auto [name, id] : contract_joints) {
    if (!skeleton.has_joint[size_t(id)]) continue;
    Vec2 p = skeleton.sketched_joints[size_t(id)];
    joints[name] = {p.x, p.y};
  }
  out["joints"] = joints;

  json annotations = json::array();
  const size_t link_strokes = skeleton.link_labels.size();
  for (size_t k = 0; k < skeleton.annotation_links.size(); ++k) {
    int link = skeleton.annotation_links[k];
    annotations.push_back({{"stroke", link_strokes + k},
                           {"link", to_string(skeleton.link_labels[size_t(link)])},
                           {"link_stroke", link}});
    // Only a following annotation says so: the output of a sketch without "follow" is as it was.
    if (const size_t bound = link_strokes + k; bound < skeleton.strokes.size() && skeleton.strokes[bound].follows) {
      const BoundStroke& stroke = skeleton.strokes[bound];
      annotations.back()["follow"] = {{"stiffness", stroke.stiffness}, {"damping", stroke.damping}};
    }
  }
  out["annotations"] = annotations;

  json bones = json::array();
  for (const Bone& bone : skeleton.bones) {
    bones.push_back({{"name", to_string(bone.end)},
                     {"parent", bone.parent >= 0 ? json(to_string(skeleton.bones[size_t(bone.parent)].end)) : json(nullptr)},
                     {"length", bone.length},
                     {"attach_fraction", bone.attach_fraction},
                     {"link", bone.link}});
  }
  out["bones"] = bones;
  json all_joints = json::object();
  for (size_t id = 0; id < size_t(JointId::count); ++id) {
    if (!skeleton.has_joint[id]) continue;
    Vec2 p = skeleton.sketched_joints[id];
    all_joints[to_string(JointId(id))] = {p.x, p.y};
  }
  out["sketched_joints"] = all_joints;
  out["hip_height"] = skeleton.hip_height;
  out["leg_length"] = skeleton.leg_length;
  out["height"] = skeleton.height;
  return out;
}

}  // namespace doodle
