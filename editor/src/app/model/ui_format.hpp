// One formatting of numbers and names for the whole editor (issue 15 item 6): the canvas, the
// timeline, the inspector and the tooltips show a gesture's name, a duration, a clock and the
// recognizer's reasons the same way, so that two panels never disagree about one value.
#pragma once
#include <doodle/recognizer.hpp>

#include <string>
#include <string_view>

namespace doodle::editor {

// A measure as the UI shows it: two decimals ("0.82", "-1.50"), two significant digits below
// 0.1 so that a small value does not read as zero ("0.042"); never "-0.00".
std::string ui_number(double value);
// Seconds: "0.82 s".
std::string ui_seconds(double seconds);
// A gesture's name as every panel shows it: "walk", "walk (back)", "front_flip x2", "? unknown".
std::string motion_name(const Motion& motion);
// The recognizer's reason with its numbers in ui_number's form ("the pen rested 0.816748 s" ->
// "the pen rested 0.82 s", "alpha 0.373" -> "alpha 0.37"); words, names and whole numbers kept.
std::string readable_reason(std::string_view reason);
// The apex ratio the reason states (identification's alpha, along x); a motion without a trace
// (a live one) gives its ratio in time.
double shown_alpha(const Motion& motion, const WordTrace* trace);
// The play clock, "1.25 / 6.20 s": the time never shown past the motion's end.
std::string clock_text(double time, double duration);

}  // namespace doodle::editor
