// c_text.cpp — see c_text.hpp.
#include "c_text.hpp"

#include <cstdio>

namespace mechgen {

namespace {

bool is_control(unsigned char c) { return c < 0x20 || c == 0x7f; }

std::string hex_escape(unsigned char c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "\\x%02x", c);
  return buf;
}

}  // namespace

std::string comment_text(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    const bool trigraph = c == '?' && i > 0 && text[i - 1] == '?';
    if (is_control(c) || c == '\\' || trigraph)
      out += hex_escape(c);
    else
      out += static_cast<char>(c);
  }
  return out;
}

std::string string_literal(std::string_view text) {
  std::string out = "\"";
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '"' || c == '\\' || (c == '?' && i > 0 && text[i - 1] == '?')) {
      out += '\\';
      out += static_cast<char>(c);
    } else if (is_control(c)) {
      char buf[8];  // octal: unlike \x, it takes at most three digits, whatever follows
      std::snprintf(buf, sizeof buf, "\\%03o", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

}  // namespace mechgen
