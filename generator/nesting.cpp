#include "nesting.hpp"

#include "shared_expressions.hpp"

#include <map>
#include <vector>

namespace mechgen {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

namespace {

// A term of a sum: numeric coefficient times atoms raised to positive integer powers. Anything
// that is not a symbol or a function is an atom too (with its inside nested on its own).
struct Monomial {
  numeric coefficient = 1;
  std::map<std::string, std::pair<ex, int>> atoms;  // key -> (atom, power)
};

class Nester {
 public:
  explicit Nester(const NestingRules& rules) : rules_(rules) {}

  ex nest(const ex& e) {
    if (e.nops() == 0) return e;
    if (auto it = memo_.find(e); it != memo_.end()) return it->second;  // shared subexpressions
    const ex r = nest_new(e);
    memo_.emplace(e, r);
    return r;
  }

 private:
  ex nest_new(const ex& e) {
    if (is_a<GiNaC::add>(e)) {
      std::vector<Monomial> terms;
      for (std::size_t i = 0; i < e.nops(); ++i) terms.push_back(monomial(e.op(i)));
      return build(std::move(terms));
    }
    if (is_a<GiNaC::mul>(e)) {
      ex r = 1;
      for (std::size_t i = 0; i < e.nops(); ++i) r *= nest(e.op(i));
      return r;
    }
    if (is_a<GiNaC::power>(e)) return GiNaC::pow(nest(e.op(0)), e.op(1));
    if (is_shared(e)) return shared(nest(e.op(0)));
    return e;
  }

  Monomial monomial(const ex& term) {
    Monomial m;
    auto take = [&](const ex& f) {
      if (is_a<numeric>(f)) {
        m.coefficient *= ex_to<numeric>(f);
        return;
      }
      ex base = f;
      int power = 1;
      if (is_a<GiNaC::power>(f) && is_a<numeric>(f.op(1)) && ex_to<numeric>(f.op(1)).is_pos_integer()) {
        base = f.op(0);
        power = ex_to<numeric>(f.op(1)).to_int();
      }
      if (is_a<GiNaC::add>(base) && rules_.key(-base) < rules_.key(base)) {
        // One sign for a sum factor: GiNaC writes a product as -x (a - b) or x (b - a) as its
        // run-dependent order falls, and the two would nest differently.
        base = -base;
        if (power % 2 != 0) m.coefficient = -m.coefficient;
      }
      if ((!is_a<GiNaC::symbol>(base) && !is_a<GiNaC::function>(base)) || is_shared(base)) base = nest(base);
      auto& slot = m.atoms[rules_.key(base)];
      slot.first = base;
      slot.second += power;
    };
    if (is_a<GiNaC::mul>(term)) {
      for (std::size_t i = 0; i < term.nops(); ++i) take(term.op(i));
    } else {
      take(term);
    }
    return m;
  }

  // Made of parameters and numbers only (a parameter-only sum or product too).
  bool parametric(const ex& atom) const {
    if (is_a<GiNaC::symbol>(atom)) return rules_.is_parameter(ex_to<GiNaC::symbol>(atom));
    for (std::size_t i = 0; i < atom.nops(); ++i)
      if (!parametric(atom.op(i))) return false;
    return true;
  }

  static ex value(const Monomial& m) {
    ex r = m.coefficient;
    for (const auto& [key, atom] : m.atoms) r *= GiNaC::pow(atom.first, atom.second);
    return r;
  }

  // Sum of the terms, the most frequent factor taken out first (kinematic before parametric),
  // ties broken by key; the common rational factor of the coefficients taken out at the end.
  ex build(std::vector<Monomial> terms) {
    if (terms.empty()) return 0;
    if (terms.size() == 1) return value(terms.front());
    std::map<std::string, int> count;
    std::map<std::string, bool> kinematic;
    for (const Monomial& m : terms)
      for (const auto& [key, atom] : m.atoms) {
        ++count[key];
        if (!kinematic.count(key)) kinematic[key] = !parametric(atom.first);
      }
    std::string best;
    int best_count = 1;
    bool best_kinematic = false;
    for (const auto& [key, n] : count) {  // keys in order: ties go to the smallest key
      const bool k = kinematic[key];
      if (n < 2) continue;
      if ((k && !best_kinematic) || (k == best_kinematic && n > best_count)) {
        best = key;
        best_count = n;
        best_kinematic = k;
      }
    }
    if (best.empty()) {
      numeric content = terms.front().coefficient;
      for (const Monomial& m : terms) content = GiNaC::gcd(content, m.coefficient);
      if (content.is_zero() || !content.is_rational()) content = 1;
      ex r = 0;
      for (Monomial m : terms) {
        m.coefficient /= content;
        r += value(m);
      }
      return content * r;
    }
    std::vector<Monomial> with, without;
    ex atom;
    for (Monomial& m : terms) {
      auto it = m.atoms.find(best);
      if (it == m.atoms.end()) {
        without.push_back(std::move(m));
        continue;
      }
      atom = it->second.first;
      if (--it->second.second == 0) m.atoms.erase(it);
      with.push_back(std::move(m));
    }
    return atom * build(std::move(with)) + build(std::move(without));
  }

  const NestingRules& rules_;
  std::map<ex, ex, GiNaC::ex_is_less> memo_;
};

}  // namespace

ex nest(const ex& e, const NestingRules& rules) { return Nester(rules).nest(e); }

}  // namespace mechgen
