// A complete character keeps its links when more is drawn on it (issue 15, item 2): a stroke on
// the preset is an annotation bound to the nearest link, as the paper does, not a new sketch;
// switching a sketched human to the mech-bot vocabulary says first what will happen and can
// take the mech-bot preset in the same step.
#include "app/model/document.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "character_generator.hpp"
#include "test_support.hpp"

namespace doodle::editor {
namespace {

// A small closed circle (an eye) around `centre`, drawn with the pen from wall time `wall`.
void draw_circle(Document& document, Vec2 centre, double radius, double wall) {
  document.pen_down({centre.x + radius, centre.y}, wall);
  for (int k = 1; k <= 16; ++k) {
    double a = 2 * kPi * k / 16;
    document.pen_move({centre.x + radius * std::cos(a), centre.y + radius * std::sin(a)}, wall + 0.01 * k);
  }
  document.pen_up(wall + 0.2);
}

int link_labelled(const Skeleton& skeleton, LinkLabel label) {
  for (size_t i = 0; i < skeleton.link_labels.size(); ++i)
    if (skeleton.link_labels[i] == label) return int(i);
  return -1;
}

TEST(CharacterAnnotation, AStrokeOnThePresetIsAnAnnotationOfItsHead) {
  Document document;
  ASSERT_TRUE(document.scene().character.skeleton) << document.scene().character.status;
  const Skeleton preset = *document.scene().character.skeleton;
  // The eye: inside the head, a little in front of the line from the neck to the top of the head.
  Vec2 neck = preset.sketched_joints[size_t(JointId::neck)], top = preset.sketched_joints[size_t(JointId::head_top)];
  Vec2 eye = neck + (top - neck) * 0.6 + Vec2{0.03, 0};
  document.set_mode(EditMode::character);
  draw_circle(document, eye, 0.015, 10);

  const CharacterStages& character = document.scene().character;
  ASSERT_TRUE(character.skeleton) << "the preset is kept: " << character.status;
  EXPECT_FALSE(character.failed);
  EXPECT_EQ(character.links_drawn(), 7) << "not a new '1 of 7 links' sketch";
  ASSERT_EQ(character.skeleton->annotation_links.size(), 1u);
  EXPECT_EQ(character.skeleton->annotation_links[0], link_labelled(*character.skeleton, LinkLabel::head))
      << "bound to the nearest link, the head";
  EXPECT_NE(character.status.find("1 annotation"), std::string::npos) << character.status;
  // Same character as the preset: same legs, so the same jump line.
  EXPECT_NEAR(character.skeleton->leg_length, preset.leg_length, 1e-9);
  // The file holds the preset's links and then the eye, as doodle character reads them.
  EXPECT_EQ(document.content().sketch.character.strokes.size(), 8u);
  // Motion mode has the character to animate.
  document.set_mode(EditMode::motion);
  Pose pose;
  EXPECT_TRUE(document.current_pose(pose));
  // One undo step brings back the preset itself.
  EXPECT_EQ(document.undo_label(), "draw a character stroke");
  ASSERT_TRUE(document.undo());
  EXPECT_EQ(document.content().sketch.character.preset, "human");
  EXPECT_TRUE(document.content().sketch.character.strokes.empty());
}

TEST(CharacterAnnotation, TheStatusOnThePresetSaysStrokesBecomeAnnotations) {
  Document document;
  EXPECT_NE(document.scene().character.status.find("annotations"), std::string::npos)
      << document.scene().character.status;
  EXPECT_NE(document.scene().character.status.find("Redraw character"), std::string::npos)
      << document.scene().character.status;
}

// A sketched human (the test generator's), drawn as character strokes.
void use_sketched_human(Document& document) {
  auto rng = test::seeded_rng(5);
  test::CharacterGeneratorOptions options;
  options.annotation_probability = 0;
  auto human = test::generate_character(rng, CharacterKind::human, options);
  document.apply(edit::RedrawCharacter{});
  for (int i = 0; i < human.link_stroke_count(); ++i) {
    TimedStroke stroke;
    for (const auto& p : human.strokes[size_t(i)]) stroke.push_back({p.x, p.y, 0});
    document.apply(edit::AddCharacterStroke{stroke});
  }
}

TEST(VocabularySwitch, ASketchedHumanToTheMechBotSaysWhatWillHappen) {
  Document document;
  use_sketched_human(document);
  ASSERT_TRUE(document.scene().character.skeleton) << document.scene().character.status;
  std::string warning = document.vocabulary_switch_warning("mechbot");
  EXPECT_NE(warning.find("drawn as a human (7 links)"), std::string::npos) << warning;
  EXPECT_NE(warning.find("5 links"), std::string::npos) << warning;
  EXPECT_NE(warning.find("mechbot preset"), std::string::npos) << warning;
  // Nothing to say where nothing is lost: the same vocabulary, or a preset (it follows).
  EXPECT_EQ(document.vocabulary_switch_warning("human"), "");
  Document preset;
  EXPECT_EQ(preset.vocabulary_switch_warning("mechbot"), "");
}

TEST(VocabularySwitch, TheSwitchCanTakeThePresetInOneUndoStep) {
  Document document;
  use_sketched_human(document);
  const DocumentContent sketched = document.content();
  ASSERT_TRUE(document.apply(edit::SetVocabulary{"mechbot", "", true}));
  EXPECT_EQ(document.content().sketch.vocabulary, "mechbot");
  EXPECT_EQ(document.content().sketch.character.preset, "mechbot");
  ASSERT_TRUE(document.scene().character.skeleton) << document.scene().character.status;
  EXPECT_EQ(document.scene().character.skeleton->kind, CharacterKind::mechbot);
  ASSERT_TRUE(document.undo());
  EXPECT_EQ(document.content(), sketched) << "one undo gives back the human and its strokes";
  // Keeping the strokes: the vocabulary changes, the strokes stay (and make no mech-bot).
  ASSERT_TRUE(document.apply(edit::SetVocabulary{"mechbot", ""}));
  EXPECT_EQ(document.content().sketch.character.strokes, sketched.sketch.character.strokes);
  EXPECT_FALSE(document.scene().character.skeleton);
}

}  // namespace
}  // namespace doodle::editor
