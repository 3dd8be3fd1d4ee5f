// printable_line: what reaches stderr as one message stays one line of valid UTF-8, whatever bytes
// a file name, a vocabulary or a plugin put into it.
#include <doodle/printable_text.hpp>

#include <cstdint>
#include <cstdio>

namespace doodle {
namespace {

// The length of the valid UTF-8 sequence that starts text[i], or 0 when it is not one (a stray
// continuation byte, a truncated sequence, an overlong form, a surrogate, beyond U+10FFFF).
size_t utf8_sequence_length(std::string_view text, size_t i, uint32_t& code_point) {
  auto byte = [&](size_t k) { return uint8_t(text[k]); };
  uint8_t lead = byte(i);
  size_t length = lead >= 0xF0 && lead <= 0xF4 ? 4 : lead >= 0xE0 ? 3 : lead >= 0xC2 && lead <= 0xDF ? 2 : 0;
  if (lead >= 0xF5) length = 0;
  if (length == 0 || i + length > text.size()) return 0;
  code_point = lead & (0x7F >> length);
  for (size_t k = 1; k < length; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    code_point = (code_point << 6) | (byte(i + k) & 0x3F);
  }
  static constexpr uint32_t kSmallest[5] = {0, 0, 0x80, 0x800, 0x10000};
  if (code_point < kSmallest[length] || code_point > 0x10FFFF || (code_point >= 0xD800 && code_point <= 0xDFFF))
    return 0;
  return length;
}

}  // namespace

std::string printable_line(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  char escape[8];
  for (size_t i = 0; i < text.size();) {
    uint8_t c = uint8_t(text[i]);
    if (c >= 0x20 && c < 0x7F) {
      out.push_back(char(c));
      ++i;
    } else if (c == '\n') {
      out += "\\n", ++i;
    } else if (c == '\t') {
      out += "\\t", ++i;
    } else if (c == '\r') {
      out += "\\r", ++i;
    } else if (c < 0x80) {  // the other C0 controls and DEL
      std::snprintf(escape, sizeof escape, "\\x%02x", c);
      out += escape, ++i;
    } else {
      uint32_t code_point = 0;
      size_t length = utf8_sequence_length(text, i, code_point);
      if (length == 0) {
        std::snprintf(escape, sizeof escape, "\\x%02x", c);
        out += escape, ++i;
      } else if (code_point < 0xA0) {  // C1 controls, which some terminals obey
        std::snprintf(escape, sizeof escape, "\\u%04x", unsigned(code_point));
        out += escape, i += length;
      } else {
        out.append(text.substr(i, length));
        i += length;
      }
    }
  }
  return out;
}

}  // namespace doodle
