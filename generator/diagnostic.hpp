// diagnostic.hpp — the one error type of the generator: a message tied to a place in a file.
#pragma once

#include "description.hpp"
#include "message_text.hpp"

#include <stdexcept>
#include <string>

namespace mechgen {

class DescriptionError : public std::runtime_error {
 public:
  // Control characters in the message (from user text that reached it unescaped) are written
  // escaped: the message stays one line and is never cut short by a NUL.
  DescriptionError(Mark mark, const std::string& message)
      : std::runtime_error(shown(message, std::string::npos)), mark_(std::move(mark)) {}
  const Mark& mark() const { return mark_; }
  // "FILE:LINE:COL: error: message" — the one line a user sees; "FILE: error: message" when the
  // mark has no line (the error concerns the whole file: it cannot be read, it is empty).
  std::string formatted() const {
    const std::string file = shown(mark_.file, std::string::npos);
    if (mark_.line <= 0) return file + ": error: " + what();
    return file + ":" + std::to_string(mark_.line) + ":" + std::to_string(mark_.column) + ": error: " + what();
  }

 private:
  Mark mark_;
};

}  // namespace mechgen
