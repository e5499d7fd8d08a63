#include "trig.hpp"

#include "shared_expressions.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <set>

namespace mechgen {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::exmap;
using GiNaC::is_a;
using GiNaC::numeric;
using GiNaC::symbol;

namespace {

using Combination = std::vector<int>;  // integer coefficient per angle
// Coefficients beyond this (1e300 th1 is an integer multiple) are no combination: they would
// overflow an int, and the weights' sum with them.
constexpr int kMaxCombinationCoefficient = 1 << 20;

// arg = sum_i k_i angle_i with integer k_i, and nothing else?
std::optional<Combination> decompose(const ex& arg, const std::vector<symbol>& angles) {
  Combination k(angles.size(), 0);
  ex rest = arg.expand();
  for (std::size_t i = 0; i < angles.size(); ++i) {
    if (!rest.is_polynomial(angles[i]) || rest.degree(angles[i]) > 1) return std::nullopt;
    const ex coefficient = rest.coeff(angles[i], 1);
    if (!is_a<numeric>(coefficient) || !ex_to<numeric>(coefficient).is_integer()) return std::nullopt;
    if (GiNaC::abs(ex_to<numeric>(coefficient)) > kMaxCombinationCoefficient) return std::nullopt;
    k[i] = ex_to<numeric>(coefficient).to_int();
    rest = (rest - coefficient * angles[i]).expand();
  }
  if (!rest.is_zero()) return std::nullopt;
  return k;
}

ex combination_value(const Combination& k, const std::vector<symbol>& angles) {
  ex e = 0;
  for (std::size_t i = 0; i < k.size(); ++i) e += k[i] * angles[i];
  return e;
}

int weight(const Combination& k) {
  int w = 0;
  for (int x : k) w += std::abs(x);
  return w;
}

void collect_trig(const ex& e, std::set<ex, GiNaC::ex_is_less>& args, std::set<ex, GiNaC::ex_is_less>& seen) {
  if (e.nops() == 0 || !seen.insert(e).second) return;  // each shared subexpression once
  if (is_a<GiNaC::function>(e)) {
    const std::string name = ex_to<GiNaC::function>(e).get_name();
    if (name == "sin" || name == "cos") args.insert(e.op(0));
  }
  for (std::size_t i = 0; i < e.nops(); ++i) collect_trig(e.op(i), args, seen);
}

void collect_trig(const ex& e, std::set<ex, GiNaC::ex_is_less>& args) {
  std::set<ex, GiNaC::ex_is_less> seen;
  collect_trig(e, args, seen);
}

}  // namespace

TrigBasis make_trig_basis(const std::vector<symbol>& angles) {
  TrigBasis b;
  b.angles = angles;
  for (const symbol& a : angles) {
    b.s.emplace_back("s_" + a.get_name());
    b.c.emplace_back("c_" + a.get_name());
  }
  return b;
}

ex trig_reduce(const ex& e, const TrigBasis& basis, int max_multiple) {
  // sin/cos of integer combinations -> polynomials in s_i, c_i, by the angle-sum identities.
  std::set<ex, GiNaC::ex_is_less> args;
  collect_trig(e, args);
  exmap to_basis;
  for (const ex& arg : args) {
    auto k = decompose(arg, basis.angles);
    if (!k || weight(*k) > max_multiple) continue;
    ex s = 0, c = 1;  // sin and cos of the partial sum
    for (std::size_t i = 0; i < k->size(); ++i) {
      const int n = (*k)[i];
      for (int j = 0; j < std::abs(n); ++j) {
        const ex si = n > 0 ? ex(basis.s[i]) : -basis.s[i];
        const ex ci = basis.c[i];
        const ex s_new = s * ci + c * si;
        c = (c * ci - s * si).expand();
        s = s_new.expand();
      }
    }
    to_basis[GiNaC::sin(arg)] = s;
    to_basis[GiNaC::cos(arg)] = c;
  }
  ex r = GiNaC::normal(e.subs(to_basis, GiNaC::subs_options::no_pattern));
  // One numer_denom call: separate numer() and denom() calls may each pick the other sign (GiNaC
  // normalises afresh, in a run-dependent order), which flipped a Delta report entry's sign.
  const ex nd = GiNaC::numer_denom(r);
  ex num = nd.op(0).expand(), den = nd.op(1);
  exmap square;
  for (std::size_t i = 0; i < basis.angles.size(); ++i)
    square[GiNaC::pow(basis.s[i], 2)] = 1 - GiNaC::pow(basis.c[i], 2);
  for (int pass = 0; pass < 64; ++pass) {
    const ex reduced = num.subs(square, GiNaC::subs_options::algebraic).expand();
    if (reduced.is_equal(num)) break;
    num = reduced;
  }
  return num / den;
}

namespace {
std::size_t tree_size(const ex& e) {
  std::size_t n = 1;
  for (std::size_t i = 0; i < e.nops(); ++i) n += tree_size(e.op(i));
  return n;
}
}  // namespace

ex fold_squares(const ex& e) {
  const GiNaC::wildcard x(0);
  const ex folded =
      e.subs(GiNaC::pow(GiNaC::sin(x), 2) == 1 - GiNaC::pow(GiNaC::cos(x), 2), GiNaC::subs_options::algebraic)
          .expand();
  return tree_size(folded) < tree_size(e) ? folded : e;
}

namespace {

struct TrigFactor {
  bool is_sin;
  ex arg;
};

// Canonical arguments already decided: (argument as written) -> (canonical argument, negated?).
using ArgumentCache = std::map<ex, std::pair<ex, bool>, GiNaC::ex_is_less>;

// sin/cos of arg with arg's sign made canonical; returns the sign taken out (sin is odd).
std::pair<ex, int> canonical_trig(bool is_sin, const ex& arg, const std::vector<symbol>& angles, ArgumentCache& cache) {
  if (auto it = cache.find(arg); it != cache.end()) {
    const auto& [c, negate] = it->second;
    if (c.is_zero()) return {is_sin ? ex(0) : ex(1), 1};
    if (is_sin) return {GiNaC::sin(c), negate ? -1 : 1};
    return {GiNaC::cos(c), 1};
  }
  const ex a = arg.expand();
  if (a.is_zero()) {
    cache.emplace(arg, std::pair<ex, bool>{0, false});
    return {is_sin ? ex(0) : ex(1), 1};
  }
  bool negate = false;
  bool decided = false;
  for (const symbol& s : angles) {
    const ex k = a.coeff(s, 1);
    if (k.is_zero()) continue;
    if (is_a<numeric>(k)) negate = ex_to<numeric>(k).is_negative();
    decided = true;
    break;
  }
  if (!decided && is_a<numeric>(a)) negate = ex_to<numeric>(a).is_negative();
  if (!decided && !is_a<numeric>(a)) {
    // A constant angle (parameters, as a body's orientation): the sign of its alphabetically first
    // symbol, so that cos(-2 a) and cos(2 a) are one term (GiNaC keeps both as written).
    std::map<std::string, symbol> by_name;
    for (auto it = a.preorder_begin(); it != a.preorder_end(); ++it)
      if (is_a<symbol>(*it)) by_name.emplace(ex_to<symbol>(*it).get_name(), ex_to<symbol>(*it));
    if (!by_name.empty()) {
      const ex k = a.coeff(by_name.begin()->second, 1);
      if (is_a<numeric>(k)) negate = ex_to<numeric>(k).is_negative();
    }
  }
  const ex c = negate ? (-a).expand() : a;
  cache.emplace(arg, std::pair<ex, bool>{c, negate});
  if (is_sin) return {GiNaC::sin(c), negate ? -1 : 1};
  return {GiNaC::cos(c), 1};
}

bool trig_function(const ex& e, bool& is_sin) {
  // By serial number, not by name: this runs on every factor of every term.
  if (GiNaC::is_the_function<GiNaC::sin_SERIAL>(e)) {
    is_sin = true;
    return true;
  }
  if (GiNaC::is_the_function<GiNaC::cos_SERIAL>(e)) {
    is_sin = false;
    return true;
  }
  return false;
}

// Whether a function is called anywhere in e (sin(th2) in cos(sin(th2))).
bool calls_function(const ex& e) {
  if (is_a<GiNaC::function>(e)) return true;
  for (std::size_t i = 0; i < e.nops(); ++i)
    if (calls_function(e.op(i))) return true;
  return false;
}

// A sine or cosine that product-to-sum may combine: its argument is polynomial in symbols (sums
// of angles and parameters, as every rotation's). Others, such as the chain rule's cos(sin(th2))
// factors of a nested angle, stay opaque: combining k of them made 2^(k-1) pieces of arguments
// that never cancel (8 nested sines in one angle ran for minutes).
bool combinable_trig(const ex& f, bool& is_sin) { return trig_function(f, is_sin) && !calls_function(f.op(0)); }

// One expanded term, its trigonometric factors multiplied out into a sum, appended to `out` as
// terms (products of atoms: nothing left to expand).
void linearize_term(const ex& term, const std::vector<symbol>& angles, ArgumentCache& cache, GiNaC::exvector& out) {
  std::vector<TrigFactor> trig;
  ex rest = 1;
  auto take = [&](const ex& f) {
    bool is_sin = false;
    if (combinable_trig(f, is_sin)) {
      trig.push_back({is_sin, f.op(0)});
    } else if (is_a<GiNaC::power>(f) && combinable_trig(f.op(0), is_sin) && is_a<numeric>(f.op(1)) &&
               ex_to<numeric>(f.op(1)).is_pos_integer()) {
      for (int i = 0; i < ex_to<numeric>(f.op(1)).to_int(); ++i) trig.push_back({is_sin, f.op(0).op(0)});
    } else {
      rest *= f;
    }
  };
  if (is_a<GiNaC::mul>(term)) {
    for (std::size_t i = 0; i < term.nops(); ++i) take(term.op(i));
  } else {
    take(term);
  }
  if (trig.size() < 2) {
    if (trig.size() == 1) {
      const auto [t, sign] = canonical_trig(trig[0].is_sin, trig[0].arg, angles, cache);
      out.push_back(rest * sign * t);
      return;
    }
    out.push_back(term);
    return;
  }
  // Sum of (coefficient, one trig factor or none) as the factors are multiplied in.
  struct Piece {
    ex coefficient;
    bool has_trig;
    TrigFactor f;
  };
  std::vector<Piece> sum{{1, false, {false, 0}}};
  for (const TrigFactor& t : trig) {
    std::vector<Piece> next;
    for (const Piece& p : sum) {
      if (!p.has_trig) {
        next.push_back({p.coefficient, true, t});
        continue;
      }
      const ex x = p.f.arg, y = t.arg, half = p.coefficient / 2;
      if (!p.f.is_sin && !t.is_sin) {  // cos x cos y
        next.push_back({half, true, {false, x - y}});
        next.push_back({half, true, {false, x + y}});
      } else if (p.f.is_sin && t.is_sin) {  // sin x sin y
        next.push_back({half, true, {false, x - y}});
        next.push_back({-half, true, {false, x + y}});
      } else if (p.f.is_sin) {  // sin x cos y
        next.push_back({half, true, {true, x + y}});
        next.push_back({half, true, {true, x - y}});
      } else {  // cos x sin y
        next.push_back({half, true, {true, x + y}});
        next.push_back({-half, true, {true, x - y}});
      }
    }
    sum = std::move(next);
  }
  for (const Piece& p : sum) {
    const auto [t, sign] = canonical_trig(p.f.is_sin, p.f.arg, angles, cache);
    out.push_back(rest * p.coefficient * sign * t);
  }
}

// A sum's terms (one term if it is not a sum).
GiNaC::exvector terms_of(const ex& sum) {
  GiNaC::exvector t;
  if (is_a<GiNaC::add>(sum)) {
    t.reserve(sum.nops());
    for (std::size_t i = 0; i < sum.nops(); ++i) t.push_back(sum.op(i));
  } else {
    t.push_back(sum);
  }
  return t;
}

// linearize_trig of e, as the expanded, linearized sum. Products are multiplied out factor by
// factor, each partial product linearized and collected before the next factor comes in: a
// rotation's entries times a velocity's collapse as they go (sin^2 + cos^2, angle sums), where
// expanding the whole product first made thousands of terms from a few dozen (a frame about an
// axis given in parameters, under a tensor turned by a parameter angle).
ex linearize(const ex& e, const std::vector<symbol>& angles, ArgumentCache& cache) {
  const auto linearized_sum = [&](const GiNaC::exvector& expanded_terms) {
    GiNaC::exvector out;
    for (const ex& t : expanded_terms) linearize_term(t, angles, cache, out);
    return ex(GiNaC::add(out));  // collects like terms (sin^2 + cos^2 cancels here)
  };
  if (is_a<GiNaC::add>(e)) {
    GiNaC::exvector parts;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      const GiNaC::exvector t = terms_of(linearize(e.op(i), angles, cache));
      parts.insert(parts.end(), t.begin(), t.end());
    }
    return GiNaC::add(parts);
  }
  const bool repeated = is_a<GiNaC::power>(e) && is_a<GiNaC::add>(e.op(0)) && is_a<numeric>(e.op(1)) &&
                        ex_to<numeric>(e.op(1)).is_pos_integer();
  if (!is_a<GiNaC::mul>(e) && !repeated) return linearized_sum(terms_of(e.expand()));
  GiNaC::exvector factors;
  if (repeated) {
    factors.assign(static_cast<std::size_t>(ex_to<numeric>(e.op(1)).to_int()), e.op(0));
  } else {
    for (std::size_t i = 0; i < e.nops(); ++i) factors.push_back(e.op(i));
  }
  // Factors that are not sums first, multiplied as one term; then the sums, one at a time.
  ex product = 1;
  GiNaC::exvector sums;
  for (const ex& f : factors) {
    const ex lf = linearize(f, angles, cache);
    if (is_a<GiNaC::add>(lf))
      sums.push_back(lf);
    else
      product *= lf;
  }
  product = linearized_sum(terms_of(product.expand()));
  for (const ex& s : sums) {
    const GiNaC::exvector left = terms_of(product), right = terms_of(s);
    GiNaC::exvector pairs;
    pairs.reserve(left.size() * right.size());
    for (const ex& a : left)
      for (const ex& b : right) pairs.push_back((a * b).expand());
    product = linearized_sum(pairs);
  }
  return product;
}

}  // namespace

ex linearize_trig(const ex& e, const std::vector<symbol>& angles) {
  ArgumentCache cache;
  return linearize(e, angles, cache);
}

bool is_identically_zero(const ex& e, const std::vector<symbol>& angles) {
  if (e.is_zero()) return true;
  const TrigBasis basis = make_trig_basis(angles);
  return GiNaC::numer(trig_reduce(e, basis, kMaxCombinationCoefficient)).expand().is_zero();
}

std::vector<ex> share_angle_sums(const std::vector<ex>& exprs, const std::vector<symbol>& angles) {
  std::set<ex, GiNaC::ex_is_less> args, seen;
  for (const ex& e : exprs) collect_trig(e, args, seen);

  // Angles to emit: integer combinations, processed by weight, then lexicographically (a
  // deterministic order that does not depend on GiNaC's).
  std::vector<Combination> wanted;
  for (const ex& arg : args) {
    auto k = decompose(arg, angles);
    if (k && weight(*k) > 0) wanted.push_back(*k);
  }
  std::sort(wanted.begin(), wanted.end(), [](const Combination& a, const Combination& b) {
    return weight(a) != weight(b) ? weight(a) < weight(b) : a < b;
  });
  wanted.erase(std::unique(wanted.begin(), wanted.end()), wanted.end());

  // sin and cos of every available angle, as emitted expressions.
  std::map<Combination, std::pair<ex, ex>> available;
  exmap rewrite;
  for (const Combination& k : wanted) {
    const ex angle = combination_value(k, angles);
    std::pair<ex, ex> sc{GiNaC::sin(angle), GiNaC::cos(angle)};
    if (weight(k) > 1) {
      for (const auto& [a, sc_a] : available) {
        Combination rest(k.size());
        for (std::size_t i = 0; i < k.size(); ++i) rest[i] = k[i] - a[i];
        auto it = available.find(rest);
        if (it == available.end()) continue;
        const auto& [sa, ca] = sc_a;
        const auto& [sb, cb] = it->second;
        sc = {sa * cb + ca * sb, ca * cb - sa * sb};
        break;
      }
    }
    available[k] = sc;
    if (weight(k) > 1 && !sc.first.is_equal(GiNaC::sin(angle))) {
      rewrite[GiNaC::sin(angle)] = sc.first;
      rewrite[GiNaC::cos(angle)] = sc.second;
    }
  }
  std::vector<ex> out;
  for (const ex& e : exprs) out.push_back(substitute_shared(e, rewrite));
  return out;
}

}  // namespace mechgen
