// algebra_support.hpp — what the tests of the generator's algebra (cse, trig, nesting) share:
// symbols, pseudo-random expressions from a fixed seed, random points and numeric comparison.
#pragma once

#include "shared_expressions.hpp"

#include <ginac/ginac.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace mechgen::algebra_test {

// The symbols of the random expressions: angles q0..q2, rates qd0..qd2, parameters l1, l2, m.
// `reversed` creates them in the opposite order: GiNaC orders the operands of sums and products
// by hashes of the symbol objects, so the same expressions then come with their operands in
// another order (what happens between two runs of the generator).
struct World {
  explicit World(bool reversed = false) {
    const std::vector<std::string> names{"q0", "q1", "q2", "qd0", "qd1", "qd2", "l1", "l2", "m"};
    std::vector<GiNaC::symbol> all(names.size());
    for (std::size_t i = 0; i < names.size(); ++i) {
      const std::size_t k = reversed ? names.size() - 1 - i : i;
      all[k] = GiNaC::symbol(names[k]);
    }
    q.assign(all.begin(), all.begin() + 3);
    qd.assign(all.begin() + 3, all.begin() + 6);
    p.assign(all.begin() + 6, all.end());
  }
  std::vector<GiNaC::symbol> q, qd, p;
  bool is_parameter(const GiNaC::symbol& s) const {
    return std::find_if(p.begin(), p.end(), [&](const GiNaC::symbol& x) { return x.is_equal(s); }) != p.end();
  }
};

// Pseudo-random expressions of a World, from std::mt19937 with a fixed seed (the same
// expressions in every run). Leaves: parameters, rates, small rationals, and sin or cos of
// integer combinations of the angles (coefficients in -2..2). Inner nodes: sums, differences,
// products, squares; `rational` adds divisions by a positive parameter-only sum.
class RandomExpressions {
 public:
  RandomExpressions(const World& w, std::uint32_t seed) : w_(w), rng_(seed) {}

  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }

  GiNaC::ex combination() {
    GiNaC::ex a = 0;
    while (a.is_zero())
      for (const GiNaC::symbol& q : w_.q) {
        const int k = pick(7) - 3;  // +-1 twice as often as 0 and as +-2
        a += (k == -3 ? -2 : k == 3 ? 2 : k > 0 ? 1 : k < 0 ? -1 : 0) * q;
      }
    return a;
  }

  GiNaC::ex leaf() {
    switch (pick(5)) {
      case 0: return w_.p[static_cast<std::size_t>(pick(3))];
      case 1: return w_.qd[static_cast<std::size_t>(pick(3))];
      case 2: {
        const int n = pick(6) - 3;
        return GiNaC::numeric(n >= 0 ? n + 1 : n, 1 + pick(3));
      }
      case 3: return GiNaC::sin(combination());
      default: return GiNaC::cos(combination());
    }
  }

  // A trigonometric polynomial (rational in the parameters when `rational`).
  GiNaC::ex trig_polynomial(int depth, bool rational = false) {
    if (depth == 0 || pick(5) == 0) return leaf();
    // Operands drawn in sequence (the order of evaluation of a + b's operands is unspecified).
    auto sub = [&] { return trig_polynomial(depth - 1, rational); };
    const int kind = pick(rational ? 6 : 5);
    const GiNaC::ex a = sub();
    if (kind == 4) return GiNaC::pow(a, 2);
    if (kind == 5) return a / (w_.p[static_cast<std::size_t>(pick(3))] + 1 + pick(2));
    const GiNaC::ex b = sub();
    return kind == 0 ? a + b : kind == 1 ? a - b : a * b;
  }

  // Anything the emitter prints: also angles as factors, powers up to 6, divisions by
  // positive sums, square roots of positive sums, shared() sums, and sines of leaves (bounded
  // arguments: sin of a large argument, q1^12, would amplify rounding beyond any tolerance).
  GiNaC::ex emittable(int depth) {
    if (depth == 0 || pick(6) == 0) return pick(6) == 0 ? GiNaC::ex(w_.q[static_cast<std::size_t>(pick(3))]) : leaf();
    auto sub = [&] { return emittable(depth - 1); };
    auto positive = [&] {
      const GiNaC::ex x = w_.p[static_cast<std::size_t>(pick(3))];
      const GiNaC::ex y = w_.p[static_cast<std::size_t>(pick(3))];
      return x + y + pick(3);
    };
    const int kind = pick(9);
    const GiNaC::ex a = sub();
    switch (kind) {
      case 4: return GiNaC::pow(a, 2 + pick(5));
      case 5: return a / positive();
      case 6: return GiNaC::sqrt(positive()) * a;
      case 8: return GiNaC::sin(leaf()) * a + GiNaC::cos(combination());
      default: break;
    }
    const GiNaC::ex b = sub();
    return kind == 0 ? a + b : kind == 1 ? a - b : kind == 7 ? shared(a + b) : a * b;
  }

  // A point: angles in [-pi, pi], rates in [-2, 2], parameters in [0.5, 2], as exact rationals
  // (thousandths), so that GiNaC's evaluation and the double evaluation see the same numbers.
  GiNaC::exmap point() {
    GiNaC::exmap at;
    auto value = [&](int lo, int hi) { return GiNaC::numeric(lo + pick(hi - lo + 1), 1000); };
    for (const GiNaC::symbol& s : w_.q) at[s] = value(-3141, 3141);
    for (const GiNaC::symbol& s : w_.qd) at[s] = value(-2000, 2000);
    for (const GiNaC::symbol& s : w_.p) at[s] = value(500, 2000);
    return at;
  }

 private:
  const World& w_;
  std::mt19937 rng_;
};

// e at the point, by GiNaC's floating-point evaluation (Digits = 17 decimal digits: a little more
// than a double carries), as a double.
inline double evaluate(const GiNaC::ex& e, const GiNaC::exmap& at) {
  const GiNaC::ex v = unshared(e).subs(at, GiNaC::subs_options::no_pattern).evalf();
  if (!GiNaC::is_a<GiNaC::numeric>(v)) throw std::runtime_error("not a number at the point");
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

// The magnitude of e at the point: its value with every sum replaced by the sum of its terms'
// magnitudes (a sine or cosine counts 1, a power with a negative or fractional exponent its
// value). Every partial result of an evaluation of e is at most this large, so the rounding
// errors of the evaluation are at most (number of operations) * 2^-53 of it.
inline double magnitude(const GiNaC::ex& e, const GiNaC::exmap& at) {
  if (GiNaC::is_a<GiNaC::numeric>(e)) return std::abs(GiNaC::ex_to<GiNaC::numeric>(e).to_double());
  if (GiNaC::is_a<GiNaC::symbol>(e)) return std::abs(GiNaC::ex_to<GiNaC::numeric>(at.at(e)).to_double());
  if (is_shared(e)) return magnitude(e.op(0), at);
  if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
    double m = GiNaC::is_a<GiNaC::add>(e) ? 0 : 1;
    for (std::size_t i = 0; i < e.nops(); ++i)
      m = GiNaC::is_a<GiNaC::add>(e) ? m + magnitude(e.op(i), at) : m * magnitude(e.op(i), at);
    return m;
  }
  if (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::numeric>(e.op(1)) &&
      GiNaC::ex_to<GiNaC::numeric>(e.op(1)).is_pos_integer())
    return std::pow(magnitude(e.op(0), at), GiNaC::ex_to<GiNaC::numeric>(e.op(1)).to_double());
  if (GiNaC::is_the_function<GiNaC::sin_SERIAL>(e) || GiNaC::is_the_function<GiNaC::cos_SERIAL>(e)) return 1;
  return std::abs(evaluate(e, at));
}

// Relative tolerance of numeric comparisons: a value computed two ways (two forms of one
// expression, or emitted code run in double against GiNaC's evalf) agree within 1e-12 of the
// larger magnitude. The expressions here have at most a few hundred operations, each rounding
// contributing at most 2^-53 ~ 1.1e-16 of the magnitude, so double evaluation stays within a
// few 1e-14 of it (GiNaC's evalf carries more digits than a double: its own errors are smaller);
// 1e-12 leaves a margin of 10 and more. The floor 1 keeps a value near zero at a point from
// demanding more than an absolute 1e-12. A wrong identity (a flipped sign, a dropped term)
// changes the value by a term's size: 1e-3 of the magnitude and more.
constexpr double relative_tolerance = 1e-12;

inline bool close(double a, double b, double scale) {
  return std::abs(a - b) <= relative_tolerance * std::max({1.0, std::abs(a), std::abs(b), scale});
}

// x and y have the same value at the point.
inline ::testing::AssertionResult agree_at(const GiNaC::ex& x, const GiNaC::ex& y, const GiNaC::exmap& at) {
  const double a = evaluate(x, at), b = evaluate(y, at);
  if (close(a, b, std::max(magnitude(x, at), magnitude(y, at)))) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << x << " = " << a << " but " << y << " = " << b;
}

// How many pseudo-random expressions each check_ test draws, and at how many points it
// compares them.
constexpr int random_cases = 300;
constexpr int points_per_case = 3;

}  // namespace mechgen::algebra_test
