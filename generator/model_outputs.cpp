// model_outputs.cpp — see model_outputs.hpp.
#include "model_outputs.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace mechgen {

const std::vector<ModelOutput>& model_outputs() {
  using MM = MechanismModel;
  using E = MechanismModel::Evaluation;
  static const std::vector<ModelOutput> outputs = {
      {"M", &MM::M, &E::M, BalanceRule::reduce},
      {"v", &MM::v, &E::v, BalanceRule::reduce},
      {"g", &MM::g, &E::g, BalanceRule::reduce},
      {"phi", &MM::phi, nullptr, BalanceRule::substitute, ReportPlace::coupling, "\\phi"},
      {"A", &MM::A, nullptr, BalanceRule::substitute, ReportPlace::coupling, "A",
       "Their Jacobian and bias, $A = \\partial \\phi / \\partial q$ and $b = \\dot{A} \\dot{q}$ "
       "($A \\ddot{q} + b = 0$):"},
      {"b", &MM::b, nullptr, BalanceRule::substitute, ReportPlace::coupling, "b"},
      {"C", &MM::C, nullptr, BalanceRule::substitute, ReportPlace::coupling, "C",
       "The orthogonal complement over the independent coordinates, $A C = 0$ with the identity on "
       "$q^{\\#}$ ($\\dot{q} = C \\dot{q}^{\\#}$), and $\\ddot{q} = C \\ddot{q}^{\\#} + D$:"},
      {"D", &MM::D, nullptr, BalanceRule::substitute, ReportPlace::coupling, "D"},
      {"Mr", &MM::Mr, &E::Mr, BalanceRule::reduce_independent, ReportPlace::reduced, "M^{\\#}"},
      {"vr", &MM::vr, &E::vr, BalanceRule::reduce_independent, ReportPlace::reduced, "v^{\\#}"},
      {"gr", &MM::gr, &E::gr, BalanceRule::reduced_gravity, ReportPlace::reduced, "g^{\\#}"},
      {"Q", &MM::Q, nullptr, BalanceRule::substitute, ReportPlace::reduced, "Q"},
      {"r", &MM::points, nullptr, BalanceRule::substitute},
      {"J", &MM::point_jacobian, nullptr, BalanceRule::substitute},
      {"c", &MM::point_bias, nullptr, BalanceRule::substitute},
      {"Y", &MM::regressor, nullptr, BalanceRule::substitute, ReportPlace::none, {}, {}, Needs::regressor},
      {"theta_b", &MM::base_parameters, nullptr, BalanceRule::substitute, ReportPlace::reduced, "\\theta_b",
       "Linear in the base inertial parameters, $M^{\\#} \\ddot{q}^{\\#} + v^{\\#} + g^{\\#} = "
       "Y(q, \\dot{q}, \\ddot{q}^{\\#}) \\, \\theta_b$, with the base parameters (in the order of "
       "`base_parameter_names`):",
       Needs::regressor},
  };
  return outputs;
}

const ModelOutput& model_output(std::string_view array) {
  for (const ModelOutput& o : model_outputs())
    if (o.array == array) return o;
  throw std::logic_error("no model output named '" + std::string(array) + "'");
}

bool derived(const ModelOutput& output, const MechanismModel& m) {
  switch (output.needs) {
    case Needs::nothing: return true;
    case Needs::regressor: return m.has_regressor;
  }
  return false;
}

bool emitted(const KernelSpec& kernel, const MechanismModel& m) {
  return std::all_of(kernel.arrays.begin(), kernel.arrays.end(),
                     [&](std::string_view array) { return derived(model_output(array), m); });
}

// Every emitted function, in the order of the files. An output alone has its own kernel; the
// combined kernels compute several outputs with their shared subexpressions once.
const std::vector<KernelSpec>& kernel_specs() {
  static const std::vector<KernelSpec> specs = {
      {"mass_matrix", "M(q), n_coordinates x n_coordinates", false, {"M"}},
      {"velocity_terms", "v(q, q'), n_coordinates", true, {"v"}},
      {"gravity", "g(q), n_coordinates", false, {"g"}},
      {"model", "M, v and g together", true, {"M", "v", "g"}},
      {"constraints", "phi(q), n_constraints", false, {"phi"}},
      {"constraint_jacobian", "A(q) = dphi/dq, n_constraints x n_coordinates", false, {"A"}},
      {"constraint_system", "phi and A together (one evaluation of the sines and cosines: Newton's method on phi)", false,
       {"phi", "A"}},
      {"constraint_bias", "b(q, q') with A q'' + b = 0, n_constraints", true, {"b"}},
      {"complement", "C(q) with A C = 0 and q' = C q#', n_coordinates x n_independent", false, {"C"}},
      {"complement_bias", "D(q, q') with q'' = C q#'' + D, n_coordinates", true, {"D"}},
      {"actuation", "Q(q) = C^T E, n_independent x n_actuators", false, {"Q"}},
      {"reduced_mass_matrix", "M# = C^T M C, n_independent x n_independent", false, {"Mr"}},
      {"reduced_velocity_terms", "v# = C^T (M D + v), n_independent", true, {"vr"}},
      {"reduced_gravity", "g# = C^T g, n_independent", false, {"gr"}},
      {"reduced_model", "M#, v# and g# together", true, {"Mr", "vr", "gr"}},
      {"reduced_dynamics", "M#, v#, g#, Q, C and D together: everything forward dynamics needs, its sines and cosines computed once",
       true, {"Mr", "vr", "gr", "Q", "C", "D"}},
      {"point_positions", "named points in ground coordinates, n_points x n_dimensions", false, {"r"}},
      {"point_jacobian", "J = dr/dq with r' = J q', (n_points n_dimensions) x n_coordinates", false, {"J"}},
      {"point_bias", "c = J' q' with r'' = J q'' + c, n_points n_dimensions", true, {"c"}},
      {"regressor", "Y(q, q', q#'') with M# q#'' + v# + g# = Y theta_b, n_independent x n_base", true, {"Y"}, true},
      {"base_parameters", "theta_b(P), the base inertial parameters, n_base", false, {"theta_b"}, false, false},
  };
  return specs;
}

// Outputs whose evaluation form is chosen together (one choice per group: the combined kernels
// compute the group's members from one form).
const std::vector<std::vector<std::string_view>>& evaluated_together() {
  static const std::vector<std::vector<std::string_view>> groups = {{"M", "v", "g"}, {"Mr", "vr", "gr"}};
  return groups;
}

// Every output of the list is emitted by some kernel, and every kernel names outputs of the list.
void check_kernel_specs() {
  for (const ModelOutput& o : model_outputs()) {
    bool emitted = false;
    for (const KernelSpec& s : kernel_specs())
      emitted = emitted || std::find(s.arrays.begin(), s.arrays.end(), o.array) != s.arrays.end();
    if (!emitted) throw std::logic_error("no kernel emits the model output '" + std::string(o.array) + "'");
  }
  for (const KernelSpec& s : kernel_specs())
    for (std::string_view array : s.arrays) model_output(array);
}

}  // namespace mechgen
