// read_forces.cpp — the forces: section of a subsystem, a part or the whole mechanism: named
// forces, each with a type (spring, torsion_spring) and the keys of that type.
#include <algorithm>
#include <string>
#include <vector>

#include "description_reader.hpp"
#include "description_values.hpp"
#include "message_text.hpp"
#include "reader_messages.hpp"

namespace mechgen::loader {

namespace {

const std::vector<std::string>& force_types() {
  static const std::vector<std::string> types = {"spring", "torsion_spring"};
  return types;
}

}  // namespace

// forces: name -> {type: T, ...}. `scope.subsystem` null: the whole mechanism's section.
void Reader::read_forces(const Entry& e, const ForceScope& scope, const ExpressionParser& parser) {
  for (const auto& entry : map_entries(e.value, e.mark, "forces", "force")) {
    check_name(entry.key, entry.mark, "force");
    const std::string name =
        scope.subsystem ? scope.subsystem->name + "." + entry.key : entry.key;
    for (const std::string& other : force_names_)
      if (other == name) fail(entry.mark, "duplicate force " + quote(name));
    force_names_.push_back(name);
    const std::string type = force_type(entry);
    if (type == "spring")
      place_spring(read_spring(entry, scope, parser), scope);
    else
      place_torsion_spring(read_torsion_spring(entry, scope, parser), scope);
  }
}

// The type: key, read before the others since it says which keys the force may have.
std::string Reader::force_type(const Entry& entry) {
  const std::string owner = "force '" + entry.key + "'";
  if (!entry.value.IsMap())
    fail(mark(entry.value, entry.mark), owner + " must be a map {type: ..., ...}, got " +
                                            kind_of(entry.value));
  for (auto it = entry.value.begin(); it != entry.value.end(); ++it) {
    if (!it->first.IsScalar() || it->first.Scalar() != "type") continue;
    const Mark m = mark(it->second, mark(it->first, entry.mark));
    const std::string type = scalar(it->second, m, "the type of " + owner);
    if (std::find(force_types().begin(), force_types().end(), type) == force_types().end()) {
      const std::string hint = did_you_mean(type, force_types());
      fail(m, "unknown force type " + quote(type) + " in " + owner +
                  (hint.empty() ? " (types: " + names_list(force_types()) + ")" : hint));
    }
    return type;
  }
  fail(mark(entry.value, entry.mark), owner + " is missing the key 'type' (" +
                                          names_list(force_types()) + ")");
}

// k, and the value that makes the spring's energy zero (free length, rest angle): expressions of
// parameters, neither negative at the defaults when it is a length or a stiffness.
Expr Reader::force_value(const Fields& k, const std::string& key, const std::string& what,
                         const Mark& where, const ExpressionParser& parser, bool signed_ok) {
  const Entry* e = k.find(key);
  if (!e) return zero(where);
  Expr x = expression(e->value, e->mark, what, Allowed::parameters, parser);
  if (!signed_ok) check_not_negative(x, e->value, what);
  return x;
}

Spring Reader::read_spring(const Entry& entry, const ForceScope& scope,
                           const ExpressionParser& parser) {
  const std::string owner = "spring '" + entry.key + "'";
  Fields k(*this, entry.value, entry.mark, owner, {"type", "between", "k", "L0"},
           {"between", "k"});
  const Entry& between = k.get("between");
  const Mark bm = mark(between.value, between.mark);
  if (!between.value.IsSequence() || between.value.size() != 2)
    fail(bm, "a spring is between two points [P, Q], got " +
                 (between.value.IsSequence() ? std::to_string(between.value.size()) + " items"
                                             : kind_of(between.value)));
  Spring s;
  s.name = entry.key;
  s.mark = entry.mark;
  s.point_a = force_point(between.value[0], bm, scope, owner);
  s.point_b = force_point(between.value[1], bm, scope, owner);
  if (s.point_a == s.point_b) fail(bm, owner + " joins point '" + s.point_a + "' to itself");
  s.stiffness = force_value(k, "k", "the stiffness k of " + owner, entry.mark, parser, false);
  s.free_length = force_value(k, "L0", "the free length L0 of " + owner, entry.mark, parser, false);
  return s;
}

// A spring's end: a point of the scope's subsystem, or subsystem.point for the whole mechanism.
std::string Reader::force_point(const YAML::Node& item, const Mark& where, const ForceScope& scope,
                                const std::string& owner) {
  if (!scope.subsystem) return point_name(item, where, owner);
  const Mark m = mark(item, where);
  const std::string name = scalar(item, m, "a point of " + owner);
  std::vector<std::string> points;
  for (const auto& p : scope.subsystem->points) points.push_back(p.name);
  if (std::find(points.begin(), points.end(), name) == points.end())
    fail(m, owner + " names unknown point " + quote(name) + " (" +
                (points.empty() ? "subsystem " + scope.subsystem->name + " has no points"
                                : "points of " + scope.subsystem->name + ": " + names_list(points)) +
                ")" + did_you_mean(name, points));
  return name;
}

TorsionSpring Reader::read_torsion_spring(const Entry& entry, const ForceScope& scope,
                                          const ExpressionParser& parser) {
  const std::string owner = "torsion spring '" + entry.key + "'";
  Fields k(*this, entry.value, entry.mark, owner,
           {"type", "coordinate", "between", "k", "rest_angle"}, {"k"});
  const Entry* one = k.find("coordinate");
  const Entry* two = k.find("between");
  if (!one == !two)
    fail(one ? two->mark : entry.mark,
         owner + (one ? " has both 'coordinate' and 'between'; give one of them"
                      : " needs 'coordinate: q' (on one coordinate) or 'between: [q1, q2]'"));
  TorsionSpring t;
  t.name = entry.key;
  t.mark = entry.mark;
  if (one) {
    const Coordinate& c = force_coordinate(one->value, one->mark, scope, owner);
    t.coordinates = {c.name};
    t.angle = {c.symbol, mark(one->value, one->mark)};
  } else {
    const Mark bm = mark(two->value, two->mark);
    if (!two->value.IsSequence() || two->value.size() != 2)
      fail(bm, "a torsion spring is between two coordinates [q1, q2], got " +
                   (two->value.IsSequence() ? std::to_string(two->value.size()) + " items"
                                            : kind_of(two->value)));
    const Coordinate& a = force_coordinate(two->value[0], bm, scope, owner);
    const Coordinate& b = force_coordinate(two->value[1], bm, scope, owner);
    if (a.name == b.name) fail(bm, owner + " is between coordinate '" + a.name + "' and itself");
    t.coordinates = {a.name, b.name};
    t.angle = {b.symbol - a.symbol, bm};
  }
  t.stiffness = force_value(k, "k", "the stiffness k of " + owner, entry.mark, parser, false);
  t.rest_angle = force_value(k, "rest_angle", "the rest angle of " + owner, entry.mark, parser, true);
  return t;
}

// A coordinate by the name the section uses: the subsystem's (a part's own names in a part), or
// any subsystem's for the whole mechanism.
const Coordinate& Reader::force_coordinate(const YAML::Node& item, const Mark& where,
                                           const ForceScope& scope, const std::string& owner) {
  const Mark m = mark(item, where);
  const std::string name = scalar(item, m, "a coordinate of " + owner);
  std::vector<std::string> known;
  if (scope.subsystem) {
    known = scope.written_coordinates;
    for (std::size_t i = 0; i < known.size(); ++i)
      if (known[i] == name) return scope.subsystem->coordinates[i];
  } else {
    for (const auto& s : d_.subsystems)
      for (const auto& c : s.coordinates) {
        if (c.name == name) return c;
        known.push_back(c.name);
      }
  }
  const std::string hint = did_you_mean(name, known);
  fail(m, owner + " names unknown coordinate " + quote(name) +
              (hint.empty() ? " (coordinates: " + names_list(known) + ")" : hint));
}

namespace {

// The subsystem of a qualified point name "subsystem.point", and the point's own name.
std::pair<std::string, std::string> split_point(const std::string& qualified) {
  const auto dot = qualified.find('.');
  return {qualified.substr(0, dot), qualified.substr(dot + 1)};
}

Subsystem* subsystem_of_coordinate(std::vector<Subsystem>& subsystems, const std::string& name) {
  for (auto& s : subsystems)
    for (const auto& c : s.coordinates)
      if (c.name == name) return &s;
  return nullptr;
}

}  // namespace

// A spring of the whole mechanism between two points of one subsystem is that subsystem's:
// its energy is then the subsystem's, in the report and in the subsystem's own model.
void Reader::place_spring(Spring s, const ForceScope& scope) {
  if (scope.subsystem) {
    scope.subsystem->forces.springs.push_back(std::move(s));
    return;
  }
  const std::pair<std::string, std::string> a = split_point(s.point_a), b = split_point(s.point_b);
  if (a.first != b.first) {
    d_.forces.springs.push_back(std::move(s));
    return;
  }
  auto sub = std::find_if(d_.subsystems.begin(), d_.subsystems.end(),
                          [&](const Subsystem& x) { return x.name == a.first; });
  s.point_a = a.second;
  s.point_b = b.second;
  sub->forces.springs.push_back(std::move(s));
}

void Reader::place_torsion_spring(TorsionSpring t, const ForceScope& scope) {
  if (scope.subsystem) {
    scope.subsystem->forces.torsion_springs.push_back(std::move(t));
    return;
  }
  Subsystem* first = subsystem_of_coordinate(d_.subsystems, t.coordinates.front());
  Subsystem* last = subsystem_of_coordinate(d_.subsystems, t.coordinates.back());
  (first == last ? first->forces : d_.forces).torsion_springs.push_back(std::move(t));
}

}  // namespace mechgen::loader
