// Text from outside (a file name, a vocabulary, a plugin's message) made safe to print as one line
// of a terminal or a log: what the CLI prints on stderr goes through it.
#pragma once
#include <string>
#include <string_view>

namespace doodle {

// `text` with control characters (a newline or a NUL from a file name) escaped as `\n`, `\t`, `\r`,
// `\xNN` or, for C1 controls, `\u00NN`, and bytes that are not UTF-8 as `\xNN`. Valid UTF-8 text
// without controls passes unchanged.
std::string printable_line(std::string_view text);

}  // namespace doodle
