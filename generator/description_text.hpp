// description_text.hpp — a description's or a part file's text: read from a regular file of
// bounded size, and checked to be UTF-8 text before YAML sees it (internal to the loader).
#pragma once

#include <optional>
#include <string>

namespace mechgen::loader {

// A file's whole text, or why it has none. `opened` tells a file that could not be opened
// (`problem` is strerror's text) from one that is not a regular file or too large (`problem`
// says so after "it" or "include 'x'": "is a directory").
struct FileText {
  std::optional<std::string> text;
  bool opened = false;
  std::string problem;
};

// The text of the file at `path`, which must be a regular file no larger than the loader's limit.
FileText read_text_file(const std::string& path);

// Throws a DescriptionError at the first byte that is not UTF-8 text or is a control character
// other than tab, newline and carriage return.
void check_text(const std::string& file, const std::string& text);

// A byte as a message shows it: "0x1b".
std::string hex_byte(unsigned char c);

}  // namespace mechgen::loader
