// Text that came from a file or a user (a YAML key or value, a PNG chunk type, a path) made
// safe for a one-line message: control characters become \n, \r, \t or \xNN, so that no
// input can break a message in two or send a terminal its escape codes.
#pragma once

#include <string>
#include <string_view>

namespace mdock::util {

inline std::string Printable(std::string_view text) {
  static const char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (byte < 0x20 || byte == 0x7F) {
      out += "\\x";
      out += kHex[byte >> 4];
      out += kHex[byte & 0xF];
    } else {
      out += c;  // UTF-8 and the rest as they are
    }
  }
  return out;
}

}  // namespace mdock::util
