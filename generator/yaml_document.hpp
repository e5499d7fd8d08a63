// yaml_document.hpp — the one YAML document of a description or a part file, its text checked
// first (internal to the loader).
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

namespace mechgen::loader {

// The one YAML document of a file (a description or a part), checked as text first. `source`
// receives the text yaml-cpp read (without a byte order mark), for column checks. `expected`
// ("a mechanism description") and `one` ("a description") name what the file holds in messages.
YAML::Node load_yaml(const std::string& text, const std::string& file, std::string& source,
                     const std::string& expected, const std::string& one);

}  // namespace mechgen::loader
