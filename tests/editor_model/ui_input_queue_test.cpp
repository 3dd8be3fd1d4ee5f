// The window's events for Dear ImGui, one transition per button and key per frame: a tap shorter
// than a frame reaches ImGui as a press in one frame and a release in the next, and a press comes
// a frame after the cursor moves that led to it.
#include "app/model/ui_input_queue.hpp"

#include <gtest/gtest.h>

#include <initializer_list>
#include <vector>

namespace doodle::editor {
namespace {

// The states ImGui would be given, frame by frame, until the queue is empty.
std::vector<UiInputState> frames(UiInputQueue& queue, UiInputState state = {}) {
  std::vector<UiInputState> out;
  while (!queue.empty() && out.size() < 100) {
    state.apply(queue.take_frame());
    out.push_back(state);
  }
  return out;
}

// The same for events that arrived within one frame, from a fresh state.
std::vector<UiInputState> frames_of(std::initializer_list<UiInput> inputs) {
  UiInputQueue queue;
  for (const UiInput& input : inputs) queue.push(input);
  return frames(queue);
}

TEST(UiInputQueue, APressAndReleaseWithinOneFrameAreSpreadOverTwo) {
  auto states = frames_of({UiInput::button_event(0, true), UiInput::button_event(0, false)});
  ASSERT_EQ(states.size(), 2u);
  EXPECT_TRUE(states[0].buttons[0]);
  EXPECT_FALSE(states[1].buttons[0]);
}

TEST(UiInputQueue, AReleaseAndPressOfTheSameButtonToo) {
  UiInputState held;
  held.buttons[1] = true;
  UiInputQueue queue;
  queue.push(UiInput::button_event(1, false));
  queue.push(UiInput::button_event(1, true));
  auto states = frames(queue, held);
  ASSERT_EQ(states.size(), 2u);
  EXPECT_FALSE(states[0].buttons[1]);
  EXPECT_TRUE(states[1].buttons[1]);
}

TEST(UiInputQueue, TwoTapsGiveFourFrames) {
  UiInputQueue queue;
  for (int i = 0; i < 2; ++i) {
    queue.push(UiInput::button_event(0, true));
    queue.push(UiInput::button_event(0, false));
  }
  auto states = frames(queue);
  ASSERT_EQ(states.size(), 4u);
  for (size_t i = 0; i < 4; ++i) EXPECT_EQ(states[i].buttons[0], i % 2 == 0) << "frame " << i;
}

TEST(UiInputQueue, DifferentButtonsMayChangeInOneFrame) {
  auto states = frames_of({UiInput::button_event(0, true), UiInput::button_event(1, true)});
  ASSERT_EQ(states.size(), 1u);
  EXPECT_TRUE(states[0].buttons[0] && states[0].buttons[1]);
}

TEST(UiInputQueue, KeysLikewise) {
  UiInputQueue queue;
  queue.push(UiInput::key_event(256, true));  // Escape
  queue.push(UiInput::key_event(256, false));
  queue.push(UiInput::key_event(65, true));   // A, down in the same frame as Escape's release
  auto states = frames(queue);
  ASSERT_EQ(states.size(), 2u);
  EXPECT_TRUE(states[0].keys[256]);
  EXPECT_FALSE(states[0].keys[65]);
  EXPECT_FALSE(states[1].keys[256]);
  EXPECT_TRUE(states[1].keys[65]);
}

TEST(UiInputQueue, CursorMovesBeforeAPressAreAppliedAFrameBeforeIt) {
  UiInputQueue queue;
  queue.push(UiInput::cursor_at(10, 10));
  queue.push(UiInput::cursor_at(300, 40));
  queue.push(UiInput::button_event(0, true));
  queue.push(UiInput::button_event(0, false));
  auto states = frames(queue);
  ASSERT_EQ(states.size(), 3u);
  EXPECT_TRUE(states[0].has_cursor);
  EXPECT_EQ(states[0].x, 300);
  EXPECT_EQ(states[0].y, 40);
  EXPECT_FALSE(states[0].buttons[0]);
  EXPECT_TRUE(states[1].buttons[0]);
  EXPECT_EQ(states[1].x, 300);
  EXPECT_FALSE(states[2].buttons[0]);
}

TEST(UiInputQueue, AMoveAfterAPressWaitsForTheNextFrame) {
  UiInputQueue queue;
  queue.push(UiInput::button_event(0, true));
  queue.push(UiInput::cursor_at(50, 60));
  queue.push(UiInput::button_event(0, false));  // a drag's end: released where it moved to
  auto states = frames(queue);
  ASSERT_EQ(states.size(), 2u);
  EXPECT_TRUE(states[0].buttons[0]);
  EXPECT_FALSE(states[0].has_cursor);
  EXPECT_EQ(states[1].x, 50);
  EXPECT_FALSE(states[1].buttons[0]);
}

TEST(UiInputQueue, TextAndWheelBelongToTheirFrameOnly) {
  UiInputQueue queue;
  queue.push(UiInput::key_event(65, true));
  queue.push(UiInput::text_input('a'));
  queue.push(UiInput::scroll_by(0, 1));
  queue.push(UiInput::scroll_by(0, 2));
  queue.push(UiInput::key_event(65, false));
  queue.push(UiInput::key_event(65, true));
  queue.push(UiInput::text_input('a'));
  auto states = frames(queue);
  ASSERT_EQ(states.size(), 3u);
  EXPECT_EQ(states[0].text, std::vector<unsigned>{'a'});
  EXPECT_EQ(states[0].wheel_y, 3);
  EXPECT_TRUE(states[1].text.empty());
  EXPECT_EQ(states[1].wheel_y, 0);
  EXPECT_EQ(states[2].text, std::vector<unsigned>{'a'});
  EXPECT_TRUE(states[2].keys[65]);
}

TEST(UiInputQueue, OrderIsKeptAcrossFrames) {
  // Nothing overtakes a waiting event: the move after the waiting press comes after it.
  UiInputQueue queue;
  queue.push(UiInput::cursor_at(1, 1));
  queue.push(UiInput::button_event(0, true));
  queue.push(UiInput::cursor_at(2, 2));
  auto states = frames(queue);
  ASSERT_EQ(states.size(), 3u);
  EXPECT_EQ(states[0].x, 1);
  EXPECT_TRUE(states[1].buttons[0]);
  EXPECT_EQ(states[1].x, 1);
  EXPECT_EQ(states[2].x, 2);
}

TEST(UiInputQueue, AnEmptyQueueGivesAnEmptyFrame) {
  UiInputQueue queue;
  EXPECT_TRUE(queue.take_frame().empty());
}

}  // namespace
}  // namespace doodle::editor
