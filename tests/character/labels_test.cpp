// Stage 3 of character inference: labels from hand-built joint graphs, and the messages of the
// graphs that are not a figure.
#include <doodle/character.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace doodle {
namespace {

LinkJoint joint(int a, int b) { return LinkJoint{{0, 0}, std::min(a, b), std::max(a, b)}; }

// Axes of a link lying between two heights (for the mech-bot's which-end-is-down rule).
LinkAxes axes_between(double low, double high) {
  LinkAxes a;
  a.mean = {0, 0.5 * (low + high)};
  a.major = {0, 1};
  a.minor = {-1, 0};
  a.major_min = -0.5 * (high - low);
  a.major_max = 0.5 * (high - low);
  a.minor_min = -0.05;
  a.minor_max = 0.05;
  return a;
}

std::vector<LinkAxes> some_axes(int n) { return std::vector<LinkAxes>(size_t(n), axes_between(0, 1)); }

// Stroke order 0..6: foot, lower_arm, torso, head, upper_leg, upper_arm, lower_leg.
std::vector<LinkJoint> shuffled_human() {
  return {joint(3, 2), joint(2, 5), joint(5, 1), joint(2, 4), joint(4, 6), joint(6, 0)};
}

TEST(LabelLinks, AHumanTreeIsLabelledFromConnectivityAlone) {
  auto labels = label_links(CharacterKind::human, 7, shuffled_human(), some_axes(7));
  ASSERT_TRUE(labels) << labels.error().text();
  std::vector<LinkLabel> expected = {LinkLabel::foot,      LinkLabel::lower_arm, LinkLabel::torso,
                                     LinkLabel::head,      LinkLabel::upper_leg, LinkLabel::upper_arm,
                                     LinkLabel::lower_leg};
  EXPECT_EQ(*labels, expected);
}

TEST(LabelLinks, ALoopIsRefusedNamingItsStrokesAndWhatToRedraw) {
  auto joints = shuffled_human();
  joints.push_back(joint(1, 3));  // the hand touches the head
  auto labels = label_links(CharacterKind::human, 7, joints, some_axes(7));
  ASSERT_FALSE(labels);
  const std::string& message = labels.error().message;
  EXPECT_NE(message.find("loop"), std::string::npos) << message;
  EXPECT_NE(message.find("1, 2, 3 and 5"), std::string::npos) << message;
  EXPECT_NE(message.find("redraw"), std::string::npos) << message;
}

TEST(LabelLinks, NoLinkWithThreeJointsMeansNoTorso) {
  // A chain of seven: the arm hangs from the head instead of the torso.
  std::vector<LinkJoint> chain = {joint(0, 1), joint(1, 2), joint(2, 3), joint(3, 4), joint(4, 5), joint(5, 6)};
  auto labels = label_links(CharacterKind::human, 7, chain, some_axes(7));
  ASSERT_FALSE(labels);
  EXPECT_NE(labels.error().message.find("torso"), std::string::npos) << labels.error().text();
}

TEST(LabelLinks, WrongChainLengthsSayWhatWasExpected) {
  // Torso 0 with branches of 1 (link 1), 1 (link 2) and 4 (links 3-6).
  std::vector<LinkJoint> joints = {joint(0, 1), joint(0, 2), joint(0, 3), joint(3, 4), joint(4, 5), joint(5, 6)};
  auto labels = label_links(CharacterKind::human, 7, joints, some_axes(7));
  ASSERT_FALSE(labels);
  EXPECT_EQ(labels.error().where, "character.strokes[0]");
  EXPECT_NE(labels.error().message.find("1, 1 and 4"), std::string::npos) << labels.error().text();
}

TEST(LabelLinks, TwoJunctionsAreRefused) {
  std::vector<LinkJoint> joints = {joint(0, 1), joint(0, 2), joint(0, 3), joint(3, 4), joint(3, 5), joint(5, 6)};
  auto labels = label_links(CharacterKind::human, 7, joints, some_axes(7));
  ASSERT_FALSE(labels);
  EXPECT_NE(labels.error().message.find("0 and 3"), std::string::npos) << labels.error().text();
}

TEST(LabelLinks, ALinkJoinedToNothingIsNamed) {
  std::vector<LinkJoint> joints = {joint(0, 1), joint(0, 2), joint(2, 3), joint(0, 4), joint(4, 5)};
  auto labels = label_links(CharacterKind::human, 7, joints, some_axes(7));
  ASSERT_FALSE(labels);
  EXPECT_NE(labels.error().message.find("stroke 6 is not joined"), std::string::npos) << labels.error().text();
}

TEST(LabelLinks, LinksThatTouchNothingAreRefused) {
  auto labels = label_links(CharacterKind::human, 7, {}, some_axes(7));
  ASSERT_FALSE(labels);
  EXPECT_NE(labels.error().message.find("no two links touch"), std::string::npos) << labels.error().text();
}

TEST(LabelLinks, TheWrongNumberOfLinksSaysHowManyAreExpected) {
  auto labels = label_links(CharacterKind::human, 5, {}, some_axes(5));
  ASSERT_FALSE(labels);
  EXPECT_NE(labels.error().message.find("7 links"), std::string::npos) << labels.error().text();
  auto bot = label_links(CharacterKind::mechbot, 7, shuffled_human(), some_axes(7));
  ASSERT_FALSE(bot);
  EXPECT_NE(bot.error().message.find("5 links"), std::string::npos) << bot.error().text();
}

TEST(LabelLinks, AMechbotChainHasItsFootAtTheLowerEnd) {
  // Chain 3 - 0 - 4 - 1 - 2 drawn standing: link 2 is on the ground, link 3 on top.
  std::vector<LinkJoint> joints = {joint(3, 0), joint(0, 4), joint(4, 1), joint(1, 2)};
  std::vector<LinkAxes> axes = {axes_between(0.8, 1.1), axes_between(0.05, 0.45), axes_between(0.0, 0.1),
                                axes_between(1.1, 1.4), axes_between(0.45, 0.8)};
  auto labels = label_links(CharacterKind::mechbot, 5, joints, axes);
  ASSERT_TRUE(labels) << labels.error().text();
  std::vector<LinkLabel> expected = {LinkLabel::torso, LinkLabel::lower_leg, LinkLabel::foot, LinkLabel::head,
                                     LinkLabel::upper_leg};
  EXPECT_EQ(*labels, expected);
  // Upside down it is labelled the other way round: the rule is "the foot is the lower end".
  std::vector<LinkAxes> flipped;
  for (const LinkAxes& a : axes) flipped.push_back(axes_between(1.4 - a.mean.y - 0.5 * a.length(), 1.4 - a.mean.y + 0.5 * a.length()));
  auto upside_down = label_links(CharacterKind::mechbot, 5, joints, flipped);
  ASSERT_TRUE(upside_down);
  EXPECT_EQ((*upside_down)[2], LinkLabel::head);
  EXPECT_EQ((*upside_down)[3], LinkLabel::foot);
}

TEST(LabelLinks, AMechbotLyingDownIsRefused) {
  std::vector<LinkJoint> joints = {joint(0, 1), joint(1, 2), joint(2, 3), joint(3, 4)};
  auto labels = label_links(CharacterKind::mechbot, 5, joints, some_axes(5));
  ASSERT_FALSE(labels);
  EXPECT_NE(labels.error().message.find("head from its foot"), std::string::npos) << labels.error().text();
}

TEST(LabelLinks, AMechbotWithABranchIsRefused) {
  std::vector<LinkJoint> joints = {joint(0, 1), joint(1, 2), joint(1, 3), joint(3, 4)};
  auto labels = label_links(CharacterKind::mechbot, 5, joints, some_axes(5));
  ASSERT_FALSE(labels);
  EXPECT_EQ(labels.error().where, "character.strokes[1]");
}

TEST(LabelLinks, AJointNamingAMissingLinkIsAnErrorNotACrash) {
  std::vector<LinkJoint> joints = shuffled_human();
  joints.push_back(LinkJoint{{0, 0}, 2, 9});
  EXPECT_FALSE(label_links(CharacterKind::human, 7, joints, some_axes(7)));
}

}  // namespace
}  // namespace doodle
