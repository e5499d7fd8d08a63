// input_files.hpp — the files a generation read, which none of its outputs may replace.
#pragma once

#include "description.hpp"

#include <string>
#include <vector>

namespace mechgen {

// The description's file and every part file it includes, as the marks of the loaded
// description name them (each once, the description first).
std::vector<std::string> input_files(const Description& d);

// `files` as `mechgen --inputs` writes them: each made absolute (from the current folder), one a
// line. std::runtime_error for a name holding a newline, which one a line cannot carry.
std::string input_list(const std::vector<std::string>& files);

}  // namespace mechgen
