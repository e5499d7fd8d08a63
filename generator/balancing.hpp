// balancing.hpp — static balancing solved symbolically (docs/method.md §3).
//
// A mechanism is balanced when its potential energy Ep is constant on the constraint manifold.
// With the loop-closure equations phi(q) = 0 (none for a serial chain), that is asked as
//   Ep(q) - sum_j lambda_j phi_j(q) = constant   for every q,
// with constant multipliers lambda_j. Ep and phi are linear combinations of sines and cosines of
// integer combinations of the coordinates (and of the coordinates themselves), so after
// reduction modulo sin^2 + cos^2 = 1 every monomial's coefficient must vanish. With the masses
// given, the coefficients are linear in the unknown positions and in the lambda_j: solved exactly.
// With balance.subsystems, only the listed subsystems' own potential energy must be constant, in
// all their coordinates (no multipliers): the counter-masses of a parallel robot's legs cancel
// the legs' weight, and the weight of what the legs carry stays in g#.
// A one-parameter family left by a closed chain (how a payload is shared between the legs that
// carry it) is fixed by the description's `fix` equations, else by sharing equally.
#pragma once

#include "description.hpp"
#include "mechanism_model.hpp"
#include "trig.hpp"

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <vector>

namespace mechgen {

struct BalanceSolution {
  // The subsystems whose weight is balanced (balance.subsystems); empty: the whole mechanism.
  std::vector<std::string> subsystems;
  std::vector<ModelParameter> unknowns;
  std::vector<GiNaC::ex> closed_forms;   // unknown_i = closed_forms[i], in the other parameters
  std::vector<std::string> fixed_by;     // how the free parameters of a family were fixed
  // Consequences, after putting the solution in (nullopt: not decided symbolically, as for a
  // closed chain whose reduced model depends on its dependent coordinates).
  std::optional<bool> mass_matrix_constant;
  std::optional<bool> velocity_terms_vanish;
  std::optional<bool> gravity_vanishes;

  // What was solved (for the report): each monomial of Ep - lambda^T phi, reduced modulo
  // sin^2 + cos^2 = 1, whose coefficient must vanish, in the order solved; the multipliers
  // lambda_j (one per constraint equation) and the sines and cosines the monomials are written in.
  struct Condition {
    GiNaC::ex monomial, coefficient;
  };
  std::vector<Condition> conditions;
  std::vector<GiNaC::symbol> multipliers;
  TrigBasis basis;
};

// Whether subsystem `name`'s weight is balanced by s (every subsystem's without balance.subsystems).
bool balances(const BalanceSolution& s, const std::string& name);

// The potential energy the balancing makes constant: that of the balanced subsystems (gravity's
// and their own springs') and of the springs between subsystems that involve balanced ones only.
GiNaC::ex balanced_potential_energy(const MechanismModel& m, const BalanceSolution& s);

// Whether m has springs (their energy is then part of what balancing and g# see).
bool has_springs(const MechanismModel& m);

// Solves m's balance section (m.balance must be set). Throws DescriptionError (at the balance
// section) when the unknowns cannot balance the mechanism, naming the condition that cannot be
// met, or when a family stays free.
BalanceSolution solve_balance(const MechanismModel& m);

// The model with the solution put in (what the kernels of a balanced mechanism compute).
MechanismModel balanced_model(const MechanismModel& m, const BalanceSolution& s);

// solve_balance and balanced_model in one: the solution's consequences (mass_matrix_constant,
// ...) are read off the balanced model, which is built once.
struct BalancedMechanism {
  BalanceSolution solution;
  MechanismModel model;
};
BalancedMechanism balance_mechanism(const MechanismModel& m);

}  // namespace mechgen
