// spatial_algebra.hpp — space's quantities for the recursions of recursive_dynamics.cpp: frames
// turned about any constant axis, so angular velocities and moments are 3-vectors (ω × Iω, an
// axis turned by its parent's rotation), inertias 3x3 tensors turned with their frames.
#pragma once

#include "description.hpp"
#include "kinematics.hpp"

#include <ginac/ginac.h>

#include <array>
#include <vector>

namespace mechgen::recursion {

struct V3 {
  GiNaC::ex x = 0, y = 0, z = 0;
};
inline V3 operator+(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class F>
V3 entrywise(const V3& a, F f) {
  return {f(a.x), f(a.y), f(a.z)};
}
inline std::vector<GiNaC::ex> entries(const V3& a) { return {a.x, a.y, a.z}; }

// A 3x3 matrix, row-major.
struct M3 {
  std::array<GiNaC::ex, 9> e{0, 0, 0, 0, 0, 0, 0, 0, 0};
  const GiNaC::ex& operator()(int i, int j) const { return e[static_cast<std::size_t>(3 * i + j)]; }
  GiNaC::ex& operator()(int i, int j) { return e[static_cast<std::size_t>(3 * i + j)]; }
};
inline M3 operator+(const M3& a, const M3& b) {
  M3 r;
  for (std::size_t i = 0; i < 9; ++i) r.e[i] = a.e[i] + b.e[i];
  return r;
}
template <class F>
M3 entrywise(const M3& a, F f) {
  M3 r;
  for (std::size_t i = 0; i < 9; ++i) r.e[i] = f(a.e[i]);
  return r;
}
inline std::vector<GiNaC::ex> entries(const M3& a) { return {a.e.begin(), a.e.end()}; }

struct Spatial {
  using ex = GiNaC::ex;
  using Vector = V3;
  using Angular = V3;
  using Inertia = M3;   // about a point, in a frame's basis
  using Rotation = M3;  // frame basis -> parent basis

  static Vector vec(const Vec3& v) { return {v.x.value, v.y.value, v.z.value}; }
  // The same in both bases: a rotation keeps its axis.
  static Angular axis(const Frame& f) { return vec(f.axis); }
  static Rotation rotation(const Frame& f, const ex& angle) { return from(mechgen::rotation(column(f.axis), angle)); }
  static Inertia central_inertia(const RigidBody& b) {
    const GiNaC::matrix Rb = inertia_basis(b);
    return from(Rb.mul(inertia_matrix(b.tensor)).mul(Rb.transpose()));
  }

  static Vector scale(const ex& k, const Vector& a) { return {k * a.x, k * a.y, k * a.z}; }
  static ex dot(const Vector& a, const Vector& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
  static Vector cross(const Vector& a, const Vector& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
  }
  static Vector apply(const M3& m, const Vector& a) {  // m a
    return {m(0, 0) * a.x + m(0, 1) * a.y + m(0, 2) * a.z, m(1, 0) * a.x + m(1, 1) * a.y + m(1, 2) * a.z,
            m(2, 0) * a.x + m(2, 1) * a.y + m(2, 2) * a.z};
  }
  static Vector inverse(const Rotation& m, const Vector& a) {  // m^T a
    return {m(0, 0) * a.x + m(1, 0) * a.y + m(2, 0) * a.z, m(0, 1) * a.x + m(1, 1) * a.y + m(2, 1) * a.z,
            m(0, 2) * a.x + m(1, 2) * a.y + m(2, 2) * a.z};
  }
  // R I R^T: an inertia about the same point, from the child's basis into the parent's.
  static Inertia rotated(const Rotation& R, const Inertia& I) {
    M3 RI, r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) RI(i, j) += R(i, k) * I(k, j);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) r(i, j) += RI(i, k) * R(j, k);
    return r;
  }
  // What a body of mass m and first moment h about o's head adds to its inertia when taken about
  // o's tail: sum m (|r|^2 1 - r r^T) over r = o + rho, less the same over rho, is
  //   m (|o|^2 1 - o o^T) + 2 (o.h) 1 - o h^T - h o^T.
  static Inertia shift(const ex& m, const Vector& o, const Vector& h) {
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

 private:
  static M3 from(const GiNaC::matrix& m) {
    M3 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r(i, j) = m(static_cast<unsigned>(i), static_cast<unsigned>(j));
    return r;
  }
};

}  // namespace mechgen::recursion
