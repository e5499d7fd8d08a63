// input_error.hpp — bad input to a command-line tool: reported on one line, exit 1.
//
// mechsim's commands throw it with the message only; mechsim.cpp prints it after "mechsim: error: "
// (tools/message_text.hpp makes it one line, however much of the command line it quotes).
#pragma once

#include <stdexcept>

namespace mechgen::tools {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Bad input whose message names files (a description given by its path, the cache folder, a
// compiler's log): printed with its control characters escaped but nothing cut short, since a
// path cut short is of no use.
struct FileInputError : InputError {
  using InputError::InputError;
};

// mechgen's own line about a bad description (`FILE:LINE:COL: error: …`), printed as mechgen
// printed it.
struct PassedThroughError : InputError {
  using InputError::InputError;
};

}  // namespace mechgen::tools
