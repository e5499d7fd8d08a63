// simulate_command.cpp — see simulate_command.hpp.
#include "tools/simulate_command.hpp"

#include "tools/assignments.hpp"
#include "tools/built_in_model.hpp"
#include "tools/reaction_units.hpp"
#include "tools/run_recording.hpp"
#include "tools/singular_stop.hpp"
#include "tools/tracking_plot.hpp"
#include "tools/trajectory_spec.hpp"

#include "runtime/control.hpp"
#include "runtime/simulation.hpp"
#include "runtime/singularity.hpp"
#include "runtime/work_bound.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <memory>
#include <optional>

namespace mechgen::tools {

namespace {

using runtime::Model;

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

// The work a run may start (at most 1e7 steps and 1e7 controller updates), refused before
// anything runs and named by the options that ask for it. Counted as the simulator counts.
void check_work_bound(const SimulateOptions& opt) {
  using runtime::max_run_events;
  const bool controlled = opt.controller != "none";
  const auto events = runtime::run_events(opt.duration, opt.dt, controlled ? 1.0 / opt.control_rate : 0.0);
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
  if (!(opt.duration > 0) || !std::isfinite(opt.duration)) throw InputError("--duration must be positive and finite");
  if (!(opt.dt > 0) || !std::isfinite(opt.dt)) throw InputError("--dt must be positive and finite");
  if (!(opt.control_rate > 0) || !std::isfinite(opt.control_rate))
    throw InputError("--control-rate must be positive and finite");
  if (!(opt.tol > 0) || !std::isfinite(opt.tol)) throw InputError("--tol must be positive and finite");
  for (double g : {opt.lambda, opt.k, opt.phi, opt.kp, opt.kd, opt.torque_limit})
    if (!std::isfinite(g) || g < 0) throw InputError("gains and limits must be finite and non-negative");
  check_work_bound(opt);
  if (!opt.plot.empty() && !gnuplot_available())
    throw InputError("--plot: gnuplot is not installed (Debian: apt-get install gnuplot-nox)");
}

std::unique_ptr<runtime::Controller> make_controller(const SimulateOptions& opt, const Model& model) {
  runtime::ControlGains gains;
  gains.lambda = opt.lambda;
  gains.k = opt.k;
  gains.boundary_layer = opt.phi;
  gains.kp = opt.kp;
  gains.kd = opt.kd;
  if (opt.torque_limit > 0) gains.torque_limit = Eigen::VectorXd::Constant(model.n_actuators(), opt.torque_limit);
  if (opt.controller == "smc") return std::make_unique<runtime::ModelSlidingMode>(model, gains);
  if (opt.controller == "smc-paper") {
    if (model.n_actuators() != model.n_independent())
      throw InputError("--controller smc-paper needs as many actuators as independent coordinates");
    return std::make_unique<runtime::PaperSlidingMode>(model, gains);
  }
  if (opt.controller == "ctc") return std::make_unique<runtime::ComputedTorque>(model, gains);
  return nullptr;  // none
}

runtime::SimulationOptions simulation_options(const SimulateOptions& opt) {
  runtime::SimulationOptions sopt;
  sopt.integrator = opt.integrator == "dp5" ? runtime::Integrator::dopri5 : runtime::Integrator::rk4;
  sopt.duration = opt.duration;
  sopt.dt = opt.dt;
  sopt.control_period = 1.0 / opt.control_rate;
  sopt.abs_tol = sopt.rel_tol = opt.tol;
  return sopt;
}

struct RunOutcome {
  runtime::SimulationStats stats;
  double wall = 0, cpu = 0;
  std::string stopped;  // a singular posture ended the run: the summary says where, exit 1
};

// The initial state is the reference at t = 0 with `offset` added to the first independent
// coordinate, and the reference's rates.
RunOutcome run_simulation(const Model& plant, const runtime::SimulationOptions& sopt, runtime::Controller* controller,
                          const TrajectoryChoice& ref, RunRecording& rec) {
  const int ni = plant.n_independent();
  Eigen::VectorXd q0(ni), qd0(ni), qdd0(ni);
  ref.trajectory->evaluate(0.0, q0, qd0, qdd0);
  q0(0) += ref.offset;
  RunOutcome out;
  std::optional<RunFailure> failure;
  try {
    runtime::Simulator sim(plant, sopt);
    sim.set_initial_state(q0, qd0);
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpu_start = std::clock();
    out.stats = sim.run(controller, ref.trajectory.get(), [&rec](const runtime::Sample& s) { rec.add(s); });
    out.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  } catch (const InputError&) {
    throw;  // the CSV's, not the simulation's
  } catch (const runtime::SingularPosture& e) {
    failure = RunFailure{e.what(), true};
  } catch (const std::exception& e) {
    failure = RunFailure{e.what(), false};
  }
  if (!failure) return out;
  // A point path that failed gives NaN references; the run then ends on those, the path knows why.
  if (ref.point && !ref.point->failure().empty())
    failure = RunFailure{ref.point->failure(), ref.point->failure_is_singular()};
  out.stopped = stop_or_fail(plant, rec.series, rec.last_q, *failure);
  return out;
}

Json summary_json(const SimulateOptions& opt, const Model& plant, bool controlled, const TrajectoryChoice& ref,
                  const RunRecording& rec, const RunOutcome& run) {
  const runtime::TrackingStats summary = rec.series.stats();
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
  if (rec.reactions) {  // a closed chain: the constraint forces over the same samples
    out["peak_reaction"] = named_values_json(plant.constraint_names(), rec.reactions->peak());
    out["reaction_unit"] = reaction_units_json(plant);
  }
  out["max_constraint_residual"] = run.stats.max_constraint_residual;
  if (!controlled) out["energy_drift"] = rec.energy.drift();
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

// The plot, then the CSV. A singular stop writes both: its samples up to the stop are valid,
// and the plot shows the way there.
void write_outputs(const SimulateOptions& opt, const Model& plant, const TrajectoryChoice& ref, RunRecording& rec,
                   Json& out) {
  require_finite(out, "in this run");
  if (!opt.plot.empty()) {
    const bool metres = out["error_unit"] == "m";
    PlotOptions po;
    po.title = std::string(plant.name()) + ", " + opt.controller + ", " + ref.spec;
    po.error_scale = metres ? 1000.0 : 1.0;
    po.error_label = metres ? "tracking error |e#| (mm)" : "tracking error |e#| (rad)";
    const runtime::TrackingSeries* one[] = {&rec.series};
    std::string reason;
    if (!plot_tracking_svg(opt.plot, one, po, reason)) throw InputError("--plot: " + reason);
    out["plot"] = opt.plot;
  }
  rec.commit_csv();
}

}  // namespace

Json simulate_command(const SimulateOptions& opt) {
  auto plant = find_model(opt.mechanism);
  auto controller_model = find_model(opt.mechanism);
  check_simulate_options(opt);
  const auto shared = parse_assignments(opt.param, "--param");
  set_parameters(*plant, shared, "--param");
  set_parameters(*controller_model, shared, "--param");
  set_parameters(*plant, parse_assignments(opt.plant_param, "--plant-param"), "--plant-param");
  plant->balance();  // balanced mechanisms: the unknowns follow the parameters just set
  controller_model->balance();

  const TrajectoryChoice ref = make_trajectory(*plant, parse_trajectory_spec(*plant, opt.trajectory));
  auto controller = make_controller(opt, *controller_model);
  RunRecording rec(*plant, ref, std::string(plant->name()) + " (" + opt.controller + ")", opt.duration, opt.dt,
                   opt.csv);
  const RunOutcome run = run_simulation(*plant, simulation_options(opt), controller.get(), ref, rec);
  Json out = summary_json(opt, *plant, controller != nullptr, ref, rec, run);
  write_outputs(opt, *plant, ref, rec, out);
  return out;
}

}  // namespace mechgen::tools
