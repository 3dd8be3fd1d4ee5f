// parse_json_text: nlohmann's parser with a callback that tracks the JSON place of each key, so a
// duplicate is reported where it is; the nesting scan runs first so deep input never recurses.
#include <doodle/json_text.hpp>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

namespace doodle {
namespace {

using nlohmann::json;

int max_nesting(std::string_view text) {
  int depth = 0, deepest = 0;
  bool in_string = false, escaped = false;
  for (char c : text) {
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') in_string = true;
    else if (c == '[' || c == '{') deepest = std::max(deepest, ++depth);
    else if (c == ']' || c == '}') --depth;
  }
  return deepest;
}

std::string line_and_column(std::string_view text, size_t byte) {
  size_t line = 1, column = 1;
  for (size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') ++line, column = 1;
    else ++column;
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// Where the parser is: one frame per open object or array.
struct Frame {
  bool array = false;
  size_t index = 0;         // arrays: the element being read
  std::string key;          // objects: the key being read
  std::set<std::string> keys;
};

std::string place_of(const std::vector<Frame>& stack, const std::string& last_key) {
  std::string place;
  for (size_t i = 0; i + 1 < stack.size(); ++i) {
    if (stack[i].array) place += "[" + std::to_string(stack[i].index) + "]";
    else place += (place.empty() ? "" : ".") + stack[i].key;
  }
  return place + (place.empty() ? "" : ".") + last_key;
}

}  // namespace

Result<json> parse_json_text(std::string_view text, int max_depth) {
  if (int depth = max_nesting(text); depth > max_depth)
    return make_error("", "nested " + std::to_string(depth) + " levels deep (at most " + std::to_string(max_depth) +
                              ")");
  std::vector<Frame> stack;
  std::string duplicate;
  auto next_element = [&] {
    if (!stack.empty() && stack.back().array) ++stack.back().index;
  };
  json::parser_callback_t track = [&](int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start: stack.emplace_back(); break;
      case json::parse_event_t::array_start:
        stack.emplace_back();
        stack.back().array = true;
        break;
      case json::parse_event_t::key: {
        Frame& frame = stack.back();
        frame.key = parsed.get<std::string>();
        if (!frame.keys.insert(frame.key).second && duplicate.empty()) duplicate = place_of(stack, frame.key);
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        stack.pop_back();
        next_element();
        break;
      case json::parse_event_t::value: next_element(); break;
    }
    return true;
  };
  json root;
  try {
    root = json::parse(text.begin(), text.end(), track);
  } catch (const json::parse_error& error) {
    std::string message = error.what();
    if (auto pos = message.find("parse error"); pos != std::string::npos) message = message.substr(pos);
    return make_error("", "invalid JSON at " + line_and_column(text, error.byte ? error.byte - 1 : 0) + " (" +
                              message + ")");
  } catch (const json::exception& error) {
    // Out-of-range numbers ("1e999") are reported by the parser as a different exception.
    std::string message = error.what();
    if (auto pos = message.find("] "); pos != std::string::npos) message = message.substr(pos + 2);
    return make_error("", "invalid JSON: " + message);
  }
  if (!duplicate.empty()) return make_error(duplicate, "key given twice in one object");
  return root;
}

}  // namespace doodle
