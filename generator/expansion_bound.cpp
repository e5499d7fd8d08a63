// expansion_bound.cpp — see expansion_bound.hpp.
#include "expansion_bound.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

namespace mechgen {

namespace {

using Count = std::uint64_t;
constexpr Count kSaturated = std::numeric_limits<Count>::max();

Count saturating_add(Count a, Count b) { return a > kSaturated - b ? kSaturated : a + b; }
Count saturating_mul(Count a, Count b) { return a != 0 && b > kSaturated / a ? kSaturated : a * b; }

// C(n + k - 1, k): monomials of degree k in n variables, computed as the product of
// (n - 1 + i) / i for i = 1..min(k, n - 1), exact at every step, saturating.
Count multiset_count(Count n, Count k) {
  if (n <= 1) return 1;
  if (k > kSaturated - n) return kSaturated;
  const Count r = std::min(k, n - 1), top = n + k - 1;  // C(top, k) = C(top, n - 1)
  Count c = 1;
  for (Count i = 1; i <= r; ++i) {
    // c * (top - r + i) / i is exact: c holds C(top - r + i - 1, i - 1).
    const Count factor = top - r + i;
    const Count g = std::gcd(c, i);
    const Count next = saturating_mul(c / g, factor / (i / g));
    if (next == kSaturated) return kSaturated;
    c = next;
  }
  return c;
}

struct Bound {
  Count terms;  // of e itself
  Count worst;  // the largest seen, e and every function argument inside it
};

Bound bound(const GiNaC::ex& e) {
  if (GiNaC::is_a<GiNaC::function>(e)) {
    Count worst = 1;
    for (std::size_t i = 0; i < e.nops(); ++i) worst = std::max(worst, bound(e.op(i)).worst);
    return {1, worst};
  }
  if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
    const bool sum = GiNaC::is_a<GiNaC::add>(e);
    Count terms = sum ? 0 : 1, worst = 0;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      const Bound b = bound(e.op(i));
      terms = sum ? saturating_add(terms, b.terms) : saturating_mul(terms, b.terms);
      worst = std::max(worst, b.worst);
    }
    return {terms, std::max(worst, terms)};
  }
  if (GiNaC::is_a<GiNaC::power>(e)) {
    const Bound base = bound(e.op(0));
    const Bound exponent = bound(e.op(1));
    Count terms = base.terms;
    const GiNaC::ex& k = e.op(1);
    // A negative power counts as the positive one: normal() multiplies denominators out too.
    if (GiNaC::is_a<GiNaC::numeric>(k) && GiNaC::ex_to<GiNaC::numeric>(k).is_integer()) {
      const GiNaC::numeric magnitude = GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(k));
      terms = magnitude > GiNaC::numeric(1 << 30)
                  ? (base.terms > 1 ? kSaturated : 1)
                  : multiset_count(base.terms, static_cast<Count>(magnitude.to_long()));
    }
    return {terms, std::max({terms, base.worst, exponent.worst})};
  }
  return {1, 1};  // a symbol, a number, a constant
}

}  // namespace

std::uint64_t expansion_bound(const GiNaC::ex& e) { return bound(e).worst; }

}  // namespace mechgen
