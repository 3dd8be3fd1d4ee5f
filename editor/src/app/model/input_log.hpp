// The editor's input as a log: every pen event and mode switch the document received, with its
// wall time. Played back into a fresh Document it redraws the same sketch with the same timing,
// so a session can be reproduced exactly (doodle edit --replay) and tested headless.
#pragma once
#include <doodle/diagnostics.hpp>
#include <doodle/geometry.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace doodle::editor {

class Document;

struct InputEvent {
  enum class Kind { character_mode, motion_mode, down, move, hold, up, cancel };
  Kind kind = Kind::move;
  Vec2 world{0, 0};  // down and move: the canvas position in metres
  double wall = 0;   // seconds, the clock the document was given
  bool operator==(const InputEvent&) const = default;
};

const char* to_string(InputEvent::Kind kind);

// One JSON object per line: {"e": "down", "x": 0.1, "y": 0.0, "t": 12.25}.
std::string write_input_log(const std::vector<InputEvent>& events);
// Errors name the line: "line 3: unknown event 'jump'".
Result<std::vector<InputEvent>> parse_input_log(std::string_view text);

// Feeds the events into the document as the canvas would have.
void replay_input(Document& document, const std::vector<InputEvent>& events);

}  // namespace doodle::editor
