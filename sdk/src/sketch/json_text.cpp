// parse_json_text: nlohmann's DOM builder fed by its SAX parser, tracking the JSON place of each key
// so a duplicate is reported where it is; the nesting scan runs first so deep input never recurses.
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

// nlohmann's DOM builder fed through SAX events, with the place of each key tracked so that a
// duplicate is reported where it is. (Its parser with a callback would do the tracking too, but
// at every object's end it scans the enclosing array for a discarded element: an array of n
// objects, `"extra": [{}, {}, ...]`, cost n^2, minutes for a few megabytes.)
class PlaceTrackingSax {
 public:
  explicit PlaceTrackingSax(json& root) : dom_(root, true) {}
  const std::string& duplicate() const { return duplicate_; }

  bool null() { return element(dom_.null()); }
  bool boolean(bool value) { return element(dom_.boolean(value)); }
  bool number_integer(json::number_integer_t value) { return element(dom_.number_integer(value)); }
  bool number_unsigned(json::number_unsigned_t value) { return element(dom_.number_unsigned(value)); }
  bool number_float(json::number_float_t value, const json::string_t& text) {
    return element(dom_.number_float(value, text));
  }
  bool string(json::string_t& value) { return element(dom_.string(value)); }
  bool binary(json::binary_t& value) { return element(dom_.binary(value)); }
  bool start_object(std::size_t size) {
    stack_.emplace_back();
    return dom_.start_object(size);
  }
  bool key(json::string_t& name) {
    Frame& frame = stack_.back();
    frame.key = name;
    if (!frame.keys.insert(frame.key).second && duplicate_.empty()) duplicate_ = place_of(stack_, frame.key);
    return dom_.key(name);
  }
  bool end_object() { return close(dom_.end_object()); }
  bool start_array(std::size_t size) {
    stack_.emplace_back();
    stack_.back().array = true;
    return dom_.start_array(size);
  }
  bool end_array() { return close(dom_.end_array()); }
  template <class Exception>
  bool parse_error(std::size_t position, const std::string& last_token, const Exception& error) {
    return dom_.parse_error(position, last_token, error);  // throws it: caught by parse_json_text
  }

 private:
  bool element(bool ok) {
    if (!stack_.empty() && stack_.back().array) ++stack_.back().index;
    return ok;
  }
  bool close(bool ok) {
    stack_.pop_back();
    return element(ok);
  }
  nlohmann::detail::json_sax_dom_parser<json> dom_;
  std::vector<Frame> stack_;
  std::string duplicate_;
};

}  // namespace

Result<json> parse_json_text(std::string_view text, int max_depth) {
  if (size_t nul = text.find('\0'); nul != std::string_view::npos)
    return make_error("", "invalid JSON at " + line_and_column(text, nul) + ": a NUL byte");
  if (int depth = max_nesting(text); depth > max_depth)
    return make_error("", "nested " + std::to_string(depth) + " levels deep (at most " + std::to_string(max_depth) +
                              ")");
  json root;
  std::string duplicate;
  try {
    PlaceTrackingSax sax(root);
    json::sax_parse(text.begin(), text.end(), &sax);
    duplicate = sax.duplicate();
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

std::string dump_json(const json& value, int indent) {
  return value.dump(indent, ' ', false, json::error_handler_t::replace);
}

}  // namespace doodle
