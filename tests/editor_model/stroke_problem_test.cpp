// Character failures as the editor says them: strokes counted from 1 (the SDK's Diagnostic counts
// from 0, as its JSON paths do), the strokes named so that the canvas can highlight them.
#include "app/model/stroke_problem.hpp"

#include <gtest/gtest.h>

namespace doodle::editor {
namespace {

TEST(StrokeProblem, AStrokesPathIsCountedFromOne) {
  StrokeProblem problem = stroke_problem({"character.strokes[3]", "a second torso (the first is stroke 1)"});
  EXPECT_EQ(problem.text, "Stroke 4: a second torso (the first is stroke 2)");
  EXPECT_EQ(problem.at, 3);
  EXPECT_EQ(problem.strokes, (std::vector<int>{3, 1}));
}

TEST(StrokeProblem, APointOfAStrokeToo) {
  StrokeProblem problem = stroke_problem({"character.strokes[2][5]", "not a finite coordinate"});
  EXPECT_EQ(problem.text, "Stroke 3, point 6: not a finite coordinate");
  EXPECT_EQ(problem.strokes, std::vector<int>{2});
}

TEST(StrokeProblem, ListsOfStrokesInTheMessageAreRenumberedAndNamed) {
  StrokeProblem problem = stroke_problem(
      {"character", "could not identify the links: strokes 1, 2, 3 and 4 join in a loop, so some link touches"});
  EXPECT_EQ(problem.text, "Could not identify the links: strokes 2, 3, 4 and 5 join in a loop, so some link touches");
  EXPECT_EQ(problem.at, -1);
  EXPECT_EQ(problem.strokes, (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(stroke_problem({"character", "(strokes 0 and 4 reach about as low)"}).text,
            "(strokes 1 and 5 reach about as low)");
  EXPECT_EQ(stroke_problem({"character", "stroke 6 is not joined to the rest"}).text,
            "Stroke 7 is not joined to the rest");
}

TEST(StrokeProblem, OtherNumbersAndWordsAreLeftAlone) {
  const char* message = "a human is drawn with 7 link strokes (then any annotations), got 5; strokes and 3 links";
  StrokeProblem problem = stroke_problem({"character.strokes", message});
  EXPECT_EQ(problem.text, "A human is drawn with 7 link strokes (then any annotations), got 5; strokes and 3 links");
  EXPECT_TRUE(problem.strokes.empty());
  // A list ends where the numbers do: "stroke 2 and draw" keeps its "and".
  EXPECT_EQ(stroke_problem({"", "redraw stroke 2 and draw it longer"}).text, "Redraw stroke 3 and draw it longer");
  EXPECT_EQ(stroke_problem({"", "keystrokes 3"}).text, "Keystrokes 3");
}

TEST(StrokeProblem, LocationsThatAreNotAStrokeAreKept) {
  EXPECT_EQ(stroke_problem({"thresholds", "need 0 < waist_fraction < 1"}).text,
            "thresholds: need 0 < waist_fraction < 1");
  StrokeProblem odd = stroke_problem({"character.strokes[2].x", "odd"});
  EXPECT_EQ(odd.text, "character.strokes[2].x: odd");
}

}  // namespace
}  // namespace doodle::editor
