// How an error message shows text taken from the input: header-only, no sim dependencies, so
// config loading and the CSV reader (analysis/) quote input the same way.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

namespace battswarm {

// The length (1-4) of the well-formed UTF-8 sequence starting at text[i], with its code point
// in *cp, or 0 when the bytes there are not UTF-8 (a stray continuation byte, an overlong or
// truncated sequence, a surrogate, a code point above U+10FFFF).
inline size_t utf8_sequence(const std::string& text, size_t i, uint32_t* cp) {
  const auto at = [&](size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = at(i);
  if (c < 0x80) {
    *cp = c;
    return 1;
  }
  size_t len = 0;
  uint32_t v = 0, min = 0;
  if ((c & 0xE0) == 0xC0) len = 2, v = c & 0x1F, min = 0x80;
  else if ((c & 0xF0) == 0xE0) len = 3, v = c & 0x0F, min = 0x800;
  else if ((c & 0xF8) == 0xF0) len = 4, v = c & 0x07, min = 0x10000;
  else return 0;
  if (i + len > text.size()) return 0;
  for (size_t k = 1; k < len; ++k) {
    if ((at(i + k) & 0xC0) != 0x80) return 0;
    v = (v << 6) | (at(i + k) & 0x3F);
  }
  if (v < min || v > 0x10FFFF || (v >= 0xD800 && v <= 0xDFFF)) return 0;
  *cp = v;
  return len;
}

// `text` as valid UTF-8 on one line: control characters escaped (\n, \t, \x00, and \u0085,
// \u2028, \u2029, which some tools break lines at), bytes that are not UTF-8 as \xNN; cut
// after about max_bytes (between characters) with the full length noted. Idempotent.
inline std::string message_text(const std::string& text, size_t max_bytes = 60) {
  std::string out;
  size_t i = 0;
  while (i < text.size()) {
    if (out.size() >= max_bytes) break;
    uint32_t cp = 0;
    const size_t len = utf8_sequence(text, i, &cp);
    char buf[12];
    if (len == 0) {
      std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned char>(text[i]));
      out += buf;
      ++i;
      continue;
    }
    if (cp == '\n') out += "\\n";
    else if (cp == '\r') out += "\\r";
    else if (cp == '\t') out += "\\t";
    else if (cp < 0x20 || cp == 0x7f) {
      std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned>(cp));
      out += buf;
    } else if ((cp >= 0x80 && cp < 0xA0) || cp == 0x2028 || cp == 0x2029) {
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(cp));
      out += buf;
    } else {
      out.append(text, i, len);
    }
    i += len;
  }
  if (i < text.size()) out += "... (" + std::to_string(text.size()) + " bytes)";
  return out;
}

// A file or folder name in a message: escaped like message_text but never cut short, since a
// path cut in the middle names no file. PATH_MAX (4096) bounds what the system accepts anyway.
inline std::string path_text(const std::string& path) { return message_text(path, 4096); }

// A whole message on one line, whatever names it quotes: the last guard of the one-line rule for
// messages built from raw paths (path_text's escapes pass through unchanged).
inline std::string message_line(const std::string& message) { return message_text(message, message.size() * 6 + 1); }

}  // namespace battswarm
