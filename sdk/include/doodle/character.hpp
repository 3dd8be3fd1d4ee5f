// Character sketching (paper section 3): link strokes -> principal axes -> joints -> labels ->
// skeleton in its reference pose, with annotations bound to links. Each stage is a pure function.
#pragma once
#include <doodle/diagnostics.hpp>
#include <doodle/geometry.hpp>
#include <doodle/sketch.hpp>

#include <array>
#include <nlohmann/json_fwd.hpp>
#include <span>
#include <string>
#include <vector>

namespace doodle {

enum class CharacterKind { human, mechbot };
const char* to_string(CharacterKind kind);  // "human", "mechbot"

enum class LinkLabel { head, torso, upper_arm, lower_arm, upper_leg, lower_leg, foot };
const char* to_string(LinkLabel label);  // "head", "torso", "upper_arm", ...

// Number of link strokes a kind is drawn with: 7 for a human, 5 for a mech-bot.
int link_count(CharacterKind kind);

// Thresholds of character inference; defaults are the paper's. Live in vocabulary data.
struct CharacterThresholds {
  double parallel_axes_deg = 20.0;      // axes closer than this to parallel: joint at the midpoint
  // From parallel_axes_deg to this the joint moves gradually from the midpoint to the axes'
  // intersection: near-parallel axes cross far off with a small error in a roundish link's axis,
  // and a joint should not jump between two drawings that look alike.
  double blend_axes_deg = 45.0;
  // Duplicate joints of one pair of links: those whose endpoint touches the other link within
  // this * the character's extent of the best contact are averaged, the others dropped.
  double joint_merge_fraction = 0.05;
  // A major-axis endpoint farther than this * the character's extent from every other link is a
  // free end (top of the head, hand, toe) and makes no joint: links drawn with a small gap still
  // join, and a hand that merely comes near the head is not taken for a joint with it.
  double free_end_fraction = 0.06;
  // An endpoint about as close (within this * the extent) to two links joins the one that has an
  // end of its own near this link: the head sits on the torso's end, the arm passing just under
  // the head does not end there.
  double contact_tie_fraction = 0.03;
  // A link less than this many times as long as it is wide (a round head) has no axis to trust:
  // its joints are the middle of where its outline meets the other link's, and the far end of a
  // round head is taken along the line from the neck through its centre.
  double round_link_aspect = 1.35;
  // Three links that all touch (the head, the torso and an arm starting just under the head) meet
  // at one junction, not in a loop, when their three joints lie within this * the shortest of
  // the three links of each other: labelling may then leave one of the contacts out. A hand
  // touching the torso far from the shoulder still closes a loop and is refused.
  double junction_fraction = 0.75;
  // A hand touching the torso is a forearm bent back onto the body (labelling may leave that
  // contact out) when the elbow is clear of the torso's bounding box (or hand_rest_angle_deg
  // below holds) and the hand touches the
  // torso farther from the neck than the shoulder by at least this * the torso's length. An arm
  // lying along the torso (its elbow on it) still closes a loop and is refused.
  double hand_rest_fraction = 0.25;
  // ... or when the elbow lies on the torso but the lower arm crosses the torso's axis at this
  // angle or more (an arm hanging along the torso lies within a few degrees of it).
  double hand_rest_angle_deg = 25.0;
  double waist_fraction = 0.33;         // along the torso from the hip: waist joint
  double upper_back_fraction = 0.66;    // along the torso from the hip: upper back joint
  double ball_fraction = 0.70;          // along the foot from the ankle to the toe: ball of foot
  // Axes at more than parallel_axes_deg still give a far-off intersection when the links are
  // offset sideways; farther from the endpoint than this * the shorter link (beyond the gap
  // between the links): the midpoint is used instead.
  double intersection_reach_fraction = 0.5;
  // Mech-bot: the foot end of the head..foot chain must reach lower than the head end by this *
  // the character's extent, or the two ends cannot be told apart (drawn lying down).
  double head_foot_separation_fraction = 0.25;
};

// Stage 1: principal axes of one stroke (mean, covariance eigenvectors), projection intervals
// along both axes, and the oriented bounding box.
struct LinkAxes {
  Vec2 mean{0, 0};
  Vec2 major{1, 0};  // unit eigenvector of the largest eigenvalue
  Vec2 minor{0, 1};  // unit, perpendicular to major
  double major_min = 0, major_max = 0;  // projection interval of the points onto major (about mean)
  double minor_min = 0, minor_max = 0;
  Vec2 major_end_a() const { return mean + major * major_min; }
  Vec2 major_end_b() const { return mean + major * major_max; }
  double length() const { return major_max - major_min; }
  double width() const { return minor_max - minor_min; }
  std::array<Vec2, 4> box() const;  // corners of the oriented bounding box, counter-clockwise
};
LinkAxes fit_link_axes(std::span<const Vec2> points);

// Distance from a point to a link outline, negative inside it: a link is the region its
// closed-ish outline encloses, so an endpoint drawn over another link is "deeper" in it.
struct OutlineDistance {
  double signed_distance = 0;  // < 0 inside (the closing segment last -> first counts)
  Vec2 closest{0, 0};          // nearest point on the outline polyline
};
OutlineDistance distance_to_outline(std::span<const Vec2> outline, Vec2 point);

// Stage 2: joints between links. For each major-axis endpoint, the closest other link (the one it
// lies deepest in or nearest to; of two about as close, the one with an end near this link); a
// joint at the intersection of the two major axes, or, when the axes are within
// parallel_axes_deg of parallel, at the midpoint of the endpoint and the other link's nearer
// axis endpoint (its closest outline point when that end is out of reach), blending between the
// two up to blend_axes_deg. Free ends make no joint; round links join where the outlines meet.
// Duplicates (same pair of links) are merged.
struct LinkJoint {
  Vec2 position{0, 0};
  int link_a = -1, link_b = -1;  // link_a < link_b
  // No end chose this pair first: each end that made it lies about as close to another link it
  // joined (an arm starting just under the head touches the head and the torso). Labelling may
  // leave such a contact out of the figure.
  bool secondary = false;
};
std::vector<LinkJoint> find_joints(std::span<const Polyline> links, std::span<const LinkAxes> axes,
                                   const CharacterThresholds& thresholds);

// Stage 3: labels from connectivity (torso: three joints; head: hangs from the torso, no further
// joint; arm chain two links; leg chain three). Fails with a message saying what could not be
// identified rather than guessing. A mech-bot is a chain head..foot: its foot is the end that
// reaches lower (thresholds.head_foot_separation_fraction), as the paper's figure 11 draws it.
Result<std::vector<LinkLabel>> label_links(CharacterKind kind, int link_count,
                                           std::span<const LinkJoint> joints,
                                           std::span<const LinkAxes> axes,
                                           const CharacterThresholds& thresholds = {});

// Named joints of the skeleton. The sketched limbs are the right ones (they face the viewer);
// left limbs are duplicates. Root is the hip.
enum class JointId {
  hip, waist, upper_back, neck, head_top,
  right_shoulder, right_elbow, right_wrist,
  left_shoulder, left_elbow, left_wrist,
  right_knee, right_ankle, right_ball, right_toe,
  left_knee, left_ankle, left_ball, left_toe,
  count
};
const char* to_string(JointId id);  // "hip", "right_knee", ...
// The left limb's twin of a right limb's joint (right_knee -> left_knee); JointId::count for a
// joint that has none (hip, torso, head).
JointId left_twin(JointId right);

// A bone runs from its parent bone's end joint (or the hip for roots) to its own end joint.
// Angles are in radians, world angle 0 = +x, counter-clockwise positive.
struct Bone {
  JointId end = JointId::hip;
  int parent = -1;            // index into Skeleton::bones; -1: starts at the hip
  double length = 0;          // metres
  double attach_fraction = 1; // where on the parent bone it starts (1 = at its end joint)
  double reference_angle = 0; // world angle in the reference pose (bones vertical, feet horizontal)
  double sketched_angle = 0;  // world angle as drawn
  int link = -1;              // the link stroke this bone was made from
};

// A stroke (link outline or annotation) expressed in a bone's local frame: x along the bone from
// its start, y to its left, so it moves with the bone.
struct BoundStroke {
  int stroke = -1;  // index in the character sketch
  int bone = -1;
  bool is_link = true;
  Polyline local_points;
  // Annotations: where it hangs from its link (its point deepest in or nearest to the link's
  // outline), in the bone's frame; a following annotation swings about it.
  Vec2 pivot{0, 0};
  bool follows = false;  // lags its link on a damped angular spring (follow_annotations)
  double stiffness = 0, damping = 0;  // the spring's, when it follows (StrokeFollow)
};

struct Skeleton {
  CharacterKind kind = CharacterKind::human;
  std::vector<Bone> bones;                 // parents before children
  std::vector<LinkLabel> link_labels;      // per link stroke
  std::vector<LinkJoint> link_joints;      // as found (stage 2), sketch coordinates
  std::vector<LinkAxes> link_axes;         // per link stroke
  std::array<Vec2, size_t(JointId::count)> sketched_joints{};  // as drawn (right limbs)
  std::vector<bool> has_joint = std::vector<bool>(size_t(JointId::count), false);
  std::vector<BoundStroke> strokes;        // links then annotations, in bone frames
  std::vector<int> annotation_links;       // per annotation: link stroke index it is bound to
  double hip_height = 0;                   // hip above the ground in the reference pose
  double leg_length = 0;                   // hip to ankle
  double height = 0;                       // ground to head top in the reference pose
  int bone_of(JointId end) const;          // -1 when the skeleton has no such bone
};

// Stage 4: bones, duplicated limbs, internal torso joints, ball of foot, reference pose, strokes in
// bone frames, annotations bound to the closest link.
Result<Skeleton> build_skeleton(CharacterKind kind, std::span<const Polyline> strokes,
                                std::span<const LinkAxes> axes, std::span<const LinkJoint> joints,
                                std::span<const LinkLabel> labels,
                                const CharacterThresholds& thresholds);

// Marks the annotations of a sketch's "follow" as lagging, with their springs. A stroke that is a
// link (the first link_count(kind)) is refused, located: "character.follow[0].stroke: ...".
Result<bool> follow_annotations(Skeleton& skeleton, std::span<const StrokeFollow> follow);

// All stages in order: the first link_count(kind) strokes are links, the rest annotations.
Result<Skeleton> infer_skeleton(CharacterKind kind, std::span<const Polyline> strokes,
                                const CharacterThresholds& thresholds = {});

// Joint positions in world space for a pose: hip position and each bone's world angle.
struct Pose {
  Vec2 hip{0, 0};
  std::vector<double> world_angles;  // per bone
  // Per Skeleton::strokes entry: radians (counter-clockwise) a following annotation is turned
  // about its pivot beyond its bone's angle, its lag; empty, or 0 for a stroke: rigid.
  std::vector<double> stroke_turns;
};
Pose reference_pose(const Skeleton& skeleton);  // standing, feet on the ground at x = 0
std::array<Vec2, size_t(JointId::count)> joint_positions(const Skeleton& skeleton, const Pose& pose);
// The turn of Skeleton::strokes[index] in a pose (Pose::stroke_turns; 0 when it has none).
double stroke_turn(const Pose& pose, size_t index);
// A point of a bound stroke in its bone's frame once the stroke is turned by `turn` radians about
// its pivot: how a lagging annotation is drawn. A turn of 0 gives the point unchanged.
Vec2 turned_point(const BoundStroke& stroke, Vec2 local, double turn);
// A bound stroke (link outline or annotation) in world space for a pose: how it is drawn then.
Polyline stroke_in_pose(const Skeleton& skeleton, const Pose& pose, const BoundStroke& stroke);

// The `doodle character --json` object of docs/contract.md: "kind", "links" [{stroke, label}],
// "joints" (neck, shoulder, elbow, hip, knee, ankle of the sketched side, sketch coordinates; a
// mech-bot has no shoulder or elbow), "annotations" [{stroke, link}]; then "bones" (name, parent,
// length, attach_fraction, link), "hip_height", "leg_length", "height".
nlohmann::json skeleton_to_json(const Skeleton& skeleton);

}  // namespace doodle
