// message_text.hpp — text from a description or a command line, made fit for a one-line message.
//
// Names, keys and file names reach error messages as the user wrote them, and YAML escapes
// ("\0", "\n", "\e") let a scalar hold any control character: a NUL cut the message short on a
// terminal, a line break split it, an escape sequence could rewrite the terminal. Header-only:
// the fuzz build links only the loader and the parser.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace mechgen {

// Longest text a message shows of one user string, in characters (code points).
inline constexpr std::size_t kShownLength = 60;

namespace message_text_detail {

// The length of the valid UTF-8 sequence starting at text[i], 0 when there is none.
inline std::size_t utf8_length(std::string_view text, std::size_t i, char32_t& code) {
  const auto c = static_cast<unsigned char>(text[i]);
  const std::size_t n = c < 0x80 ? 1 : c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC2 ? 2 : 0;
  if (n == 0 || c > 0xF4 || i + n > text.size()) return 0;
  code = n == 1 ? c : c & (0x7F >> n);
  for (std::size_t k = 1; k < n; ++k) {
    const auto d = static_cast<unsigned char>(text[i + k]);
    if ((d & 0xC0) != 0x80) return 0;
    code = (code << 6) | (d & 0x3F);
  }
  const bool overlong = (n == 3 && code < 0x800) || (n == 4 && code < 0x10000);
  if (overlong || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return 0;
  return n;
}

// C0 and C1 controls, DEL, and the Unicode line and paragraph separators.
inline bool is_control(char32_t code) {
  return code < 0x20 || (code >= 0x7F && code <= 0x9F) || code == 0x2028 || code == 0x2029;
}

// A byte that is no UTF-8 text as \xNN; a control character as \n, \t, \r, \xNN (ASCII) or
// \uNNNN.
inline std::string escape(char32_t code, bool byte) {
  if (code == '\n') return "\\n";
  if (code == '\t') return "\\t";
  if (code == '\r') return "\\r";
  char buf[16];
  std::snprintf(buf, sizeof buf, byte || code < 0x80 ? "\\x%02x" : "\\u%04x",
                static_cast<unsigned>(code));
  return buf;
}

}  // namespace message_text_detail

// `text` for a message: control characters written as \n, \t, \r, \xNN or \uNNNN, a byte
// that is not UTF-8 as \xNN; cut to `limit` characters with "…" when longer.
inline std::string shown(std::string_view text, std::size_t limit = kShownLength) {
  namespace detail = message_text_detail;
  std::string out;
  std::size_t characters = 0;
  for (std::size_t i = 0; i < text.size();) {
    if (characters == limit) return out + "…";
    char32_t code = 0;
    const std::size_t n = detail::utf8_length(text, i, code);
    if (n == 0)
      out += detail::escape(static_cast<unsigned char>(text[i]), true);
    else if (detail::is_control(code))
      out += detail::escape(code, false);
    else
      out.append(text, i, n);
    i += n == 0 ? 1 : n;
    ++characters;
  }
  return out;
}

// shown(text) between single quotes, as messages quote names.
inline std::string quote(std::string_view text) {
  std::string out = "'";  // built in steps: GCC 12 warns falsely (-Wrestrict) on "'" + ...
  out += shown(text);
  out += '\'';
  return out;
}

}  // namespace mechgen
