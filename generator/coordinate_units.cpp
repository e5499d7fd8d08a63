// coordinate_units.cpp — see coordinate_units.hpp.
#include "coordinate_units.hpp"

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

}  // namespace mechgen
