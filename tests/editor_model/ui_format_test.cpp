// Inspector and timeline agree (issue 15 item 6), headless: one formatting of numbers and names
// for the whole editor, the why line and the apex row give the same alpha, the live clock stops at
// the motion's end, and Clear motion leaves no gesture selected.
#include "app/model/ui_format.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "app/model/document.hpp"
#include "drawn_steps.hpp"

namespace doodle::editor {
namespace {

TEST(UiFormat, NumbersHaveTwoDecimalsAndSmallOnesTwoDigits) {
  EXPECT_EQ(ui_number(0.816748), "0.82");
  EXPECT_EQ(ui_number(6.2), "6.20");
  EXPECT_EQ(ui_number(-1.5), "-1.50");
  EXPECT_EQ(ui_number(-0.0001), "-0.0001");
  EXPECT_EQ(ui_number(0.042), "0.042") << "a small value does not read as zero";
  EXPECT_EQ(ui_number(0), "0.00");
  EXPECT_EQ(ui_seconds(0.816748), "0.82 s");
}

TEST(UiFormat, ReasonsAreRoundedTheSameWayWithWordsAndCountsKept) {
  EXPECT_EQ(readable_reason("the pen was held 0.816748 s > stand_pause 0.5 s"),
            "the pen was held 0.82 s > stand_pause 0.50 s");
  EXPECT_EQ(readable_reason("height 0.623 > h_walk 0.4, alpha 0.373, loops 2 (1 clockwise), dips 0"),
            "height 0.62 > h_walk 0.40, alpha 0.37, loops 2 (1 clockwise), dips 0");
  EXPECT_EQ(readable_reason("strokes 1, 2 and 3 of upper_arm2: 1.5e-05"), "strokes 1, 2 and 3 of upper_arm2: 1.5e-05");
}

TEST(UiFormat, AGesturesNameIsTheSameOnTheCanvasAndTheTimeline) {
  Motion walk;
  walk.type = "walk";
  walk.direction = Direction::backward;
  EXPECT_EQ(motion_name(walk), "walk (back)");
  Motion flip;
  flip.type = "front_flip";
  flip.rotations = 2;
  EXPECT_EQ(motion_name(flip), "front_flip x2");
  Motion unknown;
  EXPECT_EQ(motion_name(unknown), "? unknown");
}

// Two steps whose apex the pen reaches early in time (it slows after the top): alpha along x
// and alpha in time differ, and the inspector must show the one its why line gives.
TimedStroke steps() { return test::drawn_steps(2, 0.6, 0.15, 0.5, 0.35); }

// Draws `stroke` with the pen (the live recognizer), from wall-clock second `wall`; the pen stays down.
void draw(Document& document, const TimedStroke& stroke, double wall) {
  document.pen_down(stroke[0].position(), wall);
  for (size_t i = 1; i < stroke.size(); ++i) document.pen_move(stroke[i].position(), wall + stroke[i].t);
}

TEST(UiFormat, TheWhyLineAndTheApexRowGiveTheSameAlpha) {
  Document document;
  document.apply(edit::AddMotionStroke{steps()});
  const Recognition& recognition = document.scene().recognition;
  ASSERT_FALSE(recognition.motions.empty());
  ASSERT_FALSE(recognition.traces.empty());
  std::smatch found;
  std::string why = readable_reason(recognition.traces[0].reason);
  ASSERT_TRUE(std::regex_search(why, found, std::regex("alpha ([0-9.]+)"))) << why;
  EXPECT_EQ(ui_number(shown_alpha(recognition.motions[0], &recognition.traces[0])), found[1].str())
      << "the apex row says what the why line says (" << why << ")";
}

TEST(UiFormat, TheLiveClockStopsAtTheMotionsEnd) {
  Document document;
  TimedStroke doodle = steps();
  double wall = 100;
  draw(document, doodle, wall);
  // The pen rests 3 s at the end: the clock must not run on past what the character does.
  for (int i = 1; i <= 180; ++i) document.tick(1.0 / 60, wall + doodle.back().t + i / 60.0);
  ASSERT_TRUE(document.current_animation());
  EXPECT_LE(document.playback.time, document.current_duration() + 1e-9);
  EXPECT_EQ(clock_text(9.46, 6.2), "6.20 / 6.20 s");
  document.pen_up(wall + doodle.back().t + 3);
}

TEST(UiFormat, ClearMotionLeavesNoGestureSelected) {
  Document document;
  TimedStroke doodle = steps();
  double wall = 100;
  draw(document, doodle, wall);
  document.pen_up(wall + doodle.back().t);
  ASSERT_GE(document.selected_motion(), 0) << "the last gesture drawn is selected";
  ASSERT_TRUE(document.apply(edit::ClearMotion{}));
  EXPECT_EQ(document.selected_motion(), -1);
  EXPECT_FALSE(document.playing_live()) << "the cleared doodle does not play on";
  EXPECT_EQ(document.playback.time, 0);
  // Undo brings the doodle back, with nothing stale selected in it.
  ASSERT_TRUE(document.undo());
  EXPECT_EQ(document.selected_motion(), -1);
}

}  // namespace
}  // namespace doodle::editor
