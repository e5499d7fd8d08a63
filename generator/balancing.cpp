#include "balancing.hpp"

#include "shared_expressions.hpp"

#include "cse.hpp"
#include "diagnostic.hpp"
#include "trig.hpp"

#include <algorithm>
#include <map>
#include <set>

namespace mechgen {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::exmap;
using GiNaC::is_a;
using GiNaC::lst;
using GiNaC::matrix;
using GiNaC::symbol;

namespace {

// Deterministic text of an expression (GiNaC's own printing order changes from run to run).
std::string text(const ex& e, const Description& d, const TrigBasis* basis = nullptr,
                 const std::vector<symbol>* extra = nullptr) {
  ExpressionGraph g;
  for (const Parameter& p : d.parameters) g.bind(p.symbol, p.name);
  for (const Subsystem& s : d.subsystems)
    for (const Coordinate& c : s.coordinates) g.bind(c.symbol, c.name);
  if (basis)
    for (std::size_t i = 0; i < basis->angles.size(); ++i) {
      g.bind(basis->s[i], "sin(" + basis->angles[i].get_name() + ")");
      g.bind(basis->c[i], "cos(" + basis->angles[i].get_name() + ")");
    }
  if (extra)
    for (const symbol& s : *extra) g.bind(s, s.get_name());
  return g.inline_text(g.add(e));
}

bool depends_on_any(const ex& e, const std::vector<symbol>& symbols) {
  return std::any_of(symbols.begin(), symbols.end(), [&](const symbol& s) { return e.has(s); });
}

// Splits a reduced polynomial into (monomial in the basis and coordinates) -> coefficient.
std::map<ex, ex, GiNaC::ex_is_less> coefficients(const ex& polynomial, const std::vector<symbol>& variables) {
  std::map<ex, ex, GiNaC::ex_is_less> out;
  const ex p = polynomial.expand();
  auto add_term = [&](const ex& term) {
    ex monomial = 1, coefficient = 1;
    const ex factors = is_a<GiNaC::mul>(term) ? term : lst{term};
    for (std::size_t i = 0; i < factors.nops(); ++i) {
      const ex f = factors.op(i);
      (depends_on_any(f, variables) ? monomial : coefficient) *= f;
    }
    out[monomial] += coefficient;
  };
  if (is_a<GiNaC::add>(p)) {
    for (std::size_t i = 0; i < p.nops(); ++i) add_term(p.op(i));
  } else if (!p.is_zero()) {
    add_term(p);
  }
  return out;
}

bool linear_in(const ex& e, const std::vector<symbol>& vars) {
  for (const symbol& a : vars) {
    if (!e.is_polynomial(a) || e.degree(a) > 1) return false;
    for (const symbol& b : vars)
      if (!e.diff(a).diff(b).is_zero()) return false;
  }
  return true;
}

// The solution of eqs for vars, or nullopt when inconsistent. Free variables map to themselves.
std::optional<exmap> solve(const std::vector<ex>& eqs, const std::vector<symbol>& vars) {
  lst equations, unknowns;
  for (const ex& e : eqs) equations.append(e == 0);
  for (const symbol& v : vars) unknowns.append(v);
  const ex solution = GiNaC::lsolve(equations, unknowns);
  if (solution.nops() == 0 && !vars.empty()) return std::nullopt;
  exmap out;
  for (std::size_t i = 0; i < solution.nops(); ++i) out[solution.op(i).lhs()] = GiNaC::normal(solution.op(i).rhs());
  return out;
}

std::vector<symbol> free_variables(const exmap& solution, const std::vector<symbol>& vars) {
  std::vector<symbol> free;
  for (const symbol& v : vars) {
    bool is_free = false;
    for (const auto& [lhs, rhs] : solution)
      if (rhs.has(v)) is_free = true;
    if (is_free) free.push_back(v);
  }
  return free;
}

std::string names(const std::vector<symbol>& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) out += (i ? ", " : "") + s[i].get_name();
  return out;
}

struct CoordinateFunctions {
  std::vector<symbol> all, dependent, functions;  // functions: coordinates and their s_i, c_i
  TrigBasis basis;
};

CoordinateFunctions coordinate_functions(const MechanismModel& m) {
  CoordinateFunctions f;
  for (std::size_t k = 0; k < m.coordinates.size(); ++k) {
    f.all.push_back(m.coordinates[k]->symbol);
    if (std::find(m.independent.begin(), m.independent.end(), static_cast<int>(k)) == m.independent.end())
      f.dependent.push_back(m.coordinates[k]->symbol);
  }
  f.basis = make_trig_basis(f.all);
  f.functions = f.all;
  f.functions.insert(f.functions.end(), f.basis.s.begin(), f.basis.s.end());
  f.functions.insert(f.functions.end(), f.basis.c.begin(), f.basis.c.end());
  return f;
}

// Is every entry free of the coordinates (constant in the posture)? nullopt when an entry
// that is not depends on dependent coordinates: then it may still be constant on the
// constraint manifold, which this symbolic test cannot see.
std::optional<bool> posture_free(const matrix& mat, const MechanismModel& m) {
  const CoordinateFunctions f = coordinate_functions(m);
  for (unsigned i = 0; i < mat.rows(); ++i)
    for (unsigned j = 0; j < mat.cols(); ++j) {
      if (!depends_on_any(mat(i, j), f.all)) continue;
      if (depends_on_any(mat(i, j), f.dependent)) return std::nullopt;
      return false;
    }
  return true;
}

std::optional<bool> vanishes(const matrix& mat, const MechanismModel& m) {
  bool zero = true;
  for (unsigned i = 0; i < mat.rows(); ++i)
    for (unsigned j = 0; j < mat.cols(); ++j) zero = zero && mat(i, j).is_zero();
  if (zero) return true;
  const std::optional<bool> free = posture_free(mat, m);
  if (!free) return std::nullopt;
  return false;
}

}  // namespace

bool balances(const BalanceSolution& s, const std::string& name) {
  return s.subsystems.empty() || std::find(s.subsystems.begin(), s.subsystems.end(), name) != s.subsystems.end();
}

BalanceSolution solve_balance(const Description& d, const MechanismModel& m) {
  const Balance& balance = *d.balance;
  BalanceSolution out;
  std::vector<symbol> unknowns;
  for (const std::string& name : balance.unknowns) {
    auto it = std::find_if(d.parameters.begin(), d.parameters.end(), [&](const Parameter& p) { return p.name == name; });
    out.unknowns.push_back(&*it);
    unknowns.push_back(it->symbol);
  }

  // F = Ep - sum lambda_j phi_j, reduced modulo sin^2 + cos^2 = 1.
  std::vector<symbol> coordinates, multipliers;
  for (const Coordinate* c : m.coordinates) coordinates.push_back(c->symbol);
  ex F = 0;
  out.subsystems = balance.subsystems;
  const bool whole = balance.subsystems.empty();
  for (const SubsystemModel& s : m.subsystems)
    if (balances(out, s.subsystem->name)) F += s.Ep_joint;
  for (unsigned j = 0; whole && j < m.phi.rows(); ++j) {
    multipliers.emplace_back("lambda" + std::to_string(j + 1));
    F -= multipliers.back() * m.phi(j, 0);
  }
  // An unknown that neither the potential energy, the constraints nor balance.fix mention cannot
  // be solved for: say so at its name rather than as a condition it "does not involve".
  for (std::size_t i = 0; i < unknowns.size(); ++i) {
    bool in_fix = false;
    for (const Expr& f : balance.fix) in_fix = in_fix || f.value.has(unknowns[i]);
    if (!F.has(unknowns[i]) && !in_fix)
      throw DescriptionError(i < balance.unknown_marks.size() ? balance.unknown_marks[i] : balance.mark,
                             "cannot balance for '" + balance.unknowns[i] +
                                 "': neither the potential energy nor the constraints depend on it");
  }
  const TrigBasis basis = make_trig_basis(coordinates);
  const ex reduced = trig_reduce(F, basis);
  std::vector<symbol> functions = coordinates;
  functions.insert(functions.end(), basis.s.begin(), basis.s.end());
  functions.insert(functions.end(), basis.c.begin(), basis.c.end());
  const ex numerator = GiNaC::numer(GiNaC::normal(reduced));

  // One condition per non-constant monomial.
  std::vector<ex> conditions;
  std::vector<std::string> condition_text;
  std::vector<ex> condition_monomial;
  std::vector<bool> trig_monomial;  // a sine/cosine monomial (else a coordinate's own power)
  std::vector<symbol> vars = unknowns;
  vars.insert(vars.end(), multipliers.begin(), multipliers.end());
  for (const auto& [monomial, coefficient] : coefficients(numerator, functions)) {
    if (!depends_on_any(monomial, functions)) continue;  // the constant: Ep may be any constant
    const ex c = GiNaC::normal(coefficient);
    if (c.is_zero()) continue;
    const std::string what = "the coefficient of " + text(monomial, d, &basis) + " in the potential energy, " +
                             text(c, d, nullptr, &multipliers) + ", must vanish";
    if (depends_on_any(c, functions))
      throw DescriptionError(balance.mark, "cannot balance: the potential energy has terms that are not "
                                           "sines and cosines of sums of coordinates (" + what + ")");
    if (!depends_on_any(c, vars))
      throw DescriptionError(balance.mark, "cannot balance with unknowns [" + names(unknowns) + "]: " + what +
                                               ", and it does not involve them");
    conditions.push_back(c);
    condition_text.push_back(what);
    condition_monomial.push_back(monomial);
    std::vector<symbol> trig = basis.s;
    trig.insert(trig.end(), basis.c.begin(), basis.c.end());
    trig_monomial.push_back(depends_on_any(monomial, trig));
  }
  {
    // A deterministic order (the monomials came in GiNaC's run-dependent order), simplest
    // first, and among those the coordinates' own terms (a point mass's weight against its
    // multiplier) before sines and cosines: the multipliers are fixed by what they carry, so a
    // contradiction shows up in the posture-dependent condition that cannot be met.
    std::vector<std::size_t> order(conditions.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    auto count = [&](std::size_t i) {
      return std::count_if(vars.begin(), vars.end(), [&](const symbol& v) { return conditions[i].has(v); });
    };
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      if (count(a) != count(b)) return count(a) < count(b);
      if (trig_monomial[a] != trig_monomial[b]) return !trig_monomial[a];
      return condition_text[a] < condition_text[b];
    });
    std::vector<ex> c2, m2;
    std::vector<std::string> t2;
    for (std::size_t i : order) {
      c2.push_back(conditions[i]);
      t2.push_back(condition_text[i]);
      m2.push_back(condition_monomial[i]);
    }
    conditions = c2;
    condition_text = t2;
    condition_monomial = m2;
  }
  for (std::size_t i = 0; i < conditions.size(); ++i) out.conditions.push_back({condition_monomial[i], conditions[i]});
  out.multipliers = multipliers;
  out.basis = basis;
  for (const Expr& f : balance.fix) conditions.push_back(f.value);
  if (!balance.fix.empty()) out.fixed_by.push_back("the description's balance.fix equations");

  // The conditions are linear in the unknowns once the multipliers are known, but a counter-
  // mass coupled as a subsystem at an unknown place puts products lambda * L in them. So peel:
  // solve what is linear, put in what that determines, repeat.
  exmap known;
  for (bool progress = true; progress;) {
    progress = false;
    std::vector<ex> linear;
    std::vector<symbol> open;
    for (const symbol& v : vars)
      if (!known.count(v)) open.push_back(v);
    std::optional<exmap> partial = exmap{};
    for (std::size_t i = 0; i < conditions.size(); ++i) {
      const ex e = GiNaC::normal(conditions[i].subs(known));
      if (e.is_zero() || !linear_in(e, open)) continue;
      linear.push_back(e);
      partial = solve(linear, open);
      if (!partial) {  // this condition contradicts those before it: name it, in what they fixed
        linear.pop_back();
        const std::optional<exmap> before = solve(linear, open);
        const ex unmet = GiNaC::normal(e.subs(before ? *before : exmap{}));
        throw DescriptionError(balance.mark, "cannot balance with unknowns [" + names(unknowns) + "]: the condition " +
                                                 text(unmet, d, nullptr, &multipliers) + " = 0 (" +
                                                 (i < condition_text.size() ? condition_text[i] : "a balance.fix equation") +
                                                 ") cannot be met");
      }
    }
    const std::vector<symbol> still_free = free_variables(*partial, open);
    for (const symbol& v : open) {
      const ex value = partial->at(v);
      if (depends_on_any(value, open)) continue;  // not determined yet
      known[v] = value;
      progress = true;
    }
  }
  std::vector<ex> remaining;
  std::vector<symbol> open_vars;
  for (const symbol& v : vars)
    if (!known.count(v)) open_vars.push_back(v);
  for (std::size_t i = 0; i < conditions.size(); ++i) {
    const ex e = GiNaC::normal(conditions[i].subs(known));
    if (e.is_zero()) continue;
    if (!linear_in(e, open_vars))
      throw DescriptionError(balance.mark, "cannot balance: the conditions are not linear in the unknowns (" +
                                               (i < condition_text.size() ? condition_text[i] : text(e, d)) + ")");
    remaining.push_back(e);
  }
  conditions = remaining;
  vars = open_vars;

  std::optional<exmap> solution = solve(conditions, vars);
  if (!solution)
    throw DescriptionError(balance.mark, "cannot balance with unknowns [" + names(unknowns) +
                                             "]: the conditions contradict each other (" + condition_text.front() + ", ...)");

  // A family left free in the multipliers: share the load of each point equally between the
  // couplings that carry it (the seed's five-bar: the payload split between the legs).
  std::vector<symbol> free = free_variables(*solution, vars);
  if (!free.empty()) {
    std::map<std::string, std::vector<std::size_t>> by_point;
    for (std::size_t c = 0; c < d.couplings.size(); ++c) by_point[d.couplings[c].point_a].push_back(c);
    const unsigned dims = m.dimensions;
    bool added = false;
    for (const auto& [point, list] : by_point) {
      if (list.size() < 2) continue;
      for (std::size_t k = 1; k < list.size(); ++k)
        for (unsigned axis = 0; axis < dims; ++axis)
          conditions.push_back(
              GiNaC::normal((multipliers[list[k - 1] * dims + axis] - multipliers[list[k] * dims + axis]).subs(known)));
      std::string carriers;
      for (std::size_t k = 0; k < list.size(); ++k) carriers += (k ? " and " : "") + d.couplings[list[k]].point_b;
      out.fixed_by.push_back("the load at " + point + " is shared equally by " + carriers);
      added = true;
    }
    if (added) {
      solution = solve(conditions, vars);
      if (!solution)
        throw DescriptionError(balance.mark, "cannot balance with the load shared equally: give balance.fix");
      free = free_variables(*solution, vars);
    }
  }
  std::vector<symbol> free_unknowns;
  for (const symbol& v : free)
    if (std::find(unknowns.begin(), unknowns.end(), v) != unknowns.end()) free_unknowns.push_back(v);
  if (!free_unknowns.empty())
    throw DescriptionError(balance.mark, "balancing leaves a family of solutions: " + names(free_unknowns) +
                                             " free; fix them with balance.fix");

  for (const auto& [v, value] : known) (*solution)[v] = value;
  for (std::size_t i = 0; i < unknowns.size(); ++i) {
    ex value = GiNaC::normal(solution->at(unknowns[i]).subs(*solution));
    if (depends_on_any(value, multipliers)) {
      exmap zero_free;
      for (const symbol& f : free) zero_free[f] = 0;
      value = GiNaC::normal(value.subs(zero_free));
    }
    out.closed_forms.push_back(value);
  }

  const MechanismModel b = balanced_model(m, out);
  out.mass_matrix_constant = posture_free(b.Mr, b);
  out.velocity_terms_vanish = vanishes(b.vr, b);
  out.gravity_vanishes = whole ? std::optional<bool>(true) : vanishes(b.gr, b);  // whole: by construction
  return out;
}

MechanismModel balanced_model(const MechanismModel& m, const BalanceSolution& s) {
  exmap put_in;
  for (std::size_t i = 0; i < s.unknowns.size(); ++i) put_in[s.unknowns[i]->symbol] = s.closed_forms[i];
  const CoordinateFunctions f = coordinate_functions(m);
  // Entries that reduce to something free of the coordinates (the balanced rr's constant M#,
  // its zero v# and g#) are emitted in that reduced, exact form: zero is then 0, not a sum that
  // cancels to 1e-17.
  // Reduction is tried where it can decide: the stacked subsystem model (polynomial in sines
  // and cosines) and reduced entries in independent coordinates only (a closed chain's reduced
  // model is rational in its dependent coordinates: costly to reduce, and undecidable here).
  enum class Reduce { no, always, if_independent };
  auto apply = [&](const matrix& x, Reduce reduce) {
    matrix r(x.rows(), x.cols());
    for (unsigned i = 0; i < x.rows(); ++i)
      for (unsigned j = 0; j < x.cols(); ++j) {
        r(i, j) = x(i, j).subs(put_in);
        if (reduce == Reduce::no || !depends_on_any(r(i, j), f.all)) continue;
        if (reduce == Reduce::if_independent && depends_on_any(r(i, j), f.dependent)) continue;
        const ex reduced = GiNaC::normal(trig_reduce(r(i, j), f.basis));
        if (!depends_on_any(reduced, f.functions)) r(i, j) = reduced;
      }
    return r;
  };
  MechanismModel b = m;
  for (matrix* x : {&b.M, &b.v, &b.g}) *x = apply(*x, Reduce::always);
  for (matrix* x : {&b.Mr, &b.vr}) *x = apply(*x, Reduce::if_independent);
  for (matrix* x : {&b.phi, &b.A, &b.b, &b.C, &b.D, &b.Q, &b.points, &b.point_jacobian, &b.point_bias})
    *x = apply(*x, Reduce::no);
  // Ep - lambda^T phi is constant, so g = dEp/dq = A^T lambda and g# = C^T g = (A C)^T lambda = 0:
  // exactly zero by construction, serial or closed. Balancing some subsystems only zeroes their
  // entries of g; g# = C^T g keeps the others' weight.
  const bool whole = s.subsystems.empty();
  b.gr = whole ? matrix(m.gr.rows(), m.gr.cols()) : b.C.transpose().mul(b.g);
  // The evaluation forms: an entry the reduction made free of the coordinates is taken as it is
  // (exact zeros and constants); the others get the closed forms put in.
  auto evaluation = [&](const matrix& nested, const matrix& exact) {
    matrix r(nested.rows(), nested.cols());
    for (unsigned i = 0; i < r.rows(); ++i)
      for (unsigned j = 0; j < r.cols(); ++j)
        r(i, j) = depends_on_any(exact(i, j), f.all) ? substitute_shared(nested(i, j), put_in) : exact(i, j);
    return r;
  };
  MechanismModel::Evaluation& e = b.evaluation;
  e.M = evaluation(m.evaluation.M, b.M);
  e.v = evaluation(m.evaluation.v, b.v);
  e.g = evaluation(m.evaluation.g, b.g);
  e.Mr = evaluation(m.evaluation.Mr, b.Mr);
  e.vr = evaluation(m.evaluation.vr, b.vr);
  e.gr = whole ? b.gr : b.C.transpose().mul(e.g);
  return b;
}

}  // namespace mechgen
