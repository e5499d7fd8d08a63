// recursive_dynamics.cpp — the recursions of recursive_dynamics.hpp, written once over an algebra
// A (planar_algebra.hpp, spatial_algebra.hpp): A::Vector for positions, velocities and forces,
// A::Angular for angular velocities and moments, A::Inertia, A::Rotation and the products
// between them. The planar algebra's angular quantities are scalars about z, so the same lines
// give the planar recursion's expressions exactly: its kernels are committed byte for byte.
#include "recursive_dynamics.hpp"

#include "kinematics.hpp"
#include "planar_algebra.hpp"
#include "shared_expressions.hpp"
#include "spatial_algebra.hpp"

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mechgen {

using GiNaC::ex;
using GiNaC::matrix;

namespace recursion {
namespace {

// A scalar (a mass, the plane's angular quantities) is its own only entry.
template <class F>
ex entrywise(const ex& e, F f) {
  return f(e);
}
std::vector<ex> entries(const ex& e) { return {e}; }

// A frame's quantity, used by every frame after it: computed once (see shared_expressions.hpp).
template <class T>
T share(const T& a) {
  return entrywise(a, [](const ex& e) { return shared(e); });
}

template <class T>
T substituted(const T& a, const GiNaC::exmap& m) {
  return m.empty() ? a : entrywise(a, [&](const ex& e) { return e.subs(m); });
}

template <class A>
struct Mass {
  ex m;
  typename A::Vector c;   // in the frame's coordinates
  typename A::Inertia J;  // central, in the frame's basis (0 for a point mass)
};

// One frame relative to its parent: angle(q) about a constant axis, origin o(q) in the parent's
// coordinates.
template <class A>
struct Joint {
  int parent = -1;  // -1: the ground
  typename A::Vector origin;
  typename A::Angular axis;   // the joint's angular velocity per unit angle rate
  typename A::Rotation R;     // frame basis -> parent basis
  std::vector<ex> d_angle;    // d angle / d q_c
  std::vector<typename A::Vector> d_origin;  // d o / d q_c
  ex angle_rate, angle_acceleration;         // in q, q', q''
  typename A::Vector origin_rate, origin_acceleration;
  std::vector<Mass<A>> masses;
};

// Newton-Euler outwards: each frame's angular velocity and acceleration and its origin's
// acceleration, in the frame's basis, then the force and the moment about the frame's origin
// that its bodies need. `motion` sets q'' (for v) or q' and q'' (for g) to zero.
template <class A>
void body_forces(const std::vector<Joint<A>>& joints, const GiNaC::exmap& motion,
                 const typename A::Vector& ground_acceleration, std::vector<typename A::Vector>& force,
                 std::vector<typename A::Angular>& moment) {
  using V = typename A::Vector;
  using W = typename A::Angular;
  const std::size_t nf = joints.size();
  std::vector<W> omega(nf), alpha(nf);
  std::vector<V> a(nf);
  for (std::size_t k = 0; k < nf; ++k) {
    const Joint<A>& j = joints[k];
    const bool ground = j.parent < 0;
    const auto p = static_cast<std::size_t>(ground ? 0 : j.parent);
    const W omega_p = ground ? W{} : omega[p], alpha_p = ground ? W{} : alpha[p];
    const V a_p = ground ? ground_acceleration : a[p];
    const W turn = A::scale(substituted(j.angle_rate, motion), j.axis);
    const ex acceleration = substituted(j.angle_acceleration, motion);
    const V od = substituted(j.origin_rate, motion), odd = substituted(j.origin_acceleration, motion);
    // In the parent's basis, then turned into the frame's.
    const W w = omega_p + turn;
    const W dw = alpha_p + A::scale(acceleration, j.axis) + A::cross(omega_p, turn);
    const V ao = a_p + A::cross(alpha_p, j.origin) + A::cross(omega_p, A::cross(omega_p, j.origin)) +
                 A::scale(2, A::cross(omega_p, od)) + odd;
    omega[k] = share(A::inverse(j.R, share(w)));
    alpha[k] = share(A::inverse(j.R, share(dw)));
    a[k] = share(A::inverse(j.R, share(ao)));
    for (const Mass<A>& b : j.masses) {
      const V aG = a[k] + A::cross(alpha[k], b.c) + A::cross(omega[k], A::cross(omega[k], b.c));
      const V F = A::scale(b.m, aG);
      force[k] = force[k] + F;
      moment[k] = moment[k] + A::apply(b.J, alpha[k]) + A::cross(omega[k], A::apply(b.J, omega[k])) +
                  A::cross(b.c, F);
    }
  }
}

// Generalized forces of Newton-Euler with the given motion: the forces between frames inwards,
// projected on each coordinate's motion. The ground accelerates at ground_acceleration.
template <class A>
std::vector<ex> newton_euler(const std::vector<Joint<A>>& joints, const GiNaC::exmap& motion,
                             const typename A::Vector& ground_acceleration, std::size_t n) {
  const std::size_t nf = joints.size();
  std::vector<typename A::Vector> force(nf);
  std::vector<typename A::Angular> moment(nf);
  body_forces(joints, motion, ground_acceleration, force, moment);
  std::vector<ex> tau(n, 0);
  for (std::size_t k = nf; k-- > 0;) {
    const Joint<A>& j = joints[k];
    force[k] = share(force[k]);  // complete: every child has been added
    moment[k] = share(moment[k]);
    const auto F = share(A::apply(j.R, force[k]));   // across joint k, in the parent's basis
    const auto N = share(A::apply(j.R, moment[k]));  // about the frame's origin, parent's basis
    for (std::size_t c = 0; c < n; ++c) tau[c] += j.d_angle[c] * A::dot(j.axis, N) + A::dot(j.d_origin[c], F);
    if (j.parent >= 0) {
      const auto p = static_cast<std::size_t>(j.parent);
      force[p] = force[p] + F;
      moment[p] = moment[p] + N + A::cross(j.origin, F);
    }
  }
  return tau;
}

// Each frame's subtree as one rigid body, about the frame's origin in its basis.
template <class A>
struct Composite {
  std::vector<ex> m;
  std::vector<typename A::Vector> h;  // first moment
  std::vector<typename A::Inertia> I;
};

template <class A>
Composite<A> composite_bodies(const std::vector<Joint<A>>& joints) {
  const std::size_t nf = joints.size();
  Composite<A> b{std::vector<ex>(nf), std::vector<typename A::Vector>(nf), std::vector<typename A::Inertia>(nf)};
  for (std::size_t k = nf; k-- > 0;) {
    const Joint<A>& j = joints[k];
    for (const Mass<A>& mass : j.masses) {
      b.m[k] += mass.m;
      b.h[k] = b.h[k] + A::scale(mass.m, mass.c);
      b.I[k] = b.I[k] + mass.J + A::shift(mass.m, mass.c, typename A::Vector{});
    }
    b.m[k] = shared(b.m[k]);  // complete: every child has been added
    b.h[k] = share(b.h[k]);
    b.I[k] = share(b.I[k]);
    if (j.parent >= 0) {
      const auto p = static_cast<std::size_t>(j.parent);
      const auto hr = share(A::apply(j.R, b.h[k]));
      b.m[p] += b.m[k];
      b.h[p] = b.h[p] + A::scale(b.m[k], j.origin) + hr;
      b.I[p] = b.I[p] + A::rotated(j.R, b.I[k]) + A::shift(b.m[k], j.origin, hr);
    }
  }
  return b;
}

// Composite-rigid-body mass matrix.
template <class A>
matrix composite_mass_matrix(const std::vector<Joint<A>>& joints, std::size_t n) {
  const std::size_t nf = joints.size();
  const Composite<A> body = composite_bodies(joints);
  // The motion of frame k per unit rate of coordinate c, in k's basis at k's origin.
  using Motion = std::pair<typename A::Angular, typename A::Vector>;
  std::vector<std::vector<Motion>> S(nf);
  for (std::size_t k = 0; k < nf; ++k)
    for (std::size_t c = 0; c < n; ++c)
      S[k].push_back({A::scale(joints[k].d_angle[c], joints[k].axis), A::inverse(joints[k].R, joints[k].d_origin[c])});
  auto zero = [](const auto& x) {
    for (const ex& e : entries(x))
      if (!e.is_zero()) return false;
    return true;
  };
  auto moves = [&](const Motion& s) { return !zero(s.first) || !zero(s.second); };
  // M_cd = S_c^T (L, p): the rate of work of the force (L, p) on coordinate c's unit motion.
  auto work = [](const Motion& s, const auto& L, const auto& p) { return A::dot(s.first, L) + A::dot(s.second, p); };

  matrix M(static_cast<unsigned>(n), static_cast<unsigned>(n));
  for (std::size_t g = 0; g < nf; ++g) {
    for (std::size_t d = 0; d < n; ++d) {
      if (!moves(S[g][d])) continue;
      const auto& [w, u] = S[g][d];
      // Momentum and angular momentum about g's origin of g's subtree moving rigidly at unit rate
      // of coordinate d: the force that moves it.
      auto p = share(A::scale(body.m[g], u) + A::cross(w, body.h[g]));
      auto L = share(A::apply(body.I[g], w) + A::cross(body.h[g], u));
      for (std::size_t c = 0; c < n; ++c)
        if (moves(S[g][c])) M(c, d) += work(S[g][c], L, p);
      // Carried inwards: each ancestor's joints see it too (and, by symmetry, M(d, c)).
      for (std::size_t f = g; joints[f].parent >= 0;) {
        p = share(A::apply(joints[f].R, p));
        L = share(A::apply(joints[f].R, L) + A::cross(joints[f].origin, p));
        f = static_cast<std::size_t>(joints[f].parent);
        for (std::size_t c = 0; c < n; ++c) {
          if (!moves(S[f][c])) continue;
          const ex value = work(S[f][c], L, p);
          M(c, d) += value;
          M(d, c) += value;
        }
      }
    }
  }
  return M;
}

// The subsystem's frames as joints (parents come before children); nothing when an axis moves.
template <class A, class Moving>
std::optional<std::vector<Joint<A>>> joints_of(const Subsystem& sub, std::map<std::string, int>& index,
                                               const Moving& moving) {
  std::vector<Joint<A>> joints;
  auto rate = [&](const ex& e) { return time_derivative(e, sub.coordinates); };
  for (const Frame& f : sub.frames) {
    Joint<A> j;
    j.parent = f.parent == "ground" ? -1 : index.at(f.parent);
    j.origin = A::vec(f.origin);
    if (f.offset) j.origin = j.origin + A::scale(f.offset->value, A::vec(f.direction));
    j.axis = A::axis(f);
    if (moving(entries(j.axis))) return std::nullopt;
    const ex angle = f.angle ? f.angle->value : ex(0);
    j.R = A::rotation(f, angle);
    for (const Coordinate& c : sub.coordinates) {
      j.d_angle.push_back(angle.diff(c.symbol));
      j.d_origin.push_back(entrywise(j.origin, [&](const ex& e) { return e.diff(c.symbol); }));
    }
    j.angle_rate = rate(angle);
    j.angle_acceleration = rate(j.angle_rate);
    j.origin_rate = entrywise(j.origin, rate);
    j.origin_acceleration = entrywise(j.origin_rate, rate);
    index[f.name] = static_cast<int>(joints.size());
    joints.push_back(j);
  }
  return joints;
}

template <class A>
std::optional<RecursiveDynamics> dynamics(const Subsystem& sub, const Vec3& gravity) {
  const std::size_t n = sub.coordinates.size();
  auto moving = [&](const std::vector<ex>& es) {
    for (const ex& e : es)
      for (const Coordinate& c : sub.coordinates)
        if (e.has(c.symbol) || e.has(c.rate) || e.has(c.acceleration)) return true;
    return false;
  };
  std::map<std::string, int> index;
  std::optional<std::vector<Joint<A>>> joints = joints_of<A>(sub, index, moving);
  if (!joints) return std::nullopt;
  auto attach = [&](const std::string& frame, const Mass<A>& mass) {
    if (moving({mass.m}) || moving(entries(mass.c)) || moving(entries(mass.J))) return false;
    if (frame == "ground") return true;  // fixed: no inertial force
    (*joints)[static_cast<std::size_t>(index.at(frame))].masses.push_back(mass);
    return true;
  };
  for (const RigidBody& b : sub.bodies)
    if (!attach(b.frame, {b.mass.value, A::vec(b.com), A::central_inertia(b)})) return std::nullopt;
  for (const PointMass& pm : sub.masses)
    if (!attach(pm.frame, {pm.mass.value, A::vec(pm.at), typename A::Inertia{}})) return std::nullopt;

  GiNaC::exmap no_acceleration, at_rest;
  for (const Coordinate& c : sub.coordinates) {
    no_acceleration[c.acceleration] = 0;
    at_rest[c.acceleration] = 0;
    at_rest[c.rate] = 0;
  }
  RecursiveDynamics r;
  r.M = composite_mass_matrix(*joints, n);
  const std::vector<ex> v = newton_euler(*joints, no_acceleration, typename A::Vector{}, n);
  const std::vector<ex> g = newton_euler(*joints, at_rest, A::scale(-1, A::vec(gravity)), n);
  r.v = matrix(static_cast<unsigned>(n), 1);
  r.g = matrix(static_cast<unsigned>(n), 1);
  for (std::size_t c = 0; c < n; ++c) {
    r.v(static_cast<unsigned>(c), 0) = v[c];
    r.g(static_cast<unsigned>(c), 0) = g[c];
  }
  return r;
}

}  // namespace
}  // namespace recursion

std::optional<RecursiveDynamics> recursive_dynamics(const Subsystem& sub, const Vec3& gravity, int dimensions) {
  return dimensions == 2 ? recursion::dynamics<recursion::Planar>(sub, gravity)
                         : recursion::dynamics<recursion::Spatial>(sub, gravity);
}

}  // namespace mechgen
