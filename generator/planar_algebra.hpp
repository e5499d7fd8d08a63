// planar_algebra.hpp — the plane's quantities for the recursions of recursive_dynamics.cpp.
//
// Every rotation is about z, so an angular velocity, a moment and an inertia are scalars (their z
// components): a joint's axis is the unit 1, rotations leave them unchanged, and two of them are
// parallel, their cross product 0 (no gyroscopic term, no axis turned by its parent's rotation).
// Each operation builds the expressions the planar recursion always built (the kernels are
// committed byte for byte): ω × (ω × r), as cross(w, cross(w, r)), is exactly -w² r
// (recursive_dynamics_test checks it).
#pragma once

#include "description.hpp"

#include <ginac/ginac.h>

#include <vector>

namespace mechgen::recursion {

struct V2 {
  GiNaC::ex x = 0, y = 0;
};
inline V2 operator+(const V2& a, const V2& b) { return {a.x + b.x, a.y + b.y}; }
template <class F>
V2 entrywise(const V2& a, F f) {
  return {f(a.x), f(a.y)};
}
inline std::vector<GiNaC::ex> entries(const V2& a) { return {a.x, a.y}; }

struct Planar {
  using ex = GiNaC::ex;
  using Vector = V2;
  using Angular = ex;  // about z
  using Inertia = ex;  // the moment of inertia about z
  struct Rotation {
    ex c, s;
  };

  static Vector vec(const Vec3& v) { return {v.x.value, v.y.value}; }
  static Angular axis(const Frame&) { return 1; }  // z
  static Rotation rotation(const Frame&, const ex& angle) { return {GiNaC::cos(angle), GiNaC::sin(angle)}; }
  static Inertia central_inertia(const RigidBody& b) { return b.inertia.value; }

  static Vector scale(const ex& k, const Vector& a) { return {k * a.x, k * a.y}; }
  static Angular scale(const ex& k, const Angular& a) { return k * a; }
  static ex dot(const Vector& a, const Vector& b) { return a.x * b.x + a.y * b.y; }
  static ex dot(const Angular& a, const Angular& b) { return a * b; }
  static Vector cross(const Angular& w, const Vector& a) { return {-w * a.y, w * a.x}; }  // (w z) x a
  static Angular cross(const Vector& a, const Vector& b) { return a.x * b.y - a.y * b.x; }
  static Angular cross(const Angular&, const Angular&) { return 0; }  // both along z

  static Vector apply(const Rotation& R, const Vector& a) { return {R.c * a.x - R.s * a.y, R.s * a.x + R.c * a.y}; }
  static Vector inverse(const Rotation& R, const Vector& a) { return {R.c * a.x + R.s * a.y, -R.s * a.x + R.c * a.y}; }
  static Angular apply(const Rotation&, const Angular& w) { return w; }
  static Angular inverse(const Rotation&, const Angular& w) { return w; }
  static Inertia rotated(const Rotation&, const Inertia& I) { return I; }
  static Angular apply(const Inertia& I, const Angular& w) { return I * w; }

  // What a body of mass m and first moment h about o's head adds to its inertia when taken about
  // o's tail: sum m |o + rho|^2 - sum m |rho|^2.
  static Inertia shift(const ex& m, const Vector& o, const Vector& h) { return m * dot(o, o) + 2 * dot(o, h); }
};

}  // namespace mechgen::recursion
