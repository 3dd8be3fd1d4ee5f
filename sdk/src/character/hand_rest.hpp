// Shared by labelling (stage 3) and the free-end check of infer_skeleton: when a hand touching the
// torso is a forearm bent back onto the body, not the paper's arm lying along the torso.
#pragma once
#include <doodle/character.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace doodle::character_detail {

// The hand (the far end of the lower arm, `hand` the point where it touches the torso) rests on
// the body, and the figure is still a human's, when:
// - the elbow lies outside the torso's oriented bounding box (the arm leaves the body and comes
//   back), or the lower arm crosses the torso's axis at hand_rest_angle_deg or more: an arm
//   hanging along the torso has its elbow on it and its forearm along it, and is refused;
// - the contact is at the hand's end of the lower arm, not at the elbow's;
// - it lies farther from the neck along the torso than the shoulder does, by
//   hand_rest_fraction * the torso's length: the shoulder is the contact at the top of the torso,
//   which is what tells the upper arm from the lower one.
inline bool hand_rests_on_body(const LinkAxes& torso, const LinkAxes& lower_arm, Vec2 neck, Vec2 shoulder,
                               Vec2 elbow, Vec2 hand, const CharacterThresholds& thresholds) {
  const Vec2 off = elbow - torso.mean;
  const double along = glm::dot(off, torso.major), across = glm::dot(off, torso.minor);
  const bool elbow_clear = along < torso.major_min || along > torso.major_max || across < torso.minor_min ||
                           across > torso.minor_max;
  const double crossing_deg =
      std::acos(std::min(1.0, std::abs(glm::dot(lower_arm.major, torso.major)))) * 180 / kPi;
  if (!elbow_clear && crossing_deg < thresholds.hand_rest_angle_deg) return false;
  if (glm::length(hand - elbow) < 0.5 * lower_arm.length()) return false;
  auto from_neck = [&](Vec2 p) { return std::abs(glm::dot(p - neck, torso.major)); };
  return from_neck(hand) - from_neck(shoulder) >= thresholds.hand_rest_fraction * torso.length();
}

}  // namespace doodle::character_detail
