// The skeleton as synthesis drives it: which bones are the torso, legs and arms, keyframe channels
// to world angles, forward kinematics, segment masses. Fixed-size and allocation-free at run time.
#pragma once
#include "synthesis/program.hpp"

#include <doodle/character.hpp>

#include <array>
#include <vector>

namespace doodle::synthesis {

constexpr size_t kMaxBones = 64;
using BoneAngles = std::array<double, kMaxBones>;  // world angles, radians
using JointArray = std::array<Vec2, size_t(JointId::count)>;

struct LegBones {
  int thigh = -1, shin = -1, foot = -1, toe = -1;  // toe -1 when the foot is one bone
  double upper = 0, lower = 0;                     // thigh and shin lengths
  double foot_length = 0;                          // ankle to ball (or toe when one bone)
  double toe_length = 0;
};
struct ArmBones {
  int upper = -1, lower = -1;
};

struct Rig {
  CharacterKind kind = CharacterKind::human;
  int knee_side = 1;  // IK bend side: +1 knees forward (human), -1 backwards (mech-bot)
  size_t bone_count = 0;
  std::array<int, kMaxBones> parent{};
  std::array<JointId, kMaxBones> end{};
  std::array<double, kMaxBones> length{}, attach{}, reference{}, mass{};
  std::array<int, kMaxBones> flex_channel{};  // torso bones: body channel bending at its start; -1 others
  std::array<bool, kMaxBones> torso{};
  int torso_top = -1;  // the bone ending at the neck (arms hang from its direction)
  std::array<LegBones, 2> legs;  // 0 right, 1 left
  std::array<ArmBones, 2> arms;
  std::array<bool, size_t(JointId::count)> present{};  // joints this skeleton has
  double hip_height = 0.9, leg_length = 0.84;
  double sole = 0.06;  // height of the foot joints above the ground when the foot is flat
  // Radians the arms hang forward of the torso's line at a shoulder channel of 0, so that at rest
  // the elbows and wrists are outside the torso's outline (arm_clearance); 0 without outlines.
  double arm_clearance = 0;
};

// Fails when the skeleton has no usable legs or too many bones.
Result<Rig> build_rig(const Skeleton& skeleton);

// The smallest forward angle of the arms (radians, up to kMaxArmClearanceDeg) that keeps the
// elbows and wrists of the rest pose (rest_channels) out of the torso's drawn outline by half the
// upper arm's drawn width, for this character's proportions; 0 when the skeleton has no torso or
// arm outline (a hand-built skeleton) or its arms hang clear already.
constexpr double kMaxArmClearanceDeg = 60;
double arm_clearance(const Rig& rig, const Skeleton& skeleton);

// World angles of every bone from side-indexed channels (degrees and fractions as in data) with
// the whole body pitched by pitch_deg (clockwise positive). Legs come out as free (keyframed) legs.
void keyframe_angles(const Rig& rig, const Channels& channels, double pitch_deg, BoneAngles& angles);

// The free leg of keyframe_angles: ankle position relative to the hip.
Vec2 free_ankle_offset(const Rig& rig, int leg, const BoneAngles& angles);

// Bone start/end points for a hip position and world angles.
void forward_kinematics(const Rig& rig, Vec2 hip, const BoneAngles& angles, std::array<Vec2, kMaxBones>& starts,
                        std::array<Vec2, kMaxBones>& ends);
void joint_positions(const Rig& rig, Vec2 hip, const BoneAngles& angles, JointArray& joints);

// Centre of mass relative to the hip.
Vec2 com_offset(const Rig& rig, const BoneAngles& angles);
// The centre of mass of a pose (doodle::center_of_mass with the rig built once: building it
// measures the arms' clearance from the strokes, nine tenths of baking a frame).
Vec2 center_of_mass(const Rig& rig, const Pose& pose);

// Lowest point over the body relative to the ground, measuring feet from their soles: < 0 when
// something is below the ground.
double lowest_clearance(const Rig& rig, Vec2 hip, const BoneAngles& angles);

inline Vec2 direction(double angle) { return {std::cos(angle), std::sin(angle)}; }
constexpr double kDeg = kPi / 180.0;

}  // namespace doodle::synthesis
