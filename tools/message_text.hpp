// message_text.hpp — a one-line message from text that may carry what a user typed.
//
// A diagnostic quotes the values it refuses, and a value can be anything the shell passes: 131 000
// characters, a newline, an escape sequence that a terminal obeys. one_line() makes any message
// safe to print on one line, so that the reporting code needs no care at each throw:
//   - every stretch of the message longer than `keep` (60) characters that is copied from one of
//     `inputs` (the command-line arguments; a value is a piece of one) is cut to its first 60
//     characters and "… (N characters)", N its whole length;
//   - then every control character (C0, DEL, and C1 written in UTF-8) becomes an escape: \n, \r,
//     \t, \0, else \xNN (C1: \u0080 ... \u009f). A NUL can then no longer end the text early, nor
//     a newline split the line. Backslashes are kept as they are: the text is for reading.
// Characters are counted as UTF-8 code points, and a cut never splits one.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

namespace mechgen::tools {

inline constexpr std::size_t echo_keep = 60;

std::string escape_control_characters(std::string_view text);

std::string shorten_echoes(std::string_view message, std::span<const std::string_view> inputs,
                           std::size_t keep = echo_keep);

inline std::string one_line(std::string_view message, std::span<const std::string_view> inputs) {
  return escape_control_characters(shorten_echoes(message, inputs));
}

}  // namespace mechgen::tools
