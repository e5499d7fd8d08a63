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

}  // namespace mechgen::tools
