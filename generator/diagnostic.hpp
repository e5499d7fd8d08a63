// diagnostic.hpp — the one error type of the generator: a message tied to a place in a file.
#pragma once

#include "description.hpp"

#include <stdexcept>
#include <string>

namespace mechgen {

class DescriptionError : public std::runtime_error {
 public:
  DescriptionError(Mark mark, const std::string& message)
      : std::runtime_error(message), mark_(std::move(mark)) {}
  const Mark& mark() const { return mark_; }
  // "FILE:LINE:COL: error: message" — the one line a user sees.
  std::string formatted() const {
    return mark_.file + ":" + std::to_string(mark_.line) + ":" + std::to_string(mark_.column) +
           ": error: " + what();
  }

 private:
  Mark mark_;
};

}  // namespace mechgen
