// coordinate_units.cpp — see coordinate_units.hpp.
#include "coordinate_units.hpp"

#include <set>

namespace mechgen {

namespace {

struct Uses {
  bool as_angle = false, as_length = false;
};

// A rotation angle: every occurrence is an angle.
void angle_use(const GiNaC::ex& e, const GiNaC::symbol& q, Uses& uses) {
  if (e.has(q)) uses.as_angle = true;
}

bool is_trig(const GiNaC::ex& e) {
  return GiNaC::is_the_function<GiNaC::sin_SERIAL>(e) || GiNaC::is_the_function<GiNaC::cos_SERIAL>(e) ||
         GiNaC::is_the_function<GiNaC::tan_SERIAL>(e);
}

// A position: an occurrence in the argument of a sine, cosine or tangent is an angle, any other a
// length.
void position_use(const GiNaC::ex& e, const GiNaC::symbol& q, Uses& uses) {
  if (!e.has(q)) return;
  if (is_trig(e)) {
    uses.as_angle = true;
    return;
  }
  if (e.is_equal(q)) {
    uses.as_length = true;
    return;
  }
  for (std::size_t i = 0; i < e.nops(); ++i) position_use(e.op(i), q, uses);
}

void position_use(const Vec3& v, const GiNaC::symbol& q, Uses& uses) {
  for (const Expr* c : {&v.x, &v.y, &v.z}) position_use(c->value, q, uses);
}

}  // namespace

std::string coordinate_unit(const Subsystem& s, const GiNaC::symbol& q) {
  Uses uses;
  for (const Frame& f : s.frames) {
    position_use(f.origin, q, uses);
    if (f.angle) angle_use(f.angle->value, q, uses);
    if (f.offset) position_use(f.offset->value, q, uses);
  }
  for (const RigidBody& b : s.bodies) {
    position_use(b.com, q, uses);
    angle_use(b.orientation_angle.value, q, uses);
  }
  for (const PointMass& m : s.masses) position_use(m.at, q, uses);
  for (const Point& p : s.points) position_use(p.at, q, uses);
  if (uses.as_angle == uses.as_length) return "";
  return uses.as_angle ? "rad" : "m";
}

namespace {

bool has_symbol(const GiNaC::ex& e) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) return true;
  for (std::size_t i = 0; i < e.nops(); ++i)
    if (has_symbol(e.op(i))) return true;
  return false;
}

// The roles a parameter is found in; "" marks a use that gives no unit.
class ParameterRoles {
 public:
  explicit ParameterRoles(const GiNaC::symbol& p) : p_(p) {}

  // e in the role `unit`: each term a number times p (and, where sines and cosines are allowed,
  // times sines and cosines, whose arguments are angles).
  void in(const GiNaC::ex& e, const std::string& unit, bool trig_allowed) {
    if (!e.has(p_)) return;
    const GiNaC::ex x = e.expand();
    if (GiNaC::is_a<GiNaC::add>(x)) {
      for (std::size_t i = 0; i < x.nops(); ++i) term(x.op(i), unit, trig_allowed);
    } else {
      term(x, unit, trig_allowed);
    }
  }

  void in(const Vec3& v, const std::string& unit) {
    for (const Expr* c : {&v.x, &v.y, &v.z}) in(c->value, unit, true);
  }

  std::string unit() const { return roles_.size() == 1 ? *roles_.begin() : ""; }

 private:
  void term(const GiNaC::ex& t, const std::string& unit, bool trig_allowed) {
    const GiNaC::ex factors = GiNaC::is_a<GiNaC::mul>(t) ? t : GiNaC::lst{t};
    bool alone = false, with_others = false;
    for (std::size_t i = 0; i < factors.nops(); ++i) {
      const GiNaC::ex& f = factors.op(i);
      if (!has_symbol(f)) continue;  // a number, sqrt(3), Pi
      if (trig_allowed && is_trig(f)) {
        in(f.op(0), "rad", false);
      } else if (f.is_equal(p_)) {
        alone = true;
      } else {
        with_others = true;
        if (f.has(p_)) roles_.insert("");  // in a power or a function: no unit of its own
      }
    }
    if (alone) roles_.insert(with_others ? "" : unit);
  }

  GiNaC::symbol p_;
  std::set<std::string> roles_;
};

}  // namespace

std::string parameter_unit(const Description& d, const GiNaC::symbol& p) {
  ParameterRoles roles(p);
  for (const Expr* g : {&d.gravity.x, &d.gravity.y, &d.gravity.z}) roles.in(g->value, "m/s^2", false);
  for (const Subsystem& s : d.subsystems) {
    for (const Frame& f : s.frames) {
      roles.in(f.origin, "m");
      if (f.angle) roles.in(f.angle->value, "rad", false);
      if (f.offset) roles.in(f.offset->value, "m", true);
    }
    for (const RigidBody& b : s.bodies) {
      roles.in(b.mass.value, "kg", false);
      roles.in(b.com, "m");
      if (d.planar) roles.in(b.inertia.value, "kg m^2", false);
      const InertiaTensor& t = b.tensor;
      if (!d.planar)
        for (const Expr* c : {&t.xx, &t.yy, &t.zz, &t.xy, &t.xz, &t.yz}) roles.in(c->value, "kg m^2", false);
      roles.in(b.orientation_angle.value, "rad", false);
    }
    for (const PointMass& m : s.masses) {
      roles.in(m.mass.value, "kg", false);
      roles.in(m.at, "m");
    }
    for (const Point& pt : s.points) roles.in(pt.at, "m");
  }
  for (const Distance& r : d.distances) roles.in(r.length.value, "m", false);
  return roles.unit();
}

}  // namespace mechgen
