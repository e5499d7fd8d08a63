// Text from a description reaching emitted C++ (generator/c_text.hpp): a comment can neither end
// nor be spliced onto the next line, and a string literal means exactly its text.
#include "c_text.hpp"

#include <gtest/gtest.h>

#include <string>

using mechgen::comment_text;
using mechgen::string_literal;

TEST(CommentText, PlainTextPassesUnchanged) {
  EXPECT_EQ(comment_text("Two-link planar arm (eqs. 1-47), φ ∈ [0, π]?"),
            "Two-link planar arm (eqs. 1-47), φ ∈ [0, π]?");
}

TEST(CommentText, LineBreaksAndNulAreEscaped) {
  EXPECT_EQ(comment_text("x\n#error injected"), "x\\x0a#error injected");
  EXPECT_EQ(comment_text("x\r#error"), "x\\x0d#error");
  EXPECT_EQ(comment_text(std::string("a\0b", 3)), "a\\x00b");
  EXPECT_EQ(comment_text("tab\there\x7f"), "tab\\x09here\\x7f");
}

// A backslash at the end of a `//` line would splice the next line into the comment; so would
// the trigraph ??/ where trigraphs are enabled (-std=c++14, -trigraphs).
TEST(CommentText, CannotEndInALineSplice) {
  EXPECT_EQ(comment_text("ends in \\"), "ends in \\x5c");
  EXPECT_EQ(comment_text("trigraph ?" "?/"), "trigraph ?\\x3f/");
  EXPECT_EQ(comment_text("???"), "?\\x3f\\x3f");
  for (const std::string s : {"\\", "a\\\\", "?" "?/", "\\\n", "x\\\r\n"}) {
    const std::string c = comment_text(s);
    EXPECT_EQ(c.find_first_of("\n\r"), std::string::npos) << s;
    EXPECT_NE(c.back(), '\\') << s;
    EXPECT_EQ(c.find("??"), std::string::npos) << s;
  }
}

TEST(StringLiteral, EscapesWhatCEscapes) {
  EXPECT_EQ(string_literal("th1"), "\"th1\"");
  EXPECT_EQ(string_literal("a\"b"), "\"a\\\"b\"");
  EXPECT_EQ(string_literal("a\\b"), "\"a\\\\b\"");
  EXPECT_EQ(string_literal("a\nb"), "\"a\\012b\"");
  EXPECT_EQ(string_literal(std::string("\0" "1", 2)), "\"\\0001\"");  // octal: never runs on
  EXPECT_EQ(string_literal("?" "?/"), "\"?\\?/\"");
}
