// assignments.hpp — the K=V lists of the command line ("--q th1=0.3,th2=-0.7"), and the names they
// may use.
//
//   parse_assignments   "K=V,K=V" (the option may be repeated) -> {name, value}; refuses empty
//                       entries, a missing name or value, duplicates, and values that are not a
//                       finite number (InputError naming the option);
//   index_by_name       a name's position in a NameSet, or InputError listing the names known;
//   values_by_name      a vector over a NameSet, the entries not given at a fallback.
#pragma once

#include "tools/input_error.hpp"

#include <Eigen/Core>

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace mechgen::tools {

struct Assignment {
  std::string name;
  double value;
};

// What an option's names refer to, for lookups and messages.
struct NameSet {
  std::span<const std::string_view> names;
  const char* singular;  // "unknown <singular> 'x'"
  const char* plural;    // "(<plural>: a, b)"
};

std::string join(std::span<const std::string_view> names);  // "a, b, c"
std::string_view trim(std::string_view s);                  // without leading and trailing blanks

// `text` as a finite double; `name` and `option` for the message.
double parse_value(std::string_view text, std::string_view name, std::string_view option);

std::vector<Assignment> parse_assignments(const std::vector<std::string>& args, std::string_view option);

int index_by_name(const NameSet& set, std::string_view name, std::string_view option);

// Values by position in `set.names`; entries not given keep `fallback`.
Eigen::VectorXd values_by_name(const std::vector<Assignment>& assignments, const NameSet& set,
                               std::string_view option, double fallback);

}  // namespace mechgen::tools
