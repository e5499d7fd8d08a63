// simulation.cpp — see simulation.hpp.
#include "runtime/simulation.hpp"

#include "runtime/singularity.hpp"

#include <boost/numeric/odeint.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <span>
#include <stdexcept>
#include <string>

namespace mechgen::runtime {

namespace odeint = boost::numeric::odeint;
using State = std::vector<double>;

namespace {

// A projection that failed: at a singular posture by type (SingularPosture), else as it failed.
[[noreturn]] void projection_failed(const char* what, const AssemblyResult& r) {
  if (r.status == AssemblyStatus::singular) throw SingularPosture(what + r.reason);
  throw std::runtime_error(what + r.reason);
}

}  // namespace

Simulator::Simulator(const Model& plant, const SimulationOptions& options)
    : plant_(plant), options_(options), ni_(plant.n_independent()),
      independent_(std::make_unique<bool[]>(static_cast<std::size_t>(plant.n_coordinates()))),
      aws_(plant), ws_(plant) {
  if (!(options_.duration > 0) || !std::isfinite(options_.duration))
    throw std::invalid_argument("duration must be positive and finite");
  if (!(options_.dt > 0) || !std::isfinite(options_.dt))
    throw std::invalid_argument("dt must be positive and finite");
  if (options_.control_period == 0) options_.control_period = options_.dt;
  if (!(options_.control_period > 0) || !std::isfinite(options_.control_period))
    throw std::invalid_argument("the control period must be positive and finite");
  if (!(options_.abs_tol > 0) || !(options_.rel_tol >= 0))
    throw std::invalid_argument("integrator tolerances must be positive");
  const int n = plant.n_coordinates();
  for (int k = 0; k < n; ++k) independent_[static_cast<std::size_t>(k)] = false;
  for (int i : plant.independent_indices()) independent_[static_cast<std::size_t>(i)] = true;
  Mr_.resize(ni_, ni_);
  q_.resize(n);
  q_from_.resize(n);
  for (int k = 0; k < n; ++k) q_(k) = plant.assembly_guess()[static_cast<std::size_t>(k)];
  qd_ = Eigen::VectorXd::Zero(n);
  qdd_ = Eigen::VectorXd::Zero(n);
  u_ = Eigen::VectorXd::Zero(plant.n_actuators());
  q_ref_ = qd_ref_ = qdd_ref_ = Eigen::VectorXd::Zero(ni_);
  x_.assign(static_cast<std::size_t>(2 * ni_ + 1), 0.0);
  projected_.assign(static_cast<std::size_t>(2 * ni_), 0.0);
}

void Simulator::project(const State& x) {
  if (projected_valid_ && std::equal(projected_.begin(), projected_.end(), x.begin())) return;
  projected_valid_ = false;  // until this projection succeeds
  const auto idx = plant_.independent_indices();
  q_from_ = q_;  // the last posture: the path to the new q# starts there, in its mode
  for (int i = 0; i < ni_; ++i) {
    q_(idx[static_cast<std::size_t>(i)]) = x[static_cast<std::size_t>(i)];
    qd_(idx[static_cast<std::size_t>(i)]) = x[static_cast<std::size_t>(ni_ + i)];
  }
  if (plant_.n_constraints() > 0) {
    const std::span<const bool> held(independent_.get(), static_cast<std::size_t>(plant_.n_coordinates()));
    const AssemblyResult r = assemble_from(plant_, aws_, q_, held, q_from_, options_.assembly_tolerance);
    if (!r.ok) projection_failed("coordinate projection failed: ", r);
    stats_.max_constraint_residual = std::max(stats_.max_constraint_residual, r.residual);
    const AssemblyResult rr = complete_rates(plant_, aws_, q_, qd_, held);
    if (!rr.ok) projection_failed("rate completion failed: ", rr);
  }
  std::copy(x.begin(), x.begin() + 2 * ni_, projected_.begin());
  projected_valid_ = true;
}

void Simulator::control(double t) {
  trajectory_->evaluate(t, q_ref_, qd_ref_, qdd_ref_);
  if (!controller_->compute(q_, qd_, q_ref_, qd_ref_, qdd_ref_, u_))
    throw std::runtime_error("the controller failed at t = " + std::to_string(t));
  ++stats_.control_updates;
}

void Simulator::derivative(const State& x, State& dxdt, double t) {
  ++stats_.evaluations;
  project(x);
  if (options_.continuous_control && controller_) control(t);
  if (!forward_dynamics(plant_, ws_, q_, qd_, u_, qdd_))
    throw std::runtime_error("the reduced mass matrix M# is not positive definite");
  const auto idx = plant_.independent_indices();
  double power = 0;  // g#^T q#'
  for (int i = 0; i < ni_; ++i) {
    const double rate = x[static_cast<std::size_t>(ni_ + i)];
    dxdt[static_cast<std::size_t>(i)] = rate;
    dxdt[static_cast<std::size_t>(ni_ + i)] = qdd_(idx[static_cast<std::size_t>(i)]);
    power += ws_.gr(i) * rate;
  }
  dxdt[static_cast<std::size_t>(2 * ni_)] = power;
}

void Simulator::set_initial_state(const Eigen::Ref<const Eigen::VectorXd>& q_independent,
                                  const Eigen::Ref<const Eigen::VectorXd>& qd_independent,
                                  const Eigen::VectorXd* q_guess) {
  if (q_independent.size() != ni_ || qd_independent.size() != ni_)
    throw std::invalid_argument("initial q# and q#' must have n_independent entries");
  if (q_guess) {
    if (q_guess->size() != q_.size()) throw std::invalid_argument("q_guess must hold every coordinate");
    q_ = *q_guess;
  } else {
    for (Eigen::Index k = 0; k < q_.size(); ++k)
      q_(k) = plant_.assembly_guess()[static_cast<std::size_t>(k)];
  }
  for (int i = 0; i < ni_; ++i) {
    x_[static_cast<std::size_t>(i)] = q_independent(i);
    x_[static_cast<std::size_t>(ni_ + i)] = qd_independent(i);
  }
  x_[static_cast<std::size_t>(2 * ni_)] = 0.0;
  projected_valid_ = false;  // q_ was reset to the guess
  project(x_);
}

void Simulator::observe(double t, const Trajectory* trajectory,
                        const std::function<void(const Sample&)>& observer) {
  if (!observer) return;
  project(x_);
  if (options_.continuous_control && controller_) control(t);  // the u of this instant
  if (trajectory) trajectory->evaluate(t, q_ref_, qd_ref_, qdd_ref_);
  plant_.reduced_mass_matrix(q_.data(), Mr_.data());
  double kinetic = 0;
  const auto idx = plant_.independent_indices();
  for (int i = 0; i < ni_; ++i)
    for (int j = 0; j < ni_; ++j)
      kinetic += 0.5 * qd_(idx[static_cast<std::size_t>(i)]) * Mr_(i, j) * qd_(idx[static_cast<std::size_t>(j)]);
  observer(Sample{t, q_, qd_, u_, q_ref_, qd_ref_, kinetic, x_[static_cast<std::size_t>(2 * ni_)]});
}

namespace {

// Refuses, before the first step, a run that asks for more events than runtime/work_bound.hpp
// allows (counted in double: the long counters below could not hold 1e300).
void check_work(const RunEvents& e) {
  if (within_work_bound(e)) return;
  char text[200];
  std::snprintf(text, sizeof text,
                "the run asks for %.3g samples (duration / dt) and %.3g control updates (duration / "
                "control period); at most %.3g of each",
                e.samples, e.control_updates, max_run_events);
  throw std::invalid_argument(text);
}

// RK4 from t to t_next in equal steps of at most dt.
template <class Stepper, class System>
void advance_rk4(Stepper& rk4, System& system, State& x, double t, double t_next, double dt, long& steps) {
  const long n = std::max(1L, static_cast<long>(std::ceil((t_next - t) / dt - 1e-9)));
  const double h = (t_next - t) / static_cast<double>(n);
  for (long k = 0; k < n; ++k) {
    rk4.do_step(system, x, t + static_cast<double>(k) * h, h);
    ++steps;
  }
}

// DP5 from t to exactly t_next; `h` carries the step size from one interval to the next. At most
// `budget` attempted steps in the whole run, and no rejected step below 1e-14 max(1, t).
template <class Stepper, class System>
void advance_dp5(Stepper& dp5, System& system, State& x, double t, double t_next, double& h_adaptive,
                 SimulationStats& stats, double budget) {
  double tt = t;
  while (t_next - tt > 1e-15 * std::max(1.0, std::abs(t_next))) {
    if (static_cast<double>(stats.steps + stats.rejected_steps) >= budget) {
      char text[160];
      std::snprintf(text, sizeof text, "the DP5 integrator took %.3g steps by t = %.6g: the tolerance asks "
                    "for steps too short for this motion", budget, tt);
      throw std::runtime_error(text);
    }
    const bool clamped = h_adaptive >= t_next - tt;
    double h = clamped ? t_next - tt : h_adaptive;
    const double t_before = tt;
    if (dp5.try_step(system, x, tt, h) == odeint::success) {
      ++stats.steps;
      if (clamped) tt = t_next;            // exactly on the event
      if (!clamped || h > h_adaptive) h_adaptive = h;
    } else {
      ++stats.rejected_steps;
      h_adaptive = h;
      if (!(h > 1e-14 * std::max(1.0, t_before)))
        throw std::runtime_error("the DP5 step size underflowed at t = " + std::to_string(tt));
    }
  }
}

}  // namespace

SimulationStats Simulator::run(Controller* controller, const Trajectory* trajectory,
                               const std::function<void(const Sample&)>& observer) {
  if (controller && !trajectory) throw std::invalid_argument("a controller needs a trajectory");
  if (trajectory && trajectory->size() != ni_)
    throw std::invalid_argument("the trajectory must have n_independent entries");
  const double T = options_.duration, dt = options_.dt, Tc = options_.control_period;
  const bool sampled = controller && !options_.continuous_control;
  const RunEvents events = run_events(T, dt, sampled ? Tc : 0.0);
  check_work(events);
  const double dp5_budget = options_.max_adaptive_steps + events.samples + events.control_updates + 1;
  stats_ = SimulationStats{};
  controller_ = controller;
  trajectory_ = trajectory;
  q_ref_.setZero();
  qd_ref_.setZero();
  qdd_ref_.setZero();
  u_.setZero();

  // Event times by index (no accumulated rounding): samples i dt, controls j Tc, and T.
  const long n_samples = std::max(1L, static_cast<long>(std::ceil(T / dt - 1e-9)));
  long i_sample = 0, j_control = 0;  // the next sample and control events
  auto sample_time = [&](long i) { return std::min(T, static_cast<double>(i) * dt); };
  auto control_time = [&](long j) { return std::min(T, static_cast<double>(j) * Tc); };

  auto system = [this](const State& x, State& dxdt, double t) { derivative(x, dxdt, t); };
  odeint::runge_kutta4<State> rk4;
  auto dp5 = odeint::make_controlled(options_.abs_tol, options_.rel_tol, odeint::runge_kutta_dopri5<State>());
  double h_adaptive = dt;

  double t = 0;
  while (true) {
    const double close = 1e-9 * dt;  // events this close are one
    const bool control_now = (sampled && t < T && control_time(j_control) <= t + close) ||
                             (controller && options_.continuous_control && t == 0);
    if (control_now) {
      project(x_);
      control(t);
      ++j_control;
      dp5.reset();  // u changed: the FSAL derivative is stale
    }
    if (i_sample <= n_samples && sample_time(i_sample) <= t + close) {
      observe(t, trajectory, observer);
      ++i_sample;
    }
    if (t >= T) break;
    double t_next = sample_time(i_sample);
    if (sampled) t_next = std::min(t_next, control_time(j_control));
    if (t_next <= t) t_next = std::min(T, t + dt);  // guard: always advance
    if (options_.integrator == Integrator::rk4)
      advance_rk4(rk4, system, x_, t, t_next, dt, stats_.steps);
    else
      advance_dp5(dp5, system, x_, t, t_next, h_adaptive, stats_, dp5_budget);
    t = t_next;
    for (double xi : x_)
      if (!std::isfinite(xi)) throw std::runtime_error("the state is not finite at t = " + std::to_string(t));
  }
  controller_ = nullptr;
  trajectory_ = nullptr;
  return stats_;
}

}  // namespace mechgen::runtime
