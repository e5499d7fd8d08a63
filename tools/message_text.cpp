// message_text.cpp — see message_text.hpp.
#include "tools/message_text.hpp"

#include <algorithm>
#include <cstdio>
#include <unordered_map>
#include <vector>

namespace mechgen::tools {

namespace {

bool continuation_byte(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

// `stretch` itself when it has at most `keep` code points, else its first `keep` and
// "… (N characters)".
std::string cut(std::string_view stretch, std::size_t keep) {
  std::size_t count = 0, end = stretch.size();
  for (std::size_t i = 0; i < stretch.size(); ++i) {
    if (continuation_byte(stretch[i])) continue;
    if (count == keep) end = i;
    ++count;
  }
  if (count <= keep) return std::string(stretch);
  return std::string(stretch.substr(0, end)) + "\u2026 (" + std::to_string(count) + " characters)";
}

// Which bytes of `message` lie in a stretch of at least `w` bytes copied from one of `inputs`:
// the message's windows of w bytes are looked up in every input's. A window found is marked
// once and forgotten, so that a value repeated many times costs no more than once.
std::vector<bool> copied_bytes(std::string_view message, std::span<const std::string_view> inputs,
                               std::size_t w) {
  std::vector<bool> copied(message.size(), false);
  std::unordered_map<std::string_view, std::vector<std::size_t>> windows;
  for (std::size_t p = 0; p + w <= message.size(); ++p) windows[message.substr(p, w)].push_back(p);
  for (std::string_view input : inputs)
    for (std::size_t p = 0; p + w <= input.size() && !windows.empty(); ++p) {
      const auto found = windows.find(input.substr(p, w));
      if (found == windows.end()) continue;
      for (std::size_t start : found->second)
        std::fill(copied.begin() + static_cast<std::ptrdiff_t>(start),
                  copied.begin() + static_cast<std::ptrdiff_t>(start + w), true);
      windows.erase(found);
    }
  return copied;
}

}  // namespace

std::string shorten_echoes(std::string_view message, std::span<const std::string_view> inputs,
                           std::size_t keep) {
  const std::size_t w = keep + 1;  // bytes: a stretch shorter than this has at most `keep` characters
  if (message.size() < w) return std::string(message);
  const std::vector<bool> copied = copied_bytes(message, inputs, w);
  std::string out;
  for (std::size_t p = 0; p < message.size();) {
    std::size_t end = p;
    while (end < message.size() && copied[end]) ++end;
    if (end == p) {
      out += message[p++];
    } else {
      out += cut(message.substr(p, end - p), keep);
      p = end;
    }
  }
  return out;
}

std::string escape_control_characters(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  char hex[8];
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    const auto next = i + 1 < text.size() ? static_cast<unsigned char>(text[i + 1]) : 0u;
    if (c == 0xC2 && next >= 0x80 && next <= 0x9F) {  // a C1 control in UTF-8 (U+0080..U+009F)
      std::snprintf(hex, sizeof hex, "\\u%04x", next);
      out += hex;
      ++i;
    } else if (c >= 0x20 && c != 0x7F) {
      out += text[i];
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\0') {
      out += "\\0";
    } else {
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    }
  }
  return out;
}

}  // namespace mechgen::tools
