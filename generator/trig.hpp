// trig.hpp — trigonometric identities the generator relies on.
//
// * For exact checks and balancing (docs/method.md §3): expand sines and cosines of sums of
//   coordinates into those of single coordinates, name them s_i, c_i, and reduce modulo
//   s_i^2 + c_i^2 = 1. The remaining monomials are linearly independent functions, so an
//   expression is identically zero iff its reduced form is.
// * For emission: sin and cos of a sum of coordinates are rewritten through the angle-sum
//   identities when the sines and cosines of the parts are computed anyway (a trig call costs
//   ~20 ns; the identity two multiplications and an addition).
#pragma once

#include <ginac/ginac.h>

#include <vector>

namespace mechgen {

struct TrigBasis {
  std::vector<GiNaC::symbol> angles;  // the coordinates
  std::vector<GiNaC::symbol> s, c;    // sin and cos of each, as symbols
};

TrigBasis make_trig_basis(const std::vector<GiNaC::symbol>& angles);

// sin and cos of an integer combination sum k_i angle_i with sum |k_i| above this are not
// reduced: sin(k th) is a polynomial of degree k in s, c, and a gear's 1000 th took without
// limit (the largest the repository's descriptions reduce is 4, in spatial_arm.yaml).
constexpr int kMaxReducedMultiple = 12;

// Polynomial in s_i, c_i (rational in everything else), reduced so that no s_i has a power
// above 1. Terms that are not sin/cos of integer combinations of the angles, or of combinations
// beyond max_multiple, are left alone: they are then functions of their own, independent of the
// reduced ones when e is linear in sines and cosines (a linearize_trig result: the potential
// energy), not in general (sin(13 q)^2 + cos(13 q)^2 stays).
GiNaC::ex trig_reduce(const GiNaC::ex& e, const TrigBasis& basis, int max_multiple = kMaxReducedMultiple);

// True when e vanishes identically (as a function of the angles and every other symbol). Exact
// for every multiple (no kMaxReducedMultiple): for tests, on expressions of moderate degree.
bool is_identically_zero(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& angles);

// Products of sines and cosines turned into sums (cos a cos b = (cos(a-b) + cos(a+b))/2 and
// its siblings), arguments in a canonical sign (the first of the angles with a nonzero coefficient
// has a positive one). The result is expanded and linear in sines and cosines, so that
// rotations composed along a chain stay cos(th2 + th3) instead of growing into products of
// single-angle terms (2^k terms after k links), and squares cancel (sin^2 + cos^2 = 1) by
// themselves.
GiNaC::ex linearize_trig(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& angles);

// Replaces sin(x)^2 by 1 - cos(x)^2 and expands, when that makes the expression smaller
// (M# of a serial arm: l1^2 (c2^2 + s2^2) becomes l1^2).
GiNaC::ex fold_squares(const GiNaC::ex& e);

// Rewrites sin/cos of integer combinations of the angles through the angle-sum identities
// where the parts are available (see above). The same rewrite is applied to every expression.
std::vector<GiNaC::ex> share_angle_sums(const std::vector<GiNaC::ex>& exprs,
                                        const std::vector<GiNaC::symbol>& angles);

}  // namespace mechgen
