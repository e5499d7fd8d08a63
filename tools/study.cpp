// study.cpp — see study.hpp.
#include "tools/study.hpp"

#include "runtime/registry.hpp"
#include "runtime/trajectory.hpp"

#include <algorithm>
#include <chrono>
#include <memory>
#include <stdexcept>

namespace mechgen::tools {

using runtime::Circle;
using runtime::Integrator;
using runtime::Model;
using runtime::ModelSlidingMode;
using runtime::Sample;
using runtime::SimulationOptions;
using runtime::SimulationStats;
using runtime::Simulator;
using runtime::TimeShifted;
using runtime::TrackingSeries;

namespace {

std::unique_ptr<Model> model_named(const std::string& name) {
  auto m = runtime::make_model(name);
  if (!m) throw std::runtime_error("mechanism '" + name + "' is not built in");
  return m;
}


}  // namespace

std::vector<std::pair<std::string, double>> balanced_counter_masses(double mP) {
  auto balanced = model_named("five_bar_balanced");
  balanced->set_parameter("mP", mP);
  balanced->balance();
  std::vector<std::pair<std::string, double>> out;
  for (std::string_view name : balanced->balance_unknowns())
    out.emplace_back(std::string(name), balanced->parameter(name));
  return out;
}

namespace {

struct CaseSpec {
  const char *name, *slug, *plant, *model;
  bool counter_masses_for_0kg;
};

// One case: the run to t_step, the payload step in the plant, the run from there to the end.
StudyCase run_case(const CaseSpec& spec, const StudyOptions& options,
                   const std::vector<std::pair<std::string, double>>& L0) {
  auto plant = model_named(spec.plant);
  auto model = model_named(spec.model);
  for (Model* m : {plant.get(), model.get()}) {
    m->set_parameter("mP", 0.0);
    if (spec.counter_masses_for_0kg)
      for (const auto& [name, value] : L0) m->set_parameter(name, value);
    m->balance();  // five_bar_balanced: for mP = 0; the others: nothing to do
  }

  StudyCase c{spec.name, spec.slug, spec.plant, spec.model, TrackingSeries(spec.name, *plant), {}, 0};
  // The mechsim default circle for the five-bar family: (0, 0.3), r 5 cm, 1 Hz.
  const int ni = plant->n_independent();
  Eigen::VectorXd rest(ni);
  for (int i = 0; i < ni; ++i)
    rest(i) = plant->assembly_guess()[static_cast<std::size_t>(
        plant->independent_indices()[static_cast<std::size_t>(i)])];
  const Circle circle(rest, 0, 1, 0.0, 0.3, 0.05, 1.0);
  const TimeShifted after_step(circle, options.t_step);
  ModelSlidingMode smc(*model, options.gains);

  SimulationOptions sopt;
  sopt.integrator = Integrator::rk4;
  sopt.dt = options.dt;
  sopt.control_period = options.control_period;
  Eigen::VectorXd q0(ni), qd0(ni), qdd0(ni);
  circle.evaluate(0.0, q0, qd0, qdd0);
  q0(0) += 0.01;  // 1 cm off the circle

  const auto start = std::chrono::steady_clock::now();
  const double close = 1e-9 * options.dt;
  Eigen::VectorXd q_end, qd_end;  // the first run's end state (every coordinate)
  {
    sopt.duration = options.t_step;
    Simulator sim(*plant, sopt);
    sim.set_initial_state(q0, qd0);
    c.stats = sim.run(&smc, &circle, [&](const Sample& s) {
      if (s.t < options.t_step - close) c.series.add(s);
      q_end = s.q;
      qd_end = s.qd;
    });
  }

  // The payload arrives: the plant changes, the controller's model does not.
  plant->set_parameter("mP", options.payload);
  plant->balance();  // re-balanced case: the counter-masses follow the payload

  // Continue from the end state (its full q selects the assembly mode), the reference shifted.
  {
    sopt.duration = options.duration - options.t_step;
    Simulator sim(*plant, sopt);
    Eigen::VectorXd qi(ni), qdi(ni);
    for (int i = 0; i < ni; ++i) {
      qi(i) = q_end(plant->independent_indices()[static_cast<std::size_t>(i)]);
      qdi(i) = qd_end(plant->independent_indices()[static_cast<std::size_t>(i)]);
    }
    sim.set_initial_state(qi, qdi, &q_end);
    const SimulationStats s2 =
        sim.run(&smc, &after_step, [&](const Sample& s) { c.series.add(s, options.t_step); });
    c.stats.steps += s2.steps;
    c.stats.rejected_steps += s2.rejected_steps;
    c.stats.evaluations += s2.evaluations;
    c.stats.control_updates += s2.control_updates;
    c.stats.max_constraint_residual = std::max(c.stats.max_constraint_residual, s2.max_constraint_residual);
  }
  c.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return c;
}

}  // namespace

std::vector<StudyCase> run_balancing_study(const StudyOptions& options) {
  if (!(options.t_step > 0) || !(options.duration > options.t_step))
    throw std::invalid_argument("the study needs 0 < t_step < duration");
  const CaseSpec specs[] = {
      {"unbalanced", "unbalanced", "five_bar", "five_bar", false},
      {"balanced for 0 kg", "balanced_0kg", "five_bar_counter_masses", "five_bar_counter_masses", true},
      {"re-balanced at the step", "rebalanced", "five_bar_balanced", "five_bar_balanced", false},
  };
  const auto L0 = balanced_counter_masses(0.0);
  std::vector<StudyCase> cases;
  for (const CaseSpec& spec : specs) cases.push_back(run_case(spec, options, L0));
  return cases;
}

}  // namespace mechgen::tools
