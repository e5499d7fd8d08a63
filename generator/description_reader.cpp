// description_reader.cpp — what every section of a description is read with: a map's fields, a
// map of named items, scalars, names in the one namespace of symbols, expressions, vectors.
#include "description_reader.hpp"

#include <algorithm>
#include <filesystem>
#include <set>

#include "cpp_names.hpp"
#include "description_values.hpp"
#include "message_text.hpp"
#include "reader_messages.hpp"

namespace mechgen::loader {

Reader::Fields::Fields(Reader& r, const YAML::Node& map, const Mark& where,
                       const std::string& owner, const std::vector<std::string>& known,
                       const std::vector<std::string>& required) {
  if (!map.IsMap()) r.fail(r.mark(map, where), owner + " must be a map, got " + kind_of(map));
  for (auto it = map.begin(); it != map.end(); ++it) {
    Mark m = r.mark(it->first, where);
    if (!it->first.IsScalar()) r.fail(m, "keys must be names, got " + kind_of(it->first));
    std::string key = it->first.Scalar();
    if (std::find(known.begin(), known.end(), key) == known.end())
      r.fail(m, "unknown key " + quote(key) + " in " + owner + did_you_mean(key, known));
    if (const Entry* first = find(key))
      r.fail(m, "duplicate key '" + key + "' in " + owner + " (first at " + at(first->mark) + ")");
    entries_.push_back({key, m, it->second});
  }
  for (const auto& k : required)
    if (!find(k)) r.fail(r.mark(map, where), owner + " is missing the key '" + k + "'");
}

// The entries of a map of named items (parameters, frames, ...); null is an empty map.
std::vector<Entry> Reader::map_entries(const YAML::Node& map, const Mark& where,
                                       const std::string& what, const std::string& item) {
  std::vector<Entry> entries;
  if (map.IsNull()) return entries;
  if (!map.IsMap()) fail(mark(map, where), what + " must be a map, got " + kind_of(map));
  std::map<std::string, std::size_t> index;  // key -> entry: O(n log n), for 1.25 M parameters
  for (auto it = map.begin(); it != map.end(); ++it) {
    Mark m = mark(it->first, where);
    if (!it->first.IsScalar())
      fail(m, "a " + item + " name must be a name, got " + kind_of(it->first));
    const std::string& key = it->first.Scalar();
    auto [first, inserted] = index.emplace(key, entries.size());
    if (!inserted)
      fail(m, "duplicate " + item + " " + quote(key) + " (first at " +
                  at(entries[first->second].mark) + ")");
    entries.push_back({key, m, it->second});
  }
  return entries;
}

std::string Reader::scalar(const YAML::Node& n, const Mark& where, const std::string& what) {
  if (n.IsNull()) fail(where, what + " has no value");
  if (!n.IsScalar()) fail(mark(n, where), what + " must be a scalar, got " + kind_of(n));
  return n.Scalar();
}

void Reader::check_name(const std::string& name, const Mark& m, const std::string& kind) {
  if (const std::string problem = name_problem(name, kind); !problem.empty()) fail(m, problem);
}

// Parameters, coordinates and speeds share one namespace, free of the expression language's
// own names.
void Reader::declare_symbol(const std::string& name, const Mark& m, const std::string& kind) {
  check_name(name, m, kind);
  static const std::set<std::string> reserved = {"pi", "t", "e", "I"};
  if (reserved.count(name) || ExpressionParser::functions().count(name))
    fail(m, "'" + name + "' is reserved in expressions and cannot name a " + kind);
  auto [it, inserted] = symbols_.emplace(name, Declared{kind, m});
  if (!inserted && it->second.kind == kind)
    fail(m, "duplicate " + kind + " '" + name + "' (first at " + where(it->second.mark) + ")");
  if (!inserted)
    fail(m, kind + " '" + name + "' has the same name as the " + it->second.kind + " at " +
                where(it->second.mark));
}

Expr Reader::expression(const YAML::Node& n, const Mark& where, const std::string& what,
                        Allowed allowed, const ExpressionParser& parser) {
  std::string text = scalar(n, where, what);
  Mark start = mark(n, where);
  // yaml-cpp marks a quoted scalar at its quote. Columns inside the text are exact only when the
  // scalar is written verbatim (no escapes, no line folding); otherwise point at its start.
  auto pos = static_cast<std::size_t>(std::max(n.Mark().pos, 0));
  bool quoted = pos < source_.size() && (source_[pos] == '"' || source_[pos] == '\'');
  std::size_t text_pos = pos + (quoted ? 1 : 0);
  bool verbatim = n.Mark().pos >= 0 && text_pos <= source_.size() &&
                  source_.compare(text_pos, text.size(), text) == 0;
  if (verbatim && quoted) ++start.column;
  try {
    GiNaC::ex value = parser.parse(text, start, allowed, what);
    // What depends on parameters only is computed at their defaults too: acos(l1) with l1 = 2
    // would make the kernels compute NaN with the description's own values.
    if (!defaults_.empty()) check_values(value, defaults_, start, " at the parameters' defaults");
    return {value, start};
  } catch (const DescriptionError& e) {
    if (verbatim) throw;
    throw DescriptionError(mark(n, where), e.what());
  }
}

// A vector [x, y] (planar) or [x, y, z] (spatial); absent: zero.
Vec3 Reader::vector(const Entry* e, const Mark& where, const std::string& what, Allowed allowed,
                    const ExpressionParser& parser) {
  if (!e) return vec(zero(where), zero(where), zero(where), where);
  const YAML::Node& n = e->value;
  Mark m = mark(n, e->mark);
  const std::string shape = d_.planar ? "[x, y]" : "[x, y, z]";
  if (n.IsNull()) fail(e->mark, what + " has no value");
  if (!n.IsSequence()) fail(m, what + " must be a vector " + shape + ", got " + kind_of(n));
  if (d_.planar && n.size() == 3)
    fail(m, what + " has 3 components, but the description is planar; write 'dimensions: 3' "
                   "at the top for a spatial mechanism");
  const std::size_t size = d_.planar ? 2 : 3;
  if (n.size() != size)
    fail(m, what + " must have " + std::to_string(size) + " components " + shape + ", got " +
                std::to_string(n.size()));
  Expr x = expression(n[0], m, what, allowed, parser);
  Expr y = expression(n[1], m, what, allowed, parser);
  Expr z = d_.planar ? zero(m) : expression(n[2], m, what, allowed, parser);
  return vec(std::move(x), std::move(y), std::move(z), m);
}

// An axis or a direction: x, y or z, or a vector. A numeric vector is normalised; a symbolic
// one must already be a unit vector (it cannot be checked for every value of the parameters).
Vec3 Reader::unit_vector(const Entry& e, const std::string& what, const ExpressionParser& parser) {
  Mark m = mark(e.value, e.mark);
  if (e.value.IsScalar()) {
    const std::string name = e.value.Scalar();
    const int axis = name == "x" ? 0 : name == "y" ? 1 : name == "z" ? 2 : -1;
    if (axis < 0)
      fail(m, what + " must be x, y, z or a vector, got " + quote(name));
    if (d_.planar && axis == 2)
      fail(m, what + " is z, but the description is planar; write 'dimensions: 3' at the top "
                     "for a spatial mechanism");
    return vec({axis == 0 ? 1 : 0, m}, {axis == 1 ? 1 : 0, m}, {axis == 2 ? 1 : 0, m}, m);
  }
  Vec3 v = vector(&e, e.mark, what, Allowed::parameters, parser);
  GiNaC::ex n2 = (v.x.value * v.x.value + v.y.value * v.y.value + v.z.value * v.z.value).expand();
  if (is_constant(n2)) {
    auto value = finite_value(n2);
    if (!value || *value <= 0) fail(v.mark, what + " must be a nonzero real vector");
    if (!(n2 - 1).is_zero() && abs(*value - 1) > 1e-14)
      for (Expr* c : {&v.x, &v.y, &v.z}) c->value = c->value / sqrt(n2);
  }
  return v;
}

// A mass or an inertia that is a plain number must be positive; one written with parameters
// must not be negative at their defaults (a default of -1 for a mass made M indefinite).
void Reader::check_positive(const Expr& e, const YAML::Node& n, const std::string& what) {
  check_sign(e, n, what, true);
}

// A spring's stiffness or free length: the same, but 0 is accepted (a zero free length).
void Reader::check_not_negative(const Expr& e, const YAML::Node& n, const std::string& what) {
  check_sign(e, n, what, false);
}

void Reader::check_sign(const Expr& e, const YAML::Node& n, const std::string& what, bool strict) {
  if (!is_constant(e.value)) {
    auto v = finite_value(e.value.subs(defaults_));
    if (v && v->is_negative())
      fail(e.mark, what + " must not be negative, but is " + number_text(*v) +
                       " at the parameters' defaults");
    return;
  }
  auto v = finite_value(e.value);
  if (!v) fail(e.mark, what + " must be a finite real number, got " + quote(n.Scalar()));
  if (strict && *v <= 0) fail(e.mark, what + " must be positive, got " + quote(n.Scalar()));
  if (v->is_negative()) fail(e.mark, what + " must not be negative, got " + quote(n.Scalar()));
}

std::string Reader::where(const Mark& m) const {
  if (m.file == file_) return at(m);
  auto relative = std::filesystem::path(m.file).lexically_relative(
      std::filesystem::path(file_).parent_path());
  return (relative.empty() ? m.file : relative.string()) + ":" + at(m);
}

}  // namespace mechgen::loader
