// mechsim — the built-in mechanisms from the command line (DESIGN.md §6).
//
//   mechsim list                     one mechanism name per line
//   mechsim info NAME                JSON: names of coordinates, independent coordinates,
//                                    actuators; parameters with their defaults
//   mechsim eval NAME --q K=V,...    JSON: the reduced model M#, v#, g# at (q, q'), and
//        [--param K=V,...] [--qd K=V,...] [--qdd K=V,... | --tau K=V,...]
//                                    inverse dynamics (tau) or forward dynamics (qdd)
//   mechsim simulate NAME            JSON summary of a closed-loop (or free) simulation
//        [--param K=V,...] [--plant-param K=V,...] [--controller smc|smc-seed|ctc|none]
//        [--trajectory SPEC] [--duration T] [--dt H] [--control-rate HZ] [--csv FILE]
//        [--integrator rk4|dp5] [--tol TOL] [--lambda L] [--k K] [--phi PHI] [--kp KP] [--kd KD]
//        [--torque-limit U] [--plot FILE.svg]
//                                    runtime/simulation, runtime/control, runtime/trajectory;
//                                    see simulate() below for the defaults and the keys
//
// Closed chains (n_constraints > 0): --q, --qd and --qdd may give any set of entries that fixes
// the rest through phi(q) = 0, A q' = 0, A q'' + b = 0 (runtime/assembly: Newton from the
// model's assembly guess for positions; rates and accelerations given only for independent
// coordinates have the independent ones left out at 0); over-determined sets are checked for
// consistency (1e-9), and q, qd (and qdd) are printed for every coordinate, with
// constraint_residual.
//
// JSON goes to stdout, diagnostics to stderr. Exit 0 on success; 1 on bad input, with a
// one-line reason ("mechsim: error: ...": report_error), and on a result with a number that is
// not finite (require_finite: NaN and inf are never printed, as JSON's null or in a CSV).
#include "runtime/assembly.hpp"
#include "runtime/control.hpp"
#include "runtime/dynamics.hpp"
#include "runtime/message_text.hpp"
#include "runtime/registry.hpp"
#include "runtime/sample_csv.hpp"
#include "runtime/singularity.hpp"
#include "runtime/simulation.hpp"
#include "runtime/tracking.hpp"
#include "runtime/trajectory.hpp"
#include "runtime/work_bound.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace {

using mechgen::runtime::Model;

// Bad input: reported on one line, exit 1.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The one way mechsim reports an error: "mechsim: error: " and the message on one line, with
// every stretch copied from the command line longer than 60 characters cut short and control
// characters escaped (runtime/message_text.hpp), so that no throw needs to take care. Exit 1.
int report_error(std::string_view message, std::span<const std::string_view> command_line) {
  std::cerr << "mechsim: error: " << mechgen::runtime::one_line(message, command_line) << '\n';
  return 1;
}

using Json = nlohmann::ordered_json;  // keys in the order written: names stay in model order

// The first number in `value` (in printing order) that is not finite, as its path from `path`
// ("v[1]", "tau.tau1") with the number in `bad`; "" when every number is finite.
std::string non_finite_at(const Json& value, const std::string& path, double& bad) {
  if (value.is_number_float()) {
    bad = value.get<double>();
    return std::isfinite(bad) ? std::string() : path;
  }
  std::string found;
  if (value.is_array())
    for (std::size_t i = 0; i < value.size() && found.empty(); ++i)
      found = non_finite_at(value[i], path + "[" + std::to_string(i) + "]", bad);
  if (value.is_object())
    for (auto it = value.begin(); it != value.end() && found.empty(); ++it)
      found = non_finite_at(it.value(), path + "." + it.key(), bad);
  return found;
}

// What a result's key holds, for a message (falls back to the key).
std::string quantity(const std::string& key) {
  static const std::pair<const char*, const char*> names[] = {
      {"params", "the parameters are"}, {"balance", "the balancing unknowns are"},
      {"constraint_residual", "the constraint residual is"}, {"q", "the coordinates q are"},
      {"qd", "the rates qd are"}, {"qdd", "the accelerations qdd are"},
      {"M", "the reduced mass matrix M# is"}, {"v", "the velocity terms v# are"},
      {"g", "the gravity terms g# are"}, {"tau", "the actuator efforts tau are"},
      {"rms_error", "the RMS tracking error is"}, {"max_error", "the largest tracking error is"},
      {"final_error", "the final tracking error is"}, {"peak_torque", "the peak torques are"},
      {"rms_torque", "the RMS torques are"}, {"max_constraint_residual", "the constraint residual is"},
      {"energy_drift", "the energy drift is"}, {"realtime_factor", "the realtime factor is"}};
  for (const auto& [k, name] : names)
    if (key == k) return name;
  return "'" + key + "' is";
}

// A result is printed only when every number in it is finite: nlohmann would print NaN or inf as
// null, which reads as "not computed". The one check, on the whole result, for every command;
// `where` is "at this state" (eval) or "in this run" (simulate).
void require_finite(const Json& result, const char* where) {
  for (auto it = result.begin(); it != result.end(); ++it) {
    double bad = 0;
    const std::string path = non_finite_at(it.value(), it.key(), bad);
    if (path.empty()) continue;
    throw InputError(quantity(it.key()) + " not finite (" + (std::isnan(bad) ? "not a number" : "overflow") +
                     ") " + where + ": " + path + " = " + (std::isnan(bad) ? "nan" : bad > 0 ? "inf" : "-inf"));
  }
}

// stdout: the result, checked; a string that is not UTF-8 (a file name) is printed with U+FFFD
// in place of its bad bytes instead of ending mechsim with an exception.
void print_result(const Json& result, const char* where) {
  require_finite(result, where);
  std::cout << result.dump(2, ' ', false, Json::error_handler_t::replace) << '\n';
}

std::string join(std::span<const std::string_view> names) {
  std::string out;
  for (std::string_view n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

struct Assignment {
  std::string name;
  double value;
};

double parse_value(std::string_view text, std::string_view name, std::string_view option) {
  std::string_view digits = text;
  if (digits.size() > 1 && digits.front() == '+') digits.remove_prefix(1);  // from_chars rejects '+'
  double value = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  const std::string where = "'" + std::string(name) + "' in " + std::string(option);
  if (error == std::errc::result_out_of_range)
    throw InputError("value '" + std::string(text) + "' of " + where + " is out of range");
  if (error != std::errc() || end != digits.data() + digits.size())
    throw InputError("value '" + std::string(text) + "' of " + where + " is not a number");
  if (!std::isfinite(value))
    throw InputError("value '" + std::string(text) + "' of " + where + " is not finite");
  return value;
}

// "K=V,K=V" (the option may be repeated) -> assignments; rejects malformed entries and duplicates.
std::vector<Assignment> parse_assignments(const std::vector<std::string>& args,
                                          std::string_view option) {
  std::vector<Assignment> result;
  for (const std::string& arg : args) {
    std::string_view rest = arg;
    while (true) {
      const auto comma = rest.find(',');
      const std::string_view entry = trim(rest.substr(0, comma));
      if (entry.empty())
        throw InputError("empty entry in " + std::string(option) + " '" + arg + "'");
      const auto equals = entry.find('=');
      if (equals == std::string_view::npos)
        throw InputError("expected NAME=VALUE in " + std::string(option) + ", got '" +
                         std::string(entry) + "'");
      const std::string_view name = trim(entry.substr(0, equals));
      const std::string_view value = trim(entry.substr(equals + 1));
      if (name.empty())
        throw InputError("missing name in " + std::string(option) + " entry '" +
                         std::string(entry) + "'");
      if (value.empty())
        throw InputError("missing value for '" + std::string(name) + "' in " + std::string(option));
      for (const Assignment& a : result)
        if (a.name == name)
          throw InputError("duplicate '" + std::string(name) + "' in " + std::string(option));
      result.push_back({std::string(name), parse_value(value, name, option)});
      if (comma == std::string_view::npos) break;
      rest.remove_prefix(comma + 1);
    }
  }
  return result;
}

// What an option's names refer to, for lookups and messages.
struct NameSet {
  std::span<const std::string_view> names;
  const char* singular;  // "unknown <singular> 'x'"
  const char* plural;    // "(<plural>: a, b)"
};

int index_by_name(const NameSet& set, std::string_view name, std::string_view option) {
  const int i = mechgen::runtime::index_of(set.names, name);
  if (i < 0)
    throw InputError("unknown " + std::string(set.singular) + " '" + std::string(name) + "' in " +
                     std::string(option) + " (" + set.plural + ": " + join(set.names) + ")");
  return i;
}

// Values by position in `set.names`; entries not given keep `fallback`.
Eigen::VectorXd values_by_name(const std::vector<Assignment>& assignments, const NameSet& set,
                               std::string_view option, double fallback) {
  Eigen::VectorXd values =
      Eigen::VectorXd::Constant(static_cast<Eigen::Index>(set.names.size()), fallback);
  for (const Assignment& a : assignments) values(index_by_name(set, a.name, option)) = a.value;
  return values;
}

std::vector<std::string_view> independent_names(const Model& model) {
  std::vector<std::string_view> names;
  for (int i : model.independent_indices()) names.push_back(model.coordinate_names()[i]);
  return names;
}

Json names_json(std::span<const std::string_view> names) {
  Json out = Json::array();
  for (std::string_view n : names) out.push_back(std::string(n));
  return out;
}

Json named_values_json(std::span<const std::string_view> names, const Eigen::VectorXd& values) {
  Json out = Json::object();
  for (std::size_t i = 0; i < names.size(); ++i)
    out[std::string(names[i])] = values(static_cast<Eigen::Index>(i));
  return out;
}

Json vector_json(const Eigen::VectorXd& v) {
  Json out = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v(i));
  return out;
}

Json matrix_json(const mechgen::runtime::RowMatrix& m) {
  Json out = Json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    Json row = Json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    out.push_back(std::move(row));
  }
  return out;
}

std::unique_ptr<Model> find_model(const std::string& name) {
  auto model = mechgen::runtime::make_model(name);
  if (!model)
    throw InputError("unknown mechanism '" + name + "' (mechanisms: " +
                     join(mechgen::runtime::model_names()) + ")");
  return model;
}

Json parameters_json(const Model& model, bool defaults) {
  Json out = Json::object();
  for (int i = 0; i < model.n_parameters(); ++i)
    out[std::string(model.parameter_names()[i])] =
        defaults ? model.default_parameter(i) : model.parameter(i);
  return out;
}

// The keys info and eval share: which mechanism, and the names of its vectors' entries.
Json names_of(const Model& model) {
  Json out;
  out["mechanism"] = std::string(model.name());
  out["coordinates"] = names_json(model.coordinate_names());
  out["independent"] = names_json(independent_names(model));
  out["actuators"] = names_json(model.actuator_names());
  return out;
}

// 1 / 0 / -1 (not decided symbolically) as true / false / null.
Json tristate(int v) { return v < 0 ? Json(nullptr) : Json(v == 1); }

Json info(const Model& model) {
  Json out = names_of(model);
  out["parameters"] = parameters_json(model, /*defaults=*/true);
  if (!model.balance_unknowns().empty()) {
    Json b;
    b["unknowns"] = names_json(model.balance_unknowns());
    b["closed_forms"] = names_json(model.balance_closed_forms());
    b["fixed_by"] = names_json(model.balance_fixed_by());
    b["mass_matrix_constant"] = tristate(model.mass_matrix_constant());
    b["velocity_terms_vanish"] = tristate(model.velocity_terms_vanish());
    out["balance"] = b;
  }
  return out;
}

// The balancing unknowns and their values (after re-balancing for the current parameters).
Json balance_json(const Model& model) {
  Json out = Json::object();
  for (std::string_view name : model.balance_unknowns())
    out[std::string(name)] = model.parameter(name);
  return out;
}

struct EvalOptions {
  std::string mechanism;
  std::vector<std::string> param, q, qd, qdd, tau;
};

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
[[noreturn]] void assembly_failed(const Model& model, const mechgen::runtime::AssemblyResult& r,
                                  std::string_view option, const char* what) {
  if (r.status == mechgen::runtime::AssemblyStatus::inconsistent && r.worst_constraint >= 0) {
    char residual[32];
    std::snprintf(residual, sizeof residual, "%.3g", r.residual);
    throw InputError("inconsistent " + std::string(what) + ": constraint '" +
                     std::string(model.constraint_names()[static_cast<std::size_t>(r.worst_constraint)]) +
                     "' violated by " + residual);
  }
  throw InputError(std::string(option) + ": " + r.reason);
}

Json eval(const EvalOptions& opt) {
  if (!opt.qdd.empty() && !opt.tau.empty())
    throw InputError("--qdd (inverse dynamics) and --tau (forward dynamics) cannot be combined");
  auto model = find_model(opt.mechanism);
  const bool closed = model->n_constraints() > 0;

  const NameSet parameters{model->parameter_names(), "parameter", "parameters"};
  for (const Assignment& a : parse_assignments(opt.param, "--param")) {
    if (mechgen::runtime::index_of(model->balance_unknowns(), a.name) >= 0)
      throw InputError("--param: '" + a.name + "' is solved by balancing " + std::string(model->name()) +
                       " and cannot be set (set the other parameters; it follows them)");
    model->set_parameter(index_by_name(parameters, a.name, "--param"), a.value);
  }
  model->balance();  // adaptive re-balancing: the unknowns follow the parameters just set

  const NameSet coordinates{model->coordinate_names(), "coordinate", "coordinates"};
  mechgen::runtime::AssemblyWorkspace aws(*model);

  // Positions: a serial mechanism needs every coordinate; a closed chain any set that fixes the
  // posture, the rest solved by Newton from the assembly guess.
  const std::vector<Assignment> q_given = parse_assignments(opt.q, "--q");
  const GivenMask q_mask(q_given, coordinates, "--q");
  Eigen::VectorXd q(model->n_coordinates());
  for (int k = 0; k < model->n_coordinates(); ++k)
    q(k) = model->assembly_guess()[static_cast<std::size_t>(k)];
  for (const Assignment& a : q_given) q(index_by_name(coordinates, a.name, "--q")) = a.value;
  if (!closed) {
    for (std::size_t k = 0; k < coordinates.names.size(); ++k)
      if (!q_mask[k])
        throw InputError("missing coordinate '" + std::string(coordinates.names[k]) +
                         "' in --q (every coordinate must be given: " + join(coordinates.names) + ")");
  }
  double constraint_residual = 0;
  if (closed) {
    const auto r = mechgen::runtime::assemble(*model, aws, q, q_mask.span());
    if (!r.ok) assembly_failed(*model, r, "--q", "coordinates");
    constraint_residual = r.residual;
  }
  // Never divide through a singular posture (runtime/singularity.hpp): say so instead.
  if (const auto s = mechgen::runtime::check_posture(*model, q, !opt.qdd.empty()); s.singular)
    throw InputError("singular posture: " + s.what);

  // Rates: missing ones are 0 on a serial mechanism (and on a closed chain given none, or given
  // only independent ones: those left out are 0); otherwise A q' = 0 gives the rest.
  const std::vector<Assignment> qd_given = parse_assignments(opt.qd, "--qd");
  GivenMask qd_mask(qd_given, coordinates, "--qd");
  qd_mask.complete_independent(*model);
  Eigen::VectorXd qd = values_by_name(qd_given, coordinates, "--qd", 0.0);
  if (closed && !qd_given.empty()) {
    const auto r = mechgen::runtime::complete_rates(*model, aws, q, qd, qd_mask.span());
    if (!r.ok) assembly_failed(*model, r, "--qd", "rates");
  }

  mechgen::runtime::Workspace ws(*model);
  model->reduced_model(q.data(), qd.data(), ws.Mr.data(), ws.vr.data(), ws.gr.data());

  std::optional<Eigen::VectorXd> qdd, tau;
  if (!opt.qdd.empty()) {
    // Accelerations: on a serial mechanism of the independent coordinates (missing ones 0); on a
    // closed chain of any set that fixes them (only independent ones: those left out are 0),
    // A q'' + b = 0 giving the rest.
    const std::vector<std::string_view> independent = independent_names(*model);
    const std::vector<Assignment> qdd_given = parse_assignments(opt.qdd, "--qdd");
    Eigen::VectorXd all(model->n_coordinates());
    if (!closed) {
      const Eigen::VectorXd part = values_by_name(
          qdd_given, {independent, "independent coordinate", "independent"}, "--qdd", 0.0);
      all.setZero();
      for (int k = 0; k < model->n_independent(); ++k) all(model->independent_indices()[k]) = part(k);
    } else {
      all = values_by_name(qdd_given, coordinates, "--qdd", 0.0);
      GivenMask qdd_mask(qdd_given, coordinates, "--qdd");
      qdd_mask.complete_independent(*model);
      const auto r = mechgen::runtime::complete_accelerations(*model, aws, q, qd, all, qdd_mask.span());
      if (!r.ok) assembly_failed(*model, r, "--qdd", "accelerations");
    }
    Eigen::VectorXd qdd_independent(model->n_independent());
    for (int k = 0; k < model->n_independent(); ++k) qdd_independent(k) = all(model->independent_indices()[k]);
    Eigen::VectorXd u(model->n_actuators());
    if (!mechgen::runtime::inverse_dynamics(*model, ws, q, qd, qdd_independent, u))
      throw InputError("the actuation matrix Q is singular at this q: no unique tau");
    if (closed) qdd = all;  // serial: the input, as given (the existing contract)
    tau = u;
  }
  if (!opt.tau.empty()) {
    const Eigen::VectorXd u = values_by_name(parse_assignments(opt.tau, "--tau"),
                                             {model->actuator_names(), "actuator", "actuators"},
                                             "--tau", 0.0);
    Eigen::VectorXd all(model->n_coordinates());
    if (!mechgen::runtime::forward_dynamics(*model, ws, q, qd, u, all))
      throw InputError("the reduced mass matrix M# is not positive definite at this q");
    qdd = all;
  }

  Json out = names_of(*model);
  out["params"] = parameters_json(*model, /*defaults=*/false);
  if (!model->balance_unknowns().empty()) out["balance"] = balance_json(*model);
  out["constraint_residual"] = constraint_residual;
  out["q"] = named_values_json(model->coordinate_names(), q);
  out["qd"] = named_values_json(model->coordinate_names(), qd);
  if (qdd) out["qdd"] = named_values_json(model->coordinate_names(), *qdd);
  out["M"] = matrix_json(ws.Mr);
  out["v"] = vector_json(ws.vr);
  out["g"] = vector_json(ws.gr);
  if (tau) out["tau"] = named_values_json(model->actuator_names(), *tau);
  return out;
}


// ---- simulate --------------------------------------------------------------------------------

struct SimulateOptions {
  std::string mechanism;
  std::vector<std::string> param, plant_param;
  std::string controller = "smc";
  std::string trajectory;  // empty: the mechanism's default
  double duration = 2.0, dt = 1e-3, control_rate = 1000.0;
  std::string csv;
  std::string plot;  // SVG through gnuplot: tracking error and torques over time
  std::string integrator = "rk4";
  double tol = 1e-10;
  double lambda = 10.0, k = 2.0, phi = 0.0, kp = 100.0, kd = 20.0;
  double torque_limit = 0.0;  // 0: none
};

void set_parameters(Model& model, const std::vector<Assignment>& assignments, const char* option) {
  const NameSet parameters{model.parameter_names(), "parameter", "parameters"};
  for (const Assignment& a : assignments) {
    if (mechgen::runtime::index_of(model.balance_unknowns(), a.name) >= 0)
      throw InputError(std::string(option) + ": '" + a.name + "' is solved by balancing " +
                       std::string(model.name()) + " and cannot be set (set the other parameters; it follows them)");
    model.set_parameter(index_by_name(parameters, a.name, option), a.value);
  }
}

// SPEC = KIND[:K=V,...]; KIND circle (cx, cy, r, f; the first two independent coordinates),
// sine (amp, f, bias: every independent coordinate), quintic (delta, T: from the assembly guess).
// offset: added to the first independent coordinate at t = 0 (the initial error).
// point:NAME,circle:cx=..,cy=..,r=..,f=.. or point:NAME,line:ax=..,ay=..,bx=..,by=..,T=.. (spatial
// mechanisms add cz, or az and bz; the circle is then horizontal at height cz): the named point on
// a task-space path (runtime/trajectory PointPath, inverse kinematics for q#); the summary's error
// is then the point's position error (m).
struct TrajectoryChoice {
  std::unique_ptr<mechgen::runtime::Trajectory> trajectory;
  double offset;
  std::string spec;  // as used, for the summary
  const mechgen::runtime::PointPath* point = nullptr;  // a point: trajectory, else nullptr
};

TrajectoryChoice make_point_trajectory(const Model& model, const std::string& spec) {
  // spec = point:NAME,SHAPE:K=V,...
  const std::string_view body = std::string_view(spec).substr(std::string_view("point:").size());
  const auto comma = body.find(',');
  const std::string name(trim(body.substr(0, comma)));
  if (name.empty()) throw InputError("--trajectory point: needs a point name (point:NAME,circle:... or point:NAME,line:...)");
  if (mechgen::runtime::index_of(model.point_names(), name) < 0) {
    std::string known;
    for (std::string_view p : model.point_names()) known += (known.empty() ? "" : ", ") + std::string(p);
    throw InputError("unknown point '" + name + "' in --trajectory for " + std::string(model.name()) +
                     " (points: " + (known.empty() ? "none" : known) + ")");
  }
  if (comma == std::string_view::npos)
    throw InputError("--trajectory point:" + name + " needs a path: point:" + name + ",circle:... or point:" + name + ",line:...");
  const std::string_view shape_spec = body.substr(comma + 1);
  const auto colon = shape_spec.find(':');
  const std::string shape(trim(shape_spec.substr(0, colon)));
  std::vector<Assignment> keys;
  if (colon != std::string_view::npos) keys = parse_assignments({std::string(shape_spec.substr(colon + 1))}, "--trajectory");
  auto take = [&](const char* key) {
    for (auto it = keys.begin(); it != keys.end(); ++it)
      if (it->name == key) {
        const double v = it->value;
        keys.erase(it);
        return v;
      }
    throw InputError("--trajectory point:" + name + "," + shape + " needs " + key);
  };
  auto has = [&](const char* key) {
    return std::any_of(keys.begin(), keys.end(), [&](const Assignment& a) { return a.name == key; });
  };
  auto take_or = [&](const char* key, double fallback) { return has(key) ? take(key) : fallback; };
  // A spatial model's paths take a third coordinate (cz; az, bz): the circle is horizontal, at
  // height cz, the line any segment. A planar model has no third coordinate to give.
  const bool spatial = model.n_dimensions() == 3;
  for (const char* key : {"cz", "az", "bz"})
    if (!spatial && has(key))
      throw InputError("--trajectory point:" + name + "," + shape + ": '" + key + "' is for spatial mechanisms; " +
                       std::string(model.name()) + " is planar");
  const auto point3 = [&](const char* x, const char* y, const char* z) {
    Eigen::VectorXd v(model.n_dimensions());
    v(0) = take(x);
    v(1) = take(y);
    if (spatial) {
      if (!has(z))
        throw InputError("--trajectory point:" + name + "," + shape + " needs " + z + ": " +
                         std::string(model.name()) + " is spatial");
      v(2) = take(z);
    }
    return v;
  };
  using mechgen::runtime::PointTarget;
  PointTarget target;
  try {
    if (shape == "circle") {
      const Eigen::VectorXd centre = point3("cx", "cy", "cz");
      const double r = take("r"), f = take_or("f", 1.0);
      target = PointTarget::circle(centre, r, f);
    } else if (shape == "line") {
      const Eigen::VectorXd a = point3("ax", "ay", "az"), b = point3("bx", "by", "bz");
      const double T = take_or("T", 1.0);
      target = PointTarget::line(a, b, T);
    } else {
      throw InputError("unknown point path '" + shape + "' in --trajectory (paths: circle, line)");
    }
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("--trajectory: ") + e.what());
  }
  TrajectoryChoice out;
  out.offset = take_or("offset", 0.0);
  if (!keys.empty())
    throw InputError("unknown key '" + keys.front().name + "' for --trajectory point:" + name + "," + shape);
  try {
    auto path = std::make_unique<mechgen::runtime::PointPath>(model, name, std::move(target));
    out.point = path.get();
    out.trajectory = std::move(path);
  } catch (const std::exception& e) {
    throw InputError(std::string("--trajectory ") + spec + ": " + e.what());
  }
  out.spec = spec;
  return out;
}

// Independent coordinates that are an effector's position in metres (x, y first: the five-bar
// family, the Delta), not joint angles: the trajectories' defaults and the error's unit follow.
bool effector_position(const Model& model) {
  return model.n_independent() >= 2 && independent_names(model)[0] == "x" && independent_names(model)[1] == "y";
}

TrajectoryChoice make_trajectory(const Model& model, const std::string& spec_in) {
  // Defaults: a 5 cm circle at 1 Hz about the assembly guess for an effector, else a 0.5 rad sine.
  const bool effector = effector_position(model);
  const std::string spec = !spec_in.empty() ? spec_in : effector ? "circle" : "sine";
  if (spec.starts_with("point:")) return make_point_trajectory(model, spec);
  const auto colon = spec.find(':');
  const std::string kind(trim(std::string_view(spec).substr(0, colon)));
  std::vector<Assignment> keys;
  if (colon != std::string::npos) keys = parse_assignments({spec.substr(colon + 1)}, "--trajectory");
  auto take = [&](const char* name, double fallback) {
    for (auto it = keys.begin(); it != keys.end(); ++it)
      if (it->name == name) {
        const double v = it->value;
        keys.erase(it);
        return v;
      }
    return fallback;
  };
  const int n = model.n_independent();
  Eigen::VectorXd rest(n);
  for (int i = 0; i < n; ++i)
    rest(i) = model.assembly_guess()[static_cast<std::size_t>(model.independent_indices()[static_cast<std::size_t>(i)])];
  TrajectoryChoice out;
  if (kind == "circle") {
    if (n < 2) throw InputError("--trajectory circle needs two independent coordinates");
    const double cx = take("cx", rest(0)), cy = take("cy", rest(1));
    const double r = take("r", effector ? 0.05 : 0.5), f = take("f", 1.0);
    out.offset = take("offset", effector ? 0.01 : 0.05);
    out.trajectory = std::make_unique<mechgen::runtime::Circle>(rest, 0, 1, cx, cy, r, f);
  } else if (kind == "sine") {
    const double amp = take("amp", effector ? 0.05 : 0.5), f = take("f", 0.5);
    const double bias = take("bias", std::nan(""));
    out.offset = take("offset", effector ? 0.01 : 0.05);
    Eigen::VectorXd b = std::isnan(bias) ? rest : Eigen::VectorXd::Constant(n, bias);
    out.trajectory = std::make_unique<mechgen::runtime::JointSine>(
        b, Eigen::VectorXd::Constant(n, amp), Eigen::VectorXd::Constant(n, f), Eigen::VectorXd::Zero(n));
  } else if (kind == "quintic") {
    const double delta = take("delta", effector ? 0.05 : 0.5), T = take("T", 1.0);
    out.offset = take("offset", 0.0);
    if (!(T > 0)) throw InputError("--trajectory quintic: T must be positive");
    out.trajectory = std::make_unique<mechgen::runtime::Quintic>(rest, rest.array() + delta, 0.0, T);
  } else {
    throw InputError("unknown trajectory '" + kind + "' in --trajectory (trajectories: circle, sine, quintic, point)");
  }
  if (!keys.empty())
    throw InputError("unknown key '" + keys.front().name + "' for --trajectory " + kind);
  out.spec = spec;
  return out;
}

std::unique_ptr<mechgen::runtime::Controller> make_controller(const SimulateOptions& opt, const Model& model) {
  mechgen::runtime::ControlGains gains;
  gains.lambda = opt.lambda;
  gains.k = opt.k;
  gains.boundary_layer = opt.phi;
  gains.kp = opt.kp;
  gains.kd = opt.kd;
  if (opt.torque_limit > 0) gains.torque_limit = Eigen::VectorXd::Constant(model.n_actuators(), opt.torque_limit);
  if (opt.controller == "smc") return std::make_unique<mechgen::runtime::ModelSlidingMode>(model, gains);
  if (opt.controller == "smc-seed") {
    if (model.n_actuators() != model.n_independent())
      throw InputError("--controller smc-seed needs as many actuators as independent coordinates");
    return std::make_unique<mechgen::runtime::SeedSlidingMode>(model, gains);
  }
  if (opt.controller == "ctc") return std::make_unique<mechgen::runtime::ComputedTorque>(model, gains);
  return nullptr;  // none
}

// ---- simulate: the checks before a run, what it records, its summary and files ---------------

// A number as a person writes it: 3 significant digits, "1e12" rather than "1e+12".
std::string short_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  std::string s = text;
  const auto e = s.find('e');
  if (e == std::string::npos) return s;
  std::size_t digits = e + 1;
  if (s[digits] == '+') s.erase(digits, 1);
  else if (s[digits] == '-') ++digits;
  while (digits + 1 < s.size() && s[digits] == '0') s.erase(digits, 1);
  return s;
}

// The work a run may start (runtime/work_bound.hpp: at most 1e7 steps and 1e7 controller
// updates), refused before anything runs and named by the options that ask for it. Counted as
// the simulator counts, in double.
void check_work_bound(const SimulateOptions& opt) {
  using mechgen::runtime::max_run_events;
  const bool controlled = opt.controller != "none";
  const auto events =
      mechgen::runtime::run_events(opt.duration, opt.dt, controlled ? 1.0 / opt.control_rate : 0.0);
  const std::string asks = "--duration " + short_number(opt.duration) + " ";
  if (!(events.samples <= max_run_events))
    throw InputError(asks + "--dt " + short_number(opt.dt) + " asks for " + short_number(events.samples) +
                     " steps; at most " + short_number(max_run_events) +
                     " (every sample is kept for the summary and --plot: 400 MB at the bound)");
  if (!(events.control_updates <= max_run_events))
    throw InputError(asks + "--control-rate " + short_number(opt.control_rate) + " asks for " +
                     short_number(events.control_updates) + " controller updates; at most " +
                     short_number(max_run_events) + " (each one is a stop of the integrator)");
}

void check_simulate_options(const SimulateOptions& opt) {
  if (!(opt.duration > 0) || !std::isfinite(opt.duration))
    throw InputError("--duration must be positive and finite");
  if (!(opt.dt > 0) || !std::isfinite(opt.dt)) throw InputError("--dt must be positive and finite");
  if (!(opt.control_rate > 0) || !std::isfinite(opt.control_rate))
    throw InputError("--control-rate must be positive and finite");
  if (!(opt.tol > 0) || !std::isfinite(opt.tol)) throw InputError("--tol must be positive and finite");
  for (double g : {opt.lambda, opt.k, opt.phi, opt.kp, opt.kd, opt.torque_limit})
    if (!std::isfinite(g) || g < 0) throw InputError("gains and limits must be finite and non-negative");
  check_work_bound(opt);
  if (!opt.plot.empty() && !mechgen::runtime::gnuplot_available())
    throw InputError("--plot: gnuplot is not installed (Debian: apt-get install gnuplot-nox)");
}

// What a run records at every sample: the tracking series (the summary's statistics, --plot),
// the energy balance of free motion, where it last was, and the --csv rows.
class Recording {
 public:
  Recording(const Model& plant, const TrajectoryChoice& ref, const SimulateOptions& opt)
      : series(std::string(plant.name()) + " (" + opt.controller + ")", plant), last_q(plant.n_coordinates()),
        plant_(plant), ref_(ref), r_all_(plant.n_points() * plant.n_dimensions()) {
    if (ref.point) r_d_ = rd_d_ = rdd_d_ = Eigen::VectorXd(plant.n_dimensions());
    // Every sample's place taken at once, no copies as the series grows: at most the work bound
    // (checked before the run; min() keeps the cast defined regardless).
    const double samples = std::min(std::ceil(opt.duration / opt.dt), mechgen::runtime::max_run_events);
    series.reserve(static_cast<std::size_t>(samples) + 2);
    if (!opt.csv.empty()) {
      try {
        csv.emplace(opt.csv, plant);
      } catch (const std::runtime_error& e) {
        throw InputError(std::string("--csv: ") + e.what());
      }
    }
  }

  void add(const mechgen::runtime::Sample& s) {
    if (series.t.empty()) kinetic0 = s.kinetic_energy;
    last_q = s.q;
    series.add(s);
    if (ref_.point) {  // the point's position error |r(q) - r_d(t)| (m) instead of |e#|
      plant_.point_positions(s.q.data(), r_all_.data());
      ref_.point->target().evaluate(s.t, r_d_, rd_d_, rdd_d_);
      const int nd = plant_.n_dimensions();
      series.error.back() = (r_all_.segment(ref_.point->point_index() * nd, nd) - r_d_).norm();
    }
    max_kinetic = std::max(max_kinetic, s.kinetic_energy);
    max_energy_gap = std::max(max_energy_gap, std::abs(s.kinetic_energy + s.gravity_work - kinetic0));
    if (!csv) return;
    try {
      csv->add(s, series.error.back());
    } catch (const std::runtime_error& e) {  // a full disk: not a failure of the simulation
      throw InputError(std::string("--csv: ") + e.what());
    }
  }

  mechgen::runtime::TrackingSeries series;
  double max_kinetic = 0, max_energy_gap = 0, kinetic0 = 0;
  Eigen::VectorXd last_q;  // where a failed run last was
  std::optional<mechgen::runtime::SampleCsv> csv;

 private:
  const Model& plant_;
  const TrajectoryChoice& ref_;
  Eigen::VectorXd r_all_, r_d_, rd_d_, rdd_d_;
};

struct RunOutcome {
  mechgen::runtime::SimulationStats stats;
  double wall = 0, cpu = 0;
  std::string stopped;  // a singular posture ended the run: the summary says where, exit 1
};

// Singular, or Newton failing as the posture nears one: A° conditioning below 1e-2 at the last
// sample (the five-bar's: about |sin th_i2| / 2, a leg within a degree of stretched or folded;
// its working postures are above 0.1). Then the run stops with a summary; else it failed.
std::string stop_or_fail(const Model& plant, const Recording& rec, const std::string& why) {
  const double near = rec.series.t.empty() ? 1.0 : mechgen::runtime::constraint_rcond(plant, rec.last_q);
  if (rec.series.t.empty() || (why.find("singular") == std::string::npos && near >= 1e-2))
    throw InputError("simulation failed: " + why);
  char t[32], r[32];
  std::snprintf(t, sizeof t, "%.6g", rec.series.t.back());
  std::snprintf(r, sizeof r, "%.2g", near);
  std::string stopped = "singular posture at t=";
  stopped.append(t).append(" (").append(why).append("; constraint Jacobian reciprocal condition number ");
  return stopped.append(r).append(" at the last sample)");
}

// The initial state is the reference at t = 0 with `offset` added to the first independent
// coordinate, and the reference's rates.
RunOutcome run_simulation(const Model& plant, const mechgen::runtime::SimulationOptions& sopt,
                          mechgen::runtime::Controller* controller, const TrajectoryChoice& ref, Recording& rec) {
  const int ni = plant.n_independent();
  Eigen::VectorXd q0(ni), qd0(ni), qdd0(ni);
  ref.trajectory->evaluate(0.0, q0, qd0, qdd0);
  q0(0) += ref.offset;
  RunOutcome out;
  try {
    mechgen::runtime::Simulator sim(plant, sopt);
    sim.set_initial_state(q0, qd0);
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpu_start = std::clock();
    out.stats = sim.run(controller, ref.trajectory.get(), [&rec](const mechgen::runtime::Sample& s) { rec.add(s); });
    out.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  } catch (const InputError&) {
    throw;  // the CSV's, not the simulation's
  } catch (const std::exception& e) {
    out.stopped = stop_or_fail(plant, rec, ref.point && !ref.point->failure().empty() ? ref.point->failure() : e.what());
  }
  return out;
}

// Summary keys: rms_error, max_error, final_error (the norm of e# = q#_d - q#: metres when q# is
// the effector point x, y, else radians; error_unit says which), peak_torque and rms_torque (per
// actuator), max_constraint_residual (max |phi| over every evaluation), energy_drift (only with
// --controller none: max |T + W - T(0)| / max T, W the work of gravity), steps, wall_time_s and
// realtime_factor (duration / wall time of the integration), cpu_time_s (its processor time: what
// a loaded machine does not inflate).
Json summary_json(const SimulateOptions& opt, const Model& plant, bool controlled, const TrajectoryChoice& ref,
                  const Recording& rec, const RunOutcome& run) {
  const mechgen::runtime::TrackingStats summary = rec.series.stats();
  Json out;
  out["mechanism"] = std::string(plant.name());
  out["controller"] = opt.controller;
  out["trajectory"] = ref.spec;
  out["integrator"] = opt.integrator;
  out["duration"] = opt.duration;
  out["dt"] = opt.dt;
  out["control_rate"] = controlled ? Json(opt.control_rate) : Json(nullptr);
  out["error_unit"] = ref.point != nullptr || effector_position(plant) ? "m" : "rad";
  out["rms_error"] = summary.rms_error;
  out["max_error"] = summary.max_error;
  out["final_error"] = summary.final_error;
  out["peak_torque"] = named_values_json(plant.actuator_names(), summary.peak_effort);
  out["rms_torque"] = named_values_json(plant.actuator_names(), summary.rms_effort);
  out["max_constraint_residual"] = run.stats.max_constraint_residual;
  if (!controlled)
    out["energy_drift"] = rec.max_kinetic > 0 ? rec.max_energy_gap / rec.max_kinetic : rec.max_energy_gap;
  out["steps"] = run.stats.steps;
  out["control_updates"] = run.stats.control_updates;
  out["wall_time_s"] = run.wall;
  out["cpu_time_s"] = run.cpu;
  out["realtime_factor"] = run.wall > 0 ? Json(opt.duration / run.wall) : Json(nullptr);
  if (!run.stopped.empty()) {
    out["stopped"] = run.stopped;  // the tracking statistics above cover the samples before it
    out["steps"] = static_cast<long>(rec.series.t.size()) - 1;
    out["max_constraint_residual"] = nullptr;  // not known: the run did not finish
    if (!controlled) out["energy_drift"] = nullptr;
  }
  return out;
}

// The files, once the summary is known to be printable: the plot, then the CSV, committed last
// so that a run failing anywhere before leaves no CSV (and the file at its path as it was). A
// singular stop writes both: its samples up to the stop are valid, and the plot shows the way
// there.
void write_outputs(const SimulateOptions& opt, const Model& plant, const TrajectoryChoice& ref, Recording& rec,
                   Json& out) {
  require_finite(out, "in this run");
  if (!opt.plot.empty()) {
    const bool metres = out["error_unit"] == "m";
    mechgen::runtime::PlotOptions po;
    po.title = std::string(plant.name()) + ", " + opt.controller + ", " + ref.spec;
    po.error_scale = metres ? 1000.0 : 1.0;
    po.error_label = metres ? "tracking error |e#| (mm)" : "tracking error |e#| (rad)";
    const mechgen::runtime::TrackingSeries* one[] = {&rec.series};
    std::string reason;
    if (!mechgen::runtime::plot_tracking_svg(opt.plot, one, po, reason)) throw InputError("--plot: " + reason);
    out["plot"] = opt.plot;
  }
  if (!rec.csv) return;
  try {
    rec.csv->commit();
  } catch (const std::runtime_error& e) {
    throw InputError(std::string("--csv: ") + e.what());
  }
}

Json simulate(const SimulateOptions& opt) {
  auto plant = find_model(opt.mechanism);
  auto controller_model = find_model(opt.mechanism);
  check_simulate_options(opt);
  const auto shared = parse_assignments(opt.param, "--param");
  set_parameters(*plant, shared, "--param");
  set_parameters(*controller_model, shared, "--param");
  set_parameters(*plant, parse_assignments(opt.plant_param, "--plant-param"), "--plant-param");
  plant->balance();  // balanced mechanisms: the unknowns follow the parameters just set
  controller_model->balance();

  const TrajectoryChoice ref = make_trajectory(*plant, opt.trajectory);
  auto controller = make_controller(opt, *controller_model);

  mechgen::runtime::SimulationOptions sopt;
  sopt.integrator = opt.integrator == "dp5" ? mechgen::runtime::Integrator::dopri5 : mechgen::runtime::Integrator::rk4;
  sopt.duration = opt.duration;
  sopt.dt = opt.dt;
  sopt.control_period = 1.0 / opt.control_rate;
  sopt.abs_tol = sopt.rel_tol = opt.tol;

  Recording rec(*plant, ref, opt);
  const RunOutcome run = run_simulation(*plant, sopt, controller.get(), ref, rec);
  Json out = summary_json(opt, *plant, controller != nullptr, ref, rec, run);
  write_outputs(opt, *plant, ref, rec, out);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"mechsim: evaluate the built-in mechanism models (generated kernels)"};
  app.require_subcommand(1);

  auto* list_cmd = app.add_subcommand("list", "Print the built-in mechanisms, one per line");

  std::string info_name;
  auto* info_cmd = app.add_subcommand("info", "Names and default parameters of a mechanism (JSON)");
  info_cmd->add_option("NAME", info_name, "Mechanism name (see `mechsim list`)")->required();

  EvalOptions eval_opt;
  auto* eval_cmd = app.add_subcommand(
      "eval", "Reduced model M#, v#, g# at a state, with inverse (--qdd) or forward (--tau) dynamics (JSON)");
  eval_cmd->add_option("NAME", eval_opt.mechanism, "Mechanism name (see `mechsim list`)")->required();
  const auto assignments = [&](const char* flag, std::vector<std::string>& target, const char* help) {
    return eval_cmd->add_option(flag, target, help)->type_name("K=V[,K=V...]")->expected(1)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  };
  assignments("--param", eval_opt.param, "Parameter values (others keep their defaults)");
  assignments("--q", eval_opt.q,
              "Coordinates: every one (serial), or any set fixing the posture (closed chains; the rest "
              "solved from the assembly guess)")->required();
  assignments("--qd", eval_opt.qd,
              "Coordinate rates: missing ones are 0 (serial, or none given), else any set fixing the "
              "motion (closed chains; given only independent ones, those left out are 0)");
  assignments("--qdd", eval_opt.qdd,
              "Accelerations: of the independent coordinates, missing ones 0 (serial); of any set "
              "fixing them (closed chains; only independent ones: those left out are 0): prints qdd "
              "and tau");
  assignments("--tau", eval_opt.tau, "Actuator efforts (missing ones are 0): prints qdd");

  SimulateOptions sim_opt;
  auto* sim_cmd = app.add_subcommand(
      "simulate", "Simulate a mechanism under a controller tracking a trajectory (JSON summary)");
  sim_cmd->add_option("NAME", sim_opt.mechanism, "Mechanism name (see `mechsim list`)")->required();
  const auto sim_assignments = [&](const char* flag, std::vector<std::string>& target, const char* help) {
    return sim_cmd->add_option(flag, target, help)->type_name("K=V[,K=V...]")->expected(1)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  };
  sim_assignments("--param", sim_opt.param, "Parameters of the plant and of the controller's model");
  sim_assignments("--plant-param", sim_opt.plant_param,
                  "Parameters of the plant only, after --param (model errors of the controller)");
  sim_cmd->add_option("--controller", sim_opt.controller,
                      "smc (model-based sliding mode on q#), smc-seed (the seed's law over all "
                      "coordinates), ctc (computed torque), none (free motion, u = 0)")
      ->check(CLI::IsMember({"smc", "smc-seed", "ctc", "none"}))->capture_default_str();
  sim_cmd->add_option("--trajectory", sim_opt.trajectory,
                      "KIND[:K=V,...]: circle (cx, cy, r, f; default when the independent coordinates are "
                      "an effector's x, y (the five-bar, the Delta): r 0.05 m, f 1 Hz about the assembly "
                      "guess), sine (amp, f, bias; default otherwise), "
                      "quintic (delta, T); offset: the initial error of the first coordinate; "
                      "point:NAME,circle:cx=..,cy=..,r=..,f=.. or point:NAME,line:ax=..,ay=..,bx=..,by=..,T=.. "
                      "(a named point on a task-space path, inverse kinematics; error in m; spatial "
                      "mechanisms add cz, or az and bz: the circle horizontal at height cz)");
  sim_cmd->add_option("--duration", sim_opt.duration, "Simulated time (s)")->capture_default_str();
  sim_cmd->add_option("--dt", sim_opt.dt, "RK4 step and sample interval (s)")->capture_default_str();
  sim_cmd->add_option("--control-rate", sim_opt.control_rate, "Controller rate (Hz), zero-order hold")
      ->capture_default_str();
  sim_cmd->add_option("--csv", sim_opt.csv, "Write every sample (t, q, q', u, q#_d, error) to FILE");
  sim_cmd->add_option("--integrator", sim_opt.integrator, "rk4 (fixed step dt) or dp5 (Dormand-Prince 5(4))")
      ->check(CLI::IsMember({"rk4", "dp5"}))->capture_default_str();
  sim_cmd->add_option("--tol", sim_opt.tol, "dp5 absolute and relative tolerance")->capture_default_str();
  sim_cmd->add_option("--lambda", sim_opt.lambda, "Sliding surface slope (1/s)")->capture_default_str();
  sim_cmd->add_option("--k", sim_opt.k, "Switching gain")->capture_default_str();
  sim_cmd->add_option("--phi", sim_opt.phi, "Boundary layer (0: sign)")->capture_default_str();
  sim_cmd->add_option("--kp", sim_opt.kp, "Computed torque: position gain (1/s^2)")->capture_default_str();
  sim_cmd->add_option("--kd", sim_opt.kd, "Computed torque: rate gain (1/s)")->capture_default_str();
  sim_cmd->add_option("--torque-limit", sim_opt.torque_limit, "Clamp |u| per actuator (0: none)")
      ->capture_default_str();
  sim_cmd->add_option("--plot", sim_opt.plot,
                      "Draw the tracking error and the efforts over time to FILE.svg (needs gnuplot)");

  const std::vector<std::string_view> command_line(argv, argv + argc);
  try {
    app.parse(argc, argv);
    if (*list_cmd) {
      for (std::string_view name : mechgen::runtime::model_names()) std::cout << name << '\n';
    } else if (*info_cmd) {
      print_result(info(*find_model(info_name)), "among the defaults");
    } else if (*eval_cmd) {
      print_result(eval(eval_opt), "at this state");
    } else if (*sim_cmd) {
      const Json summary = simulate(sim_opt);
      print_result(summary, "in this run");
      if (summary.contains("stopped")) return report_error(summary["stopped"].get<std::string>(), command_line);
    }
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return report_error(e.what(), command_line);
  } catch (const InputError& e) {
    return report_error(e.what(), command_line);
  }
  return 0;
}
