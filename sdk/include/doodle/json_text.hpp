// Reading JSON text as every reader of doodle's files needs it: errors with a line and column,
// nesting bounded before parsing, and a key given twice in one object refused with its place
// (nlohmann would keep the last one silently).
#pragma once
#include <doodle/diagnostics.hpp>

#include <nlohmann/json.hpp>
#include <string_view>

namespace doodle {

// The parsed document, or what is wrong and where ("invalid JSON at line 3, column 7 (...)",
// "character.preset: key given twice"). The Diagnostic has no file: callers prefix it.
// A NUL byte anywhere is refused ("invalid JSON at line 1, column 90: a NUL byte"): nlohmann would
// take it for the end of the input and ignore whatever follows.
Result<nlohmann::json> parse_json_text(std::string_view text, int max_depth = 64);

// `value` as JSON text (indent as nlohmann's dump: -1 compact), always valid UTF-8: a string with
// bytes that are not UTF-8 (a file name, a message quoting one) has them replaced by U+FFFD
// rather than making the dump throw. Every JSON that doodle prints or writes goes through it.
std::string dump_json(const nlohmann::json& value, int indent = -1);

}  // namespace doodle
