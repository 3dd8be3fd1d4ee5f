// Writing, reading and replaying the editor's input log.
#include "app/model/input_log.hpp"
#include <doodle/json_text.hpp>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/model/document.hpp"

namespace doodle::editor {
namespace {

constexpr InputEvent::Kind kKinds[] = {InputEvent::Kind::character_mode, InputEvent::Kind::motion_mode,
                                       InputEvent::Kind::down,           InputEvent::Kind::move,
                                       InputEvent::Kind::hold,           InputEvent::Kind::up,
                                       InputEvent::Kind::cancel};

bool has_position(InputEvent::Kind kind) { return kind == InputEvent::Kind::down || kind == InputEvent::Kind::move; }

}  // namespace

const char* to_string(InputEvent::Kind kind) {
  switch (kind) {
    case InputEvent::Kind::character_mode: return "character_mode";
    case InputEvent::Kind::motion_mode: return "motion_mode";
    case InputEvent::Kind::down: return "down";
    case InputEvent::Kind::move: return "move";
    case InputEvent::Kind::hold: return "hold";
    case InputEvent::Kind::up: return "up";
    case InputEvent::Kind::cancel: return "cancel";
  }
  return "?";
}

std::string write_input_log(const std::vector<InputEvent>& events) {
  std::string out;
  for (const InputEvent& event : events) {
    nlohmann::json line = {{"e", to_string(event.kind)}, {"t", event.wall}};
    if (has_position(event.kind)) line["x"] = event.world.x, line["y"] = event.world.y;
    out += dump_json(line) + "\n";
  }
  return out;
}

Result<std::vector<InputEvent>> parse_input_log(std::string_view text) {
  std::vector<InputEvent> events;
  std::istringstream in{std::string(text)};
  std::string line;
  for (size_t number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::string where = "line " + std::to_string(number);
    nlohmann::json value = nlohmann::json::parse(line, nullptr, false);
    if (value.is_discarded() || !value.is_object()) return make_error(where, "not a JSON object");
    if (!value.contains("e") || !value["e"].is_string()) return make_error(where, "needs \"e\": the event name");
    InputEvent event;
    std::string name = value["e"].get<std::string>();
    bool known = false;
    for (InputEvent::Kind kind : kKinds)
      if (name == to_string(kind)) event.kind = kind, known = true;
    if (!known) return make_error(where, "unknown event '" + name + "'");
    // The sketch reader's own limits: the editor must never draw (and save) what it would refuse.
    const SketchLimits limits;
    if (!value.contains("t") || !value["t"].is_number() || !std::isfinite(value["t"].get<double>()))
      return make_error(where, "needs \"t\": a time in seconds");
    event.wall = value["t"].get<double>();
    if (std::abs(event.wall) > limits.max_abs_time)
      return make_error(where, "t is out of range (|t| <= " + std::to_string(limits.max_abs_time) + " s)");
    if (!events.empty() && event.wall < events.back().wall)
      return make_error(where, "t goes backwards");
    if (has_position(event.kind)) {
      for (const char* axis : {"x", "y"}) {
        if (!value.contains(axis) || !value[axis].is_number() || !std::isfinite(value[axis].get<double>()))
          return make_error(where, std::string("needs \"") + axis + "\": a position in metres");
        if (std::abs(value[axis].get<double>()) > limits.max_abs_coordinate)
          return make_error(where, std::string(axis) + " is out of range (|" + axis +
                                       "| <= " + std::to_string(limits.max_abs_coordinate) + " m)");
      }
      event.world = {value["x"].get<double>(), value["y"].get<double>()};
    }
    events.push_back(event);
  }
  return events;
}

void replay_input(Document& document, const std::vector<InputEvent>& events) {
  for (const InputEvent& event : events) {
    switch (event.kind) {
      case InputEvent::Kind::character_mode: document.set_mode(EditMode::character); break;
      case InputEvent::Kind::motion_mode: document.set_mode(EditMode::motion); break;
      case InputEvent::Kind::down: document.pen_down(event.world, event.wall); break;
      case InputEvent::Kind::move: document.pen_move(event.world, event.wall); break;
      case InputEvent::Kind::hold: document.pen_hold(event.wall); break;
      case InputEvent::Kind::up: document.pen_up(event.wall); break;
      case InputEvent::Kind::cancel: document.pen_cancel(); break;
    }
  }
}

}  // namespace doodle::editor
