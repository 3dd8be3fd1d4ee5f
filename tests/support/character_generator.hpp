// Generated character sketches with their ground truth, for the character-inference tests: random
// side-view poses and proportions drawn as noisy outlines, plus the paper's known failure cases.
#pragma once
#include <doodle/character.hpp>

#include <map>
#include <random>
#include <string>
#include <vector>

namespace doodle::test {

// How sloppily the generated links are drawn. Lengths are fractions of the character's height.
struct CharacterGeneratorOptions {
  int min_points = 40, max_points = 80;  // per link outline
  double jitter_fraction = 0.003;        // standard deviation of the pen's noise
  double wobble_fraction = 0.06;         // slow change of an outline's width (fraction of the width)
  double max_gap_fraction = 0.03;        // two links may stop short of their joint by this in all
  double max_overlap_fraction = 0.04;    // ... or reach past it by up to this each
  double detail_probability = 0.35;      // a nose on the head, a thumb, a belly
  double annotation_probability = 0.5;   // eyes, a hat, a belt after the links
  double capsule_probability = 0.5;      // capsule outline rather than an ellipse
  double box_probability = 0.0;          // box-like outline (mech-bots use 0.6)
  // A drawing rule, not the algorithm's: links that are not neighbours stay this far apart, and
  // the free ends (hand, toe, top of the head) this much farther from other links.
  double clearance_fraction = 0.03;
  double free_end_clearance_fraction = 0.10;
};

struct GeneratedCharacter {
  CharacterKind kind = CharacterKind::human;
  std::vector<Polyline> strokes;            // the links in drawing order, then the annotations
  std::vector<LinkLabel> labels;            // truth per link stroke
  std::vector<LinkLabel> annotation_links;  // truth per annotation: the link it decorates
  // Truth joints of the sketched side: "neck", "shoulder", "elbow", "hip", "knee", "ankle", and the
  // free ends "head_top", "wrist", "toe" (tips of the outlines). A mech-bot has no arm joints.
  std::map<std::string, Vec2> joints;
  double height = 0;       // standing height: ground to the top of the head with bones vertical
  double hip_height = 0;   // hip above the ground standing
  std::string description; // what was drawn, for failure messages
  int link_stroke_count() const { return int(labels.size()); }
};

// A well-drawn character: random pose and proportions, clear of the known failure cases.
GeneratedCharacter generate_character(std::mt19937_64& rng, CharacterKind kind,
                                      const CharacterGeneratorOptions& options = {});

// The paper's known failure cases, which inference must report rather than mislabel.
GeneratedCharacter generate_arms_parallel_case(std::mt19937_64& rng, const CharacterGeneratorOptions& options = {});
GeneratedCharacter generate_hand_on_head_case(std::mt19937_64& rng, const CharacterGeneratorOptions& options = {});

// Building blocks: a closed-ish outline around the segment a-b with the given half-width, drawn
// from a random start point in a random direction (the rng decides). shape: 0 ellipse, 1 capsule,
// 2 box-like.
Polyline link_outline(std::mt19937_64& rng, Vec2 a, Vec2 b, double half_width, int shape, int points,
                      double jitter, double wobble);
// An exact ellipse outline (no noise), counter-clockwise from angle `phase`.
Polyline ellipse_points(Vec2 centre, double semi_major, double semi_minor, double angle, int points,
                        double phase = 0);

// Truth joint error of an inferred skeleton, in fractions of the character's height: per joint
// name of GeneratedCharacter::joints that the skeleton has (sketched side).
std::map<std::string, double> joint_errors(const GeneratedCharacter& truth, const Skeleton& skeleton);

}  // namespace doodle::test
