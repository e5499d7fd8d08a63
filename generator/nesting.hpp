// nesting.hpp — expanded sums rewritten in nested (multivariate Horner) form for evaluation.
//
// The derivation keeps its results expanded: exact comparisons, coefficient matching and trig
// identities need that. Evaluated as written, an expanded mass matrix repeats every parameter
// product and every sine in each of its terms. Before common-subexpression elimination the
// emitter nests each sum: the factor shared by most terms is taken out, recursively, kinematic
// factors (sines, cosines, rates) before parameters. The parameter-only polynomials left at the
// leaves come out the same wherever they occur, so the CSE pass computes each once for all outputs.
#pragma once

#include <ginac/ginac.h>

#include <functional>
#include <string>

namespace mechgen {

struct NestingRules {
  // Symbols that stay fixed during a call (parameters): taken out after the kinematic factors.
  std::function<bool(const GiNaC::symbol&)> is_parameter;
  // A deterministic key for tie-breaking between equally frequent factors (GiNaC's own order
  // changes between runs).
  std::function<std::string(const GiNaC::ex&)> key;
};

GiNaC::ex nest(const GiNaC::ex& e, const NestingRules& rules);

}  // namespace mechgen
