// parse_json_text: nlohmann's DOM builder fed by its SAX parser, tracking the JSON place of each key
// so a duplicate is reported where it is; the shape scan runs first so deep input never recurses.
// free_json takes a document apart without allocating, so running out of memory is an error.
#include <doodle/json_text.hpp>

#include <algorithm>
#include <new>
#include <set>
#include <string>
#include <vector>

namespace doodle {
namespace {

using nlohmann::json;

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

JsonShape scan_json_shape(std::string_view text) {
  JsonShape shape;
  // Per open container: whether it is an array that so far holds nothing but containers. Growing
  // only as deep as the text nests, and parse_json_text refuses deep text before it is built.
  std::vector<bool> bare;
  bool in_string = false, escaped = false;
  for (char c : text) {
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '[' || c == '{') {
      ++shape.containers;
      bare.push_back(c == '[');
      shape.depth = std::max(shape.depth, int(bare.size()));
    } else if (c == ']' || c == '}') {
      if (bare.empty()) continue;  // unbalanced: the parser says where
      if (bare.back()) ++shape.bare_arrays;
      bare.pop_back();
    } else if (c != ' ' && c != '\t' && c != '\n' && c != '\r' && c != ',' && c != ':' && !bare.empty()) {
      bare.back() = false;  // a string, number, true, false or null of its own (or a key: an object)
    }
    if (c == '"') in_string = true;
  }
  return shape;
}

void free_json(json& value) noexcept {
  // The way down to the container being emptied; when it is full (deeper than any reader allows),
  // the walk starts again from the top, slower but still allocating nothing.
  constexpr size_t kPathLength = 256;
  json* path[kPathLength];
  size_t depth = 0;
  path[depth++] = &value;
  while (depth > 0) {
    json& top = *path[depth - 1];
    json* last = nullptr;
    if (top.is_array() && !top.empty()) last = &top.back();
    else if (top.is_object() && !top.empty()) last = &std::prev(top.get_ref<json::object_t&>().end())->second;
    if (!last) {
      --depth;
      continue;
    }
    if ((last->is_array() || last->is_object()) && !last->empty()) {
      if (depth == kPathLength) depth = 1;
      path[depth++] = last;
      continue;
    }
    // A leaf or an empty container: nlohmann's destructor allocates nothing for it.
    if (top.is_array()) top.get_ref<json::array_t&>().pop_back();
    else top.get_ref<json::object_t&>().erase(std::prev(top.get_ref<json::object_t&>().end()));
  }
  value = nullptr;
}

Result<json> parse_json_text(std::string_view text, int max_depth) {
  if (size_t nul = text.find('\0'); nul != std::string_view::npos)
    return make_error("", "invalid JSON at " + line_and_column(text, nul) + ": a NUL byte");
  if (int depth = scan_json_shape(text).depth; depth > max_depth)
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
  } catch (const std::bad_alloc&) {
    // What was built so far is freed first: its destructor would allocate, and throw again.
    free_json(root);
    return make_error("", kOutOfMemoryReading);
  }
  if (!duplicate.empty()) return make_error(duplicate, "key given twice in one object");
  return root;
}

std::string dump_json(const json& value, int indent) {
  return value.dump(indent, ' ', false, json::error_handler_t::replace);
}

}  // namespace doodle
