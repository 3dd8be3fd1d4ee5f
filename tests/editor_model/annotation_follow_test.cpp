// The inspector's "follows with a lag" on an annotation (issue 13, item 5): the command sets the
// sketch's character.follow, the skeleton and the animation take it, undo and removing the stroke
// take it away, and the file written keeps it.
#include "app/model/document.hpp"

#include <gtest/gtest.h>

namespace doodle::editor {
namespace {

// A ponytail: a stroke from the back of the preset's head outwards, drawn in Character mode.
void draw_ponytail(Document& document) {
  const Skeleton& preset = *document.scene().character.skeleton;
  Vec2 top = preset.sketched_joints[size_t(JointId::head_top)];
  document.set_mode(EditMode::character);
  document.pen_down(top + Vec2{-0.06, -0.02}, 10);
  for (int k = 1; k <= 12; ++k) document.pen_move(top + Vec2{-0.06 - 0.02 * k, -0.02 - 0.02 * k}, 10 + 0.02 * k);
  document.pen_up(10.4);
}

TEST(AnnotationFollow, TheInspectorsCheckboxMakesAnAnnotationFollow) {
  Document document;
  ASSERT_TRUE(document.scene().character.skeleton) << document.scene().character.status;
  draw_ponytail(document);
  ASSERT_EQ(document.content().sketch.character.strokes.size(), 8u);
  EXPECT_TRUE(document.apply(edit::SetAnnotationFollow{7, true, 90, 5}));
  const auto& follow = document.content().sketch.character.follow;
  ASSERT_EQ(follow.size(), 1u);
  EXPECT_EQ(follow[0], (StrokeFollow{7, 90, 5}));
  const CharacterStages& character = document.scene().character;
  ASSERT_TRUE(character.skeleton) << character.status;
  EXPECT_TRUE(character.skeleton->strokes[7].follows);
  EXPECT_EQ(character.skeleton->strokes[7].stiffness, 90);
  EXPECT_EQ(document.undo_label(), "let stroke 8 follow with a lag");
  // Out of range is clamped; the same again changes nothing.
  EXPECT_TRUE(document.apply(edit::SetAnnotationFollow{7, true, 1e6, 0}));
  EXPECT_EQ(document.content().sketch.character.follow[0],
            (StrokeFollow{7, kFollowStiffnessRange.max, kFollowDampingRange.min}));
  EXPECT_FALSE(document.apply(edit::SetAnnotationFollow{7, true, 1e6, 0}));
  EXPECT_FALSE(document.apply(edit::SetAnnotationFollow{8, true}));
  // The file keeps it.
  auto back = parse_sketch(write_sketch(document.content().sketch));
  ASSERT_TRUE(back) << back.error().text();
  EXPECT_EQ(back->character.follow, document.content().sketch.character.follow);
  // Undo takes it away, step by step; holding it rigid does too.
  ASSERT_TRUE(document.undo());
  ASSERT_TRUE(document.undo());
  EXPECT_TRUE(document.content().sketch.character.follow.empty());
  EXPECT_FALSE(document.scene().character.skeleton->strokes[7].follows);
  ASSERT_TRUE(document.redo());
  EXPECT_TRUE(document.apply(edit::SetAnnotationFollow{7, false}));
  EXPECT_TRUE(document.content().sketch.character.follow.empty());
}

TEST(AnnotationFollow, RemovingTheStrokeRemovesItsFollow) {
  Document document;
  ASSERT_TRUE(document.scene().character.skeleton);
  draw_ponytail(document);
  ASSERT_TRUE(document.apply(edit::SetAnnotationFollow{7, true}));
  ASSERT_TRUE(document.apply(edit::RemoveLastCharacterStroke{}));
  EXPECT_TRUE(document.content().sketch.character.follow.empty()) << "a file naming a stroke it lacks would not load";
  EXPECT_TRUE(parse_sketch(write_sketch(document.content().sketch)));
}

TEST(AnnotationFollow, SwitchingToAKindWithMoreLinksDropsTheFollowOfAStrokeThatBecomesALink) {
  Document document;
  ASSERT_TRUE(document.apply(edit::SetVocabulary{"mechbot", "", true}));
  ASSERT_TRUE(document.scene().character.skeleton) << document.scene().character.status;
  draw_ponytail(document);  // the mech-bot's five links and an annotation, stroke 6
  ASSERT_EQ(document.content().sketch.character.strokes.size(), 6u);
  ASSERT_TRUE(document.apply(edit::SetAnnotationFollow{5, true}));
  // Keeping the strokes, stroke 6 is one of the human's seven links.
  ASSERT_TRUE(document.apply(edit::SetVocabulary{"human", ""}));
  EXPECT_EQ(document.content().sketch.character.strokes.size(), 6u);
  // A follow on a link would make every later load of the file fail at synthesis ("stroke 6 is a link").
  EXPECT_TRUE(document.content().sketch.character.follow.empty());
  ASSERT_TRUE(document.undo());
  EXPECT_EQ(document.content().sketch.character.follow.size(), 1u) << "undo gives the follow back with the mech-bot";
}

}  // namespace
}  // namespace doodle::editor
