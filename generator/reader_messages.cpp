// reader_messages.cpp — the pieces the loader's messages are made of.
#include "reader_messages.hpp"

#include <algorithm>
#include <vector>

namespace mechgen::loader {

namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string at(const Mark& m) { return std::to_string(m.line) + ":" + std::to_string(m.column); }

std::string kind_of(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Sequence:
      return "a sequence";
    case YAML::NodeType::Scalar:
      return "a scalar";
    default:
      return "nothing";
  }
}

std::string names_list(const std::vector<std::string>& names) {
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  return list;
}

// Only a name within two edits, and closer than its own length (so "x" does not suggest "y").
std::string did_you_mean(const std::string& name, const std::vector<std::string>& known) {
  std::string best;
  std::size_t best_distance = 3;
  for (const auto& k : known) {
    auto dist = edit_distance(name, k);
    if (dist < best_distance && dist < k.size()) best = k, best_distance = dist;
  }
  return best.empty() ? "" : " (did you mean '" + best + "'?)";
}

}  // namespace mechgen::loader
