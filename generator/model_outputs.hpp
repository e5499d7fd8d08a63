// model_outputs.hpp — the one list of the matrices a derived mechanism hands to the kernels, and
// the list of the kernels that emit them.
//
// Balancing (balancing.cpp), folding (fold_parameters.cpp), emission (emit.cpp) and the
// derivation report (report.cpp) all walk this list, so an output cannot be emitted and forgotten
// by one of them. A new output is a field of MechanismModel (and of its Evaluation when a
// recursion gives a cheaper form), its derivation, one entry in model_outputs() (with where the
// report shows it) and its kernel in kernel_specs().
#pragma once

#include "mechanism_model.hpp"

#include <ginac/ginac.h>

#include <string>
#include <string_view>
#include <vector>

namespace mechgen {

// What balancing does with an output once the solution is put in.
enum class BalanceRule {
  substitute,        // the closed forms put in, nothing more
  reduce,            // and every entry reduced modulo sin^2 + cos^2 = 1 where that frees it of q
  reduce_independent,  // the same, only for entries free of the dependent coordinates (a closed
                       // chain's reduced model is rational in them: costly, and undecidable here)
  reduced_gravity,   // g# = C^T g: exactly 0 when the whole mechanism is balanced
};

// Where the derivation report (report.cpp) shows an output of the whole mechanism.
enum class ReportPlace {
  none,      // not shown (M, v, g are the subsystems' stacked; the points' kinematics are per subsystem)
  coupling,  // the constraints and their complement
  reduced,   // the reduced model (and the balanced one)
};

// What an output needs besides the derivation every generation does.
enum class Needs {
  nothing,
  regressor,  // derive_regressor (mechgen --regressor): absent from the model, the files and the report otherwise
};

struct ModelOutput {
  std::string_view array;  // its name in the kernels: "M", "vr", "point_jacobian" as "J"
  GiNaC::matrix MechanismModel::*exact;
  GiNaC::matrix MechanismModel::Evaluation::*nested;  // a cheaper equal form, or nullptr
  BalanceRule balance;
  ReportPlace report = ReportPlace::none;
  std::string_view tex = {};           // its symbol in the report
  std::string_view report_intro = {};  // the sentence the report puts before it, if any
  Needs needs = Needs::nothing;
};

const std::vector<ModelOutput>& model_outputs();

// Whether m has this output (an output that needs the regressor is there only after derive_regressor).
bool derived(const ModelOutput& output, const MechanismModel& m);

// The output named `array` (std::logic_error when there is none: a kernel naming an output
// that is not in the list).
const ModelOutput& model_output(std::string_view array);

// One emitted function: its outputs are row-major arrays named after the model's outputs
// (model_outputs.hpp).
struct KernelSpec {
  std::string name, doc;
  bool uses_rates = false;
  std::vector<std::string_view> arrays;
  bool uses_accelerations = false;  // takes q#'' (qdd, n_independent)
  bool uses_coordinates = true;     // takes q (not a function of the parameters alone)
};

// Every emitted function, in the order of the files. An output alone has its own kernel; the
// combined kernels compute several outputs with their shared subexpressions once.
const std::vector<KernelSpec>& kernel_specs();

// Whether m has every output of the kernel: the kernels emitted for m.
bool emitted(const KernelSpec& kernel, const MechanismModel& m);

// Outputs whose evaluation form is chosen together (one choice per group: the combined kernels
// compute the group's members from one form).
const std::vector<std::vector<std::string_view>>& evaluated_together();

// Every output of the list is emitted by some kernel, and every kernel names outputs of the list
// (std::logic_error otherwise).
void check_kernel_specs();

}  // namespace mechgen
