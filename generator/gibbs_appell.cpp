#include "gibbs_appell.hpp"

#include "trig.hpp"

#include <algorithm>

namespace mechgen {

using GiNaC::ex;
using GiNaC::exmap;
using GiNaC::matrix;
using GiNaC::symbol;

namespace {

matrix map_entries(const matrix& m, const std::function<ex(const ex&)>& f) {
  matrix r(m.rows(), m.cols());
  for (unsigned i = 0; i < m.rows(); ++i)
    for (unsigned j = 0; j < m.cols(); ++j) r(i, j) = f(m(i, j));
  return r;
}

// Expanded, with products of sines and cosines turned into sums (trig.hpp).
matrix linearized(const matrix& m, const std::vector<symbol>& angles) {
  return map_entries(m, [&](const ex& e) { return linearize_trig(e, angles); });
}

matrix substituted(const matrix& m, const exmap& s) {
  return map_entries(m, [&](const ex& e) { return e.subs(s); });
}

ex dot(const matrix& a, const matrix& b) {
  ex d = 0;
  for (unsigned i = 0; i < a.rows(); ++i) d += a(i, 0) * b(i, 0);
  return d;
}

// One component of the absolute velocities w of the bodies (docs/method.md §1.2).
struct VelocityComponent {
  std::string name;
  ex definition;  // linear in the coordinate rates
};

// What the steps of derive_subsystem share: the subsystem, its kinematics and the absolute
// velocities w of its bodies as symbols of p (w_symbol) and of p' (w_rate).
struct Derivation {
  const Subsystem& sub;
  const SubsystemKinematics& kin;
  unsigned dims, n_omega;               // components of a velocity, of an angular velocity
  std::vector<symbol> angles;           // the coordinates
  std::vector<matrix> inertia_basis;    // R_b per body: inertia basis -> frame basis
  std::vector<symbol> w_symbol, w_rate;

  std::size_t first_velocity() const { return n_omega * sub.bodies.size(); }  // in w, the CoM velocities
  // The w component k of body/mass e, as a 3-vector (planar: the plane's, z = 0).
  matrix velocity_of(const std::vector<symbol>& from, std::size_t first) const {
    matrix v(3, 1);
    for (unsigned k = 0; k < dims; ++k) v(k, 0) = from[first + k];
    return v;
  }
  matrix omega_of(const std::vector<symbol>& from, std::size_t first) const {
    matrix v(3, 1);
    for (unsigned k = 0; k < n_omega; ++k) v(3 - n_omega + k, 0) = from[first + k];
    return v;
  }
};

const char* const axis_name[] = {"x", "y", "z"};

// p# = Psi q#' (the paper's eq. 23): the description's speeds, or the coordinate rates.
void independent_speeds(SubsystemModel& m, const Subsystem& sub) {
  const auto& coords = sub.coordinates;
  const unsigned n = static_cast<unsigned>(coords.size());
  for (unsigned i = 0; i < n; ++i) {
    QuasiVelocity qv;
    if (sub.speeds.empty()) {
      qv.name = coords[i].name + "'";
      qv.definition = coords[i].rate;
    } else {
      qv.name = sub.speeds[i].name;
      qv.definition = sub.speeds[i].definition.value;
    }
    qv.p = symbol("p_" + qv.name);
    qv.p_rate = symbol("p_" + qv.name + "'");
    m.p.push_back(qv);
  }
  // Invertible: the loader refuses speeds whose Jacobian with respect to the rates is singular.
  m.Psi = matrix(n, n);
  for (unsigned i = 0; i < n; ++i)
    for (unsigned j = 0; j < n; ++j) m.Psi(i, j) = m.p[i].definition.diff(coords[j].rate);
  m.Psi_inv = map_entries(m.Psi.inverse(), [](const ex& e) { return GiNaC::normal(e); });
}

// w = [w_omega; w_v]: angular velocities of the rigid bodies, then their CoM velocities
// (body bases), then the point masses' inertial velocities (docs/method.md §1.2). Planar: the
// angular velocity about z and the velocity in the plane. Spatial: all three components, in
// the body's inertia basis (the frame's rotated by the body's orientation, a constant R_b).
std::vector<VelocityComponent> body_velocities(const Derivation& x) {
  const Subsystem& sub = x.sub;
  std::vector<VelocityComponent> w;
  for (std::size_t bi = 0; bi < sub.bodies.size(); ++bi) {
    const RigidBody& b = sub.bodies[bi];
    const matrix omega = linearized(x.inertia_basis[bi].transpose().mul(x.kin.frames.at(b.frame).omega), x.angles);
    for (unsigned k = 3 - x.n_omega; k < 3; ++k)
      w.push_back({std::string("w") + axis_name[k] + "_" + b.name, omega(k, 0)});
  }
  for (std::size_t bi = 0; bi < sub.bodies.size(); ++bi) {
    const RigidBody& b = sub.bodies[bi];
    const matrix vG = linearized(
        x.inertia_basis[bi].transpose().mul(x.kin.velocity_in_frame(b.frame, column(b.com), sub.coordinates)),
        x.angles);
    for (unsigned k = 0; k < x.dims; ++k) w.push_back({std::string("v") + axis_name[k] + "_" + b.name, vG(k, 0)});
  }
  for (const PointMass& pm : sub.masses) {
    const matrix v0 = linearized(
        x.kin.frames.at(pm.frame).R.mul(x.kin.velocity_in_frame(pm.frame, column(pm.at), sub.coordinates)), x.angles);
    for (unsigned k = 0; k < x.dims; ++k) w.push_back({std::string("v") + axis_name[k] + "_" + pm.name, v0(k, 0)});
  }
  return w;
}

// Each component of w is either one of p# (the paper's p# = [wz1; wz2]) or a new entry of p°.
void dependent_speeds(SubsystemModel& m, Derivation& x, const std::vector<VelocityComponent>& w) {
  for (const VelocityComponent& c : w) {
    const QuasiVelocity* same = nullptr;
    for (std::size_t i = 0; i < m.n_independent; ++i)
      if ((c.definition - m.p[i].definition).expand().is_zero()) same = &m.p[i];
    if (same == nullptr) {
      QuasiVelocity qv{c.name, symbol("p_" + c.name), symbol("p_" + c.name + "'"), c.definition};
      m.p.push_back(qv);
      same = &m.p.back();
    }
    x.w_symbol.push_back(same->p);
    x.w_rate.push_back(same->p_rate);
  }
}

// Upsilon (26), A (28), C (29), and b = A' p with q#' = Psi^-1 p# (§1.6).
void velocity_constraints(SubsystemModel& m, const Derivation& x) {
  const auto& coords = x.sub.coordinates;
  const unsigned n = static_cast<unsigned>(m.n_independent), np = static_cast<unsigned>(m.p.size());
  const unsigned nd = np - n;
  m.Upsilon = matrix(nd, n);
  for (unsigned i = 0; i < nd; ++i)
    for (unsigned j = 0; j < n; ++j) m.Upsilon(i, j) = m.p[n + i].definition.diff(coords[j].rate);
  const matrix UP = linearized(m.Upsilon.mul(m.Psi_inv), x.angles);
  m.A = matrix(nd, np);
  m.C = matrix(np, n);
  for (unsigned i = 0; i < n; ++i) m.C(i, i) = 1;
  for (unsigned i = 0; i < nd; ++i) {
    for (unsigned j = 0; j < n; ++j) {
      m.A(i, j) = UP(i, j);
      m.C(n + i, j) = UP(i, j);
    }
    m.A(i, n + i) = -1;
  }
  matrix p_vec(np, 1), p_sharp(n, 1);
  for (unsigned i = 0; i < np; ++i) p_vec(i, 0) = m.p[i].p;
  for (unsigned i = 0; i < n; ++i) p_sharp(i, 0) = m.p[i].p;
  const matrix q_rate = m.Psi_inv.mul(p_sharp);
  matrix A_rate(nd, np);
  for (unsigned k = 0; k < n; ++k)
    A_rate = A_rate.add(map_entries(m.A, [&](const ex& e) { return e.diff(coords[k].symbol); })
                            .mul_scalar(q_rate(k, 0)));
  m.b = linearized(A_rate.mul(p_vec), x.angles);
}

// q = [q#; q°] with q° the CoM coordinates; Gamma = d q'*/dp (§1.7).
void rate_map(SubsystemModel& m, const Derivation& x) {
  const unsigned n = static_cast<unsigned>(m.n_independent), np = static_cast<unsigned>(m.p.size());
  matrix p_sharp(n, 1);
  for (unsigned i = 0; i < n; ++i) p_sharp(i, 0) = m.p[i].p;
  const matrix q_rate = m.Psi_inv.mul(p_sharp);
  std::vector<ex> q_rate_star;
  for (unsigned i = 0; i < n; ++i) q_rate_star.push_back(q_rate(i, 0));
  std::size_t wi = x.first_velocity();
  for (std::size_t bi = 0; bi < x.sub.bodies.size(); ++bi) {
    const RigidBody& b = x.sub.bodies[bi];
    const matrix v0 = x.kin.frames.at(b.frame).R.mul(x.inertia_basis[bi]).mul(x.velocity_of(x.w_symbol, wi));
    for (unsigned k = 0; k < x.dims; ++k) {
      m.q_dependent.emplace_back(axis_name[k] + std::string("_") + b.name);
      q_rate_star.push_back(v0(k, 0));
    }
    wi += x.dims;
  }
  for (const PointMass& pm : x.sub.masses) {
    for (unsigned k = 0; k < x.dims; ++k) {
      m.q_dependent.emplace_back(axis_name[k] + std::string("_") + pm.name);
      q_rate_star.push_back(x.w_symbol[wi + k]);
    }
    wi += x.dims;
  }
  const unsigned nq = static_cast<unsigned>(q_rate_star.size());
  m.Gamma = matrix(nq, np);
  for (unsigned i = 0; i < nq; ++i)
    for (unsigned j = 0; j < np; ++j) m.Gamma(i, j) = q_rate_star[i].diff(m.p[j].p);
}

// Acceleration energy (§2.1-§2.3) in p and p': per rigid body, in its inertia basis,
//   S = 1/2 m a.a + 1/2 alpha.I alpha + alpha.(omega x I omega),  a = v' + omega x v,
// per point mass 1/2 m a.a with a its inertial acceleration. Planar: omega = [0, 0, wz].
// Then M = d2S/dp'2 (33), v = dS/dp' at p' = 0 (34: S is quadratic in p').
void acceleration_energy(SubsystemModel& m, const Derivation& x) {
  const Subsystem& sub = x.sub;
  m.S = 0;
  for (std::size_t bi = 0; bi < sub.bodies.size(); ++bi) {
    const RigidBody& b = sub.bodies[bi];
    const matrix I = inertia_matrix(b.tensor);
    const matrix omega = x.omega_of(x.w_symbol, x.n_omega * bi), alpha = x.omega_of(x.w_rate, x.n_omega * bi);
    const std::size_t vi = x.first_velocity() + x.dims * bi;
    const matrix a = x.velocity_of(x.w_rate, vi).add(cross(omega, x.velocity_of(x.w_symbol, vi)));
    const matrix I_alpha = I.mul(alpha);
    m.S += ex(1) / 2 * b.mass.value * dot(a, a) + ex(1) / 2 * dot(alpha, I_alpha) +
           dot(alpha, cross(omega, I.mul(omega)));
  }
  std::size_t wi = x.first_velocity() + x.dims * sub.bodies.size();
  for (const PointMass& pm : sub.masses) {
    const matrix a = x.velocity_of(x.w_rate, wi);
    m.S += ex(1) / 2 * pm.mass.value * dot(a, a);
    wi += x.dims;
  }
  exmap no_acceleration;
  for (const QuasiVelocity& qv : m.p) no_acceleration[qv.p_rate] = 0;
  const unsigned np = static_cast<unsigned>(m.p.size());
  m.M = matrix(np, np);
  m.v = matrix(np, 1);
  for (unsigned i = 0; i < np; ++i) {
    const ex dS = m.S.diff(m.p[i].p_rate);
    m.v(i, 0) = dS.subs(no_acceleration).expand();
    for (unsigned j = 0; j < np; ++j) m.M(i, j) = dS.diff(m.p[j].p_rate).expand();
  }
}

// Ep in q° (37) and g = Gamma^T dEp/dq (35); Ep in q# too, for g#.
void potential_energy(SubsystemModel& m, const Derivation& x, const Vec3& gravity) {
  const matrix gvec = column(gravity);
  m.Ep = 0;
  m.Ep_joint = 0;
  std::size_t qi = 0;
  auto add_mass = [&](const ex& mass, const std::string& frame, const matrix& at) {
    matrix rq(3, 1);
    for (unsigned k = 0; k < x.dims; ++k) rq(k, 0) = m.q_dependent[qi + k];
    m.Ep -= mass * dot(gvec, rq);
    m.Ep_joint -= mass * dot(gvec, x.kin.position(frame, at));
    qi += x.dims;
  };
  for (const RigidBody& b : x.sub.bodies) add_mass(b.mass.value, b.frame, column(b.com));
  for (const PointMass& pm : x.sub.masses) add_mass(pm.mass.value, pm.frame, column(pm.at));
  // Springs depend on q# only, so the gradient below and g# = dEp_joint/dq# carry their forces.
  auto point_position = [&](const std::string& name) {
    const auto pt = std::find_if(x.sub.points.begin(), x.sub.points.end(), [&](const Point& p) { return p.name == name; });
    return x.kin.position(pt->frame, column(pt->at));
  };
  m.Ep_springs = spring_energy(x.sub.forces, point_position, x.angles);
  m.Ep += m.Ep_springs;
  m.Ep_joint += m.Ep_springs;
  const unsigned n = static_cast<unsigned>(m.n_independent), nq = m.Gamma.rows();
  matrix grad(nq, 1);
  for (unsigned i = 0; i < n; ++i) grad(i, 0) = m.Ep.diff(x.sub.coordinates[i].symbol);
  for (unsigned i = n; i < nq; ++i) grad(i, 0) = m.Ep.diff(m.q_dependent[i - n]);
  m.g = linearized(m.Gamma.transpose().mul(grad), x.angles);
}

// Joint space (§5): p = C Psi q#', p' = C (Psi q#'' + Psi' q#') + D, D = [0; b].
void joint_space(SubsystemModel& m, const Derivation& x) {
  const auto& coords = x.sub.coordinates;
  const unsigned n = static_cast<unsigned>(m.n_independent), np = static_cast<unsigned>(m.p.size());
  exmap on_motion;
  matrix qd(n, 1);
  for (unsigned i = 0; i < n; ++i) qd(i, 0) = coords[i].rate;
  const matrix CPsi = m.C.mul(m.Psi);
  const matrix p_on_motion = CPsi.mul(qd);
  for (unsigned i = 0; i < np; ++i) on_motion[m.p[i].p] = p_on_motion(i, 0).expand();
  matrix Psi_rate(n, n);
  for (unsigned i = 0; i < n; ++i)
    for (unsigned j = 0; j < n; ++j) Psi_rate(i, j) = time_derivative(m.Psi(i, j), coords);
  matrix D(np, 1);
  for (unsigned i = 0; i < np - n; ++i) D(n + i, 0) = m.b(i, 0);
  const matrix CPsiT = CPsi.transpose();
  m.Mr = linearized(CPsiT.mul(m.M).mul(CPsi), x.angles);
  const matrix inner = m.M.mul(m.C.mul(Psi_rate).mul(qd).add(D)).add(m.v);
  m.vr = linearized(substituted(CPsiT.mul(inner), on_motion), x.angles);
  // g# = Psi^T C^T g equals dEp/dq# on the motion (the tests check it); the gradient of Ep in
  // q# is the shorter expression (no sin^2 + cos^2 to fold).
  m.gr = matrix(n, 1);
  for (unsigned i = 0; i < n; ++i) m.gr(i, 0) = linearize_trig(m.Ep_joint.diff(coords[i].symbol), x.angles);
}

}  // namespace

ex spring_energy(const Forces& forces, const std::function<matrix(const std::string&)>& position,
                 const std::vector<symbol>& angles) {
  ex energy = 0;
  for (const Spring& s : forces.springs) {
    const matrix ab = position(s.point_a).sub(position(s.point_b));
    // |a - b|^2 with products of sines as sums: sin^2 + cos^2 folds, so a zero-free-length
    // spring's energy is a trigonometric polynomial, as gravity's is (balancing needs that).
    const ex squared = linearize_trig(dot(ab, ab), angles);
    const ex& k = s.stiffness.value;
    const ex& L0 = s.free_length.value;
    energy += L0.is_zero() ? k * squared / 2 : k * GiNaC::pow(GiNaC::sqrt(squared) - L0, 2) / 2;
  }
  for (const TorsionSpring& t : forces.torsion_springs)
    energy += t.stiffness.value * GiNaC::pow(t.angle.value - t.rest_angle.value, 2) / 2;
  return energy;
}

SubsystemModel derive_subsystem(const Subsystem& sub, const Vec3& gravity, bool planar) {
  SubsystemModel m;
  m.name = sub.name;
  m.speeds_given = !sub.speeds.empty();
  m.parts = subsystem_parts(sub);
  m.kinematics = compute_kinematics(sub, planar);
  m.n_independent = sub.coordinates.size();
  Derivation x{sub, m.kinematics, planar ? 2u : 3u, planar ? 1u : 3u, {}, {}, {}, {}};
  for (const Coordinate& c : sub.coordinates) x.angles.push_back(c.symbol);
  for (const RigidBody& b : sub.bodies)
    x.inertia_basis.push_back(planar ? GiNaC::ex_to<matrix>(GiNaC::unit_matrix(3)) : mechgen::inertia_basis(b));

  independent_speeds(m, sub);
  dependent_speeds(m, x, body_velocities(x));
  velocity_constraints(m, x);
  rate_map(m, x);
  acceleration_energy(m, x);
  potential_energy(m, x, gravity);
  joint_space(m, x);
  for (const Point& pt : sub.points) m.points.push_back(m.kinematics.position(pt.frame, column(pt.at)));
  return m;
}

}  // namespace mechgen
