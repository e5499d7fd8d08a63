// shared_expressions.hpp — traversals of expressions whose subexpressions are shared.
//
// The recursive evaluation forms (recursive_dynamics.hpp) are DAGs: link k's acceleration is
// one GiNaC object that every later link refers to several times. GiNaC's own traversals (subs,
// has) visit a shared subtree once per path, exponentially many times down a chain; these visit
// each distinct subtree once.
#pragma once

#include <ginac/ginac.h>

namespace mechgen {

// A sum kept as one operand: GiNaC flattens a sum inside a sum, so a composite body's mass
// (m3 + m4 + m5) would be copied into every inner frame's (m2 + m3 + m4 + m5) and computed
// again there. shared(sum) is a wrapper function that stops the flattening; the emitter's graph
// (cse.hpp) sees through it, and unshared() removes it (for exact comparisons). Anything but a
// sum is returned as it is.
GiNaC::ex shared(const GiNaC::ex& e);
bool is_shared(const GiNaC::ex& e);
GiNaC::ex unshared(const GiNaC::ex& e);

// e with the map applied to its symbols (and to any subexpression equal to a key).
GiNaC::ex substitute_shared(const GiNaC::ex& e, const GiNaC::exmap& map);

}  // namespace mechgen
