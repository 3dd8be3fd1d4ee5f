// The window's pointer and key events for Dear ImGui, queued in arrival order and fed one frame at a
// time. ImGui 1.86 reads one mouse and keyboard state per frame (its own input queue came in 1.87),
// so a press and release that arrive within one frame, as a tablet tap or a quick key gives, would
// reach it as nothing or as half a click. Here each frame takes events from the front of the queue
// only while none would be lost: at most one transition per mouse button and per key, a press
// only once the cursor moves before it have been seen a frame (ImGui decides what is hovered from
// the previous frame), and no move or wheel after a button transition in the same frame.
// The app's own shortcuts (and Enter and Escape in its prompts) read the key presses of that same
// frame, never the window's events as they arrive: a prompt acting on an Enter that ImGui sees
// frames later would read a text field that still lacks the characters typed before it. Keys
// whose state ImGui never reads (letters typed into a field: ImGui takes their characters) need no
// frame of their own, so typing does not fall behind on a slow machine; each event keeps the time
// it arrived, for ImGui's clock (a double click spread over four slow frames is still a double
// click). No window and no ImGui: the app applies UiInputState to ImGuiIO.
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
  bool repeat = false;  // key: the window's auto-repeat of a held key (down, no transition)
  int mods = 0;         // key: the GLFW modifier bits of the event
  double x = 0, y = 0;  // cursor: window pixels; scroll: the wheel's offsets
  unsigned character = 0;  // text: a Unicode code point
  double time = 0;         // when the window reported it (seconds of the app's clock)

  static UiInput cursor_at(double x, double y) { return {Kind::cursor, 0, false, false, 0, x, y, 0, 0}; }
  static UiInput button_event(int button, bool down) { return {Kind::button, button, down, false, 0, 0, 0, 0, 0}; }
  static UiInput key_event(int key, bool down, int mods = 0) { return {Kind::key, key, down, false, mods, 0, 0, 0, 0}; }
  static UiInput key_repeat(int key, int mods = 0) { return {Kind::key, key, true, true, mods, 0, 0, 0, 0}; }
  static UiInput text_input(unsigned character) { return {Kind::text, 0, false, false, 0, 0, 0, character, 0}; }
  static UiInput scroll_by(double dx, double dy) { return {Kind::scroll, 0, false, false, 0, dx, dy, 0, 0}; }
};

// A key pressed (or auto-repeated) in a frame, for the app's shortcuts.
struct KeyPress {
  int key = 0, mods = 0;
  bool operator==(const KeyPress&) const = default;
};

class UiInputQueue {
 public:
  void push(const UiInput& input) { pending_.push_back(input); }
  void push(UiInput input, double time) {
    input.time = time;
    pending_.push_back(input);
  }
  // The keys whose up/down state ImGui reads (its key map, the modifiers): only their transitions
  // wait for a frame of their own. Until this is called, every key's do.
  void set_state_keys(const std::vector<int>& keys);
  bool empty() const { return pending_.empty(); }
  size_t size() const { return pending_.size(); }
  // The next frame's events, taken from the front in order (the rest wait for later frames). Never
  // empty while the queue is not.
  std::vector<UiInput> take_frame();

 private:
  std::deque<UiInput> pending_;
  std::vector<bool> state_keys_;  // by key code; empty: every key
  bool is_state_key(int key) const;
};

// What ImGui is told for one frame: the state after that frame's events, plus the wheel, the
// characters and the key presses of the frame alone.
struct UiInputState {
  static constexpr int kButtons = 5, kKeys = 512;
  bool has_cursor = false;
  double x = 0, y = 0;
  std::array<bool, kButtons> buttons{};
  std::array<bool, kKeys> keys{};
  double wheel_x = 0, wheel_y = 0;
  std::vector<unsigned> text;
  std::vector<KeyPress> presses;  // in order; a repeat is a press too
  double time = 0;                // the stamp of the last event applied (0 before any)

  void apply(const std::vector<UiInput>& frame);  // clears the wheel, the text and the presses first
};

// ImGui's clock for a frame (ImGui times double clicks by it): the arrival time of the frame's
// last event when it fed any, else `now`; never backwards, always a little forwards (ImGui wants a
// positive frame time). Clicks queued together and fed over several frames keep the time between
// them, however long those frames take.
double ui_clock(double previous, const std::vector<UiInput>& frame, const UiInputState& state, double now);

}  // namespace doodle::editor
