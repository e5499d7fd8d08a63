#include "balancing.hpp"

#include "shared_expressions.hpp"

#include "cse.hpp"
#include "diagnostic.hpp"
#include "model_outputs.hpp"
#include "trig.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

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
std::string text(const ex& e, const MechanismModel& m, const TrigBasis* basis = nullptr,
                 const std::vector<symbol>* extra = nullptr) {
  ExpressionGraph g;
  for (const ModelParameter& p : m.parameters) g.bind(p.symbol, p.name);
  for (const ModelCoordinate& c : m.coordinates) g.bind(c.symbol, c.name);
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
    f.all.push_back(m.coordinates[k].symbol);
    if (std::find(m.independent.begin(), m.independent.end(), static_cast<int>(k)) == m.independent.end())
      f.dependent.push_back(m.coordinates[k].symbol);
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

// A force between subsystems counts when every subsystem whose coordinates it involves is balanced.
ex balanced_potential_energy(const MechanismModel& m, const BalanceSolution& s) {
  ex F = 0;
  for (const SubsystemModel& sub : m.subsystems)
    if (balances(s, sub.name)) F += sub.Ep_joint;
  for (const ex& spring : m.Ep_between) {
    bool counted = true;
    for (const ModelCoordinate& c : m.coordinates)
      if (spring.has(c.symbol) && !balances(s, m.subsystems[c.subsystem].name)) counted = false;
    if (counted) F += spring;
  }
  return F;
}

bool has_springs(const MechanismModel& m) {
  return !m.Ep_between.empty() ||
         std::any_of(m.subsystems.begin(), m.subsystems.end(), [](const SubsystemModel& s) { return !s.Ep_springs.is_zero(); });
}

namespace {

// What solve_balance works on, built up step by step.
struct BalanceProblem {
  const MechanismModel& m;
  const Balance& balance;
  BalanceSolution out;
  std::vector<symbol> unknowns, multipliers, vars;  // vars: unknowns and multipliers
  std::vector<ex> conditions;                      // = 0, linear in vars once peeled
  std::vector<std::string> condition_text;         // for the monomial conditions (not balance.fix)
  exmap known;                                     // vars determined so far

  std::string shown(const ex& e) const { return text(e, m, nullptr, &multipliers); }
  [[noreturn]] void fail(const std::string& message) const { throw DescriptionError(balance.mark, message); }
};

// F = Ep - sum lambda_j phi_j (one multiplier per constraint row; balancing chosen subsystems:
// their own Ep, no multipliers), with every unknown shown to matter.
ex balanced_energy(BalanceProblem& p) {
  for (const std::string& name : p.balance.unknowns) {
    auto it = std::find_if(p.m.parameters.begin(), p.m.parameters.end(),
                           [&](const ModelParameter& q) { return q.name == name; });
    p.out.unknowns.push_back(*it);
    p.unknowns.push_back(it->symbol);
  }
  p.out.subsystems = p.balance.subsystems;
  ex F = balanced_potential_energy(p.m, p.out);
  for (unsigned j = 0; p.out.subsystems.empty() && j < p.m.phi.rows(); ++j) {
    p.multipliers.emplace_back("lambda" + std::to_string(j + 1));
    F -= p.multipliers.back() * p.m.phi(j, 0);
  }
  // An unknown that neither the potential energy, the constraints nor balance.fix mention cannot
  // be solved for: say so at its name rather than as a condition it "does not involve".
  for (std::size_t i = 0; i < p.unknowns.size(); ++i) {
    bool in_fix = false;
    for (const Expr& f : p.balance.fix) in_fix = in_fix || f.value.has(p.unknowns[i]);
    if (!F.has(p.unknowns[i]) && !in_fix)
      throw DescriptionError(i < p.balance.unknown_marks.size() ? p.balance.unknown_marks[i] : p.balance.mark,
                             "cannot balance for '" + p.balance.unknowns[i] +
                                 "': neither the potential energy nor the constraints depend on it");
  }
  p.vars = p.unknowns;
  p.vars.insert(p.vars.end(), p.multipliers.begin(), p.multipliers.end());
  return F;
}

// One condition per non-constant monomial of F reduced modulo sin^2 + cos^2 = 1, in a
// deterministic order (the monomials come in GiNaC's run-dependent order): simplest first, and
// among those the coordinates' own terms (a point mass's weight against its multiplier) before
// sines and cosines, so that a contradiction shows up in the posture-dependent condition that
// cannot be met. Then the description's balance.fix equations.
void monomial_conditions(BalanceProblem& p, const ex& F) {
  std::vector<symbol> coordinates;
  for (const ModelCoordinate& c : p.m.coordinates) coordinates.push_back(c.symbol);
  const TrigBasis basis = make_trig_basis(coordinates);
  std::vector<symbol> functions = coordinates, trig = basis.s;
  functions.insert(functions.end(), basis.s.begin(), basis.s.end());
  functions.insert(functions.end(), basis.c.begin(), basis.c.end());
  trig.insert(trig.end(), basis.c.begin(), basis.c.end());
  struct Found {
    BalanceSolution::Condition condition;
    std::string text;
    long involved;  // how many of the vars
    bool trig;      // a sine/cosine monomial (else a coordinate's own power)
  };
  std::vector<Found> found;
  for (const auto& [monomial, coefficient] : coefficients(GiNaC::numer(GiNaC::normal(trig_reduce(F, basis))), functions)) {
    if (!depends_on_any(monomial, functions)) continue;  // the constant: Ep may be any constant
    const ex c = GiNaC::normal(coefficient);
    if (c.is_zero()) continue;
    const std::string what = "the coefficient of " + text(monomial, p.m, &basis) + " in the potential energy, " +
                             p.shown(c) + ", must vanish";
    if (depends_on_any(c, functions))
      p.fail("cannot balance: the potential energy has terms that are not sines and cosines of sums of coordinates (" +
             what + ")");
    if (!depends_on_any(c, p.vars))
      p.fail("cannot balance with unknowns [" + names(p.unknowns) + "]: " + what + ", and it does not involve them");
    const long involved = std::count_if(p.vars.begin(), p.vars.end(), [&](const symbol& v) { return c.has(v); });
    found.push_back({{monomial, c}, what, involved, depends_on_any(monomial, trig)});
  }
  std::sort(found.begin(), found.end(), [](const Found& a, const Found& b) {
    if (a.involved != b.involved) return a.involved < b.involved;
    if (a.trig != b.trig) return !a.trig;
    return a.text < b.text;
  });
  for (const Found& f : found) {
    p.out.conditions.push_back(f.condition);
    p.conditions.push_back(f.condition.coefficient);
    p.condition_text.push_back(f.text);
  }
  p.out.multipliers = p.multipliers;
  p.out.basis = basis;
  for (const Expr& f : p.balance.fix) p.conditions.push_back(f.value);
  if (!p.balance.fix.empty()) p.out.fixed_by.push_back("the description's balance.fix equations");
}

std::string condition_name(const BalanceProblem& p, std::size_t i) {
  return i < p.condition_text.size() ? p.condition_text[i] : "a balance.fix equation";
}

// The conditions are linear in the unknowns once the multipliers are known, but a counter-mass
// coupled as a subsystem at an unknown place puts products lambda * L in them. So peel: solve
// what is linear, put in what that determines, repeat. Then keep what is still open.
void peel_linear_conditions(BalanceProblem& p) {
  for (bool progress = true; progress;) {
    progress = false;
    std::vector<ex> linear;
    std::vector<symbol> open;
    for (const symbol& v : p.vars)
      if (!p.known.count(v)) open.push_back(v);
    std::optional<exmap> partial = exmap{};
    for (std::size_t i = 0; i < p.conditions.size(); ++i) {
      const ex e = GiNaC::normal(p.conditions[i].subs(p.known));
      if (e.is_zero() || !linear_in(e, open)) continue;
      linear.push_back(e);
      partial = solve(linear, open);
      if (!partial) {  // this condition contradicts those before it: name it, in what they fixed
        linear.pop_back();
        const std::optional<exmap> before = solve(linear, open);
        p.fail("cannot balance with unknowns [" + names(p.unknowns) + "]: the condition " +
               p.shown(GiNaC::normal(e.subs(before ? *before : exmap{}))) + " = 0 (" + condition_name(p, i) +
               ") cannot be met");
      }
    }
    for (const symbol& v : open) {
      const ex value = partial->at(v);
      if (depends_on_any(value, open)) continue;  // not determined yet
      p.known[v] = value;
      progress = true;
    }
  }
  std::vector<ex> remaining;
  std::vector<symbol> open_vars;
  for (const symbol& v : p.vars)
    if (!p.known.count(v)) open_vars.push_back(v);
  for (std::size_t i = 0; i < p.conditions.size(); ++i) {
    const ex e = GiNaC::normal(p.conditions[i].subs(p.known));
    if (e.is_zero()) continue;
    if (!linear_in(e, open_vars))
      p.fail("cannot balance: the conditions are not linear in the unknowns (" +
             (i < p.condition_text.size() ? p.condition_text[i] : text(e, p.m)) + ")");
    remaining.push_back(e);
  }
  p.conditions = remaining;
  p.vars = open_vars;
}

// The multiplier of the row of `coupling` along `axis`.
const symbol& coupling_multiplier(const BalanceProblem& p, std::size_t coupling, unsigned axis) {
  for (std::size_t r = 0; r < p.m.constraints.size(); ++r) {
    const ConstraintRow& row = p.m.constraints[r];
    if (row.origin == ConstraintRow::Origin::coupling && row.source == coupling && row.axis == axis)
      return p.multipliers.at(r);
  }
  throw std::logic_error("coupling " + std::to_string(coupling) + " has no constraint row");
}

// A family left free in the multipliers: share the load of each point equally between the
// couplings that carry it (the five-bar of the paper: the payload split between the legs).
std::vector<symbol> share_loads(BalanceProblem& p, std::optional<exmap>& solution) {
  std::vector<symbol> free = free_variables(*solution, p.vars);
  if (free.empty()) return free;
  struct Carrier {
    std::size_t coupling;
    std::string point;  // the point of the leg that carries
  };
  std::map<std::string, std::vector<Carrier>> by_point;
  for (const ConstraintRow& row : p.m.constraints)
    if (row.origin == ConstraintRow::Origin::coupling && row.axis == 0)
      by_point[row.point_a].push_back({row.source, row.point_b});
  bool added = false;
  for (const auto& [point, carriers] : by_point) {
    if (carriers.size() < 2) continue;
    for (std::size_t k = 1; k < carriers.size(); ++k)
      for (unsigned axis = 0; axis < p.m.dimensions; ++axis)
        p.conditions.push_back(GiNaC::normal(
            (coupling_multiplier(p, carriers[k - 1].coupling, axis) - coupling_multiplier(p, carriers[k].coupling, axis))
                .subs(p.known)));
    std::string list;
    for (std::size_t k = 0; k < carriers.size(); ++k) list += (k ? " and " : "") + carriers[k].point;
    p.out.fixed_by.push_back("the load at " + point + " is shared equally by " + list);
    added = true;
  }
  if (!added) return free;
  solution = solve(p.conditions, p.vars);
  if (!solution) p.fail("cannot balance with the load shared equally: give balance.fix");
  return free_variables(*solution, p.vars);
}

// Each unknown's closed form in the other parameters; a family still free in them is an error.
void closed_forms(BalanceProblem& p, exmap& solution, const std::vector<symbol>& free) {
  std::vector<symbol> free_unknowns;
  for (const symbol& v : free)
    if (std::find(p.unknowns.begin(), p.unknowns.end(), v) != p.unknowns.end()) free_unknowns.push_back(v);
  if (!free_unknowns.empty())
    p.fail("balancing leaves a family of solutions: " + names(free_unknowns) + " free; fix them with balance.fix");
  for (const auto& [v, value] : p.known) solution[v] = value;
  for (const symbol& u : p.unknowns) {
    ex value = GiNaC::normal(solution.at(u).subs(solution));
    if (depends_on_any(value, p.multipliers)) {
      exmap zero_free;
      for (const symbol& f : free) zero_free[f] = 0;
      value = GiNaC::normal(value.subs(zero_free));
    }
    p.out.closed_forms.push_back(value);
  }
}

}  // namespace

BalancedMechanism balance_mechanism(const MechanismModel& m) {
  if (!m.balance) throw std::logic_error("balance_mechanism: the description has no balance section");
  BalanceProblem p{m, *m.balance, {}, {}, {}, {}, {}, {}, {}};
  monomial_conditions(p, balanced_energy(p));
  peel_linear_conditions(p);
  std::optional<exmap> solution = solve(p.conditions, p.vars);
  if (!solution)
    p.fail("cannot balance with unknowns [" + names(p.unknowns) + "]: the conditions contradict each other (" +
           p.condition_text.front() + ", ...)");
  const std::vector<symbol> free = share_loads(p, solution);
  closed_forms(p, *solution, free);

  BalancedMechanism out{p.out, balanced_model(m, p.out)};
  BalanceSolution& s = out.solution;
  const MechanismModel& b = out.model;
  s.mass_matrix_constant = posture_free(b.Mr, b);
  s.velocity_terms_vanish = vanishes(b.vr, b);
  s.gravity_vanishes = s.subsystems.empty() ? std::optional<bool>(true) : vanishes(b.gr, b);  // by construction
  return out;
}

BalanceSolution solve_balance(const MechanismModel& m) { return balance_mechanism(m).solution; }

MechanismModel balanced_model(const MechanismModel& m, const BalanceSolution& s) {
  exmap put_in;
  for (std::size_t i = 0; i < s.unknowns.size(); ++i) put_in[s.unknowns[i].symbol] = s.closed_forms[i];
  const CoordinateFunctions f = coordinate_functions(m);
  // Entries that reduce to something free of the coordinates (the balanced rr's constant M#,
  // its zero v# and g#) are emitted in that reduced, exact form: zero is then 0, not a sum that
  // cancels to 1e-17. Each output's rule (model_outputs.hpp) says where reduction can decide.
  auto apply = [&](const matrix& x, BalanceRule rule) {
    matrix r(x.rows(), x.cols());
    for (unsigned i = 0; i < x.rows(); ++i)
      for (unsigned j = 0; j < x.cols(); ++j) {
        r(i, j) = x(i, j).subs(put_in);
        if (rule == BalanceRule::substitute || !depends_on_any(r(i, j), f.all)) continue;
        if (rule == BalanceRule::reduce_independent && depends_on_any(r(i, j), f.dependent)) continue;
        const ex reduced = GiNaC::normal(trig_reduce(r(i, j), f.basis));
        if (!depends_on_any(reduced, f.functions)) r(i, j) = reduced;
      }
    return r;
  };
  // The evaluation forms: an entry the reduction made free of the coordinates is taken as it is
  // (exact zeros and constants); the others get the closed forms put in.
  auto evaluation = [&](const matrix& nested, const matrix& exact) {
    matrix r(nested.rows(), nested.cols());
    for (unsigned i = 0; i < r.rows(); ++i)
      for (unsigned j = 0; j < r.cols(); ++j)
        r(i, j) = depends_on_any(exact(i, j), f.all) ? substitute_shared(nested(i, j), put_in) : exact(i, j);
    return r;
  };
  MechanismModel b = m;
  for (const ModelOutput& o : model_outputs()) {
    if (o.balance == BalanceRule::reduced_gravity) continue;  // from g and C, below
    if (!derived(o, m)) continue;
    b.*o.exact = apply(m.*o.exact, o.balance);
    if (o.nested) b.evaluation.*o.nested = evaluation(m.evaluation.*o.nested, b.*o.exact);
  }
  // Ep - lambda^T phi is constant, so g = dEp/dq = A^T lambda and g# = C^T g = (A C)^T lambda = 0:
  // exactly zero by construction, serial or closed. Balancing some subsystems only zeroes their
  // entries of g; g# = C^T g keeps the others' weight.
  const bool whole = s.subsystems.empty();
  for (const ModelOutput& o : model_outputs()) {
    if (o.balance != BalanceRule::reduced_gravity) continue;
    const matrix& gravity = m.*o.exact;
    b.*o.exact = whole ? matrix(gravity.rows(), gravity.cols()) : b.C.transpose().mul(b.g);
    if (o.nested) b.evaluation.*o.nested = whole ? b.*o.exact : b.C.transpose().mul(b.evaluation.g);
  }
  return b;
}

}  // namespace mechgen
