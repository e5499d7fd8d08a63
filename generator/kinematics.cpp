#include "kinematics.hpp"

#include "trig.hpp"

namespace mechgen {

using GiNaC::ex;
using GiNaC::matrix;

ex time_derivative(const ex& e, const std::vector<Coordinate>& coordinates) {
  ex d = 0;
  for (const Coordinate& c : coordinates) {
    d += e.diff(c.symbol) * c.rate + e.diff(c.rate) * c.acceleration;
  }
  return d;
}

matrix cross(const matrix& a, const matrix& b) {
  return matrix(3, 1, GiNaC::lst
                {a(1, 0) * b(2, 0) - a(2, 0) * b(1, 0), a(2, 0) * b(0, 0) - a(0, 0) * b(2, 0),
                 a(0, 0) * b(1, 0) - a(1, 0) * b(0, 0)});
}

matrix column(const Vec3& v) { return matrix(3, 1, GiNaC::lst{v.x.value, v.y.value, v.z.value}); }

matrix rotation_z(const ex& angle) {
  const ex c = GiNaC::cos(angle), s = GiNaC::sin(angle);
  return matrix(3, 3, GiNaC::lst{c, -s, 0, s, c, 0, 0, 0, 1});
}

matrix rotation(const matrix& a, const ex& angle) {
  const ex c = GiNaC::cos(angle), s = GiNaC::sin(angle), k = 1 - c;
  const ex x = a(0, 0), y = a(1, 0), z = a(2, 0);
  return matrix(3, 3, GiNaC::lst{c + k * x * x, k * x * y - s * z, k * x * z + s * y,
                                 k * x * y + s * z, c + k * y * y, k * y * z - s * x,
                                 k * x * z - s * y, k * y * z + s * x, c + k * z * z});
}

matrix inertia_basis(const RigidBody& b) { return rotation(column(b.orientation_axis), b.orientation_angle.value); }

static matrix time_derivative(const matrix& m, const std::vector<Coordinate>& coordinates) {
  matrix d(m.rows(), m.cols());
  for (unsigned i = 0; i < m.rows(); ++i)
    for (unsigned j = 0; j < m.cols(); ++j) d(i, j) = time_derivative(m(i, j), coordinates);
  return d;
}

matrix SubsystemKinematics::position(const std::string& frame, const matrix& at) const {
  const FrameState& f = frames.at(frame);
  return f.r.add(f.R.mul(at));
}

matrix SubsystemKinematics::velocity_in_frame(const std::string& frame, const matrix& at,
                                              const std::vector<Coordinate>& coordinates) const {
  const FrameState& f = frames.at(frame);
  return f.v.add(cross(f.omega, at)).add(time_derivative(at, coordinates));
}

SubsystemKinematics compute_kinematics(const Subsystem& subsystem, bool planar) {
  SubsystemKinematics k;
  std::vector<GiNaC::symbol> angles;
  for (const Coordinate& c : subsystem.coordinates) angles.push_back(c.symbol);
  const matrix zero(3, 1);
  k.frames["ground"] = FrameState{0, GiNaC::ex_to<matrix>(GiNaC::unit_matrix(3)), zero, zero, zero};
  for (const Frame& f : subsystem.frames) {  // parents come before children
    const FrameState& parent = k.frames.at(f.parent);
    matrix o = column(f.origin);
    if (f.offset) o = o.add(column(f.direction).mul_scalar(f.offset->value));
    const ex rel_angle = f.angle ? f.angle->value : ex(0);
    const matrix axis = column(f.axis);
    const matrix R_rel = planar ? rotation_z(rel_angle) : rotation(axis, rel_angle);
    const matrix R_rel_T = R_rel.transpose();

    FrameState s;
    if (planar) {
      s.angle = parent.angle + rel_angle;
      s.R = rotation_z(s.angle);
    } else {
      s.angle = 0;
      s.R = parent.R.mul(R_rel);
      for (unsigned i = 0; i < 3; ++i)
        for (unsigned j = 0; j < 3; ++j) s.R(i, j) = linearize_trig(s.R(i, j), angles);
    }
    s.r = parent.r.add(parent.R.mul(o));
    const ex rel_rate = time_derivative(rel_angle, subsystem.coordinates);
    s.omega = R_rel_T.mul(parent.omega.add(axis.mul_scalar(rel_rate)));
    const matrix o_rate = time_derivative(o, subsystem.coordinates);
    s.v = R_rel_T.mul(parent.v.add(cross(parent.omega, o)).add(o_rate));
    for (matrix* m : {&s.omega, &s.v})
      for (unsigned i = 0; i < 3; ++i) (*m)(i, 0) = linearize_trig((*m)(i, 0), angles);
    k.frames[f.name] = s;
  }
  return k;
}

}  // namespace mechgen
