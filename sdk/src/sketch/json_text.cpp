// parse_json_text: nlohmann's DOM builder fed by its SAX parser, tracking the JSON place of each key
// so a duplicate is reported where it is; the shape scan runs first so deep input never recurses.
// free_json takes a document apart without allocating, so running out of memory is an error.
#include <doodle/json_text.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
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

// What each byte is to the shape scan: most of a sketch is digits, which only mark their array.
enum ByteClass : unsigned char { kSpace, kComma, kValue, kOpenArray, kOpenObject, kClose, kQuote };
constexpr std::array<unsigned char, 256> kByteClasses = [] {
  std::array<unsigned char, 256> classes{};
  classes.fill(kValue);
  for (unsigned char c : {' ', '\t', '\n', '\r', ':'}) classes[c] = kSpace;
  classes[','] = kComma;
  classes['['] = kOpenArray;
  classes['{'] = kOpenObject;
  classes[']'] = classes['}'] = kClose;
  classes['"'] = kQuote;
  return classes;
}();

// SWAR: the high bit of each byte of `word` that equals `byte` (the lowest one flagged is exact;
// bytes above it may be flagged wrongly, which only costs a closer look).
constexpr uint64_t kOnes = 0x0101010101010101ULL, kHighBits = 0x8080808080808080ULL;
constexpr uint64_t bytes_equal(uint64_t word, unsigned char byte) {
  const uint64_t x = word ^ (kOnes * byte);
  return (x - kOnes) & ~x & kHighBits;
}
constexpr uint64_t structural_bytes(uint64_t word) {
  return bytes_equal(word, '[') | bytes_equal(word, ']') | bytes_equal(word, '{') | bytes_equal(word, '}') |
         bytes_equal(word, '"');
}
// Exactly the bytes of `word` that equal `byte` (no borrow between bytes), for counting them.
constexpr uint64_t bytes_exactly_equal(uint64_t word, unsigned char byte) {
  constexpr uint64_t kLowBits = ~kHighBits;
  const uint64_t x = word ^ (kOnes * byte);
  return ~(((x & kLowBits) + kLowBits) | x | kLowBits);
}
// How many bytes a mask of bytes_exactly_equal flags (each 0x80 or 0): one multiply, where
// __builtin_popcountll without -mpopcnt is a library call.
constexpr size_t count_flagged_bytes(uint64_t flags) { return size_t(((flags >> 7) * kOnes) >> 56); }
// The first flagged byte's place in the text (memcpy'd words are little-endian on every target we build for).
size_t first_flagged_byte(uint64_t flags) {
  static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the scan reads words little-endian");
  return size_t(__builtin_ctzll(flags)) / 8;
}

// Where the string that opens before `from` ends: after its closing quote (one not escaped by an
// odd run of backslashes), or the text's end.
size_t end_of_string(std::string_view text, size_t from) {
  for (;;) {
    const void* found = std::memchr(text.data() + from, '"', text.size() - from);
    if (!found) return text.size();
    size_t quote = size_t(static_cast<const char*>(found) - text.data());
    size_t backslashes = 0;
    while (quote - backslashes > from && text[quote - backslashes - 1] == '\\') ++backslashes;
    if (backslashes % 2 == 0) return quote + 1;
    from = quote + 1;
  }
}

}  // namespace

JsonShape scan_json_shape(std::string_view text) {
  JsonShape shape;
  // Per open container: whether it is an array that so far holds nothing but containers; the
  // innermost one's in `bare`, those around it in `outer`. Growing only as deep as the text
  // nests, and parse_json_text refuses deep text before it is built.
  std::vector<unsigned char> outer;
  bool open = false, bare = false;
  const char* const data = text.data();
  for (size_t i = 0; i < text.size();) {
    // Inside a container already known not to be bare only brackets and quotes matter: skipped
    // to eight bytes at a time (a sketch is mostly the digits of its points).
    // Commas are counted on the way (none is inside a string: strings are skipped whole).
    if (!bare && i + 8 <= text.size()) {
      uint64_t word;
      std::memcpy(&word, data + i, 8);
      const uint64_t commas = bytes_exactly_equal(word, ',');
      if (uint64_t found = structural_bytes(word); found == 0) {
        shape.commas += count_flagged_bytes(commas);
        i += 8;
        continue;
      } else if (size_t skip = first_flagged_byte(found); skip > 0) {
        shape.commas += count_flagged_bytes(commas & ((uint64_t(1) << (8 * skip)) - 1));
        i += skip;
        continue;
      }
    }
    const unsigned char byte_class = kByteClasses[static_cast<unsigned char>(data[i])];
    if (byte_class == kValue) {  // a number, true, false or null of its own
      bare = false;
      ++i;
      continue;
    }
    if (byte_class == kComma) ++shape.commas;
    if (byte_class == kQuote) {
      bare = false;  // a string of its own, or a key: an object
      ++shape.strings;
      i = end_of_string(text, i + 1);
      continue;
    }
    if (byte_class == kOpenArray || byte_class == kOpenObject) {
      ++shape.containers;
      if (open) outer.push_back(bare);
      open = true;
      bare = byte_class == kOpenArray;
      shape.depth = std::max(shape.depth, int(outer.size()) + 1);
    } else if (byte_class == kClose && open) {  // unbalanced: the parser says where
      if (bare) ++shape.bare_arrays;
      open = !outer.empty();
      bare = open && outer.back();
      if (open) outer.pop_back();
    }
    ++i;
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

namespace {

constexpr int kIndent = 2;  // as dump_json(value, 2)

// Text nlohmann writes unchanged between its quotes: printable ASCII but the quote and backslash.
bool is_plain_text(std::string_view text) {
  return std::all_of(text.begin(), text.end(), [](char c) { return c >= 0x20 && c < 0x7f && c != '"' && c != '\\'; });
}

}  // namespace

void JsonWriter::before_value() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (counts_.empty()) return;
  if (counts_.back()++ > 0) out_ += ',';
  if (layout_ == Layout::compact) return;
  out_ += '\n';
  out_.append(counts_.size() * kIndent, ' ');
}

void JsonWriter::open(char bracket) {
  before_value();
  out_ += bracket;
  counts_.push_back(0);
}

void JsonWriter::close(char bracket) {
  const bool empty = counts_.back() == 0;
  counts_.pop_back();
  if (!empty && layout_ == Layout::indented) {
    out_ += '\n';
    out_.append(counts_.size() * kIndent, ' ');
  }
  out_ += bracket;
}

void JsonWriter::key(std::string_view name) {
  before_value();
  write_string(name);
  out_ += layout_ == Layout::compact ? ":" : ": ";
  after_key_ = true;
}

void JsonWriter::value(double number) {
  before_value();
  if (!std::isfinite(number)) {
    out_ += "null";
    return;
  }
  // nlohmann's own shortest-digits formatting, so that the text is dump_json's to the byte.
  std::array<char, 64> digits;
  char* end = nlohmann::detail::to_chars(digits.data(), digits.data() + digits.size(), number);
  out_.append(digits.data(), end);
}

void JsonWriter::value(long long number) {
  before_value();
  out_ += std::to_string(number);
}

void JsonWriter::value(unsigned long long number) {
  before_value();
  out_ += std::to_string(number);
}

void JsonWriter::value(bool truth) {
  before_value();
  out_ += truth ? "true" : "false";
}

void JsonWriter::value(std::nullptr_t) {
  before_value();
  out_ += "null";
}

void JsonWriter::value(std::string_view text) {
  before_value();
  write_string(text);
}

void JsonWriter::write_string(std::string_view text) {
  if (!is_plain_text(text)) {
    out_ += dump_json(json(std::string(text)));  // escapes and bytes that are not UTF-8, as dump_json has them
    return;
  }
  out_ += '"';
  out_ += text;
  out_ += '"';
}

void JsonWriter::value(const json& document) {
  before_value();
  if (layout_ == Layout::compact) {
    out_ += dump_json(document);
    return;
  }
  const std::string text = dump_json(document, kIndent);
  const std::string indent(counts_.size() * kIndent, ' ');
  for (char c : text) {
    out_ += c;
    if (c == '\n') out_ += indent;
  }
}

}  // namespace doodle
