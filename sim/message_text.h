// How an error message shows text taken from the input: header-only, no sim dependencies, so
// config loading and the CSV reader (analysis/) quote input the same way.
#pragma once

#include <cstdio>
#include <string>

namespace battswarm {

// `text` with control characters escaped (\n, \t, \x00) so that a message stays one line, cut
// after about max_bytes (between UTF-8 characters) with the full length noted.
inline std::string message_text(const std::string& text, size_t max_bytes = 60) {
  std::string out;
  size_t i = 0;
  for (; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (out.size() >= max_bytes && (c & 0xC0) != 0x80) break;
    if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else if (c == '\t') out += "\\t";
    else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  if (i < text.size()) out += "... (" + std::to_string(text.size()) + " bytes)";
  return out;
}

}  // namespace battswarm
