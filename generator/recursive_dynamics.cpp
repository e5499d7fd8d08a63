#include "recursive_dynamics.hpp"

#include "kinematics.hpp"
#include "shared_expressions.hpp"

#include <map>
#include <string>
#include <vector>

namespace mechgen {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

// Planar vectors and the few operations the recursions need (z is the rotation axis).
struct V2 {
  ex x = 0, y = 0;
};
V2 operator+(const V2& a, const V2& b) { return {a.x + b.x, a.y + b.y}; }
V2 operator-(const V2& a, const V2& b) { return {a.x - b.x, a.y - b.y}; }
V2 scale(const ex& k, const V2& a) { return {k * a.x, k * a.y}; }
V2 perp(const ex& w, const V2& a) { return {-w * a.y, w * a.x}; }  // (w z) x a
ex cross(const V2& a, const V2& b) { return a.x * b.y - a.y * b.x; }
ex dot(const V2& a, const V2& b) { return a.x * b.x + a.y * b.y; }
bool is_zero(const V2& a) { return a.x.is_zero() && a.y.is_zero(); }
// A frame's quantity, used by every frame after it: computed once (see shared_expressions.hpp).
V2 shared(const V2& a) { return {mechgen::shared(a.x), mechgen::shared(a.y)}; }
using mechgen::shared;

struct Rotation {
  ex c, s;
  V2 apply(const V2& a) const { return {c * a.x - s * a.y, s * a.x + c * a.y}; }      // R a
  V2 inverse(const V2& a) const { return {c * a.x + s * a.y, -s * a.x + c * a.y}; }   // R^T a
};

struct Mass {
  ex m;
  V2 c;   // in the frame's coordinates
  ex J;   // about the centre of mass (0 for a point mass)
};

// One frame relative to its parent: angle theta(q) and origin o(q) in the parent's coordinates.
struct Joint {
  int parent = -1;  // -1: the ground
  V2 origin;
  Rotation R;
  std::vector<ex> d_angle;   // d theta / d q_c
  std::vector<V2> d_origin;  // d o / d q_c
  ex angle_rate, angle_acceleration;  // in q, q', q''
  V2 origin_rate, origin_acceleration;
  std::vector<Mass> masses;
};

V2 planar(const Vec3& v) { return {v.x.value, v.y.value}; }

ex substituted(const ex& e, const GiNaC::exmap& m) { return m.empty() ? e : e.subs(m); }
V2 substituted(const V2& a, const GiNaC::exmap& m) { return {substituted(a.x, m), substituted(a.y, m)}; }

// Generalized forces of Newton-Euler with the given motion: `motion` sets rates and/or
// accelerations to zero; the ground accelerates at ground_acceleration (-gravity for g).
std::vector<ex> newton_euler(const std::vector<Joint>& joints, const GiNaC::exmap& motion,
                             const V2& ground_acceleration, std::size_t n) {
  const std::size_t nf = joints.size();
  std::vector<ex> omega(nf), alpha(nf);
  std::vector<V2> a(nf), force(nf);
  std::vector<ex> moment(nf);
  for (std::size_t k = 0; k < nf; ++k) {
    const Joint& j = joints[k];
    const bool ground = j.parent < 0;
    const ex omega_p = ground ? ex(0) : omega[static_cast<std::size_t>(j.parent)];
    const ex alpha_p = ground ? ex(0) : alpha[static_cast<std::size_t>(j.parent)];
    const V2 a_p = ground ? ground_acceleration : a[static_cast<std::size_t>(j.parent)];
    const V2 od = substituted(j.origin_rate, motion), odd = substituted(j.origin_acceleration, motion);
    omega[k] = shared(omega_p + substituted(j.angle_rate, motion));
    alpha[k] = shared(alpha_p + substituted(j.angle_acceleration, motion));
    // The origin's acceleration in the parent's rotating basis, then in the frame's own.
    const V2 ao = a_p + perp(alpha_p, j.origin) - scale(omega_p * omega_p, j.origin) + scale(2, perp(omega_p, od)) + odd;
    a[k] = shared(j.R.inverse(shared(ao)));
    for (const Mass& b : j.masses) {
      const V2 aG = a[k] + perp(alpha[k], b.c) - scale(omega[k] * omega[k], b.c);
      const V2 F = scale(b.m, aG);
      force[k] = force[k] + F;
      moment[k] += b.J * alpha[k] + cross(b.c, F);
    }
  }
  std::vector<ex> tau(n, 0);
  for (std::size_t k = nf; k-- > 0;) {
    const Joint& j = joints[k];
    force[k] = shared(force[k]);  // complete: every child has been added
    moment[k] = shared(moment[k]);
    const V2 F = shared(j.R.apply(force[k]));  // the force across joint k, in the parent's basis
    for (std::size_t c = 0; c < n; ++c) tau[c] += j.d_angle[c] * moment[k] + dot(j.d_origin[c], F);
    if (j.parent >= 0) {
      const auto p = static_cast<std::size_t>(j.parent);
      force[p] = force[p] + F;
      moment[p] += moment[k] + cross(j.origin, F);
    }
  }
  return tau;
}

// Composite-rigid-body mass matrix.
matrix composite_mass_matrix(const std::vector<Joint>& joints, std::size_t n) {
  const std::size_t nf = joints.size();
  std::vector<ex> m(nf), I(nf);
  std::vector<V2> h(nf);  // first moment about the frame's origin
  for (std::size_t k = nf; k-- > 0;) {
    const Joint& j = joints[k];
    for (const Mass& b : j.masses) {
      m[k] += b.m;
      h[k] = h[k] + scale(b.m, b.c);
      I[k] += b.J + b.m * dot(b.c, b.c);
    }
    m[k] = shared(m[k]);  // complete: every child has been added
    h[k] = shared(h[k]);
    I[k] = shared(I[k]);
    if (j.parent >= 0) {
      const auto p = static_cast<std::size_t>(j.parent);
      const V2 hr = shared(j.R.apply(h[k]));
      m[p] += m[k];
      h[p] = h[p] + scale(m[k], j.origin) + hr;
      I[p] += I[k] + 2 * dot(j.origin, hr) + m[k] * dot(j.origin, j.origin);
    }
  }
  // S of frame k for coordinate c, in k's basis at k's origin: (d theta, R^T d o).
  std::vector<std::vector<std::pair<ex, V2>>> S(nf);
  for (std::size_t k = 0; k < nf; ++k)
    for (std::size_t c = 0; c < n; ++c) S[k].push_back({joints[k].d_angle[c], joints[k].R.inverse(joints[k].d_origin[c])});
  auto moves = [](const std::pair<ex, V2>& s) { return !s.first.is_zero() || !is_zero(s.second); };

  matrix M(static_cast<unsigned>(n), static_cast<unsigned>(n));
  for (std::size_t g = 0; g < nf; ++g) {
    for (std::size_t d = 0; d < n; ++d) {
      if (!moves(S[g][d])) continue;
      const auto& [w, u] = S[g][d];
      // The force that moves the subtree of g rigidly at unit rate of coordinate d.
      V2 p = shared(scale(m[g], u) + perp(w, h[g]));
      ex L = shared(I[g] * w + cross(h[g], u));
      for (std::size_t c = 0; c < n; ++c)
        if (moves(S[g][c])) M(c, d) += S[g][c].first * L + dot(S[g][c].second, p);
      // Carried inwards: each ancestor's joints see it too (and, by symmetry, M(d, c)).
      for (std::size_t f = g; joints[f].parent >= 0;) {
        p = shared(joints[f].R.apply(p));
        L = shared(L + cross(joints[f].origin, p));
        f = static_cast<std::size_t>(joints[f].parent);
        for (std::size_t c = 0; c < n; ++c) {
          if (!moves(S[f][c])) continue;
          const ex value = S[f][c].first * L + dot(S[f][c].second, p);
          M(c, d) += value;
          M(d, c) += value;
        }
      }
    }
  }
  return M;
}

}  // namespace

std::optional<RecursiveDynamics> recursive_dynamics(const Subsystem& sub, const Vec3& gravity) {
  const std::size_t n = sub.coordinates.size();
  auto moving = [&](const ex& e) {
    for (const Coordinate& c : sub.coordinates)
      if (e.has(c.symbol) || e.has(c.rate) || e.has(c.acceleration)) return true;
    return false;
  };
  std::map<std::string, int> index;
  std::vector<Joint> joints;
  for (const Frame& f : sub.frames) {  // parents come before children
    Joint j;
    j.parent = f.parent == "ground" ? -1 : index.at(f.parent);
    j.origin = planar(f.origin);
    if (f.offset) j.origin = j.origin + scale(f.offset->value, planar(f.direction));
    const ex angle = f.angle ? f.angle->value : ex(0);
    j.R = {GiNaC::cos(angle), GiNaC::sin(angle)};
    for (const Coordinate& c : sub.coordinates) {
      j.d_angle.push_back(angle.diff(c.symbol));
      j.d_origin.push_back({j.origin.x.diff(c.symbol), j.origin.y.diff(c.symbol)});
    }
    j.angle_rate = time_derivative(angle, sub.coordinates);
    j.angle_acceleration = time_derivative(j.angle_rate, sub.coordinates);
    j.origin_rate = {time_derivative(j.origin.x, sub.coordinates), time_derivative(j.origin.y, sub.coordinates)};
    j.origin_acceleration = {time_derivative(j.origin_rate.x, sub.coordinates),
                             time_derivative(j.origin_rate.y, sub.coordinates)};
    index[f.name] = static_cast<int>(joints.size());
    joints.push_back(j);
  }
  auto attach = [&](const std::string& frame, const Mass& mass) {
    if (moving(mass.m) || moving(mass.c.x) || moving(mass.c.y) || moving(mass.J)) return false;
    if (frame == "ground") return true;  // fixed: no inertial force
    joints[static_cast<std::size_t>(index.at(frame))].masses.push_back(mass);
    return true;
  };
  for (const RigidBody& b : sub.bodies)
    if (!attach(b.frame, {b.mass.value, planar(b.com), b.inertia.value})) return std::nullopt;
  for (const PointMass& pm : sub.masses)
    if (!attach(pm.frame, {pm.mass.value, planar(pm.at), 0})) return std::nullopt;

  GiNaC::exmap no_acceleration, at_rest;
  for (const Coordinate& c : sub.coordinates) {
    no_acceleration[c.acceleration] = 0;
    at_rest[c.acceleration] = 0;
    at_rest[c.rate] = 0;
  }
  RecursiveDynamics r;
  r.M = composite_mass_matrix(joints, n);
  const std::vector<ex> v = newton_euler(joints, no_acceleration, V2{}, n);
  const std::vector<ex> g = newton_euler(joints, at_rest, scale(-1, planar(gravity)), n);
  r.v = matrix(static_cast<unsigned>(n), 1);
  r.g = matrix(static_cast<unsigned>(n), 1);
  for (std::size_t c = 0; c < n; ++c) {
    r.v(static_cast<unsigned>(c), 0) = v[c];
    r.g(static_cast<unsigned>(c), 0) = g[c];
  }
  return r;
}

}  // namespace mechgen
