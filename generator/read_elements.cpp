// read_elements.cpp — a subsystem's bodies (mass, centre of mass, inertia, orientation), point
// masses and named points.
#include <algorithm>
#include <map>
#include <string>

#include "description_reader.hpp"
#include "description_values.hpp"
#include "message_text.hpp"
#include "reader_messages.hpp"

namespace mechgen::loader {

// Bodies, point masses and named points: one namespace per subsystem, which holds the ones already
// read too (an instance's part's, when an instance adds points and masses).
void Reader::read_elements(const Fields& f, Subsystem& s, const ExpressionParser& parser) {
  ElementNames names;
  for (const auto& b : s.bodies) names.emplace(b.name, Declared{"body", b.mark});
  for (const auto& m : s.masses) names.emplace(m.name, Declared{"point mass", m.mark});
  for (const auto& p : s.points) names.emplace(p.name, Declared{"point", p.mark});
  if (const Entry* e = f.find("bodies"))
    for (const auto& entry : map_entries(e->value, e->mark, "bodies", "body")) {
      declare_element(names, entry, "body");
      s.bodies.push_back(read_body(entry, s, parser));
    }
  if (const Entry* e = f.find("masses"))
    for (const auto& entry : map_entries(e->value, e->mark, "masses", "point mass")) {
      declare_element(names, entry, "point mass");
      s.masses.push_back(read_point_mass(entry, s, parser));
    }
  if (const Entry* e = f.find("points"))
    for (const auto& entry : map_entries(e->value, e->mark, "points", "point")) {
      declare_element(names, entry, "point");
      s.points.push_back(read_point(entry, s, parser));
    }
}

void Reader::declare_element(ElementNames& names, const Entry& e, const std::string& kind) {
  check_name(e.key, e.mark, kind);
  auto [it, inserted] = names.emplace(e.key, Declared{kind, e.mark});
  if (!inserted)
    fail(e.mark, kind + " '" + e.key + "' has the same name as the " + it->second.kind + " at " +
                     where(it->second.mark));
}

// The frame an element is on: one of the subsystem's, or ground for a point (a body or a mass on
// ground would never move).
std::string Reader::element_frame(const Fields& k, const std::string& owner, bool ground_ok,
                                  const Subsystem& s) {
  const Entry& e = k.get("frame");
  std::string frame = scalar(e.value, e.mark, "the frame of " + owner);
  Mark m = mark(e.value, e.mark);
  if (frame == "ground") {
    if (!ground_ok)
      fail(m, owner + " is on 'ground', which never moves; attach it to a frame of subsystem '" +
                  s.name + "'");
    return frame;
  }
  bool known = std::any_of(s.frames.begin(), s.frames.end(),
                           [&](const Frame& fr) { return fr.name == frame; });
  if (!known) fail(m, owner + " is on unknown frame " + quote(frame));
  return frame;
}

RigidBody Reader::read_body(const Entry& entry, const Subsystem& s, const ExpressionParser& parser) {
  std::string owner = "body '" + entry.key + "'";
  Fields k(*this, entry.value, entry.mark, owner,
           {"frame", "mass", "com", "inertia", "orientation"}, {"frame", "mass", "inertia"});
  RigidBody b;
  b.name = entry.key;
  b.mark = entry.mark;
  b.frame = element_frame(k, owner, false, s);
  const Entry& mass = k.get("mass");
  b.mass = expression(mass.value, mass.mark, "the mass of " + owner, Allowed::parameters, parser);
  check_positive(b.mass, mass.value, "the mass of " + owner);
  b.com = vector(k.find("com"), entry.mark, "the com of " + owner, Allowed::coordinates, parser);
  read_inertia(k.get("inertia"), owner, b, parser);
  b.orientation_axis = vec(zero(entry.mark), zero(entry.mark), {1, entry.mark}, entry.mark);
  b.orientation_angle = zero(entry.mark);
  if (const Entry* o = k.find("orientation")) read_orientation(*o, owner, b, parser);
  return b;
}

PointMass Reader::read_point_mass(const Entry& entry, const Subsystem& s,
                                  const ExpressionParser& parser) {
  std::string owner = "point mass '" + entry.key + "'";
  Fields k(*this, entry.value, entry.mark, owner, {"frame", "mass", "at"}, {"frame", "mass"});
  PointMass pm;
  pm.name = entry.key;
  pm.mark = entry.mark;
  pm.frame = element_frame(k, owner, false, s);
  const Entry& mass = k.get("mass");
  pm.mass = expression(mass.value, mass.mark, "the mass of " + owner, Allowed::parameters, parser);
  check_positive(pm.mass, mass.value, "the mass of " + owner);
  pm.at =
      vector(k.find("at"), entry.mark, "the position of " + owner, Allowed::coordinates, parser);
  return pm;
}

Point Reader::read_point(const Entry& entry, const Subsystem& s, const ExpressionParser& parser) {
  std::string owner = "point '" + entry.key + "'";
  Fields k(*this, entry.value, entry.mark, owner, {"frame", "at"}, {"frame"});
  Point p;
  p.name = entry.key;
  p.mark = entry.mark;
  p.frame = element_frame(k, owner, true, s);
  p.at = vector(k.find("at"), entry.mark, "the position of " + owner, Allowed::coordinates, parser);
  return p;
}

// Planar: the moment of inertia about z. Spatial: the central tensor {xx, yy, zz, xy, xz, yz}
// (products of inertia default to 0), positive definite when it is numeric.
void Reader::read_inertia(const Entry& e, const std::string& owner, RigidBody& b,
                          const ExpressionParser& parser) {
  const std::string what = "the inertia of " + owner;
  if (d_.planar) {
    if (e.value.IsMap())
      fail(mark(e.value, e.mark), what + " is a tensor, but the description is planar (a body "
                                         "has one moment of inertia, about z); write 'dimensions: 3' "
                                         "at the top for a spatial mechanism");
    b.inertia = expression(e.value, e.mark, what, Allowed::parameters, parser);
    check_positive(b.inertia, e.value, what);
    b.tensor = {zero(e.mark), zero(e.mark), b.inertia, zero(e.mark), zero(e.mark), zero(e.mark)};
    return;
  }
  if (!e.value.IsMap())
    fail(mark(e.value, e.mark), what + " must be a tensor {xx, yy, zz, xy, xz, yz} (the description "
                                       "is spatial), got " + kind_of(e.value));
  Fields k(*this, e.value, e.mark, what, {"xx", "yy", "zz", "xy", "xz", "yz"}, {"xx", "yy", "zz"});
  auto entry = [&](const char* key) {
    const Entry* x = k.find(key);
    if (!x) return zero(e.mark);
    Expr v = expression(x->value, x->mark, what + " (" + key + ")", Allowed::parameters, parser);
    if (key[0] == key[1]) check_positive(v, x->value, what + " (" + key + ")");
    return v;
  };
  b.tensor = {entry("xx"), entry("yy"), entry("zz"), entry("xy"), entry("xz"), entry("yz")};
  b.inertia = b.tensor.zz;
  const GiNaC::matrix I = inertia_matrix(b.tensor);
  if (!is_constant(I.determinant())) {
    // Written with parameters: at their defaults, no principal minor may be negative.
    const auto at_defaults = GiNaC::ex_to<GiNaC::matrix>(I.subs(defaults_));
    if (positive_semidefinite(at_defaults) == false)
      fail(mark(e.value, e.mark),
           what + " is not positive semidefinite at the parameters' defaults");
    return;
  }
  auto minor2 = finite_value(I(0, 0) * I(1, 1) - I(0, 1) * I(0, 1));
  auto minor3 = finite_value(I.determinant());
  if (!minor2 || !minor3 || *minor2 <= 0 || *minor3 <= 0)
    fail(mark(e.value, e.mark), what + " is not positive definite");
}

// orientation: {axis, angle}: the inertia basis is the frame's rotated by angle about axis.
void Reader::read_orientation(const Entry& e, const std::string& owner, RigidBody& b,
                              const ExpressionParser& parser) {
  const std::string what = "the orientation of " + owner;
  if (d_.planar)
    fail(e.mark, owner + " has an orientation, but the description is planar; write "
                         "'dimensions: 3' at the top for a spatial mechanism");
  Fields k(*this, e.value, e.mark, what, {"axis", "angle"}, {"axis", "angle"});
  b.orientation_axis = unit_vector(k.get("axis"), "the axis of " + what, parser);
  const Entry& angle = k.get("angle");
  b.orientation_angle = expression(angle.value, angle.mark, "the angle of " + what,
                                   Allowed::parameters, parser);
}

}  // namespace mechgen::loader
