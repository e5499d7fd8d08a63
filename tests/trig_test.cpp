// The trigonometric identities of the generator (generator/trig.hpp): exam_ cases worked out by
// hand, and check_ cases on pseudo-random trigonometric polynomials (every rewrite equals its
// input: numerically at random points, and exactly).
#include "algebra_support.hpp"
#include "trig.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using GiNaC::cos;
using GiNaC::ex;
using GiNaC::numeric;
using GiNaC::pow;
using GiNaC::sin;
using GiNaC::symbol;
using mechgen::is_identically_zero;
using mechgen::linearize_trig;
using mechgen::trig_reduce;
using namespace mechgen::algebra_test;

namespace {

struct Exam {
  symbol q0{"q0"}, q1{"q1"}, l1{"l1"}, l2{"l2"};
  std::vector<symbol> angles{q0, q1};
  mechgen::TrigBasis basis = mechgen::make_trig_basis(angles);
  ex s0 = basis.s[0], c0 = basis.c[0], s1 = basis.s[1], c1 = basis.c[1];
};

::testing::AssertionResult same(const ex& actual, const ex& expected) {
  if (actual.is_equal(expected)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << actual << " is not " << expected;
}

// ---- make_trig_basis ----------------------------------------------------------------------

TEST(TrigBasis, NamesSinAndCosOfEachAngle) {
  const Exam x;
  ASSERT_EQ(x.basis.s.size(), 2u);
  ASSERT_EQ(x.basis.c.size(), 2u);
  EXPECT_EQ(x.basis.s[0].get_name(), "s_q0");
  EXPECT_EQ(x.basis.c[1].get_name(), "c_q1");
  EXPECT_TRUE(x.basis.angles[1].is_equal(x.q1));
}

// ---- trig_reduce --------------------------------------------------------------------------

TEST(TrigReduce, SquaresOfSinAndCosSumToOne) {
  const Exam x;
  EXPECT_TRUE(same(trig_reduce(pow(sin(x.q0), 2) + pow(cos(x.q0), 2), x.basis), 1));
}

// sin(q0 + q1) = s0 c1 + c0 s1, sin(q0 - q1) = s0 c1 - c0 s1, cos(2 q0) = c0^2 - s0^2 = 2 c0^2 - 1.
TEST(TrigReduce, ExpandsAngleSumsIntoSingleAngles) {
  const Exam x;
  EXPECT_TRUE(same(trig_reduce(sin(x.q0 + x.q1), x.basis), x.s0 * x.c1 + x.c0 * x.s1));
  EXPECT_TRUE(same(trig_reduce(sin(x.q0 - x.q1), x.basis), x.s0 * x.c1 - x.c0 * x.s1));
  EXPECT_TRUE(same(trig_reduce(cos(2 * x.q0), x.basis), 2 * pow(x.c0, 2) - 1));
}

// sin^3 = s (1 - c^2): no power of a sine above 1.
TEST(TrigReduce, LeavesNoPowerOfASineAboveOne) {
  const Exam x;
  EXPECT_TRUE(same(trig_reduce(pow(sin(x.q0), 3), x.basis), x.s0 - x.s0 * pow(x.c0, 2)));
}

TEST(TrigReduce, KeepsDenominators) {
  const Exam x;
  EXPECT_TRUE(same(trig_reduce((pow(sin(x.q0), 2) + pow(cos(x.q0), 2)) / x.l1, x.basis), 1 / x.l1));
}

// Arguments that are not integer combinations of the angles are left as they are.
TEST(TrigReduce, LeavesOtherArgumentsAlone) {
  const Exam x;
  EXPECT_TRUE(same(trig_reduce(sin(x.q0 / 2) + cos(x.l1), x.basis), sin(x.q0 / 2) + cos(x.l1)));
}

// sin/cos of large multiples are left as they are: sin(k q) is of degree k in s, c, and a gear's
// 1000 q never finished (GearedAngles.* in bounds_test.cpp). Up to kMaxReducedMultiple they are
// reduced.
TEST(TrigReduce, LeavesLargeMultiplesAlone) {
  const Exam x;
  const int k = mechgen::kMaxReducedMultiple;
  EXPECT_TRUE(same(trig_reduce(sin((k + 1) * x.q0), x.basis), sin((k + 1) * x.q0)));
  EXPECT_TRUE(same(trig_reduce(cos(k * x.q0 + x.q1), x.basis), cos(k * x.q0 + x.q1)));
  const ex reduced = trig_reduce(cos(k * x.q0), x.basis);
  EXPECT_FALSE(reduced.has(x.q0)) << reduced;  // a polynomial in c0 and s0
  EXPECT_TRUE(reduced.has(x.c0)) << reduced;
  // Coefficients beyond an int are no combination at all (they were read with to_int()).
  const ex huge = GiNaC::numeric("1000000000000000000000") * x.q0;
  EXPECT_TRUE(same(trig_reduce(sin(huge), x.basis), sin(huge)));
}

// ---- is_identically_zero --------------------------------------------------------------------

TEST(IsIdenticallyZero, KnownIdentities) {
  const Exam x;
  EXPECT_TRUE(is_identically_zero(0, x.angles));
  EXPECT_TRUE(is_identically_zero(sin(x.q0 + x.q1) - sin(x.q0) * cos(x.q1) - cos(x.q0) * sin(x.q1), x.angles));
  EXPECT_TRUE(is_identically_zero(cos(2 * x.q0) - 2 * pow(cos(x.q0), 2) + 1, x.angles));
  EXPECT_TRUE(is_identically_zero(pow(x.l1 * sin(x.q0), 2) + pow(x.l1 * cos(x.q0), 2) - pow(x.l1, 2), x.angles));
  EXPECT_TRUE(is_identically_zero((pow(sin(x.q1), 2) + pow(cos(x.q1), 2) - 1) / (x.l1 + 1), x.angles));
}

TEST(IsIdenticallyZero, KnownNonIdentities) {
  const Exam x;
  EXPECT_FALSE(is_identically_zero(pow(sin(x.q0), 2) - pow(cos(x.q0), 2), x.angles));
  EXPECT_FALSE(is_identically_zero(sin(x.q0 + x.q1) - sin(x.q0) * cos(x.q1) + cos(x.q0) * sin(x.q1), x.angles));
  EXPECT_FALSE(is_identically_zero(x.l1 - x.l2, x.angles));
}

// ---- linearize_trig -------------------------------------------------------------------------

// Sines and cosines of arguments that call a function stay opaque factors: the chain rule of n
// nested sines multiplies n cosines of nested arguments, which product-to-sum made 2^(n-1)
// pieces of arguments that never cancel (8 nested sines in an angle ran for minutes).
TEST(LinearizeTrig, FactorsOfFunctionArgumentsStayOpaque) {
  const Exam x;
  ex nested = x.q0, chain = 1;
  for (int n = 0; n < 8; ++n) {
    chain *= cos(nested);
    nested = sin(nested);
  }
  // chain = cos(q0) cos(sin q0) cos(sin sin q0) ...: one term, only cos(q0) is combinable.
  const ex l = linearize_trig(chain, x.angles);
  EXPECT_FALSE(GiNaC::is_a<GiNaC::add>(l)) << l;
  EXPECT_TRUE(same(l, chain));
  // The combinable factors of a term are still multiplied out beside the opaque ones.
  const ex mixed = cos(sin(x.q0)) * cos(x.q0) * cos(x.q1);
  const ex s = x.q0 + x.q1, d = x.q0 - x.q1;
  EXPECT_TRUE(same(linearize_trig(mixed, x.angles), (cos(sin(x.q0)) * (cos(d) + cos(s)) / 2).expand()));
}

// cos a cos b = (cos(a - b) + cos(a + b))/2, sin a sin b = (cos(a - b) - cos(a + b))/2,
// cos a sin b = (sin(a + b) - sin(a - b))/2; a - b written with q0's coefficient positive.
TEST(LinearizeTrig, ProductsBecomeSums) {
  const Exam x;
  const ex d = x.q0 - x.q1, s = x.q0 + x.q1;
  EXPECT_TRUE(same(linearize_trig(cos(x.q0) * cos(x.q1), x.angles), (cos(d) + cos(s)) / 2));
  EXPECT_TRUE(same(linearize_trig(sin(x.q0) * sin(x.q1), x.angles), (cos(d) - cos(s)) / 2));
  EXPECT_TRUE(same(linearize_trig(cos(x.q0) * sin(x.q1), x.angles), (sin(s) - sin(d)) / 2));
  EXPECT_TRUE(same(linearize_trig(sin(x.q0) * cos(x.q1), x.angles), (sin(s) + sin(d)) / 2));
}

// The first angle (in the order given) with a nonzero coefficient gets a positive one: sin is
// odd, cos even. Without angles in the argument, the alphabetically first symbol decides.
TEST(LinearizeTrig, ArgumentsTakeTheCanonicalSign) {
  const Exam x;
  EXPECT_TRUE(same(linearize_trig(sin(x.q1 - x.q0), x.angles), -sin(x.q0 - x.q1)));
  EXPECT_TRUE(same(linearize_trig(cos(x.q1 - x.q0), x.angles), cos(x.q0 - x.q1)));
  EXPECT_TRUE(same(linearize_trig(sin(x.q0 - x.q1), {x.q1, x.q0}), -sin(x.q1 - x.q0)));
  EXPECT_TRUE(same(linearize_trig(sin(x.l2 - 2 * x.l1), x.angles), -sin(2 * x.l1 - x.l2)));
}

// sin^2 = (1 - cos 2a)/2, and sin^2 + cos^2 collapses to 1 by itself (cos(0) = 1).
TEST(LinearizeTrig, SquaresBecomeDoubleAngles) {
  const Exam x;
  EXPECT_TRUE(same(linearize_trig(pow(sin(x.q0), 2), x.angles), (1 - cos(2 * x.q0)) / 2));
  EXPECT_TRUE(same(linearize_trig(pow(x.l1 * sin(x.q0), 2) + pow(x.l1 * cos(x.q0), 2), x.angles), pow(x.l1, 2)));
}

// ---- fold_squares -------------------------------------------------------------------------

TEST(FoldSquares, FoldsOnlyWhenSmaller) {
  const Exam x;
  const ex rotated = pow(x.l1, 2) * pow(sin(x.q1), 2) + pow(x.l1, 2) * pow(cos(x.q1), 2);
  EXPECT_TRUE(same(mechgen::fold_squares(rotated), pow(x.l1, 2)));
  EXPECT_TRUE(same(mechgen::fold_squares(pow(sin(x.q0), 2)), pow(sin(x.q0), 2)));  // 1 - cos^2 is larger
}

// ---- share_angle_sums ---------------------------------------------------------------------

// sin(q0 + q1) and cos(q0 + q1) where q0 and q1 are computed anyway: the angle-sum identities.
TEST(ShareAngleSums, RewritesSumsWhosePartsAreComputed) {
  const Exam x;
  const auto out = mechgen::share_angle_sums(
      {sin(x.q0), x.l1 * cos(x.q1), sin(x.q0 + x.q1), x.l2 * cos(x.q0 + x.q1)}, x.angles);
  ASSERT_EQ(out.size(), 4u);
  EXPECT_TRUE(same(out[0], sin(x.q0)));
  EXPECT_TRUE(same(out[1], x.l1 * cos(x.q1)));
  EXPECT_TRUE(same(out[2], sin(x.q0) * cos(x.q1) + cos(x.q0) * sin(x.q1)));
  EXPECT_TRUE(same(out[3], x.l2 * (cos(x.q0) * cos(x.q1) - sin(x.q0) * sin(x.q1))));
}

// Alone, sin(q0 + q1) is one call: rewriting it would add the parts' calls.
TEST(ShareAngleSums, LeavesSumsWithoutParts) {
  const Exam x;
  const auto out = mechgen::share_angle_sums({sin(x.q0 + x.q1) * x.l1}, x.angles);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(same(out[0], sin(x.q0 + x.q1) * x.l1));
}

// ---- check_: random expressions -------------------------------------------------------------

// rewritten and e agree at points_per_case random points.
::testing::AssertionResult agree(const ex& rewritten, const ex& e, RandomExpressions& r) {
  for (int p = 0; p < points_per_case; ++p) {
    auto same_value = agree_at(rewritten, e, r.point());
    if (!same_value) return same_value;
  }
  return ::testing::AssertionSuccess();
}

TEST(LinearizeTrigCheck, EqualsItsInput) {
  const World w;
  RandomExpressions r(w, 3001);
  for (int n = 0; n < random_cases; ++n) {
    const ex e = r.trig_polynomial(3);
    const ex l = linearize_trig(e, w.q);
    ASSERT_TRUE(agree(l, e, r)) << "case " << n;
    ASSERT_TRUE(is_identically_zero(l - e, w.q)) << "case " << n << ": " << e << " -> " << l;
  }
}

// The angle of a sine or cosine: its integer coefficient per angle, or false.
bool combination(const ex& arg, const std::vector<symbol>& angles, std::vector<int>& k) {
  ex rest = arg.expand();
  k.clear();
  for (const symbol& a : angles) {
    const ex c = rest.coeff(a, 1);
    if (!GiNaC::is_a<numeric>(c) || !GiNaC::ex_to<numeric>(c).is_integer()) return false;
    k.push_back(GiNaC::ex_to<numeric>(c).to_int());
    rest = (rest - c * a).expand();
  }
  return rest.is_zero();
}

// The result is expanded, and each term has at most one sine or cosine, to the power 1, of an
// integer combination whose first nonzero coefficient is positive.
TEST(LinearizeTrigCheck, ResultIsLinearInCanonicalSinesAndCosines) {
  const World w;
  RandomExpressions r(w, 3002);
  for (int n = 0; n < random_cases; ++n) {
    const ex l = linearize_trig(r.trig_polynomial(3), w.q);
    ASSERT_TRUE(l.is_equal(l.expand())) << l;
    for (std::size_t i = 0; i < (GiNaC::is_a<GiNaC::add>(l) ? l.nops() : 1); ++i) {
      const ex term = GiNaC::is_a<GiNaC::add>(l) ? l.op(i) : l;
      int trig = 0;
      for (std::size_t j = 0; j < (GiNaC::is_a<GiNaC::mul>(term) ? term.nops() : 1); ++j) {
        const ex f = GiNaC::is_a<GiNaC::mul>(term) ? term.op(j) : term;
        ASSERT_FALSE(GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<GiNaC::function>(f.op(0))) << term;
        if (!GiNaC::is_the_function<GiNaC::sin_SERIAL>(f) && !GiNaC::is_the_function<GiNaC::cos_SERIAL>(f)) continue;
        ++trig;
        std::vector<int> k;
        ASSERT_TRUE(combination(f.op(0), w.q, k)) << f;
        const auto first = std::find_if(k.begin(), k.end(), [](int x) { return x != 0; });
        ASSERT_TRUE(first != k.end() && *first > 0) << "argument not in the canonical sign: " << f;
      }
      ASSERT_LE(trig, 1) << term;
    }
  }
}

// Exact values at a rational point of the unit circle: s = 2t/(1 + t^2), c = (1 - t^2)/(1 + t^2)
// for rational t, so that sin and cos of every integer combination are rational too (the real
// and imaginary parts of prod (c_i + i s_i)^k_i, computed here independently of trig.cpp).
struct CirclePoint {
  std::vector<numeric> s, c;
  GiNaC::exmap others;  // rates and parameters, rational
};

CirclePoint circle_point(const World& w, RandomExpressions& r) {
  CirclePoint pt;
  for (std::size_t i = 0; i < w.q.size(); ++i) {
    const numeric t(r.pick(41) - 20, 7);
    pt.s.push_back(2 * t / (1 + t * t));
    pt.c.push_back((1 - t * t) / (1 + t * t));
  }
  GiNaC::exmap at = r.point();
  for (const symbol& s : w.qd) pt.others[s] = at[s];
  for (const symbol& s : w.p) pt.others[s] = at[s];
  return pt;
}

ex exact_value(const ex& e, const World& w, const CirclePoint& pt) {
  struct Trig : GiNaC::map_function {
    const World& w;
    const CirclePoint& pt;
    Trig(const World& w_, const CirclePoint& pt_) : w(w_), pt(pt_) {}
    ex operator()(const ex& x) override {
      const bool is_sin = GiNaC::is_the_function<GiNaC::sin_SERIAL>(x);
      if (!is_sin && !GiNaC::is_the_function<GiNaC::cos_SERIAL>(x)) return x.map(*this);
      std::vector<int> k;
      if (!combination(x.op(0), w.q, k)) throw std::runtime_error("not an integer combination");
      numeric z = 1;
      for (std::size_t i = 0; i < k.size(); ++i) z *= (pt.c[i] + pt.s[i] * GiNaC::I).power(k[i]);
      return is_sin ? z.imag() : z.real();
    }
  } trig(w, pt);
  return GiNaC::normal(trig(e).subs(pt.others));
}

// trig_reduce(e), with s_i and c_i read as sin and cos, equals e: numerically at random points,
// and exactly at rational points of the unit circle.
TEST(TrigReduceCheck, EqualsItsInput) {
  const World w;
  const mechgen::TrigBasis basis = mechgen::make_trig_basis(w.q);
  GiNaC::exmap back;
  for (std::size_t i = 0; i < w.q.size(); ++i) {
    back[basis.s[i]] = sin(w.q[i]);
    back[basis.c[i]] = cos(w.q[i]);
  }
  RandomExpressions r(w, 3003);
  for (int n = 0; n < random_cases; ++n) {
    const ex e = r.trig_polynomial(3, true);
    const ex reduced = trig_reduce(e, basis);
    ASSERT_TRUE(agree(reduced.subs(back), e, r)) << "case " << n;
    const CirclePoint pt = circle_point(w, r);
    GiNaC::exmap on_circle = pt.others;
    for (std::size_t i = 0; i < w.q.size(); ++i) {
      on_circle[basis.s[i]] = pt.s[i];
      on_circle[basis.c[i]] = pt.c[i];
    }
    ASSERT_TRUE((reduced.subs(on_circle) - exact_value(e, w, pt)).is_zero()) << "case " << n << ": " << e;
  }
}

// The numerator has no s_i to a power above 1, and no sine or cosine of the angles is left.
TEST(TrigReduceCheck, NoPowerOfASineAboveOne) {
  const World w;
  const mechgen::TrigBasis basis = mechgen::make_trig_basis(w.q);
  RandomExpressions r(w, 3004);
  for (int n = 0; n < random_cases; ++n) {
    const ex reduced = trig_reduce(r.trig_polynomial(3, true), basis);
    const ex num = GiNaC::numer(reduced).expand();
    for (const symbol& s : basis.s) ASSERT_LE(num.degree(s), 1) << reduced;
    for (const symbol& q : w.q) ASSERT_FALSE(reduced.has(q)) << reduced;
  }
}

// An identity applied by the test to one sine or cosine of e: sin A = sin(A - y) cos y +
// cos(A - y) sin y, cos A = cos(A - y) cos y - sin(A - y) sin y, with y an angle; `wrong`
// flips the sign of the second term (a false identity).
ex rewrite_one(const ex& e, const ex& y, int which, bool wrong) {
  std::vector<ex> trig;
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (GiNaC::is_the_function<GiNaC::sin_SERIAL>(*it) || GiNaC::is_the_function<GiNaC::cos_SERIAL>(*it))
      trig.push_back(*it);
  if (trig.empty()) return e;
  const ex f = trig[static_cast<std::size_t>(which) % trig.size()];
  const ex a = f.op(0) - y, sign = wrong ? -1 : 1;
  const ex by = GiNaC::is_the_function<GiNaC::sin_SERIAL>(f) ? sin(a) * cos(y) + sign * cos(a) * sin(y)
                                                               : cos(a) * cos(y) - sign * sin(a) * sin(y);
  GiNaC::exmap m;
  m[f] = by;
  return e.subs(m, GiNaC::subs_options::no_pattern);
}

// is_identically_zero(e) says what evaluation at random points says: e is f - g for g an
// identity's rewriting of f (zero), a false identity's (nonzero unless f does not depend on
// the rewritten term), f + h (sin^2 + cos^2 - 1) (zero), or f itself. Zero numerically: within
// the tolerance at every point; nonzero: above 1e-6 of the scale at one point at least (a false
// identity changes the value by a term's size); nothing falls in between.
TEST(IsIdenticallyZeroCheck, AgreesWithNumericEvaluation) {
  const World w;
  RandomExpressions r(w, 3005);
  int zeros = 0, nonzeros = 0;
  for (int n = 0; n < random_cases; ++n) {
    const ex f = r.trig_polynomial(3, true);
    const ex y = w.q[static_cast<std::size_t>(r.pick(3))];
    const int which = r.pick(100);
    ex g;
    switch (n % 4) {
      case 0: g = rewrite_one(f, y, which, false); break;
      case 1: g = rewrite_one(f, y, which, true); break;
      case 2: {
        const ex a = r.combination();
        g = f + r.trig_polynomial(2) * (pow(sin(a), 2) + pow(cos(a), 2) - 1);
        break;
      }
      default: g = 0;
    }
    bool numerically_zero = true, numerically_nonzero = false;
    for (int p = 0; p < points_per_case; ++p) {
      const GiNaC::exmap at = r.point();
      const double a = evaluate(f, at), b = evaluate(g, at);
      const double scale = std::max({1.0, std::abs(a), std::abs(b), magnitude(f, at), magnitude(g, at)});
      numerically_zero = numerically_zero && close(a, b, scale);
      numerically_nonzero = numerically_nonzero || std::abs(a - b) > 1e-6 * scale;
    }
    ASSERT_NE(numerically_zero, numerically_nonzero) << "case " << n << ": undecided numerically";
    ASSERT_EQ(is_identically_zero(f - g, w.q), numerically_zero) << "case " << n << ": " << f << " - " << g;
    (numerically_zero ? zeros : nonzeros)++;
  }
  EXPECT_GT(zeros, random_cases / 3);  // both answers are exercised
  EXPECT_GT(nonzeros, random_cases / 3);
}

// Every expression of a batch rewritten together equals its input, numerically and exactly;
// some are rewritten (sums whose parts occur elsewhere in the batch).
TEST(ShareAngleSumsCheck, EqualsItsInput) {
  const World w;
  RandomExpressions r(w, 3006);
  int rewritten = 0;
  for (int n = 0; n < random_cases / 10; ++n) {
    std::vector<ex> batch;
    for (int k = 0; k < 10; ++k) batch.push_back(r.trig_polynomial(3));
    const std::vector<ex> out = mechgen::share_angle_sums(batch, w.q);
    ASSERT_EQ(out.size(), batch.size());
    for (std::size_t k = 0; k < batch.size(); ++k) {
      ASSERT_TRUE(agree(out[k], batch[k], r)) << "case " << n;
      ASSERT_TRUE(is_identically_zero(out[k] - batch[k], w.q)) << "case " << n << ": " << batch[k] << " -> " << out[k];
      rewritten += !out[k].is_equal(batch[k]);
    }
  }
  EXPECT_GT(rewritten, random_cases / 10);
}

TEST(FoldSquaresCheck, EqualsItsInput) {
  const World w;
  RandomExpressions r(w, 3007);
  int folded = 0;
  for (int n = 0; n < random_cases; ++n) {
    const ex e = r.trig_polynomial(3).expand();
    const ex f = mechgen::fold_squares(e);
    ASSERT_TRUE(agree(f, e, r)) << "case " << n;
    ASSERT_TRUE(is_identically_zero(f - e, w.q)) << "case " << n << ": " << e << " -> " << f;
    folded += !f.is_equal(e);
  }
  EXPECT_GT(folded, 0);
}

}  // namespace
