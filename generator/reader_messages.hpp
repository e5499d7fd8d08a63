// reader_messages.hpp — the pieces the loader's messages are made of: a node's kind, a position,
// a list of names, the known name a misspelt one was meant to be (internal to the loader).
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "description.hpp"

namespace mechgen::loader {

// A mark as "LINE:COL" (within the file the message is about).
std::string at(const Mark& m);

// "a map", "a sequence", "a scalar" or "nothing": what a node is, for "must be ..., got ...".
std::string kind_of(const YAML::Node& n);

// "a, b, c".
std::string names_list(const std::vector<std::string>& names);

// " (did you mean 'K'?)" for the known name K closest to `name`, or "" when none is close.
std::string did_you_mean(const std::string& name, const std::vector<std::string>& known);

}  // namespace mechgen::loader
