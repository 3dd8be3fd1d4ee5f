// Stage 4 and the whole of character inference: bones, the reference pose, strokes in bone
// frames, annotations, the JSON of `doodle character --json`, and the input errors.
#include <doodle/character.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "character_generator.hpp"

namespace doodle {
namespace {

Polyline link_around(Vec2 a, Vec2 b, double half_width, double past_a, double past_b) {
  Vec2 d = glm::normalize(b - a);
  Vec2 from = a - past_a * d, to = b + past_b * d;
  return test::ellipse_points(0.5 * (from + to), 0.5 * glm::length(to - from), half_width, std::atan2(d.y, d.x), 60, 0.7);
}

// A tidy human, drawn facing +x with the arm raised forward, in a made-up stroke order.
struct TidyHuman {
  Vec2 hip{0.3, 0.95}, neck{0.3, 1.55}, head_top{0.32, 1.80}, shoulder{0.3, 1.45}, elbow{0.55, 1.30},
      wrist{0.79, 1.39}, knee{0.32, 0.52}, ankle{0.30, 0.11}, toe{0.50, 0.11};
  std::vector<Polyline> strokes;
  std::vector<LinkLabel> labels;
  TidyHuman() {
    auto add = [&](LinkLabel label, Polyline outline) {
      strokes.push_back(std::move(outline));
      labels.push_back(label);
    };
    add(LinkLabel::upper_leg, link_around(hip, knee, 0.075, 0.03, 0.02));
    add(LinkLabel::head, link_around(neck, head_top, 0.09, 0.02, 0.0));
    add(LinkLabel::foot, link_around(ankle - Vec2{0.07, 0}, toe, 0.05, 0.0, 0.0));
    add(LinkLabel::torso, link_around(hip, neck, 0.13, 0.03, 0.02));
    add(LinkLabel::lower_arm, link_around(elbow, wrist, 0.04, 0.02, 0.0));
    add(LinkLabel::lower_leg, link_around(knee, ankle, 0.06, 0.02, 0.02));
    add(LinkLabel::upper_arm, link_around(shoulder, elbow, 0.045, 0.03, 0.02));
  }
};

double distance(Vec2 a, Vec2 b) { return glm::length(a - b); }

TEST(InferSkeleton, ATidyHumanGetsItsLabelsJointsAndBones) {
  TidyHuman h;
  auto skeleton = infer_skeleton(CharacterKind::human, h.strokes);
  ASSERT_TRUE(skeleton) << skeleton.error().text();
  EXPECT_EQ(skeleton->link_labels, h.labels);
  const auto& at = skeleton->sketched_joints;
  EXPECT_LT(distance(at[size_t(JointId::hip)], h.hip), 0.02);
  EXPECT_LT(distance(at[size_t(JointId::neck)], h.neck), 0.02);
  EXPECT_LT(distance(at[size_t(JointId::right_shoulder)], h.shoulder), 0.02);
  EXPECT_LT(distance(at[size_t(JointId::right_elbow)], h.elbow), 0.02);
  EXPECT_LT(distance(at[size_t(JointId::right_knee)], h.knee), 0.02);
  EXPECT_LT(distance(at[size_t(JointId::right_ankle)], h.ankle), 0.02);
  EXPECT_LT(distance(at[size_t(JointId::head_top)], h.head_top), 0.02);
  EXPECT_LT(distance(at[size_t(JointId::right_wrist)], h.wrist), 0.02);
  EXPECT_LT(distance(at[size_t(JointId::right_toe)], h.toe), 0.02);

  // Every joint but the hip ends exactly one bone, parents come before children.
  for (size_t id = 1; id < size_t(JointId::count); ++id) {
    JointId joint = JointId(id);
    bool is_shoulder = joint == JointId::right_shoulder || joint == JointId::left_shoulder;
    EXPECT_EQ(skeleton->bone_of(joint) >= 0, !is_shoulder) << to_string(joint);
    EXPECT_TRUE(skeleton->has_joint[id]) << to_string(joint);
  }
  EXPECT_EQ(skeleton->bone_of(JointId::hip), -1);
  EXPECT_EQ(left_twin(JointId::hip), JointId::count);
  EXPECT_EQ(left_twin(JointId::right_shoulder), JointId::left_shoulder);
  for (size_t b = 0; b < skeleton->bones.size(); ++b) EXPECT_LT(skeleton->bones[b].parent, int(b));
  // The torso's internal joints sit at their fractions; the arm hangs from the upper back.
  CharacterThresholds t;
  EXPECT_LT(distance(at[size_t(JointId::waist)], at[size_t(JointId::hip)] + t.waist_fraction * (at[size_t(JointId::neck)] - at[size_t(JointId::hip)])), 1e-9);
  const Bone& upper_arm = skeleton->bones[size_t(skeleton->bone_of(JointId::right_elbow))];
  EXPECT_EQ(skeleton->bones[size_t(upper_arm.parent)].end, JointId::neck) << "shoulder in the top third";
  EXPECT_GT(upper_arm.attach_fraction, 0.0);
  EXPECT_LT(upper_arm.attach_fraction, 1.0);
  // Left limbs copy the right ones.
  for (auto [right, left] : {std::pair{JointId::right_elbow, JointId::left_elbow}, {JointId::right_wrist, JointId::left_wrist},
                             {JointId::right_knee, JointId::left_knee}, {JointId::right_toe, JointId::left_toe}}) {
    const Bone& r = skeleton->bones[size_t(skeleton->bone_of(right))];
    const Bone& l = skeleton->bones[size_t(skeleton->bone_of(left))];
    EXPECT_DOUBLE_EQ(r.length, l.length) << to_string(left);
    EXPECT_EQ(r.link, l.link);
  }
}

// The tidy human with its arm bent away from the body and the hand back on the torso, well below
// the shoulder: the hand-torso contact closes a loop that labelling may leave out.
TEST(InferSkeleton, AForearmBentBackOntoTheTorsoIsStillAnArm) {
  TidyHuman h;
  for (size_t k = 0; k < h.strokes.size(); ++k) {
    if (h.labels[k] == LinkLabel::upper_arm) h.strokes[k] = link_around(h.shoulder, {0.58, 1.24}, 0.045, 0.03, 0.02);
    if (h.labels[k] == LinkLabel::lower_arm) h.strokes[k] = link_around({0.58, 1.24}, {0.40, 1.08}, 0.04, 0.02, 0.03);
  }
  auto skeleton = infer_skeleton(CharacterKind::human, h.strokes);
  ASSERT_TRUE(skeleton) << skeleton.error().text();
  EXPECT_EQ(skeleton->link_labels, h.labels);
  EXPECT_LT(distance(skeleton->sketched_joints[size_t(JointId::right_shoulder)], h.shoulder), 0.04);
  EXPECT_LT(distance(skeleton->sketched_joints[size_t(JointId::right_elbow)], {0.58, 1.24}), 0.04);
}

// The same contact with the arm lying along the torso (the paper's failure case) is refused, and
// so is a hand on the torso that is not clearly below the shoulder.
TEST(InferSkeleton, AnArmAlongTheTorsoOrAHandBesideTheShoulderIsRefused) {
  TidyHuman along;
  for (size_t k = 0; k < along.strokes.size(); ++k) {
    if (along.labels[k] == LinkLabel::upper_arm) along.strokes[k] = link_around(along.shoulder, {0.33, 1.18}, 0.045, 0.03, 0.02);
    if (along.labels[k] == LinkLabel::lower_arm) along.strokes[k] = link_around({0.33, 1.18}, {0.36, 0.92}, 0.04, 0.02, 0.0);
  }
  EXPECT_FALSE(infer_skeleton(CharacterKind::human, along.strokes));
  CharacterThresholds strict;
  strict.hand_rest_fraction = 0.9;  // the hand would have to touch below the hip
  TidyHuman bent;
  for (size_t k = 0; k < bent.strokes.size(); ++k) {
    if (bent.labels[k] == LinkLabel::upper_arm) bent.strokes[k] = link_around(bent.shoulder, {0.58, 1.24}, 0.045, 0.03, 0.02);
    if (bent.labels[k] == LinkLabel::lower_arm) bent.strokes[k] = link_around({0.58, 1.24}, {0.40, 1.08}, 0.04, 0.02, 0.03);
  }
  EXPECT_FALSE(infer_skeleton(CharacterKind::human, bent.strokes, strict));
}

TEST(InferSkeleton, TheSketchedPoseReproducesTheSketchedJointsAndStrokes) {
  TidyHuman h;
  auto skeleton = infer_skeleton(CharacterKind::human, h.strokes);
  ASSERT_TRUE(skeleton);
  Pose as_drawn;
  as_drawn.hip = skeleton->sketched_joints[size_t(JointId::hip)];
  for (const Bone& bone : skeleton->bones) as_drawn.world_angles.push_back(bone.sketched_angle);
  auto positions = joint_positions(*skeleton, as_drawn);
  for (size_t id = 0; id < size_t(JointId::count); ++id)
    EXPECT_LT(distance(positions[id], skeleton->sketched_joints[id]), 1e-9) << to_string(JointId(id));
  ASSERT_EQ(skeleton->strokes.size(), h.strokes.size());
  for (const BoundStroke& bound : skeleton->strokes) {
    Polyline world = stroke_in_pose(*skeleton, as_drawn, bound);
    ASSERT_EQ(world.size(), h.strokes[size_t(bound.stroke)].size());
    for (size_t k = 0; k < world.size(); ++k) EXPECT_LT(distance(world[k], h.strokes[size_t(bound.stroke)][k]), 1e-9);
  }
}

TEST(InferSkeleton, TheReferencePoseStandsUprightOnTheGround) {
  TidyHuman h;
  auto skeleton = infer_skeleton(CharacterKind::human, h.strokes);
  ASSERT_TRUE(skeleton);
  Pose standing = reference_pose(*skeleton);
  auto at = joint_positions(*skeleton, standing);
  for (const Bone& bone : skeleton->bones) {
    bool foot = bone.end == JointId::right_ball || bone.end == JointId::right_toe || bone.end == JointId::left_ball ||
                bone.end == JointId::left_toe;
    bool up = bone.end == JointId::waist || bone.end == JointId::upper_back || bone.end == JointId::neck ||
              bone.end == JointId::head_top;
    EXPECT_NEAR(bone.reference_angle, foot ? 0.0 : up ? kPi / 2 : -kPi / 2, 1e-12) << to_string(bone.end);
  }
  EXPECT_NEAR(at[size_t(JointId::right_ankle)].x, 0.0, 1e-12);
  EXPECT_GT(at[size_t(JointId::right_toe)].x, 0.1) << "feet point forward";
  EXPECT_NEAR(at[size_t(JointId::hip)].y, skeleton->hip_height, 1e-12);
  EXPECT_NEAR(skeleton->hip_height - at[size_t(JointId::right_ankle)].y, skeleton->leg_length, 1e-9);
  // The lowest point of the foot outline touches the ground; the head outline's top is the height.
  double lowest = std::numeric_limits<double>::infinity(), highest = -lowest;
  for (const BoundStroke& bound : skeleton->strokes) {
    Polyline world = stroke_in_pose(*skeleton, standing, bound);
    for (Vec2 p : world) {
      if (skeleton->link_labels[size_t(bound.stroke)] == LinkLabel::foot) lowest = std::min(lowest, p.y);
      if (skeleton->link_labels[size_t(bound.stroke)] == LinkLabel::head) highest = std::max(highest, p.y);
    }
  }
  EXPECT_NEAR(lowest, 0.0, 1e-9);
  EXPECT_NEAR(highest, skeleton->height, 1e-9);
  // Drawn standing on y = 0.06 with a 5 cm thick half-foot: about as tall standing as drawn.
  EXPECT_NEAR(skeleton->height, 1.80 - 0.06, 0.04);
  EXPECT_NEAR(skeleton->leg_length, 0.84, 0.03);
}

TEST(InferSkeleton, AnnotationsBindToTheLinkTheyAreDrawnOn) {
  TidyHuman h;
  std::vector<Polyline> strokes = h.strokes;
  strokes.push_back(test::ellipse_points({0.36, 1.70}, 0.012, 0.01, 0, 10));                  // eye
  strokes.push_back({{0.20, 1.80}, {0.44, 1.80}, {0.38, 1.88}, {0.26, 1.88}, {0.20, 1.80}});  // hat
  strokes.push_back({{0.16, 1.10}, {0.30, 1.11}, {0.44, 1.10}});                              // belt
  strokes.push_back({{0.52, 0.09}, {0.56, 0.12}});                                            // toe cap
  auto skeleton = infer_skeleton(CharacterKind::human, strokes);
  ASSERT_TRUE(skeleton) << skeleton.error().text();
  ASSERT_EQ(skeleton->annotation_links.size(), 4u);
  auto label_of = [&](size_t k) { return skeleton->link_labels[size_t(skeleton->annotation_links[k])]; };
  EXPECT_EQ(label_of(0), LinkLabel::head);
  EXPECT_EQ(label_of(1), LinkLabel::head);
  EXPECT_EQ(label_of(2), LinkLabel::torso);
  EXPECT_EQ(label_of(3), LinkLabel::foot);
  const BoundStroke& hat = skeleton->strokes[8];
  EXPECT_FALSE(hat.is_link);
  EXPECT_EQ(hat.stroke, 8);
  EXPECT_EQ(skeleton->bones[size_t(hat.bone)].end, JointId::head_top);
}

TEST(InferSkeleton, AMechbotHasNoArmsAndAChainOfBones) {
  auto rng = std::mt19937_64(5);
  test::GeneratedCharacter bot = test::generate_character(rng, CharacterKind::mechbot);
  auto skeleton = infer_skeleton(CharacterKind::mechbot, bot.strokes);
  ASSERT_TRUE(skeleton) << skeleton.error().text();
  EXPECT_EQ(skeleton->kind, CharacterKind::mechbot);
  EXPECT_EQ(skeleton->link_labels, bot.labels);
  EXPECT_EQ(skeleton->bone_of(JointId::right_elbow), -1);
  EXPECT_FALSE(skeleton->has_joint[size_t(JointId::right_shoulder)]);
  EXPECT_GE(skeleton->bone_of(JointId::left_toe), 0);
  nlohmann::json json = skeleton_to_json(*skeleton);
  EXPECT_EQ(json["kind"], "mechbot");
  EXPECT_FALSE(json["joints"].contains("shoulder"));
  EXPECT_FALSE(json["joints"].contains("elbow"));
  for (const char* name : {"neck", "hip", "knee", "ankle"}) EXPECT_TRUE(json["joints"].contains(name)) << name;
}

TEST(SkeletonJson, HasTheContractShape) {
  TidyHuman h;
  std::vector<Polyline> strokes = h.strokes;
  strokes.push_back(test::ellipse_points({0.36, 1.70}, 0.012, 0.01, 0, 10));
  auto skeleton = infer_skeleton(CharacterKind::human, strokes);
  ASSERT_TRUE(skeleton);
  nlohmann::json json = skeleton_to_json(*skeleton);
  EXPECT_EQ(json["kind"], "human");
  ASSERT_EQ(json["links"].size(), 7u);
  for (size_t i = 0; i < 7; ++i) {
    EXPECT_EQ(json["links"][i]["stroke"], i);
    EXPECT_EQ(json["links"][i]["label"], to_string(h.labels[i]));
  }
  for (const char* name : {"neck", "shoulder", "elbow", "hip", "knee", "ankle"}) {
    ASSERT_TRUE(json["joints"].contains(name)) << name;
    ASSERT_TRUE(json["joints"][name].is_array() && json["joints"][name].size() == 2) << name;
  }
  EXPECT_NEAR(json["joints"]["hip"][0].get<double>(), h.hip.x, 0.02);
  EXPECT_NEAR(json["joints"]["hip"][1].get<double>(), h.hip.y, 0.02);
  ASSERT_EQ(json["annotations"].size(), 1u);
  EXPECT_EQ(json["annotations"][0]["stroke"], 7);
  EXPECT_EQ(json["annotations"][0]["link"], "head");
  EXPECT_TRUE(json["height"].is_number());
  EXPECT_TRUE(json["leg_length"].is_number());
  EXPECT_TRUE(json["bones"].is_array());
}

TEST(InferSkeleton, InputErrorsSayWhereAndWhat) {
  TidyHuman h;
  std::vector<Polyline> five(h.strokes.begin(), h.strokes.begin() + 5);
  auto too_few = infer_skeleton(CharacterKind::human, five);
  ASSERT_FALSE(too_few);
  EXPECT_NE(too_few.error().message.find("7 link strokes"), std::string::npos) << too_few.error().text();
  EXPECT_NE(too_few.error().message.find("got 5"), std::string::npos) << too_few.error().text();

  std::vector<Polyline> broken = h.strokes;
  broken[2][5].y = std::numeric_limits<double>::quiet_NaN();
  auto nan = infer_skeleton(CharacterKind::human, broken);
  ASSERT_FALSE(nan);
  EXPECT_EQ(nan.error().where, "character.strokes[2][5]");

  broken = h.strokes;
  broken[4] = {{0, 0}, {1, 1}};
  auto short_link = infer_skeleton(CharacterKind::human, broken);
  ASSERT_FALSE(short_link);
  EXPECT_EQ(short_link.error().where, "character.strokes[4]");

  broken = h.strokes;
  broken[3] = Polyline(5, Vec2{0.3, 1.2});
  auto dot = infer_skeleton(CharacterKind::human, broken);
  ASSERT_FALSE(dot);
  EXPECT_EQ(dot.error().where, "character.strokes[3]");

  broken = h.strokes;
  broken.push_back({});
  auto empty_note = infer_skeleton(CharacterKind::human, broken);
  ASSERT_FALSE(empty_note);
  EXPECT_EQ(empty_note.error().where, "character.strokes[7]");
}

TEST(InferSkeleton, HostileCoordinatesFailOrSucceedButNeverCrash) {
  // Everything drawn at one place, huge coordinates, a zig-zag: a result, whatever it is.
  auto rng = std::mt19937_64(11);
  for (int n = 0; n < 20; ++n) {
    std::vector<Polyline> strokes(7);
    for (Polyline& s : strokes)
      for (int k = 0; k < 5; ++k)
        s.push_back({std::uniform_real_distribution<double>(-1e5, 1e5)(rng), std::uniform_real_distribution<double>(-1, 1)(rng)});
    auto result = infer_skeleton(CharacterKind::human, strokes);
    if (result) {
      EXPECT_EQ(result->link_labels.size(), 7u);
    }
  }
}

}  // namespace
}  // namespace doodle
