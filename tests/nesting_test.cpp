// The nested (multivariate Horner) form of the emitter (generator/nesting.hpp): exam_ cases
// worked out by hand from its rules, and check_ cases on pseudo-random polynomials (the nested
// form expands back to its input, leaves no kinematic factor to take out, and does not depend
// on the order GiNaC gives operands).
#include "algebra_support.hpp"
#include "cse.hpp"
#include "nesting.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using GiNaC::cos;
using GiNaC::ex;
using GiNaC::pow;
using GiNaC::sin;
using GiNaC::symbol;
using mechgen::nest;
using mechgen::NestingRules;
using namespace mechgen::algebra_test;

namespace {

::testing::AssertionResult same(const ex& actual, const ex& expected) {
  if (actual.is_equal(expected)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << actual << " is not " << expected;
}

// Exam symbols: l1, l2, m, a0..a3 are parameters; x, y, z, w kinematic. Keys are the printed
// atoms (symbols and sin(q0), cos(q0) here), so ties go to the alphabetically first.
struct Exam {
  symbol x{"x"}, y{"y"}, z{"z"}, w{"w"}, q0{"q0"}, l1{"l1"}, l2{"l2"}, m{"m"}, a0{"a0"}, a1{"a1"}, a2{"a2"}, a3{"a3"};
  NestingRules rules{[this](const symbol& s) {
                       for (const symbol& p : {l1, l2, m, a0, a1, a2, a3})
                         if (p.is_equal(s)) return true;
                       return false;
                     },
                     [](const ex& atom) {
                       std::ostringstream s;
                       s << atom;
                       return s.str();
                     }};
};

// a0 + a1 x + a2 x^2 + a3 x^3: x is in three terms, taken out, then again in two, then in one.
TEST(Nest, UnivariatePolynomialBecomesHorner) {
  const Exam e;
  EXPECT_TRUE(same(nest(e.a0 + e.a1 * e.x + e.a2 * pow(e.x, 2) + e.a3 * pow(e.x, 3), e.rules),
                   e.a0 + e.x * (e.a1 + e.x * (e.a2 + e.x * e.a3))));
}

// l1 is in three terms, sin(q0) in two: the kinematic factor still comes out first, then l1
// from what is left: sin(q0) (l1 + l2) + l1 (cos(q0) + m).
TEST(Nest, KinematicFactorsComeOutBeforeParameters) {
  const Exam e;
  const ex s = sin(e.q0), c = cos(e.q0);
  EXPECT_TRUE(same(nest(e.l1 * s + e.l1 * c + e.l1 * e.m + e.l2 * s, e.rules), s * (e.l1 + e.l2) + e.l1 * (c + e.m)));
}

// Among kinematic factors the most frequent: x (three terms) before y and w (two each).
TEST(Nest, MostFrequentFactorFirst) {
  const Exam e;
  EXPECT_TRUE(same(nest(e.x * e.y + e.x * e.z + e.x * e.w + e.y * e.w, e.rules), e.x * (e.y + e.z + e.w) + e.y * e.w));
}

// x and y are in two terms each: the smaller key wins (x), and with keys reversed, y.
TEST(Nest, TiesGoToTheSmallestKey) {
  const Exam e;
  const ex p = e.x * e.y + e.x * e.z + e.y * e.w;
  EXPECT_TRUE(same(nest(p, e.rules), e.x * (e.y + e.z) + e.y * e.w));
  NestingRules reversed = e.rules;
  reversed.key = [&](const ex& atom) {
    std::string k = e.rules.key(atom);
    for (char& ch : k) ch = static_cast<char>(255 - static_cast<unsigned char>(ch));
    return k;
  };
  EXPECT_TRUE(same(nest(p, reversed), e.y * (e.x + e.w) + e.x * e.z));
}

// x^2 l1 + x m: x is taken out once, the x left in the first term stays there.
TEST(Nest, PowersComeOutOneAtATime) {
  const Exam e;
  EXPECT_TRUE(same(nest(pow(e.x, 2) * e.l1 + e.x * e.m, e.rules), e.x * (e.m + e.l1 * e.x)));
}

// The factors of a product and the base of a power are nested on their own.
TEST(Nest, NestsFactorsOfProductsAndBasesOfPowers) {
  const Exam e;
  const ex sum = e.l1 * e.x + e.l1 * e.y;
  EXPECT_TRUE(same(nest(e.z * sum, e.rules), e.z * e.l1 * (e.x + e.y)));
  EXPECT_TRUE(same(nest(pow(sum, 3), e.rules), pow(e.l1 * (e.x + e.y), 3)));
}

// ---- check_: random expressions ----------------------------------------------------------

// The rules as the emitter makes them (emit.cpp): parameters by name, keys from the
// structural hash of an ExpressionGraph (the same in every run).
struct WorldRules {
  explicit WorldRules(const World& w) : world(w) {
    for (std::size_t i = 0; i < w.q.size(); ++i) {
      keys.bind(w.q[i], "q[" + std::to_string(i) + "]");
      keys.bind(w.qd[i], "qd[" + std::to_string(i) + "]");
    }
    for (const symbol& s : w.p) keys.bind(s, "P." + s.get_name());
    rules.is_parameter = [this](const symbol& s) { return world.is_parameter(s); };
    rules.key = [this](const ex& atom) {
      const mechgen::Node& n = keys.node(keys.add(atom));
      char key[33];
      std::snprintf(key, sizeof key, "%016llx%016llx", static_cast<unsigned long long>(n.hash),
                    static_cast<unsigned long long>(n.exact_hash));
      return std::string(key);
    };
  }
  const World& world;
  mechgen::ExpressionGraph keys;
  NestingRules rules;
};

// nest only regroups: the difference expands to 0 exactly, and is 0 numerically.
TEST(NestCheck, ExpandsBackToItsInput) {
  const World w;
  WorldRules rules(w);
  RandomExpressions r(w, 4001);
  for (int n = 0; n < random_cases; ++n) {
    const ex e = r.trig_polynomial(3, n % 2 == 1);
    for (const ex& input : {e, e.expand()}) {
      const ex nested = nest(input, rules.rules);
      ASSERT_TRUE((nested - input).expand().is_zero()) << "case " << n << ": " << input << " -> " << nested;
      for (int p = 0; p < points_per_case; ++p) {
        const GiNaC::exmap at = r.point();
        ASSERT_TRUE(agree_at(nested, input, at)) << "case " << n;
      }
    }
  }
}

// The kinematic factors of a term of a sum: rates and sines or cosines that are factors of the
// term itself (qd0 and sin(q0) in 2 qd0^2 l1 sin(q0)).
std::set<std::string> kinematic_factors(const ex& term, const World& w) {
  std::set<std::string> f;
  auto take = [&](ex x) {
    if (GiNaC::is_a<GiNaC::power>(x)) x = x.op(0);
    const bool rate = GiNaC::is_a<GiNaC::symbol>(x) && !w.is_parameter(GiNaC::ex_to<symbol>(x));
    if (rate || GiNaC::is_a<GiNaC::function>(x)) {
      std::ostringstream s;
      s << x;
      f.insert(s.str());
    }
  };
  if (GiNaC::is_a<GiNaC::mul>(term)) {
    for (std::size_t i = 0; i < term.nops(); ++i) take(term.op(i));
  } else {
    take(term);
  }
  return f;
}

// No kinematic factor left to take out: in every sum of the nested form of an expanded
// polynomial, no rate, sine or cosine is a factor of two terms. (A parameter can be: the
// kinematic factors come out first, and cos(u) m^2 A + sin(u) m^2 A keeps m^2 A in both.)
TEST(NestCheck, NoKinematicFactorOfTwoTermsOfASum) {
  const World w;
  WorldRules rules(w);
  RandomExpressions r(w, 4002);
  for (int n = 0; n < random_cases; ++n) {
    const ex nested = nest(r.trig_polynomial(3).expand(), rules.rules);
    for (auto it = nested.preorder_begin(); it != nested.preorder_end(); ++it) {
      if (!GiNaC::is_a<GiNaC::add>(*it)) continue;
      std::set<std::string> seen;
      for (std::size_t i = 0; i < it->nops(); ++i)
        for (const std::string& f : kinematic_factors(it->op(i), w))
          ASSERT_TRUE(seen.insert(f).second) << "case " << n << ": " << f << " twice in " << *it;
    }
  }
}

// The nested form has the same structure whatever order GiNaC gives the operands (symbols made
// in reverse order): printed through ExpressionGraph (which prints in structural order), the
// same text.
TEST(NestCheck, SameFormWhateverGiNaCsOrder) {
  const World a(false), b(true);
  WorldRules ra(a), rb(b);
  RandomExpressions ea(a, 4003), eb(b, 4003);
  for (int n = 0; n < random_cases; ++n) {
    const ex na = nest(ea.trig_polynomial(3).expand(), ra.rules), nb = nest(eb.trig_polynomial(3).expand(), rb.rules);
    mechgen::ExpressionGraph ga = ra.keys, gb = rb.keys;
    ASSERT_EQ(ga.inline_text(ga.add(na)), gb.inline_text(gb.add(nb))) << "case " << n;
  }
}

}  // namespace
