// load_description.hpp — a description file -> a validated Description (format:
// docs/description-format.md). Every problem is a DescriptionError at the offending YAML.
#pragma once

#include <string>

#include "description.hpp"
#include "diagnostic.hpp"

namespace mechgen {

// Reads the file at `path`; marks name the file as `path` is written.
Description load_description(const std::string& path);

// The same from text already in memory (`file` only names it in marks).
Description parse_description(const std::string& text, const std::string& file);

}  // namespace mechgen
