// output_targets.hpp — what is refused before anything is written: an output set that could not
// be written whole, or that would destroy what the generation read.
#pragma once

#include <string>
#include <vector>

namespace mechgen {

// Throws std::runtime_error("cannot write PATH: reason") for the first of `targets` that
//   - has no file name, or names something other than a regular file or a symbolic link (a
//     directory, a FIFO, a device, a socket; a link is replaced by the new file, never followed);
//   - is the same file as an earlier target: the same folder after resolving `.`, `..` and
//     links, and the same name, or a hard link to it;
//   - is one of `inputs` (the description, its part files, the templates), or a symbolic link
//     to one: replacing a link on an input's path would change what the input's path names.
void check_output_targets(const std::vector<std::string>& targets, const std::vector<std::string>& inputs);

}  // namespace mechgen
