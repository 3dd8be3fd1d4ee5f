// The window's pointer and key events for Dear ImGui, queued in arrival order and fed one frame at a
// time. ImGui 1.86 reads one mouse and keyboard state per frame (its own input queue came in 1.87),
// so a press and release that arrive within one frame, as a tablet tap or a quick key gives, would
// reach it as nothing or as half a click. Here each frame takes events from the front of the queue
// only while none would be lost: at most one transition per mouse button and per key, a press
// only once the cursor moves before it have been seen a frame (ImGui decides what is hovered from
// the previous frame), and no move or wheel after a button transition in the same frame. No window
// and no ImGui: the app applies UiInputState to ImGuiIO.
#pragma once
#include <array>
#include <cstddef>
#include <deque>
#include <vector>

namespace doodle::editor {

struct UiInput {
  enum class Kind { cursor, button, key, text, scroll };
  Kind kind = Kind::cursor;
  int code = 0;         // button: 0 left, 1 right, 2 middle...; key: the GLFW key code
  bool down = false;    // button and key
  double x = 0, y = 0;  // cursor: window pixels; scroll: the wheel's offsets
  unsigned character = 0;  // text: a Unicode code point

  static UiInput cursor_at(double x, double y) { return {Kind::cursor, 0, false, x, y, 0}; }
  static UiInput button_event(int button, bool down) { return {Kind::button, button, down, 0, 0, 0}; }
  static UiInput key_event(int key, bool down) { return {Kind::key, key, down, 0, 0, 0}; }
  static UiInput text_input(unsigned character) { return {Kind::text, 0, false, 0, 0, character}; }
  static UiInput scroll_by(double dx, double dy) { return {Kind::scroll, 0, false, dx, dy, 0}; }
};

class UiInputQueue {
 public:
  void push(const UiInput& input) { pending_.push_back(input); }
  bool empty() const { return pending_.empty(); }
  size_t size() const { return pending_.size(); }
  // The next frame's events, taken from the front in order (the rest wait for later frames). Never
  // empty while the queue is not.
  std::vector<UiInput> take_frame();

 private:
  std::deque<UiInput> pending_;
};

// What ImGui is told for one frame: the state after that frame's events, plus the wheel and the
// characters of the frame alone.
struct UiInputState {
  static constexpr int kButtons = 5, kKeys = 512;
  bool has_cursor = false;
  double x = 0, y = 0;
  std::array<bool, kButtons> buttons{};
  std::array<bool, kKeys> keys{};
  double wheel_x = 0, wheel_y = 0;
  std::vector<unsigned> text;

  void apply(const std::vector<UiInput>& frame);  // clears the wheel and the text first
};

}  // namespace doodle::editor
