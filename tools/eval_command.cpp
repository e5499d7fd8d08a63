// eval_command.cpp — see eval_command.hpp.
#include "tools/eval_command.hpp"

#include "tools/assignments.hpp"
#include "tools/built_in_model.hpp"
#include "tools/model_json.hpp"
#include "tools/reaction_units.hpp"

#include "runtime/assembly.hpp"
#include "runtime/dynamics.hpp"
#include "runtime/reactions.hpp"
#include "runtime/singularity.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>

namespace mechgen::tools {

namespace {

using runtime::Model;

// Which entries of a vector over the coordinates an option gave.
class GivenMask {
 public:
  GivenMask(const std::vector<Assignment>& assignments, const NameSet& set, std::string_view option)
      : size_(set.names.size()), given_(std::make_unique<bool[]>(size_)) {
    for (const Assignment& a : assignments) given_[static_cast<std::size_t>(index_by_name(set, a.name, option))] = true;
  }
  bool operator[](std::size_t k) const { return given_[k]; }
  std::span<const bool> span() const { return {given_.get(), size_}; }
  // When only independent coordinates are given, the independent ones left out count as given
  // (their values 0, as on a serial mechanism): `--qd x=0.1` on the Delta means y' = z' = 0.
  void complete_independent(const Model& model) {
    const auto independent = model.independent_indices();
    for (std::size_t k = 0; k < size_; ++k)
      if (given_[k] && std::find(independent.begin(), independent.end(), static_cast<int>(k)) == independent.end())
        return;
    for (const int k : independent) given_[static_cast<std::size_t>(k)] = true;
  }

 private:
  std::size_t size_;
  std::unique_ptr<bool[]> given_;
};

// A closed-chain solve that failed, as one line: the option, and why.
// The option is named unless the reason names the constraint (the values are the option's).
[[noreturn]] void assembly_failed(const Model& model, const runtime::AssemblyResult& r, std::string_view option,
                                  const char* what) {
  if (r.status == runtime::AssemblyStatus::inconsistent && r.worst_constraint >= 0) {
    char residual[32];
    std::snprintf(residual, sizeof residual, "%.3g", r.residual);
    throw InputError("inconsistent " + std::string(what) + ": constraint '" +
                     std::string(model.constraint_names()[static_cast<std::size_t>(r.worst_constraint)]) +
                     "' violated by " + residual);
  }
  throw InputError(std::string(option) + ": " + r.reason);
}

// What eval computes, on its way to the result.
struct EvalState {
  Eigen::VectorXd q, qd;
  double constraint_residual = 0;
  std::optional<Eigen::VectorXd> qdd, tau;
  Eigen::VectorXd u;                          // the efforts of the dynamics solved (given or tau)
  std::optional<Eigen::VectorXd> reactions;  // closed chains, once qdd and u are known
};

// Positions: a serial mechanism needs every coordinate; a closed chain any set that fixes the
// posture, the rest solved by Newton from the assembly guess.
void solve_positions(const Model& model, runtime::AssemblyWorkspace& aws, const EvalOptions& opt, EvalState& s) {
  const NameSet coordinates{model.coordinate_names(), "coordinate", "coordinates"};
  const std::vector<Assignment> given = parse_assignments(opt.q, "--q");
  const GivenMask mask(given, coordinates, "--q");
  s.q.resize(model.n_coordinates());
  for (int k = 0; k < model.n_coordinates(); ++k) s.q(k) = model.assembly_guess()[static_cast<std::size_t>(k)];
  for (const Assignment& a : given) s.q(index_by_name(coordinates, a.name, "--q")) = a.value;
  if (model.n_constraints() == 0) {
    for (std::size_t k = 0; k < coordinates.names.size(); ++k)
      if (!mask[k])
        throw InputError("missing coordinate '" + std::string(coordinates.names[k]) +
                         "' in --q (every coordinate must be given: " + join(coordinates.names) + ")");
    return;
  }
  const auto r = runtime::assemble(model, aws, s.q, mask.span());
  if (!r.ok) assembly_failed(model, r, "--q", "coordinates");
  s.constraint_residual = r.residual;
}

// Rates: missing ones are 0 on a serial mechanism (and on a closed chain given none, or given
// only independent ones: those left out are 0); otherwise A q' = 0 gives the rest.
void solve_rates(const Model& model, runtime::AssemblyWorkspace& aws, const EvalOptions& opt, EvalState& s) {
  const NameSet coordinates{model.coordinate_names(), "coordinate", "coordinates"};
  const std::vector<Assignment> given = parse_assignments(opt.qd, "--qd");
  GivenMask mask(given, coordinates, "--qd");
  mask.complete_independent(model);
  s.qd = values_by_name(given, coordinates, "--qd", 0.0);
  if (model.n_constraints() > 0 && !given.empty()) {
    const auto r = runtime::complete_rates(model, aws, s.q, s.qd, mask.span());
    if (!r.ok) assembly_failed(model, r, "--qd", "rates");
  }
}

// Accelerations: on a serial mechanism of the independent coordinates (missing ones 0); on a
// closed chain of any set that fixes them (only independent ones: those left out are 0),
// A q'' + b = 0 giving the rest. Then tau by inverse dynamics.
void solve_inverse_dynamics(const Model& model, runtime::AssemblyWorkspace& aws, runtime::Workspace& ws,
                            const EvalOptions& opt, EvalState& s) {
  const bool closed = model.n_constraints() > 0;
  const std::vector<Assignment> given = parse_assignments(opt.qdd, "--qdd");
  Eigen::VectorXd all(model.n_coordinates());
  if (!closed) {
    const std::vector<std::string_view> independent = independent_names(model);
    const Eigen::VectorXd part =
        values_by_name(given, {independent, "independent coordinate", "independent"}, "--qdd", 0.0);
    all.setZero();
    for (int k = 0; k < model.n_independent(); ++k) all(model.independent_indices()[k]) = part(k);
  } else {
    const NameSet coordinates{model.coordinate_names(), "coordinate", "coordinates"};
    all = values_by_name(given, coordinates, "--qdd", 0.0);
    GivenMask mask(given, coordinates, "--qdd");
    mask.complete_independent(model);
    const auto r = runtime::complete_accelerations(model, aws, s.q, s.qd, all, mask.span());
    if (!r.ok) assembly_failed(model, r, "--qdd", "accelerations");
  }
  Eigen::VectorXd qdd_independent(model.n_independent());
  for (int k = 0; k < model.n_independent(); ++k) qdd_independent(k) = all(model.independent_indices()[k]);
  Eigen::VectorXd u(model.n_actuators());
  if (!runtime::inverse_dynamics(model, ws, s.q, s.qd, qdd_independent, u))
    throw InputError("the actuation matrix Q is singular at this q: no unique tau");
  if (closed) s.qdd = all;  // serial: the input, as given (the existing contract)
  s.tau = u;
  s.u = u;
}

void solve_forward_dynamics(const Model& model, runtime::Workspace& ws, const EvalOptions& opt, EvalState& s) {
  const Eigen::VectorXd u = values_by_name(parse_assignments(opt.tau, "--tau"),
                                           {model.actuator_names(), "actuator", "actuators"}, "--tau", 0.0);
  Eigen::VectorXd all(model.n_coordinates());
  if (!runtime::forward_dynamics(model, ws, s.q, s.qd, u, all))
    throw InputError("the reduced mass matrix M# is not positive definite at this q");
  s.qdd = all;
  s.u = u;
}

// The constraint multipliers (runtime/reactions.hpp) at the state just solved, one per row.
void solve_reactions(const Model& model, EvalState& s) {
  runtime::ReactionWorkspace rws(model);
  Eigen::VectorXd lambda(model.n_constraints());
  try {
    runtime::constraint_multipliers(model, rws, s.q, s.qd, *s.qdd, s.u, lambda);
  } catch (const runtime::SingularPosture& e) {
    throw InputError(std::string("singular posture: ") + e.what());
  }
  s.reactions = lambda;
}

Json eval_json(const Model& model, const runtime::Workspace& ws, const EvalState& s) {
  Json out = names_of(model);
  out["params"] = parameters_json(model, /*defaults=*/false);
  if (!model.balance_unknowns().empty()) out["balance"] = balance_json(model);
  out["constraint_residual"] = s.constraint_residual;
  out["q"] = named_values_json(model.coordinate_names(), s.q);
  out["qd"] = named_values_json(model.coordinate_names(), s.qd);
  if (s.qdd) out["qdd"] = named_values_json(model.coordinate_names(), *s.qdd);
  out["M"] = matrix_json(ws.Mr);
  out["v"] = vector_json(ws.vr);
  out["g"] = vector_json(ws.gr);
  if (s.tau) out["tau"] = named_values_json(model.actuator_names(), *s.tau);
  if (s.reactions) {
    out["reactions"] = named_values_json(model.constraint_names(), *s.reactions);
    out["reaction_unit"] = reaction_units_json(model);
  }
  return out;
}

}  // namespace

Json eval_command(const EvalOptions& opt) {
  if (!opt.qdd.empty() && !opt.tau.empty())
    throw InputError("--qdd (inverse dynamics) and --tau (forward dynamics) cannot be combined");
  auto model = find_model(opt.mechanism);
  set_parameters(*model, parse_assignments(opt.param, "--param"), "--param");
  model->balance();  // adaptive re-balancing: the unknowns follow the parameters just set

  runtime::AssemblyWorkspace aws(*model);
  EvalState s;
  solve_positions(*model, aws, opt, s);
  // Never divide through a singular posture (runtime/singularity.hpp): say so instead.
  if (const auto singular = runtime::check_posture(*model, s.q, !opt.qdd.empty()); singular.singular)
    throw InputError("singular posture: " + singular.what);
  solve_rates(*model, aws, opt, s);

  runtime::Workspace ws(*model);
  model->reduced_model(s.q.data(), s.qd.data(), ws.Mr.data(), ws.vr.data(), ws.gr.data());
  if (!opt.qdd.empty()) solve_inverse_dynamics(*model, aws, ws, opt, s);
  if (!opt.tau.empty()) solve_forward_dynamics(*model, ws, opt, s);
  if (model->n_constraints() > 0 && s.qdd) solve_reactions(*model, s);
  return eval_json(*model, ws, s);
}

}  // namespace mechgen::tools
