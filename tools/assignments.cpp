// assignments.cpp — see assignments.hpp.
#include "tools/assignments.hpp"

#include "runtime/model.hpp"

#include <charconv>
#include <cmath>

namespace mechgen::tools {

std::string join(std::span<const std::string_view> names) {
  std::string out;
  for (std::string_view n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

double parse_value(std::string_view text, std::string_view name, std::string_view option) {
  std::string_view digits = text;
  if (digits.size() > 1 && digits.front() == '+') digits.remove_prefix(1);  // from_chars rejects '+'
  double value = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  std::string where = "'";  // append: GCC 12's -Wrestrict misfires on "'" + ...
  where.append(name).append("' in ").append(option);
  if (error == std::errc::result_out_of_range)
    throw InputError("value '" + std::string(text) + "' of " + where + " is out of range");
  if (error != std::errc() || end != digits.data() + digits.size())
    throw InputError("value '" + std::string(text) + "' of " + where + " is not a number");
  if (!std::isfinite(value))
    throw InputError("value '" + std::string(text) + "' of " + where + " is not finite");
  return value;
}

namespace {

// One entry "K=V" of `arg`, checked against the entries before it.
Assignment parse_entry(std::string_view entry, const std::string& arg, std::string_view option,
                       const std::vector<Assignment>& before) {
  if (entry.empty()) throw InputError("empty entry in " + std::string(option) + " '" + arg + "'");
  const auto equals = entry.find('=');
  if (equals == std::string_view::npos)
    throw InputError("expected NAME=VALUE in " + std::string(option) + ", got '" + std::string(entry) + "'");
  const std::string_view name = trim(entry.substr(0, equals));
  const std::string_view value = trim(entry.substr(equals + 1));
  if (name.empty())
    throw InputError("missing name in " + std::string(option) + " entry '" + std::string(entry) + "'");
  if (value.empty()) throw InputError("missing value for '" + std::string(name) + "' in " + std::string(option));
  for (const Assignment& a : before)
    if (a.name == name) throw InputError("duplicate '" + std::string(name) + "' in " + std::string(option));
  return {std::string(name), parse_value(value, name, option)};
}

}  // namespace

std::vector<Assignment> parse_assignments(const std::vector<std::string>& args, std::string_view option) {
  std::vector<Assignment> result;
  for (const std::string& arg : args) {
    std::string_view rest = arg;
    while (true) {
      const auto comma = rest.find(',');
      result.push_back(parse_entry(trim(rest.substr(0, comma)), arg, option, result));
      if (comma == std::string_view::npos) break;
      rest.remove_prefix(comma + 1);
    }
  }
  return result;
}

int index_by_name(const NameSet& set, std::string_view name, std::string_view option) {
  const int i = runtime::index_of(set.names, name);
  if (i < 0)
    throw InputError("unknown " + std::string(set.singular) + " '" + std::string(name) + "' in " +
                     std::string(option) + " (" + set.plural + ": " + join(set.names) + ")");
  return i;
}

Eigen::VectorXd values_by_name(const std::vector<Assignment>& assignments, const NameSet& set,
                               std::string_view option, double fallback) {
  Eigen::VectorXd values = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(set.names.size()), fallback);
  for (const Assignment& a : assignments) values(index_by_name(set, a.name, option)) = a.value;
  return values;
}

}  // namespace mechgen::tools
