// A hand-built stick character and helpers shared by the render tests: the drawing stage is tested
// against this skeleton, independent of character inference.
#pragma once
#include <doodle/render.hpp>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <cmath>
#include <vector>

namespace doodle::test {

// An outline stroke in a bone's frame: a thin closed ellipse from x = 0 to x = length.
inline Polyline link_outline(double length, double half_width) {
  Polyline outline;
  for (int i = 0; i <= 24; ++i) {
    double a = 2 * kPi * i / 24;
    outline.push_back({length * 0.5 * (1 - std::cos(a)), half_width * std::sin(a)});
  }
  return outline;
}

// A human standing at x = 0 with its feet on the ground: hip at 0.9 m, 12 bones (the left limbs
// duplicate the right ones), one outline stroke per right-side link and a head circle.
inline Skeleton stick_human() {
  Skeleton skeleton;
  skeleton.kind = CharacterKind::human;
  auto bone = [&](JointId end, int parent, double length, double angle, int link, double attach = 1) {
    Bone b;
    b.end = end;
    b.parent = parent;
    b.length = length;
    b.reference_angle = b.sketched_angle = angle;
    b.link = link;
    b.attach_fraction = attach;
    skeleton.bones.push_back(b);
    return int(skeleton.bones.size()) - 1;
  };
  const double up = kPi / 2, down = -kPi / 2;
  int torso = bone(JointId::neck, -1, 0.6, up, 1);
  int head = bone(JointId::head_top, torso, 0.25, up, 0);
  int r_thigh = bone(JointId::right_knee, -1, 0.45, down, 4);
  int r_shin = bone(JointId::right_ankle, r_thigh, 0.45, down, 5);
  int r_foot = bone(JointId::right_toe, r_shin, 0.22, 0.0, 6);
  int l_thigh = bone(JointId::left_knee, -1, 0.45, down, 4);
  int l_shin = bone(JointId::left_ankle, l_thigh, 0.45, down, 5);
  bone(JointId::left_toe, l_shin, 0.22, 0.0, 6);
  int r_upper = bone(JointId::right_elbow, torso, 0.3, down, 2, 0.92);
  int r_lower = bone(JointId::right_wrist, r_upper, 0.28, down, 3);
  int l_upper = bone(JointId::left_elbow, torso, 0.3, down, 2, 0.92);
  bone(JointId::left_wrist, l_upper, 0.28, down, 3);
  skeleton.hip_height = 0.9;
  skeleton.leg_length = 0.9;
  skeleton.height = 1.75;
  auto stroke = [&](int index, int on_bone, Polyline local, bool is_link = true) {
    skeleton.strokes.push_back(BoundStroke{index, on_bone, is_link, std::move(local)});
  };
  Polyline head_circle;
  for (int i = 0; i <= 32; ++i) {
    double a = 2 * kPi * i / 32;
    head_circle.push_back({0.125 - 0.125 * std::cos(a), 0.11 * std::sin(a)});
  }
  stroke(0, head, head_circle);
  stroke(1, torso, link_outline(0.6, 0.07));
  stroke(2, r_upper, link_outline(0.3, 0.035));
  stroke(3, r_lower, link_outline(0.28, 0.03));
  stroke(4, r_thigh, link_outline(0.45, 0.05));
  stroke(5, r_shin, link_outline(0.45, 0.04));
  stroke(6, r_foot, Polyline{{0, 0.02}, {0.22, 0.0}, {0.2, -0.03}, {0, -0.03}});
  stroke(7, head, Polyline{{0.2, 0.05}, {0.28, 0.12}}, false);  // an annotation: a feather
  skeleton.annotation_links.push_back(0);
  return skeleton;
}

inline Pose standing_pose(const Skeleton& skeleton, Vec2 hip = {0, 0.9}) {
  Pose pose;
  pose.hip = hip;
  for (const auto& bone : skeleton.bones) pose.world_angles.push_back(bone.reference_angle);
  return pose;
}

// One arc from x0 to x1 peaking at `height`, sampled every 10 ms over `duration` seconds.
inline std::vector<TimedPoint> arc_doodle(double x0, double x1, double height, double t0, double duration) {
  std::vector<TimedPoint> points;
  const int n = std::max(2, int(duration / 0.01));
  for (int i = 0; i <= n; ++i) {
    double u = double(i) / n;
    points.push_back({x0 + (x1 - x0) * u, 4 * height * u * (1 - u), t0 + duration * u});
  }
  return points;
}

}  // namespace doodle::test
