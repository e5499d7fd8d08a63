// simulation.hpp — time integration of a Model under a held control (docs/method.md §1.7, §1.6, §5).
//
// State x = [q#; q#'; W]: the independent coordinates and rates, and W = integral of g#^T q#' dt,
// the work done against gravity (so that T + W is conserved in free motion: an energy check that
// needs no closed form of Ep). Every evaluation of x' (coordinate projection):
//   q   the assembly solve phi(q) = 0 with q# held, by continuation from the previous q in its
//       modes (assemble_from, tolerance `assembly_tolerance`; one mode per loop, each block of
//       A_free): a stage that would change any loop's mode (a step across a singular posture,
//       two loops at once included) fails the projection and stops the run, naming the loop;
//   q'  complete_rates: A q' = 0 with q#' held;
//   q#'' forward_dynamics: M# q#'' = Q u - v# - g#;
//   x'  = [q#'; q#''; g#^T q#'].
// Only q# and q#' are integrated, so the loops close to the assembly tolerance at every stage
// instead of drifting (no Baumgarte terms).
//
// Integrators (Boost.Odeint): fixed-step RK4 (step dt), or Dormand-Prince 5(4) in a controlled
// stepper (runge_kutta_dopri5, error control abs_tol / rel_tol, FSAL). Both stop exactly at every
// sample time (multiples of dt) and at every control time (multiples of control_period), where
// the controller is called and its u held until the next control time (zero-order hold: the
// controller runs at its own rate, never at integrator stages). After a new u the DP5 stepper's
// FSAL derivative is discarded (u is discontinuous there). With continuous_control the law is
// evaluated at every stage instead (then the exact-model tracking error is the integrator's only).
//
// A projection is skipped when [q#; q#'] equals the last one projected (the first RK stage after a
// sample or control event, which project the same state): four projections per RK4 step.
//
// Allocation: none per evaluation or step; the workspaces are sized in the constructor. Odeint's
// steppers size their std::vector stages once, on the first step of run(). The failure paths
// (assembly or dynamics failing: std::runtime_error) build strings.
#pragma once

#include "runtime/assembly.hpp"
#include "runtime/control.hpp"
#include "runtime/dynamics.hpp"
#include "runtime/model.hpp"
#include "runtime/trajectory.hpp"
#include "runtime/work_bound.hpp"

#include <Eigen/Core>

#include <functional>
#include <memory>
#include <vector>

namespace mechgen::runtime {

enum class Integrator { rk4, dopri5 };

struct SimulationOptions {
  Integrator integrator = Integrator::rk4;
  double duration = 1.0;
  double dt = 1e-3;              // RK4 step; the sample interval (both integrators)
  double control_period = 0.0;   // zero-order hold; 0: dt
  // The controller in every evaluation of x' instead (the continuous-time law, as the analysis of
  // docs/method.md §5 assumes): for verification, not a sampled controller. control_period is then unused.
  bool continuous_control = false;
  double abs_tol = 1e-10;        // DP5
  double rel_tol = 1e-10;        // DP5
  double assembly_tolerance = 1e-13;
  // DP5: the most steps (accepted and rejected) beyond one per sample and control time; run()
  // throws past it (runtime/work_bound.hpp).
  double max_adaptive_steps = max_run_events;
};

// What the observer sees at t = 0, at every sample time and at the end (references into the
// simulator: valid during the call).
struct Sample {
  double t;
  const Eigen::VectorXd& q;        // all coordinates
  const Eigen::VectorXd& qd;       // all coordinates
  const Eigen::VectorXd& u;        // the effort held at t
  const Eigen::VectorXd& q_ref;    // q#_d(t) (zero without a trajectory)
  const Eigen::VectorXd& qd_ref;   // q#_d'(t)
  double kinetic_energy;           // T = 1/2 q#'^T M# q#'
  double gravity_work;             // W = integral of g#^T q#' dt from t = 0 (= Ep(t) - Ep(0))
};

struct SimulationStats {
  long steps = 0;             // accepted integrator steps
  long rejected_steps = 0;    // DP5 only
  long evaluations = 0;       // of x'
  long control_updates = 0;
  double max_constraint_residual = 0;  // max |phi(q)| over every evaluation
};

class Simulator {
 public:
  Simulator(const Model& plant, const SimulationOptions& options);

  // The initial state from q# and q#' (the other coordinates reached by continuation from
  // `q_guess`, by default the plant's assembly guess, in its assembly mode: assemble_from). Throws
  // std::runtime_error when the loops cannot be closed there that way.
  void set_initial_state(const Eigen::Ref<const Eigen::VectorXd>& q_independent,
                         const Eigen::Ref<const Eigen::VectorXd>& qd_independent,
                         const Eigen::VectorXd* q_guess = nullptr);

  // Integrates over [0, duration] (time restarts at 0) from the current state (set_initial_state,
  // or where the last run ended). controller == nullptr: u = 0 (free motion); trajectory may be
  // nullptr only then. The observer (optional) sees every sample. Throws std::invalid_argument
  // before the first step when the run asks for more than max_run_events samples or control
  // updates (runtime/work_bound.hpp), and std::runtime_error when the assembly, the dynamics or
  // the controller fail, DP5 exceeds its bounds, or the state stops being finite; a projection
  // that fails at a singular posture (AssemblyStatus::singular) throws its subclass SingularPosture
  // (runtime/singularity.hpp), here and in set_initial_state.
  SimulationStats run(Controller* controller, const Trajectory* trajectory,
                      const std::function<void(const Sample&)>& observer = {});

  // x' = f(x) with the held u, in Odeint's form (public for tests).
  void derivative(const std::vector<double>& x, std::vector<double>& dxdt, double t);

  const SimulationOptions& options() const noexcept { return options_; }

 private:
  void project(const std::vector<double>& x);  // q_, qd_ from x (see the header comment)
  void control(double t);  // u_ from the controller at the projected state
  void observe(double t, const Trajectory* trajectory, const std::function<void(const Sample&)>& observer);

  const Model& plant_;
  SimulationOptions options_;
  int ni_;
  std::unique_ptr<bool[]> independent_;
  AssemblyWorkspace aws_;
  Workspace ws_;
  RowMatrix Mr_;                              // M# at samples
  Eigen::VectorXd q_, qd_, qdd_, u_, q_ref_, qd_ref_, qdd_ref_;
  std::vector<double> x_;
  std::vector<double> projected_;  // the [q#; q#'] that q_, qd_ were last projected from
  bool projected_valid_ = false;
  Eigen::VectorXd q_from_;         // the posture a projection starts from (assemble_from)
  Controller* controller_ = nullptr;       // during run()
  const Trajectory* trajectory_ = nullptr;
  SimulationStats stats_;
};

}  // namespace mechgen::runtime
