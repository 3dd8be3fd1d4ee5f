// Reading JSON text as every reader of doodle's files needs it: errors with a line and column,
// nesting bounded before parsing, and a key given twice in one object refused with its place
// (nlohmann would keep the last one silently).
#pragma once
#include <doodle/diagnostics.hpp>

#include <nlohmann/json.hpp>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace doodle {

// The parsed document, or what is wrong and where ("invalid JSON at line 3, column 7 (...)",
// "character.preset: key given twice"). The Diagnostic has no file: callers prefix it.
// A NUL byte anywhere is refused ("invalid JSON at line 1, column 90: a NUL byte"): nlohmann would
// take it for the end of the input and ignore whatever follows.
// Out of memory while parsing is an error too ("out of memory reading it"), not an exception.
Result<nlohmann::json> parse_json_text(std::string_view text, int max_depth = 64);

// What parse_json_text and a reader's own limits are checked against before anything is built.
struct JsonShape {
  int depth = 0;           // how deep arrays and objects nest
  size_t containers = 0;   // arrays and objects
  size_t bare_arrays = 0;  // arrays holding no value of their own but arrays and objects (an empty one too)
  size_t strings = 0;      // string values and keys, each of which the DOM spends fifty bytes on
  size_t commas = 0;       // between values and members: a container of n holds n - 1
};
// One pass over the text (strings skipped), allocating only as deep as it nests.
JsonShape scan_json_shape(std::string_view text);

// The message of a document that did not fit in memory (the caller names the file).
inline constexpr const char* kOutOfMemoryReading = "out of memory reading it";

// Empties `value` (it becomes null) from its leaves up, allocating nothing. nlohmann's destructor
// first moves a container's elements into a new vector, and under memory pressure that throws in a
// destructor (std::terminate): a reader that may run out of memory frees its documents with this.
void free_json(nlohmann::json& value) noexcept;

// free_json on every way out of a scope, the unwinding from std::bad_alloc included.
class FreeJsonOnExit {
 public:
  explicit FreeJsonOnExit(nlohmann::json& value) : value_(value) {}
  FreeJsonOnExit(const FreeJsonOnExit&) = delete;
  FreeJsonOnExit& operator=(const FreeJsonOnExit&) = delete;
  ~FreeJsonOnExit() { free_json(value_); }

 private:
  nlohmann::json& value_;
};

// `value` as JSON text (indent as nlohmann's dump: -1 compact), always valid UTF-8: a string with
// bytes that are not UTF-8 (a file name, a message quoting one) has them replaced by U+FFFD
// rather than making the dump throw. Every JSON that doodle prints or writes goes through it.
std::string dump_json(const nlohmann::json& value, int indent = -1);

// JSON text written as it goes, without building a document: the same bytes as dump_json(value, 2)
// (or, compact, dump_json(value)) of the document it describes, provided each object's keys come
// in sorted order (nlohmann's objects are sorted maps). For outputs with many values (`recognize
// --json` and `bake --json` of a long doodle), where building the document cost more than writing
// it. The text may be taken from `out` and `out` cleared between values: the writer only appends.
class JsonWriter {
 public:
  enum class Layout { indented, compact };
  explicit JsonWriter(std::string& out, Layout layout = Layout::indented) : out_(out), layout_(layout) {}
  void begin_object() { open('{'); }
  void end_object() { close('}'); }
  void begin_array() { open('['); }
  void end_array() { close(']'); }
  // The key of the object's next value.
  void key(std::string_view name);
  void value(double number);
  void value(long long number);
  void value(unsigned long long number);
  void value(int number) { value(static_cast<long long>(number)); }
  void value(unsigned long number) { value(static_cast<unsigned long long>(number)); }
  void value(bool truth);
  void value(std::string_view text);
  void value(const char* text) { value(std::string_view(text)); }
  void value(const std::string& text) { value(std::string_view(text)); }
  void value(std::nullptr_t);
  // A document made elsewhere, at this place and depth.
  void value(const nlohmann::json& document);
  // A key and its value.
  template <class Value>
  void field(std::string_view name, const Value& v) {
    key(name);
    value(v);
  }

 private:
  void open(char bracket);
  void close(char bracket);
  void before_value();  // the comma and the line of an array's element; nothing after a key
  void write_string(std::string_view text);

  std::string& out_;
  Layout layout_;
  std::vector<size_t> counts_;  // values so far in each open container
  bool after_key_ = false;
};

}  // namespace doodle
