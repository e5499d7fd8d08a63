// c_text.hpp — a description's text made safe to place in emitted C++.
//
// Text from a description or a command line (a summary, a file name) ends up in comments and
// string literals of the generated files, which users compile into their libraries. Unescaped,
// a line break would end a `//` comment and the rest of the text would be compiled; a backslash
// (or the trigraph ??/) at the end of a comment line would splice the next line of code into it.
#pragma once

#include <string>
#include <string_view>

namespace mechgen {

// For a `//` comment: every control character, backslash and second '?' of a pair is written as
// a C escape (\x0a, \x5c, \x3f), so the text holds no line break and cannot end in a backslash;
// printable ASCII and UTF-8 pass unchanged.
std::string comment_text(std::string_view text);

// A C++ string literal, quotes included: '"' and '\' escaped, control characters as octal
// escapes, '?' after '?' escaped (no trigraph).
std::string string_literal(std::string_view text);

}  // namespace mechgen
