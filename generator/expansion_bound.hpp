// expansion_bound.hpp — how many terms a description's expression can become once expanded,
// estimated from its shape before any derivation multiplies it out.
//
// The derivation expands products (a mass times a com squared, a rotation times a velocity): a
// short text such as (lg1+l1+l2+lg2)^1000 would become C(1003, 3) = 1.7e8 terms and run for
// hours. The estimate is an upper bound of expand()'s term count: a sum adds its terms' counts,
// a product multiplies them, and a sum of n terms raised to an integer k gives C(n+k-1, k) (the
// monomials of degree k in n variables). A function's value counts as one term; its arguments,
// which GiNaC expands too, are bounded on their own.
#pragma once

#include <ginac/ginac.h>

#include <cstdint>

namespace mechgen {

// The most terms a description's expression may expand to. The largest estimate among the
// repository's descriptions (mechanisms/, examples/, tests/data/) is 3: the limit leaves a
// factor above 30. The derivation's time grows with the square of a com's terms (rr.yaml with
// link 2's com x = (lg1+l1+l2+lg2)^k: 84 terms 0.6 s, 165 terms 1.9 s, 455 terms 13 s, 9139
// terms over 300 s), and with the product of those of expressions it multiplies together (a
// mass and both com coordinates of 20 terms each: 2.6 s, of 35 each: 13 s): the bound is for
// one expression as written, not for the whole derivation (the progress line tells about that).
constexpr std::uint64_t kMaxExpandedTerms = 100;

// Upper bound of the number of terms of e.expand(), saturating at UINT64_MAX; the largest such
// bound of e and of every function argument inside it.
std::uint64_t expansion_bound(const GiNaC::ex& e);

}  // namespace mechgen
