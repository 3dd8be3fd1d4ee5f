// A BVH reader written from the format itself, for the export tests: the hierarchy (joints,
// OFFSETs, CHANNELS, End Sites), the motion, and forward kinematics of one frame.
#pragma once
#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>

#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace doodle::test {

struct BvhJoint {
  std::string name;
  int parent = -1;
  glm::dvec3 offset{0};
  std::vector<std::string> channels;
  bool has_end_site = false;
  glm::dvec3 end_site{0};
};

struct BvhFile {
  std::vector<BvhJoint> joints;  // in file order (the order of the motion's columns)
  size_t frames = 0;
  double frame_time = 0;
  std::vector<std::vector<double>> motion;
  int roots = 0;
};

// Reads a BVH file; ADD_FAILURE and an empty result on anything malformed.
inline BvhFile parse_bvh(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> tokens;
  for (std::string token; in >> token;) tokens.push_back(token);
  BvhFile bvh;
  size_t i = 0;
  auto next = [&]() -> std::string { return i < tokens.size() ? tokens[i++] : std::string(); };
  auto number = [&]() { return std::stod(next()); };
  if (next() != "HIERARCHY") {
    ADD_FAILURE() << "no HIERARCHY";
    return {};
  }
  std::function<bool(int)> joint_body = [&](int self) -> bool {
    if (next() != "{") return false;
    while (true) {
      std::string key = next();
      if (key == "}") return true;
      if (key == "OFFSET") {
        glm::dvec3 o;
        o.x = number(), o.y = number(), o.z = number();
        bvh.joints[size_t(self)].offset = o;
      } else if (key == "CHANNELS") {
        int n = std::stoi(next());
        for (int c = 0; c < n; ++c) bvh.joints[size_t(self)].channels.push_back(next());
      } else if (key == "JOINT") {
        BvhJoint child;
        child.name = next();
        child.parent = self;
        bvh.joints.push_back(child);
        if (!joint_body(int(bvh.joints.size()) - 1)) return false;
      } else if (key == "End") {
        if (next() != "Site" || next() != "{" || next() != "OFFSET") return false;
        glm::dvec3 o;
        o.x = number(), o.y = number(), o.z = number();
        bvh.joints[size_t(self)].has_end_site = true;
        bvh.joints[size_t(self)].end_site = o;
        if (next() != "}") return false;
      } else {
        ADD_FAILURE() << "unexpected '" << key << "'";
        return false;
      }
    }
  };
  while (i < tokens.size() && tokens[i] == "ROOT") {
    ++i;
    BvhJoint root;
    root.name = next();
    bvh.joints.push_back(root);
    ++bvh.roots;
    if (!joint_body(int(bvh.joints.size()) - 1)) {
      ADD_FAILURE() << "malformed hierarchy";
      return {};
    }
  }
  if (next() != "MOTION" || next() != "Frames:") {
    ADD_FAILURE() << "no MOTION / Frames:";
    return {};
  }
  bvh.frames = size_t(std::stoul(next()));
  if (next() != "Frame" || next() != "Time:") {
    ADD_FAILURE() << "no Frame Time:";
    return {};
  }
  bvh.frame_time = number();
  size_t columns = 0;
  for (const auto& joint : bvh.joints) columns += joint.channels.size();
  for (size_t f = 0; f < bvh.frames; ++f) {
    std::vector<double> row;
    for (size_t c = 0; c < columns; ++c) {
      if (i >= tokens.size()) {
        ADD_FAILURE() << "frame " << f << " is short";
        return {};
      }
      row.push_back(number());
    }
    bvh.motion.push_back(std::move(row));
  }
  EXPECT_EQ(i, tokens.size()) << "trailing data after the frames";
  return bvh;
}

// World positions of the joints at one frame: each joint's transform is parent * T(offset) *
// T(position channels) * rotations in the order their channels are listed (degrees).
inline std::vector<glm::dvec3> bvh_positions(const BvhFile& bvh, size_t frame) {
  std::vector<glm::dmat4> world(bvh.joints.size());
  std::vector<glm::dvec3> positions;
  size_t column = 0;
  for (size_t j = 0; j < bvh.joints.size(); ++j) {
    const BvhJoint& joint = bvh.joints[j];
    glm::dmat4 local = glm::translate(glm::dmat4(1), joint.offset);
    glm::dvec3 position(0);
    glm::dmat4 rotation(1);
    for (const std::string& channel : joint.channels) {
      const double value = bvh.motion[frame][column++];
      if (channel == "Xposition") position.x = value;
      else if (channel == "Yposition") position.y = value;
      else if (channel == "Zposition") position.z = value;
      else {
        glm::dvec3 axis = channel == "Xrotation" ? glm::dvec3(1, 0, 0)
                          : channel == "Yrotation" ? glm::dvec3(0, 1, 0)
                                                   : glm::dvec3(0, 0, 1);
        rotation = rotation * glm::rotate(glm::dmat4(1), glm::radians(value), axis);
      }
    }
    local = local * glm::translate(glm::dmat4(1), position) * rotation;
    world[j] = joint.parent < 0 ? local : world[size_t(joint.parent)] * local;
    positions.push_back(glm::dvec3(world[j][3]));
  }
  return positions;
}

inline int find_joint(const BvhFile& bvh, const std::string& name) {
  for (size_t j = 0; j < bvh.joints.size(); ++j)
    if (bvh.joints[j].name == name) return int(j);
  return -1;
}

}  // namespace doodle::test
