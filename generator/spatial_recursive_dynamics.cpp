// spatial_recursive_dynamics.cpp — the recursions of recursive_dynamics.hpp for a spatial
// subsystem: frames turned about any axis, bodies with full inertia tensors (ω × Iω in the
// Newton–Euler pass, composite 3x3 inertias about each frame's origin for M). The planar
// recursion (recursive_dynamics.cpp) stays as it is: its kernels are committed byte for byte.
#include "recursive_dynamics.hpp"

#include "kinematics.hpp"
#include "shared_expressions.hpp"

#include <array>
#include <map>
#include <string>
#include <vector>

namespace mechgen {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

struct V3 {
  ex x = 0, y = 0, z = 0;
};
V3 operator+(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 scale(const ex& k, const V3& a) { return {k * a.x, k * a.y, k * a.z}; }
V3 cross(const V3& a, const V3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
ex dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
bool is_zero(const V3& a) { return a.x.is_zero() && a.y.is_zero() && a.z.is_zero(); }
V3 shared(const V3& a) { return {mechgen::shared(a.x), mechgen::shared(a.y), mechgen::shared(a.z)}; }

// A 3x3 matrix, row-major.
struct M3 {
  std::array<ex, 9> e{0, 0, 0, 0, 0, 0, 0, 0, 0};
  const ex& operator()(int i, int j) const { return e[static_cast<std::size_t>(3 * i + j)]; }
  ex& operator()(int i, int j) { return e[static_cast<std::size_t>(3 * i + j)]; }
  V3 apply(const V3& a) const {  // M a
    const M3& m = *this;
    return {m(0, 0) * a.x + m(0, 1) * a.y + m(0, 2) * a.z, m(1, 0) * a.x + m(1, 1) * a.y + m(1, 2) * a.z,
            m(2, 0) * a.x + m(2, 1) * a.y + m(2, 2) * a.z};
  }
  V3 inverse(const V3& a) const {  // M^T a (a rotation's inverse)
    const M3& m = *this;
    return {m(0, 0) * a.x + m(1, 0) * a.y + m(2, 0) * a.z, m(0, 1) * a.x + m(1, 1) * a.y + m(2, 1) * a.z,
            m(0, 2) * a.x + m(1, 2) * a.y + m(2, 2) * a.z};
  }
};
M3 operator+(const M3& a, const M3& b) {
  M3 r;
  for (std::size_t i = 0; i < 9; ++i) r.e[i] = a.e[i] + b.e[i];
  return r;
}
M3 from(const matrix& m) {
  M3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m(static_cast<unsigned>(i), static_cast<unsigned>(j));
  return r;
}
M3 shared(const M3& a) {
  M3 r;
  for (std::size_t i = 0; i < 9; ++i) r.e[i] = mechgen::shared(a.e[i]);
  return r;
}
// R I R^T: an inertia about the same point, from the child's basis into the parent's.
M3 rotated(const M3& R, const M3& I) {
  M3 RI, r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) RI(i, j) += R(i, k) * I(k, j);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) r(i, j) += RI(i, k) * R(j, k);
  return r;
}
// sum m (|r|^2 1 - r r^T) for r = o + rho over a body of mass m and first moment h about o's tail:
//   m (|o|^2 1 - o o^T) + 2 (o.h) 1 - o h^T - h o^T  (the shift of an inertia from o's head).
M3 shift(const ex& m, const V3& o, const V3& h) {
  const std::array<ex, 3> ov{o.x, o.y, o.z}, hv{h.x, h.y, h.z};
  const ex oo = dot(o, o), oh = dot(o, h);
  M3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const auto a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(j);
      r(i, j) = -m * ov[a] * ov[b] - ov[a] * hv[b] - hv[a] * ov[b];
      if (i == j) r(i, j) += m * oo + 2 * oh;
    }
  return r;
}

V3 vec(const Vec3& v) { return {v.x.value, v.y.value, v.z.value}; }

struct Mass {
  ex m;
  V3 c;  // in the frame's coordinates
  M3 J;  // central inertia in the frame's basis (0 for a point mass)
};

// One frame relative to its parent: rotation angle(q) about a constant axis, origin o(q) in the
// parent's coordinates. The axis is the same in both bases (a rotation keeps its axis).
struct Joint {
  int parent = -1;  // -1: the ground
  V3 origin, axis;
  M3 R;                       // frame basis -> parent basis
  std::vector<ex> d_angle;    // d angle / d q_c
  std::vector<V3> d_origin;   // d o / d q_c
  ex angle_rate, angle_acceleration;
  V3 origin_rate, origin_acceleration;
  std::vector<Mass> masses;
};

ex substituted(const ex& e, const GiNaC::exmap& m) { return m.empty() ? e : e.subs(m); }
V3 substituted(const V3& a, const GiNaC::exmap& m) {
  return {substituted(a.x, m), substituted(a.y, m), substituted(a.z, m)};
}

std::vector<ex> newton_euler(const std::vector<Joint>& joints, const GiNaC::exmap& motion,
                             const V3& ground_acceleration, std::size_t n) {
  const std::size_t nf = joints.size();
  std::vector<V3> omega(nf), alpha(nf), a(nf), force(nf), moment(nf);
  for (std::size_t k = 0; k < nf; ++k) {
    const Joint& j = joints[k];
    const bool ground = j.parent < 0;
    const auto p = static_cast<std::size_t>(ground ? 0 : j.parent);
    const V3 omega_p = ground ? V3{} : omega[p], alpha_p = ground ? V3{} : alpha[p];
    const V3 a_p = ground ? ground_acceleration : a[p];
    const ex rate = substituted(j.angle_rate, motion), acceleration = substituted(j.angle_acceleration, motion);
    const V3 od = substituted(j.origin_rate, motion), odd = substituted(j.origin_acceleration, motion);
    // In the parent's basis, then turned into the frame's.
    const V3 w = omega_p + scale(rate, j.axis);
    const V3 dw = alpha_p + scale(acceleration, j.axis) + cross(omega_p, scale(rate, j.axis));
    const V3 ao = a_p + cross(alpha_p, j.origin) + cross(omega_p, cross(omega_p, j.origin)) +
                  scale(2, cross(omega_p, od)) + odd;
    omega[k] = shared(j.R.inverse(shared(w)));
    alpha[k] = shared(j.R.inverse(shared(dw)));
    a[k] = shared(j.R.inverse(shared(ao)));
    for (const Mass& b : j.masses) {
      const V3 aG = a[k] + cross(alpha[k], b.c) + cross(omega[k], cross(omega[k], b.c));
      const V3 F = scale(b.m, aG);
      force[k] = force[k] + F;
      moment[k] = moment[k] + b.J.apply(alpha[k]) + cross(omega[k], b.J.apply(omega[k])) + cross(b.c, F);
    }
  }
  std::vector<ex> tau(n, 0);
  for (std::size_t k = nf; k-- > 0;) {
    const Joint& j = joints[k];
    force[k] = shared(force[k]);  // complete: every child has been added
    moment[k] = shared(moment[k]);
    const V3 F = shared(j.R.apply(force[k]));  // across joint k, in the parent's basis
    const V3 N = shared(j.R.apply(moment[k]));  // about the frame's origin, parent's basis
    for (std::size_t c = 0; c < n; ++c) tau[c] += j.d_angle[c] * dot(j.axis, N) + dot(j.d_origin[c], F);
    if (j.parent >= 0) {
      const auto p = static_cast<std::size_t>(j.parent);
      force[p] = force[p] + F;
      moment[p] = moment[p] + N + cross(j.origin, F);
    }
  }
  return tau;
}

matrix composite_mass_matrix(const std::vector<Joint>& joints, std::size_t n) {
  const std::size_t nf = joints.size();
  std::vector<ex> m(nf);
  std::vector<V3> h(nf);  // first moment about the frame's origin
  std::vector<M3> I(nf);  // inertia about the frame's origin, frame's basis
  for (std::size_t k = nf; k-- > 0;) {
    const Joint& j = joints[k];
    for (const Mass& b : j.masses) {
      m[k] += b.m;
      h[k] = h[k] + scale(b.m, b.c);
      I[k] = I[k] + b.J + shift(b.m, b.c, V3{});
    }
    m[k] = mechgen::shared(m[k]);
    h[k] = shared(h[k]);
    I[k] = shared(I[k]);
    if (j.parent >= 0) {
      const auto p = static_cast<std::size_t>(j.parent);
      const V3 hr = shared(j.R.apply(h[k]));
      m[p] += m[k];
      h[p] = h[p] + scale(m[k], j.origin) + hr;
      I[p] = I[p] + rotated(j.R, I[k]) + shift(m[k], j.origin, hr);
    }
  }
  // The motion of frame k per unit rate of coordinate c, in k's basis at k's origin.
  std::vector<std::vector<std::pair<V3, V3>>> S(nf);
  for (std::size_t k = 0; k < nf; ++k)
    for (std::size_t c = 0; c < n; ++c)
      S[k].push_back({scale(joints[k].d_angle[c], joints[k].axis), joints[k].R.inverse(joints[k].d_origin[c])});
  auto moves = [](const std::pair<V3, V3>& s) { return !is_zero(s.first) || !is_zero(s.second); };

  matrix M(static_cast<unsigned>(n), static_cast<unsigned>(n));
  for (std::size_t g = 0; g < nf; ++g) {
    for (std::size_t d = 0; d < n; ++d) {
      if (!moves(S[g][d])) continue;
      const auto& [w, u] = S[g][d];
      // Momentum and angular momentum about g's origin of g's subtree moving rigidly.
      V3 p = shared(scale(m[g], u) + cross(w, h[g]));
      V3 L = shared(I[g].apply(w) + cross(h[g], u));
      for (std::size_t c = 0; c < n; ++c)
        if (moves(S[g][c])) M(c, d) += dot(S[g][c].first, L) + dot(S[g][c].second, p);
      for (std::size_t f = g; joints[f].parent >= 0;) {
        p = shared(joints[f].R.apply(p));
        L = shared(joints[f].R.apply(L) + cross(joints[f].origin, p));
        f = static_cast<std::size_t>(joints[f].parent);
        for (std::size_t c = 0; c < n; ++c) {
          if (!moves(S[f][c])) continue;
          const ex value = dot(S[f][c].first, L) + dot(S[f][c].second, p);
          M(c, d) += value;
          M(d, c) += value;
        }
      }
    }
  }
  return M;
}

}  // namespace

std::optional<RecursiveDynamics> spatial_recursive_dynamics(const Subsystem& sub, const Vec3& gravity) {
  const std::size_t n = sub.coordinates.size();
  auto moving = [&](const ex& e) {
    for (const Coordinate& c : sub.coordinates)
      if (e.has(c.symbol) || e.has(c.rate) || e.has(c.acceleration)) return true;
    return false;
  };
  auto moving_vector = [&](const V3& v) { return moving(v.x) || moving(v.y) || moving(v.z); };
  std::map<std::string, int> index;
  std::vector<Joint> joints;
  for (const Frame& f : sub.frames) {  // parents come before children
    Joint j;
    j.parent = f.parent == "ground" ? -1 : index.at(f.parent);
    j.origin = vec(f.origin);
    if (f.offset) j.origin = j.origin + scale(f.offset->value, vec(f.direction));
    j.axis = vec(f.axis);
    if (moving_vector(j.axis)) return std::nullopt;
    const ex angle = f.angle ? f.angle->value : ex(0);
    j.R = from(rotation(column(f.axis), angle));
    for (const Coordinate& c : sub.coordinates) {
      j.d_angle.push_back(angle.diff(c.symbol));
      j.d_origin.push_back({j.origin.x.diff(c.symbol), j.origin.y.diff(c.symbol), j.origin.z.diff(c.symbol)});
    }
    j.angle_rate = time_derivative(angle, sub.coordinates);
    j.angle_acceleration = time_derivative(j.angle_rate, sub.coordinates);
    auto rate = [&](const V3& v) {
      return V3{time_derivative(v.x, sub.coordinates), time_derivative(v.y, sub.coordinates),
                time_derivative(v.z, sub.coordinates)};
    };
    j.origin_rate = rate(j.origin);
    j.origin_acceleration = rate(j.origin_rate);
    index[f.name] = static_cast<int>(joints.size());
    joints.push_back(j);
  }
  auto attach = [&](const std::string& frame, const Mass& mass) {
    if (moving(mass.m) || moving_vector(mass.c)) return false;
    for (const ex& e : mass.J.e)
      if (moving(e)) return false;
    if (frame == "ground") return true;  // fixed: no inertial force
    joints[static_cast<std::size_t>(index.at(frame))].masses.push_back(mass);
    return true;
  };
  for (const RigidBody& b : sub.bodies) {
    const matrix Rb = inertia_basis(b);
    if (!attach(b.frame, {b.mass.value, vec(b.com), from(Rb.mul(inertia_matrix(b.tensor)).mul(Rb.transpose()))}))
      return std::nullopt;
  }
  for (const PointMass& pm : sub.masses)
    if (!attach(pm.frame, {pm.mass.value, vec(pm.at), M3{}})) return std::nullopt;

  GiNaC::exmap no_acceleration, at_rest;
  for (const Coordinate& c : sub.coordinates) {
    no_acceleration[c.acceleration] = 0;
    at_rest[c.acceleration] = 0;
    at_rest[c.rate] = 0;
  }
  RecursiveDynamics r;
  r.M = composite_mass_matrix(joints, n);
  const std::vector<ex> v = newton_euler(joints, no_acceleration, V3{}, n);
  const std::vector<ex> g = newton_euler(joints, at_rest, scale(-1, vec(gravity)), n);
  r.v = matrix(static_cast<unsigned>(n), 1);
  r.g = matrix(static_cast<unsigned>(n), 1);
  for (std::size_t c = 0; c < n; ++c) {
    r.v(static_cast<unsigned>(c), 0) = v[c];
    r.g(static_cast<unsigned>(c), 0) = g[c];
  }
  return r;
}

}  // namespace mechgen
