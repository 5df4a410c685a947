// User text (a method, a swept value or key, a folder, an analysis's name or label) as it goes
// into a Markdown report: it reads as the same characters, and never opens a link, an image, an
// HTML tag, code, an autolink, or a new table cell or line.
#pragma once

#include <string>
#include <string_view>

namespace battswarm::analysis {

inline std::string md_text(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '\n' || c == '\r' || c == '\t') {
      out += ' ';  // a line break would end the table row or the paragraph
    } else if (std::string_view("\\`[]<|&!@").find(c) != std::string_view::npos ||
               (c == '/' && i > 0 && s[i - 1] == ':') || (c == '.' && i >= 3 && s.substr(i - 3, 3) == "www")) {
      // CommonMark's escape of ASCII punctuation, shown as the character itself ('>' needs none:
      // with every '<' escaped it opens no tag, and mid-line no quote)
      out += '\\';
      out += c;
    } else {
      out += c;
    }
  }
  return out;
}

// A relative path as a link destination: percent-encoded but for unreserved characters and '/',
// so that no character ends the destination, opens a title or names a scheme.
inline std::string md_link(std::string_view path) {
  static const char* const hex = "0123456789ABCDEF";
  std::string out;
  for (const char c : path) {
    const unsigned char u = static_cast<unsigned char>(c);
    if ((u >= 'A' && u <= 'Z') || (u >= 'a' && u <= 'z') || (u >= '0' && u <= '9') || std::string_view("-._~/").find(c) != std::string_view::npos) {
      out += c;
    } else {
      out += '%';
      out += hex[u >> 4];
      out += hex[u & 15];
    }
  }
  return out;
}

}  // namespace battswarm::analysis
