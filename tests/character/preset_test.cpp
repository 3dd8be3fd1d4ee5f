// The preset characters (vocabularies/<name>/character.json) go through the same inference as a
// sketch and give docs/contract.md's sizes: the human 0.90 m at the hip, 0.84 m of leg, 1.75 m tall.
#include <doodle/character.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <vector>

#include "test_support.hpp"

namespace doodle {
namespace {

std::vector<Polyline> preset_strokes(const std::string& name) {
  std::ifstream in(test::source_path("vocabularies/" + name + "/character.json"));
  EXPECT_TRUE(in.good()) << name;
  nlohmann::json json = nlohmann::json::parse(in);
  std::vector<Polyline> strokes;
  for (const auto& stroke : json.at("strokes")) {
    Polyline points;
    for (const auto& p : stroke) points.push_back({p.at(0).get<double>(), p.at(1).get<double>()});
    strokes.push_back(points);
  }
  return strokes;
}

TEST(PresetCharacters, TheHumanIsInferredWithContractSizes) {
  std::vector<Polyline> strokes = preset_strokes("human");
  ASSERT_EQ(strokes.size(), 7u);
  for (const Polyline& s : strokes) {
    EXPECT_GE(s.size(), 40u);
    EXPECT_LE(s.size(), 80u);
  }
  auto skeleton = infer_skeleton(CharacterKind::human, strokes);
  ASSERT_TRUE(skeleton) << skeleton.error().text();
  std::vector<LinkLabel> expected = {LinkLabel::head,      LinkLabel::torso,     LinkLabel::upper_arm,
                                     LinkLabel::lower_arm, LinkLabel::upper_leg, LinkLabel::lower_leg,
                                     LinkLabel::foot};
  EXPECT_EQ(skeleton->link_labels, expected);
  EXPECT_NEAR(skeleton->hip_height, 0.90, 0.01);
  EXPECT_NEAR(skeleton->leg_length, 0.84, 0.01);
  EXPECT_NEAR(skeleton->height, 1.75, 0.02);
  // Drawn standing on the ground: the reference pose hardly moves the hip.
  EXPECT_NEAR(skeleton->sketched_joints[size_t(JointId::hip)].y, 0.90, 0.01);
  EXPECT_NEAR(skeleton->sketched_joints[size_t(JointId::hip)].x, 0.0, 0.01);
  EXPECT_GT(skeleton->sketched_joints[size_t(JointId::right_toe)].x, 0.15) << "faces +x";
  std::printf("[ preset   ] human: hip %.3f m, leg %.3f m, height %.3f m\n", skeleton->hip_height, skeleton->leg_length,
              skeleton->height);
}

TEST(PresetCharacters, TheMechbotIsInferredAboutOnePointFourMetresTall) {
  std::vector<Polyline> strokes = preset_strokes("mechbot");
  ASSERT_EQ(strokes.size(), 5u);
  auto skeleton = infer_skeleton(CharacterKind::mechbot, strokes);
  ASSERT_TRUE(skeleton) << skeleton.error().text();
  std::vector<LinkLabel> expected = {LinkLabel::head, LinkLabel::torso, LinkLabel::upper_leg, LinkLabel::lower_leg,
                                     LinkLabel::foot};
  EXPECT_EQ(skeleton->link_labels, expected);
  EXPECT_NEAR(skeleton->height, 1.4, 0.06);
  // The knee is drawn behind the hip and the ankle: it bends backwards.
  const auto& at = skeleton->sketched_joints;
  EXPECT_LT(at[size_t(JointId::right_knee)].x, at[size_t(JointId::hip)].x - 0.05);
  EXPECT_LT(at[size_t(JointId::right_knee)].x, at[size_t(JointId::right_ankle)].x - 0.05);
  std::printf("[ preset   ] mechbot: hip %.3f m, leg %.3f m, height %.3f m\n", skeleton->hip_height,
              skeleton->leg_length, skeleton->height);
}

TEST(PresetCharacters, AHumanPresetReadAsAMechbotSaysHowManyLinksAreExpected) {
  auto skeleton = infer_skeleton(CharacterKind::human, preset_strokes("mechbot"));
  ASSERT_FALSE(skeleton);
  EXPECT_NE(skeleton.error().message.find("7 link strokes"), std::string::npos) << skeleton.error().text();
}

}  // namespace
}  // namespace doodle
