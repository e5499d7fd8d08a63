// child_process.hpp — running a helper program (gnuplot, mechgen, a compiler) without a shell:
// the program is found on PATH and started by posix_spawn with an argument list, so no file name
// or label ever becomes part of a command line.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace mechgen::tools {

// The first executable `name` in the directories of $PATH, or "" when there is none.
std::string find_on_path(std::string_view name);

// Runs `program` (a path) with no arguments, `input` on its standard input, its standard output
// into the descriptor `output` and its standard error shared with this process. Returns its exit
// status (128 + N when killed by signal N); throws std::runtime_error when it cannot be started.
int run_with_input(const std::string& program, std::string_view input, int output);

// Runs `program` (a path) with the arguments `args` (after argv[0], the program), standard input
// from /dev/null and standard output and error both into the descriptor `output`; waits for it.
// Returns its exit status as run_with_input does, and throws as it does.
int run_program(const std::string& program, const std::vector<std::string>& args, int output);

}  // namespace mechgen::tools
