#include "app/model/ui_input_queue.hpp"

#include <algorithm>

namespace doodle::editor {

void UiInputQueue::set_state_keys(const std::vector<int>& keys) {
  state_keys_.assign(UiInputState::kKeys, false);
  for (int key : keys)
    if (key >= 0 && key < UiInputState::kKeys) state_keys_[size_t(key)] = true;
}

bool UiInputQueue::is_state_key(int key) const {
  return state_keys_.empty() || (key >= 0 && size_t(key) < state_keys_.size() && state_keys_[size_t(key)]);
}

std::vector<UiInput> UiInputQueue::take_frame() {
  std::vector<UiInput> frame;
  std::vector<int> buttons_changed, keys_changed;
  bool moved = false, button_changed = false, scrolled = false;
  auto contains = [](const std::vector<int>& codes, int code) {
    return std::find(codes.begin(), codes.end(), code) != codes.end();
  };
  while (!pending_.empty()) {
    const UiInput& next = pending_.front();
    bool fits = true;
    switch (next.kind) {
      case UiInput::Kind::cursor: fits = !button_changed && !scrolled; break;
      case UiInput::Kind::scroll: fits = !button_changed; break;
      case UiInput::Kind::button: fits = !contains(buttons_changed, next.code) && !(next.down && moved); break;
      case UiInput::Kind::key:
        fits = next.repeat || !is_state_key(next.code) || !contains(keys_changed, next.code);
        break;
      case UiInput::Kind::text: break;
    }
    if (!fits && !frame.empty()) break;
    switch (next.kind) {
      case UiInput::Kind::cursor: moved = true; break;
      case UiInput::Kind::scroll: scrolled = true; break;
      case UiInput::Kind::button:
        buttons_changed.push_back(next.code);
        button_changed = true;
        break;
      case UiInput::Kind::key:
        if (!next.repeat) keys_changed.push_back(next.code);
        break;
      case UiInput::Kind::text: break;
    }
    frame.push_back(next);
    pending_.pop_front();
  }
  return frame;
}

double ui_clock(double previous, const std::vector<UiInput>& frame, const UiInputState& state, double now) {
  double target = frame.empty() ? now : std::min(now, state.time);
  return std::max(previous + 1e-4, target);
}

void UiInputState::apply(const std::vector<UiInput>& frame) {
  wheel_x = wheel_y = 0;
  text.clear();
  presses.clear();
  for (const UiInput& input : frame) {
    time = std::max(time, input.time);
    switch (input.kind) {
      case UiInput::Kind::cursor:
        has_cursor = true;
        x = input.x, y = input.y;
        break;
      case UiInput::Kind::button:
        if (input.code >= 0 && input.code < kButtons) buttons[size_t(input.code)] = input.down;
        break;
      case UiInput::Kind::key:
        if (input.code >= 0 && input.code < kKeys) keys[size_t(input.code)] = input.down;
        if (input.down) presses.push_back({input.code, input.mods});
        break;
      case UiInput::Kind::text: text.push_back(input.character); break;
      case UiInput::Kind::scroll:
        wheel_x += input.x;
        wheel_y += input.y;
        break;
    }
  }
}

}  // namespace doodle::editor
