// eval_command.hpp — `mechsim eval NAME --q K=V,... [--param] [--qd] [--qdd | --tau]`: the reduced
// model M#, v#, g# at a state, with inverse (--qdd: tau) or forward (--tau: qdd) dynamics.
//
// Closed chains (n_constraints > 0): --q, --qd and --qdd may give any set of entries that fixes the
// rest through phi(q) = 0, A q' = 0, A q'' + b = 0 (runtime/assembly: continuation from the
// model's assembly guess for positions; rates and accelerations given only for independent
// coordinates have the independent ones left out at 0); over-determined sets are checked for
// consistency (1e-9), and q, qd (and qdd) are given for every coordinate, with
// constraint_residual. With dynamics (--qdd or --tau) a closed chain also gets `reactions`, the
// multiplier of each constraint row by name (runtime/reactions.hpp). A singular posture
// (runtime/singularity.hpp) is refused, never divided through.
#pragma once

#include "tools/result_json.hpp"

#include <string>
#include <vector>

namespace mechgen::tools {

struct EvalOptions {
  std::string mechanism;
  std::vector<std::string> param, q, qd, qdd, tau;  // K=V lists, as given
};

// The result (unchecked: print it with print_result); InputError on bad input.
Json eval_command(const EvalOptions& options);

}  // namespace mechgen::tools
