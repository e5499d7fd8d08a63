// read_joining.cpp — what joins the subsystems into one mechanism: actuators, the independent
// coordinates, couplings, distances, constraints and the assembly guess of a closed chain.
#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "description_reader.hpp"
#include "description_values.hpp"
#include "message_text.hpp"
#include "reader_messages.hpp"

namespace mechgen::loader {

void Reader::read_actuators(const Entry& e) {
  std::map<std::string, const Actuator*> by_coordinate;
  for (const auto& entry : map_entries(e.value, e.mark, "actuators", "actuator")) {
    check_name(entry.key, entry.mark, "actuator");
    std::string owner = "actuator '" + entry.key + "'";
    std::string coordinate = scalar(entry.value, entry.mark, "the coordinate of " + owner);
    Mark m = mark(entry.value, entry.mark);
    if (!owner_of_.count(coordinate))
      fail(m, owner + " acts on unknown coordinate " + quote(coordinate));
    d_.actuators.push_back({entry.key, coordinate, entry.mark});
  }
  for (const auto& a : d_.actuators) {
    auto [it, inserted] = by_coordinate.emplace(a.coordinate, &a);
    if (!inserted)
      fail(a.mark, "coordinate '" + a.coordinate + "' already has actuator '" + it->second->name +
                       "' (at " + at(it->second->mark) + ")");
  }
}

void Reader::read_independent(const Entry& e) {
  const YAML::Node& list = e.value;
  d_.independent_mark = e.mark;
  if (!list.IsNull() && !list.IsSequence())
    fail(mark(list, e.mark), "independent must be a sequence of coordinates, got " + kind_of(list));
  if (list.IsNull() || list.size() == 0)
    fail(e.mark, "independent must list at least one coordinate");
  std::map<std::string, Mark> seen;
  for (const auto& item : list) {
    Mark m = mark(item, e.mark);
    std::string name = scalar(item, m, "an independent coordinate");
    if (!owner_of_.count(name)) fail(m, "unknown coordinate " + quote(name) + " in independent");
    auto [it, inserted] = seen.emplace(name, m);
    if (!inserted)
      fail(m, "coordinate '" + name + "' is listed twice in independent (first at " +
                  at(it->second) + ")");
    d_.independent.push_back(name);
  }
}

// ---- closed chains ----

void Reader::read_couplings(const Entry& e) {
  const YAML::Node& list = e.value;
  if (list.IsNull()) return;
  if (!list.IsSequence())
    fail(mark(list, e.mark),
         "couplings must be a sequence of point pairs [a.P, b.Q], got " + kind_of(list));
  for (const auto& item : list) {
    Mark m = mark(item, e.mark);
    if (!item.IsSequence() || item.size() != 2)
      fail(m, "a coupling must be a pair of points [subsystem.point, subsystem.point], got " +
                  (item.IsSequence() ? std::to_string(item.size()) + " items" : kind_of(item)));
    const std::string names[2] = {point_name(item[0], m, "coupling"),
                                  point_name(item[1], m, "coupling")};
    if (names[0] == names[1]) fail(m, "coupling joins point '" + names[0] + "' to itself");
    d_.couplings.push_back({names[0], names[1], m});
  }
}

// A point named subsystem.point that exists; `what` (coupling, distance) names the user.
std::string Reader::point_name(const YAML::Node& item, const Mark& where, const std::string& what) {
  Mark nm = mark(item, where);
  std::string name = scalar(item, nm, "a " + what + "'s point");
  auto dot = name.find('.');
  if (dot == std::string::npos)
    fail(nm, what + " names point " + quote(name) +
                 " without its subsystem; write subsystem.point, as in leg1.tip");
  std::string sub = name.substr(0, dot), point = name.substr(dot + 1);
  auto s = std::find_if(d_.subsystems.begin(), d_.subsystems.end(),
                        [&](const Subsystem& x) { return x.name == sub; });
  if (s == d_.subsystems.end()) {
    std::vector<std::string> known;
    for (const auto& x : d_.subsystems) known.push_back(x.name);
    fail(nm, what + " names unknown subsystem " + quote(sub) + " (subsystems: " +
                 names_list(known) + ")");
  }
  std::vector<std::string> points;
  for (const auto& p : s->points) points.push_back(p.name);
  if (std::find(points.begin(), points.end(), point) == points.end())
    fail(nm, what + " names unknown point " + quote(name) + " (" +
                 (points.empty() ? "subsystem " + sub + " has no points"
                                 : "points of " + sub + ": " + names_list(points)) +
                 ")");
  return name;
}

// distances: [{between: [a.P, b.Q], length: L}, ...]: rods with a spherical joint at each end.
void Reader::read_distances(const Entry& e, const ExpressionParser& parser) {
  const YAML::Node& list = e.value;
  if (list.IsNull()) return;
  if (!list.IsSequence())
    fail(mark(list, e.mark), "distances must be a sequence of {between: [a.P, b.Q], length: L}, got " +
                                 kind_of(list));
  for (const auto& item : list) {
    Mark m = mark(item, e.mark);
    Fields k(*this, item, m, "a distance", {"between", "length"}, {"between", "length"});
    const Entry& between = k.get("between");
    Mark bm = mark(between.value, between.mark);
    if (!between.value.IsSequence() || between.value.size() != 2)
      fail(bm, "a distance is between two points [subsystem.point, subsystem.point], got " +
                   (between.value.IsSequence() ? std::to_string(between.value.size()) + " items"
                                               : kind_of(between.value)));
    Distance dist;
    dist.point_a = point_name(between.value[0], bm, "distance");
    dist.point_b = point_name(between.value[1], bm, "distance");
    if (dist.point_a == dist.point_b)
      fail(bm, "distance joins point '" + dist.point_a + "' to itself");
    const Entry& length = k.get("length");
    dist.length = expression(length.value, length.mark, "the length of a distance",
                             Allowed::parameters, parser);
    check_positive(dist.length, length.value, "the length of a distance");
    dist.mark = m;
    d_.distances.push_back(std::move(dist));
  }
}

void Reader::read_constraints(const Entry& e, const ExpressionParser& parser) {
  const YAML::Node& list = e.value;
  if (list.IsNull()) return;
  if (!list.IsSequence())
    fail(mark(list, e.mark),
         "constraints must be a sequence of expressions (each = 0), got " + kind_of(list));
  for (const auto& item : list) {
    Mark m = mark(item, e.mark);
    Expr c = expression(item, m, "a constraint", Allowed::coordinates, parser);
    bool has_coordinate = false;
    for (auto it = c.value.preorder_begin(); it != c.value.preorder_end(); ++it)
      if (GiNaC::is_a<GiNaC::symbol>(*it) &&
          owner_of_.count(GiNaC::ex_to<GiNaC::symbol>(*it).get_name()))
        has_coordinate = true;
    if (!has_coordinate)
      fail(c.mark, "constraint " + quote(item.Scalar()) +
                       " does not depend on any coordinate (a constraint is phi(q) = 0)");
    d_.constraints.push_back(std::move(c));
  }
}

void Reader::read_assembly(const Entry& e, const ExpressionParser& parser) {
  for (const auto& entry : map_entries(e.value, e.mark, "assembly", "assembly guess")) {
    if (!owner_of_.count(entry.key))
      fail(entry.mark, "unknown coordinate " + quote(entry.key) + " in assembly");
    std::string what = "the assembly guess of '" + entry.key + "'";
    Expr guess = expression(entry.value, entry.mark, what, Allowed::parameters, parser);
    GiNaC::ex value = guess.value.subs(defaults_);
    auto v = finite_value(value);
    if (!v) fail(guess.mark, what + " is not a finite real number");
    bool rational = GiNaC::is_a<GiNaC::numeric>(value) &&
                    GiNaC::ex_to<GiNaC::numeric>(value).is_rational();
    guess.value = rational ? value : GiNaC::ex(*v);
    d_.assembly[entry.key] = std::move(guess);
  }
}

// A closed chain's guess selects its assembly mode (the runtime continues from it): every dependent
// coordinate needs one. Reported at the first of the keys that close the chain.
void Reader::require_assembly_guess(const Fields& f, const Mark& top) {
  const Entry* closing = nullptr;
  for (const char* key : {"couplings", "distances", "constraints"})
    if (const Entry* e = f.find(key); e && (!closing || e->mark.line < closing->mark.line)) closing = e;
  if (!closing || (d_.couplings.empty() && d_.distances.empty() && d_.constraints.empty())) return;
  std::string missing;
  int count = 0;
  for (const auto& s : d_.subsystems)
    for (const auto& c : s.coordinates) {
      const bool independent =
          std::find(d_.independent.begin(), d_.independent.end(), c.name) != d_.independent.end();
      if (independent || d_.assembly.count(c.name)) continue;
      missing += (count++ ? ", " : "") + quote(c.name);
    }
  if (count == 0) return;
  const Entry* assembly = f.find("assembly");
  fail(closing->mark.line > 0 ? closing->mark : top,
       "the closed chain's dependent coordinate" + std::string(count == 1 ? " " : "s ") + missing +
           (count == 1 ? " has" : " have") + " no assembly guess (" +
           (assembly ? (count == 1 ? "add it to assembly" : "add them to assembly")
                     : "add an assembly map") +
           "; the guess selects the assembly mode)");
}

}  // namespace mechgen::loader
