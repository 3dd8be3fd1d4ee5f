// The window's events for Dear ImGui, one transition per button and key per frame: a tap shorter
// than a frame reaches ImGui as a press in one frame and a release in the next, and a press comes
// a frame after the cursor moves that led to it; the key presses the app's shortcuts and prompts
// read come in the same frames as ImGui's keys, so a field has its characters before Enter.
#include "app/model/ui_input_queue.hpp"

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>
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

// Typing into a field of a prompt whose Enter acts on the field, as the Save-as dialog does: each
// frame the field takes that frame's characters (ImGui's InputText), then the prompt reads that
// frame's presses. Returns the field's text when Enter was acted on ("<no Enter>" if never).
std::string text_when_enter_is_acted_on(UiInputQueue& queue) {
  UiInputState state;
  std::string field;
  for (int frame = 0; frame < 100 && !queue.empty(); ++frame) {
    state.apply(queue.take_frame());
    for (unsigned character : state.text) field += char(character);
    for (const KeyPress& press : state.presses)
      if (press.key == 257) return field;  // GLFW_KEY_ENTER
  }
  return "<no Enter>";
}

// The keys of a typed word as a window gives them: each key's press, its character, its release.
void type_word(UiInputQueue& queue, const std::string& word) {
  for (char c : word) {
    int key = c >= 'a' && c <= 'z' ? c - 'a' + 65 : c;  // GLFW_KEY_A...
    queue.push(UiInput::key_event(key, true));
    queue.push(UiInput::text_input(unsigned(c)));
    queue.push(UiInput::key_event(key, false));
  }
}

// What the field holds when Enter, typed right after `word` within one frame, is acted on.
std::string typed_then_enter(const std::string& word) {
  UiInputQueue queue;
  type_word(queue, word);
  queue.push(UiInput::key_event(257, true));  // GLFW_KEY_ENTER
  queue.push(UiInput::key_event(257, false));
  return text_when_enter_is_acted_on(queue);
}

TEST(UiInputQueue, CharactersTypedBeforeEnterReachTheFieldBeforeEnterIsActedOn) {
  // "ab" and Enter within one frame (a loaded machine, or a fast typist): the prompt must not
  // submit "a" or "" while the characters wait for their frames.
  EXPECT_EQ(typed_then_enter("ab"), "ab");
}

TEST(UiInputQueue, AWholeFileNameTypedWithinAFrameIsKeptToItsLastCharacter) {
  EXPECT_EQ(typed_then_enter("copy.json"), "copy.json");
}

TEST(UiInputQueue, PressesCarryTheirModifiersAndRepeatsArePressesWithoutATransition) {
  UiInputQueue queue;
  queue.push(UiInput::key_event(341, true));      // left Ctrl
  queue.push(UiInput::key_event(90, true, 2));    // Z with GLFW_MOD_CONTROL
  queue.push(UiInput::key_repeat(90, 2));         // held: the window repeats it
  queue.push(UiInput::key_repeat(90, 2));
  queue.push(UiInput::key_event(90, false, 2));
  auto states = frames(queue);
  ASSERT_EQ(states.size(), 2u);
  EXPECT_EQ(states[0].presses, (std::vector<KeyPress>{{341, 0}, {90, 2}, {90, 2}, {90, 2}}));
  EXPECT_TRUE(states[0].keys[90]);
  EXPECT_TRUE(states[1].presses.empty());
  EXPECT_FALSE(states[1].keys[90]);
}

TEST(UiInputQueue, KeysWhoseStateImGuiDoesNotReadNeedNoFrameEach) {
  // Only Enter's state is read here: "json" typed within one frame reaches the field in one frame,
  // Enter's press with it (after the characters), its release in the next.
  UiInputQueue queue;
  queue.set_state_keys({257});
  type_word(queue, "json");
  queue.push(UiInput::key_event(257, true));
  queue.push(UiInput::key_event(257, false));
  auto states = frames(queue);
  ASSERT_EQ(states.size(), 2u);
  EXPECT_EQ(states[0].text, (std::vector<unsigned>{'j', 's', 'o', 'n'}));
  EXPECT_EQ(states[0].presses.back(), (KeyPress{257, 0}));
  EXPECT_TRUE(states[0].keys[257]);
  EXPECT_FALSE(states[1].keys[257]);
  UiInputQueue again;
  again.set_state_keys({257});
  type_word(again, "json");
  again.push(UiInput::key_event(257, true));
  EXPECT_EQ(text_when_enter_is_acted_on(again), "json");
}

TEST(UiInputQueue, AKeyWhoseStateImGuiReadsStillGetsAFramePerTransition) {
  UiInputQueue queue;
  queue.set_state_keys({65});  // A, for Ctrl+A
  type_word(queue, "aa");
  EXPECT_EQ(frames(queue).size(), 4u);  // down, up, down, up: one transition of A a frame
}

TEST(UiInputQueue, AFrameKnowsWhenItsEventsArrived) {
  UiInputQueue queue;
  queue.push(UiInput::button_event(0, true), 10.0);
  queue.push(UiInput::button_event(0, false), 10.05);
  queue.push(UiInput::button_event(0, true), 10.2);
  auto states = frames(queue);
  ASSERT_EQ(states.size(), 3u);
  EXPECT_EQ(states[0].time, 10.0);
  EXPECT_EQ(states[1].time, 10.05);
  EXPECT_EQ(states[2].time, 10.2) << "a double click 0.2 s apart, however long the frames between";
}

TEST(UiInputQueue, ImGuisClockReadsWhenAFramesEventsArrivedNotWhenTheFrameRan) {
  // A double click, 0.12 s between the presses, fed by frames 0.4 s apart (a loaded machine): the
  // clock ImGui times it by puts the presses 0.12 s apart, well within the double-click time.
  UiInputQueue queue;
  UiInputState state;
  double clock = 0, now = 10.0, press_times[2] = {0, 0};
  int presses = 0;
  queue.push(UiInput::button_event(0, true), 10.0);
  queue.push(UiInput::button_event(0, false), 10.05);
  queue.push(UiInput::button_event(0, true), 10.12);
  queue.push(UiInput::button_event(0, false), 10.17);
  while (!queue.empty()) {
    now += 0.4;
    std::vector<UiInput> frame = queue.take_frame();
    state.apply(frame);
    double next = ui_clock(clock, frame, state, now);
    EXPECT_GT(next, clock);
    clock = next;
    if (frame.front().down && presses < 2) press_times[presses++] = clock;
  }
  ASSERT_EQ(presses, 2);
  EXPECT_NEAR(press_times[1] - press_times[0], 0.12, 1e-9);
  // With nothing to feed, the clock catches up with now.
  EXPECT_EQ(ui_clock(clock, {}, state, now + 0.4), now + 0.4);
}

TEST(UiInputQueue, AnEmptyQueueGivesAnEmptyFrame) {
  UiInputQueue queue;
  EXPECT_TRUE(queue.take_frame().empty());
}

}  // namespace
}  // namespace doodle::editor
