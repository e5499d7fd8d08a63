// simulation_test — runtime/simulation in closed and open loop:
//   * free motion under gravity (no input) conserves E = T + Ep, with Ep in closed form from the
//     bodies' heights (rr; the five-bar's two rr legs and its effector), and also T + W with W the
//     simulator's integrated work of g# (independent of any closed form): DP5 at 1e-12;
//   * the five-bar's loops stay closed (max |phi| <= 1e-13, the assembly tolerance, over every
//     evaluation);
//   * computed torque with the exact model tracks the effector circle to 4e-10 m (RK4) and 2e-13 m
//     (DP5) (continuous law; a
//     consistency check: the plant is the controller's own model);
//   * the model-based sliding mode with a boundary layer and +-20 % mass errors in its model brings
//     the five-bar's s# into the layer and keeps it there (sampled, zero-order hold at 1 kHz);
//   * the zero-order hold: the controller runs at its rate, not at the integrator's stages.
#include "runtime/control.hpp"
#include "runtime/registry.hpp"
#include "runtime/simulation.hpp"
#include "runtime/trajectory.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

namespace {

using mechgen::runtime::Model;
using Eigen::VectorXd;


// Ep of an rr arm (joint at height 0, relative angles t1, t2): the paper's (37).
double rr_potential(const Model& m, double t1, double t2) {
  const double g = m.parameter("g");
  return g * (m.parameter("m1") * m.parameter("lg1") * std::sin(t1) +
              m.parameter("m2") * (m.parameter("l1") * std::sin(t1) + m.parameter("lg2") * std::sin(t1 + t2)));
}

struct EnergyRecord {
  double max_drift_closed_form = 0;  // max |E(t) - E(0)|, E = T + Ep
  double max_drift_work = 0;         // max |T + W - T(0)|
  double max_kinetic = 0;
};

// What the simulator's projection guarantees of the loops: SimulationOptions::assembly_tolerance.
constexpr double kAssemblyTolerance = 1e-13;

template <class Potential>
EnergyRecord free_motion(const Model& model, const VectorXd& q0, const VectorXd& qd0, double duration,
                         Potential potential, mechgen::runtime::SimulationStats& stats) {
  mechgen::runtime::SimulationOptions opt;
  opt.integrator = mechgen::runtime::Integrator::dopri5;
  opt.duration = duration;
  opt.dt = 1e-2;
  opt.abs_tol = opt.rel_tol = 1e-12;
  mechgen::runtime::Simulator sim(model, opt);
  sim.set_initial_state(q0, qd0);
  EnergyRecord rec;
  double e0 = 0, t0 = 0;
  bool first = true;
  stats = sim.run(nullptr, nullptr, [&](const mechgen::runtime::Sample& s) {
    const double e = s.kinetic_energy + potential(s.q);
    if (first) e0 = e, t0 = s.kinetic_energy, first = false;
    rec.max_drift_closed_form = std::max(rec.max_drift_closed_form, std::abs(e - e0));
    rec.max_drift_work = std::max(rec.max_drift_work, std::abs(s.kinetic_energy + s.gravity_work - t0));
    rec.max_kinetic = std::max(rec.max_kinetic, s.kinetic_energy);
  });
  return rec;
}

// What these energy tests cannot see (each is checked elsewhere):
//   * a force that does no work changes neither T nor W: the gyroscopic w x I w (identically 0 in
//     the plane, and w . (w x I w) = 0 in space), the centripetal pull on a link turning about a
//     fixed joint, any velocity term perpendicular to q'. work_free_terms_test checks them
//     against hand formulas; exam_paper_rr the whole v exactly; mujoco_rr_test and
//     mujoco_five_bar_test against MuJoCo's bias forces and motion.
//   * a wrong mass or inertia that M and v follow alike: T is the kernels' own q#'^T M# q#' / 2,
//     and the wrong energy is conserved (exam_paper_rr, exam_paper_five_bar, the MuJoCo tests).
//   * T + W: W is the simulator's own integral of g#, a consistency check; the closed-form Ep is
//     the independent one (and sees a wrong g#).
// Relative drift: against the largest kinetic energy of the motion (the energy that moves between
// T and Ep; E itself depends on the arbitrary datum of Ep). Bounds: about 100 times the drift
// measured (printed) with DP5 at 1e-12; a mass or an inertia the kernels and the closed form
// disagree on drifts by 1e-3 of max T or more. The loops: the simulator's projection closes them
// to its assembly tolerance (measured 1.1e-16).
TEST(FreeMotion, RrConservesEnergy) {
  auto model = mechgen::runtime::make_model("rr");
  mechgen::runtime::SimulationStats stats;
  const VectorXd q0 = (VectorXd(2) << 0.3, -0.7).finished();
  const EnergyRecord rec = free_motion(*model, q0, VectorXd::Zero(2), 2.0, [&](const VectorXd& q) {
    return rr_potential(*model, q(0), q(1));
  }, stats);
  ASSERT_GT(rec.max_kinetic, 0.1);  // it really moves
  EXPECT_LE(rec.max_drift_closed_form / rec.max_kinetic, 1e-10);  // measured 9.8e-13
  EXPECT_LE(rec.max_drift_work / rec.max_kinetic, 1e-10);         // measured 9.0e-13
  std::printf("rr: drift %.3g (closed form), %.3g (work), steps %ld\n",
              rec.max_drift_closed_form / rec.max_kinetic, rec.max_drift_work / rec.max_kinetic, stats.steps);
}

// Ep of an rr leg with counter-masses M1 on link 1 at L1 and M2 on link 2 at L2: the paper's (56).
double leg_potential(const Model& m, double t1, double t2, const char* M1, const char* L1,
                     const char* M2, const char* L2) {
  const double g = m.parameter("g"), mM1 = m.parameter(M1), mM2 = m.parameter(M2);
  return g * ((mM1 * m.parameter(L1) + m.parameter("m1") * m.parameter("lg1") + (mM2 + m.parameter("m2")) * m.parameter("l1")) *
                  std::sin(t1) +
              (mM2 * m.parameter(L2) + m.parameter("m2") * m.parameter("lg2")) * std::sin(t1 + t2));
}

// The unbalanced five-bar falls into a leg singularity within 0.3 s from rest (its lowest posture,
// legs stretched, is singular: mujoco_five_bar_test), so it is checked over 0.25 s; the 2 s run is
// the five_bar_balanced (its kernels are balanced symbolically: g# = 0 for any parameters, Ep
// constant), thrown with an initial velocity: the closed chain's inertial (v#) terms over 2 s.
TEST(FreeMotion, FiveBarConservesEnergyAndKeepsItsLoopsClosed) {
  auto model = mechgen::runtime::make_model("five_bar");
  model->set_parameter("mP", 0.3);  // an effector mass, so that the coupling carries load
  const double mP = model->parameter("mP"), g = model->parameter("g");
  // q = [x, y, th11, th12, th21, th22]: two rr legs (relative angles) at height 0, and P at y.
  auto potential = [&](const VectorXd& q) {
    return rr_potential(*model, q(2), q(3)) + rr_potential(*model, q(4), q(5)) + mP * g * q(1);
  };
  mechgen::runtime::SimulationStats stats;
  const VectorXd q0 = (VectorXd(2) << 0.02, 0.3).finished();
  const EnergyRecord rec = free_motion(*model, q0, VectorXd::Zero(2), 0.25, potential, stats);
  ASSERT_GT(rec.max_kinetic, 0.1);  // it really moves
  EXPECT_LE(rec.max_drift_closed_form / rec.max_kinetic, 1e-10);  // measured 1.4e-12
  EXPECT_LE(rec.max_drift_work / rec.max_kinetic, 1e-10);         // measured 1.2e-12
  EXPECT_LE(stats.max_constraint_residual, kAssemblyTolerance);
  std::printf("five_bar 0.25 s: T max %.3g J, drift %.3g (closed form), %.3g (work), max |phi| %.3g, steps %ld\n",
              rec.max_kinetic, rec.max_drift_closed_form / rec.max_kinetic,
              rec.max_drift_work / rec.max_kinetic, stats.max_constraint_residual, stats.steps);
}

TEST(FreeMotion, FiveBarBalancedOverTwoSeconds) {
  auto model = mechgen::runtime::make_model("five_bar_balanced");
  model->set_parameter("mP", 0.3);
  model->balance();  // the counter-mass positions in Params follow (the kernels' already do)
  const double mP = model->parameter("mP"), g = model->parameter("g");
  auto potential = [&](const VectorXd& q) {
    return leg_potential(*model, q(2), q(3), "M11", "L11", "M12", "L12") +
           leg_potential(*model, q(4), q(5), "M21", "L21", "M22", "L22") + mP * g * q(1);
  };
  mechgen::runtime::SimulationStats stats;
  const VectorXd q0 = (VectorXd(2) << 0.02, 0.28).finished();
  const VectorXd qd0 = (VectorXd(2) << 0.08, -0.05).finished();
  double x_min = 1, x_max = -1, y_min = 1, y_max = -1;
  const EnergyRecord rec = free_motion(*model, q0, qd0, 2.0, [&](const VectorXd& q) {
    x_min = std::min(x_min, q(0)), x_max = std::max(x_max, q(0));
    y_min = std::min(y_min, q(1)), y_max = std::max(y_max, q(1));
    return potential(q);
  }, stats);
  EXPECT_GT(x_max - x_min, 0.05);  // it really moves
  EXPECT_LE(rec.max_drift_closed_form / rec.max_kinetic, 1e-12);  // measured 1.2e-14
  EXPECT_LE(rec.max_drift_work / rec.max_kinetic, 1e-12);         // measured 7.6e-15
  EXPECT_LE(stats.max_constraint_residual, kAssemblyTolerance);
  std::printf("five_bar_balanced 2 s: x in [%.3f, %.3f], y in [%.3f, %.3f], T max %.3g J, drift %.3g "
              "(closed form), %.3g (work), max |phi| %.3g, steps %ld\n",
              x_min, x_max, y_min, y_max, rec.max_kinetic, rec.max_drift_closed_form / rec.max_kinetic,
              rec.max_drift_work / rec.max_kinetic, stats.max_constraint_residual, stats.steps);
}

// The default task: the effector on a 5 cm circle at 1 Hz about (0, 0.3).
mechgen::runtime::Circle effector_circle() {
  return mechgen::runtime::Circle(VectorXd::Zero(2), 0, 1, 0.0, 0.3, 0.05, 1.0);
}

double planar_error(const mechgen::runtime::Sample& s) {
  return std::hypot(s.q_ref(0) - s.q(0), s.q_ref(1) - s.q(1));
}

// Consistency check: the plant and the controller's model are the same kernels, so exact tracking
// shows that computed torque inverts the model the simulator integrates (and how well DP5 and RK4
// integrate it), not that the model is right. Independent checks: the model by
// five_bar_dynamics_test (the open tree with multipliers, computed torque's law on its reference
// included) and mujoco_five_bar_test; the law's error dynamics by control_test.
TEST(ClosedLoop, ComputedTorqueWithTheExactModelTracksTheCircle) {
  auto model = mechgen::runtime::make_model("five_bar");
  model->set_parameter("mP", 0.3);
  auto controller_model = mechgen::runtime::make_model("five_bar");
  controller_model->set_parameter("mP", 0.3);
  const auto circle = effector_circle();
  for (auto integrator : {mechgen::runtime::Integrator::rk4, mechgen::runtime::Integrator::dopri5}) {
    mechgen::runtime::SimulationOptions opt;
    opt.integrator = integrator;
    opt.duration = 2.0;
    opt.dt = 1e-3;
    opt.continuous_control = true;  // the law itself: no hold error
    mechgen::runtime::Simulator sim(*model, opt);
    VectorXd q(2), qd(2), qdd(2);
    circle.evaluate(0, q, qd, qdd);
    sim.set_initial_state(q, qd);
    mechgen::runtime::ComputedTorque ctc(*controller_model);
    double max_error = 0;
    const auto stats = sim.run(&ctc, &circle, [&](const mechgen::runtime::Sample& s) {
      max_error = std::max(max_error, planar_error(s));
    });
    // About 100 times what each integrator measures (printed): RK4's error at 1 ms (3.6e-12 m),
    // DP5's at its default tolerance (1.9e-15 m).
    const bool rk4 = integrator == mechgen::runtime::Integrator::rk4;
    EXPECT_LE(max_error, rk4 ? 4e-10 : 2e-13);
    EXPECT_LE(stats.max_constraint_residual, kAssemblyTolerance);
    std::printf("ctc exact (%s): max error %.3g m\n", rk4 ? "rk4" : "dp5", max_error);
  }
}

TEST(ClosedLoop, SlidingModeWithMassErrorsStaysInItsBoundaryLayer) {
  auto plant = mechgen::runtime::make_model("five_bar");
  plant->set_parameter("mP", 0.3);
  auto wrong = mechgen::runtime::make_model("five_bar");  // +-20 % on every mass and inertia
  wrong->set_parameter("mP", 0.3 * 1.2);
  wrong->set_parameter("m1", plant->parameter("m1") * 1.2);
  wrong->set_parameter("m2", plant->parameter("m2") * 0.8);
  wrong->set_parameter("Jz1", plant->parameter("Jz1") * 0.8);
  wrong->set_parameter("Jz2", plant->parameter("Jz2") * 1.2);

  mechgen::runtime::ControlGains gains;
  gains.lambda = 10;
  gains.k = 10;               // above the acceleration the model errors cause (a few m/s^2)
  gains.boundary_layer = 0.05;
  mechgen::runtime::ModelSlidingMode smc(*wrong, gains);
  const auto circle = effector_circle();
  mechgen::runtime::SimulationOptions opt;
  opt.duration = 3.0;
  opt.dt = 1e-3;
  opt.control_period = 1e-3;  // 1 kHz, zero-order hold
  mechgen::runtime::Simulator sim(*plant, opt);
  VectorXd q(2), qd(2), qdd(2);
  circle.evaluate(0, q, qd, qdd);
  q(0) += 0.01;  // 1 cm off the circle, at rest: |s#| starts near 0.4 m/s
  sim.set_initial_state(q, VectorXd::Zero(2));
  double t_in = -1, max_s_after = 0, max_e_after = 0, s0 = 0;
  sim.run(&smc, &circle, [&](const mechgen::runtime::Sample& s) {
    double smax = 0;
    for (int i = 0; i < 2; ++i)
      smax = std::max(smax, std::abs((s.qd_ref(i) - s.qd(i)) + gains.lambda * (s.q_ref(i) - s.q(i))));
    if (s.t == 0) s0 = smax;
    if (t_in < 0 && smax <= gains.boundary_layer) t_in = s.t;
    if (t_in >= 0) max_s_after = std::max(max_s_after, smax);
    if (s.t >= 1.0) max_e_after = std::max(max_e_after, planar_error(s));  // after e# settles
  });
  ASSERT_GT(s0, gains.boundary_layer);  // it starts outside the layer
  ASSERT_GE(t_in, 0) << "never reached the layer";
  EXPECT_LE(t_in, 0.5);
  EXPECT_LE(max_s_after, gains.boundary_layer);
  // In the layer e#' = -lambda e# + (bounded by Phi): |e#_i| <= Phi / lambda once settled.
  EXPECT_LE(max_e_after, std::sqrt(2.0) * gains.boundary_layer / gains.lambda);
  std::printf("smc +-20%%: |s| %.3g -> layer at t = %.3f s, then max |s| %.3g (Phi %.3g), max error after 1 s %.3g m\n",
              s0, t_in, max_s_after, gains.boundary_layer, max_e_after);
}

// A counting controller: called once per control period (zero-order hold), not per stage.
class Counting final : public mechgen::runtime::Controller {
 public:
  explicit Counting(const Model& m) : Controller(m, {}) {}
  bool compute(const Eigen::Ref<const VectorXd>&, const Eigen::Ref<const VectorXd>&,
               const Eigen::Ref<const VectorXd>&, const Eigen::Ref<const VectorXd>&,
               const Eigen::Ref<const VectorXd>&, Eigen::Ref<VectorXd> u) override {
    ++calls;
    u.setConstant(0.01 * static_cast<double>(calls));
    return true;
  }
  int calls = 0;
};

TEST(ZeroOrderHold, TheControllerRunsAtItsOwnRate) {
  auto model = mechgen::runtime::make_model("rr");
  const auto circle = effector_circle();  // any 2-entry trajectory
  for (auto integrator : {mechgen::runtime::Integrator::rk4, mechgen::runtime::Integrator::dopri5}) {
    mechgen::runtime::SimulationOptions opt;
    opt.integrator = integrator;
    opt.duration = 1.0;
    opt.dt = 1e-3;
    opt.control_period = 1.0 / 250;
    mechgen::runtime::Simulator sim(*model, opt);
    sim.set_initial_state(VectorXd::Zero(2), VectorXd::Zero(2));
    Counting c(*model);
    double last_change = -1, last_u = 0;
    int changes = 0;
    const auto stats = sim.run(&c, &circle, [&](const mechgen::runtime::Sample& s) {
      if (s.u(0) != last_u) {
        ++changes;
        if (last_change >= 0) {
          EXPECT_NEAR(s.t - last_change, opt.control_period, 1e-12);
        }
        last_change = s.t;
        last_u = s.u(0);
      }
    });
    EXPECT_EQ(c.calls, 250);
    EXPECT_EQ(stats.control_updates, 250);
    EXPECT_EQ(changes, 250);
    EXPECT_GT(stats.evaluations, 4 * 250);
  }
}

// The whole closed loop (projection, dynamics, the paper's law with its inverse kinematics, the
// trajectory) never asks Eigen for memory (this test links the checked runtime: Eigen's guard armed).
TEST(Simulator, ClosedLoopRunIsAllocationFreeInEigen) {
  auto model = mechgen::runtime::make_model("five_bar_balanced");
  auto controller_model = mechgen::runtime::make_model("five_bar_balanced");
  const auto circle = effector_circle();
  for (auto integrator : {mechgen::runtime::Integrator::rk4, mechgen::runtime::Integrator::dopri5}) {
    mechgen::runtime::SimulationOptions opt;
    opt.integrator = integrator;
    opt.duration = 0.2;
    mechgen::runtime::Simulator sim(*model, opt);
    VectorXd q(2), qd(2), qdd(2);
    circle.evaluate(0, q, qd, qdd);
    sim.set_initial_state(q, qd);
    mechgen::runtime::PaperSlidingMode smc(*controller_model);
    double energy = 0;
    Eigen::internal::set_is_malloc_allowed(false);
    const auto stats = sim.run(&smc, &circle, [&](const mechgen::runtime::Sample& s) { energy += s.kinetic_energy; });
    Eigen::internal::set_is_malloc_allowed(true);
    EXPECT_EQ(stats.control_updates, 200);
    EXPECT_GT(energy, 0);
  }
}

// The trajectories' analytic rates and accelerations against central differences of their values.
TEST(Trajectories, DerivativesMatchCentralDifferences) {
  const mechgen::runtime::JointSine sine((VectorXd(2) << 0.1, -0.2).finished(), (VectorXd(2) << 0.5, 0.3).finished(),
                                         (VectorXd(2) << 0.5, 1.5).finished(), (VectorXd(2) << 0.0, 0.7).finished());
  const mechgen::runtime::Quintic quintic((VectorXd(2) << 0.0, 1.0).finished(), (VectorXd(2) << 0.5, -1.0).finished(),
                                          0.2, 1.3);
  const mechgen::runtime::Circle circle = effector_circle();
  const double h = 1e-5;
  for (const mechgen::runtime::Trajectory* tr :
       std::initializer_list<const mechgen::runtime::Trajectory*>{&sine, &quintic, &circle}) {
    VectorXd q(2), qd(2), qdd(2), qp(2), qm(2), dp(2), dm(2), scratch(2);
    for (double t : {0.05, 0.3, 0.77, 1.1, 1.45}) {
      tr->evaluate(t, q, qd, qdd);
      tr->evaluate(t + h, qp, dp, scratch);
      tr->evaluate(t - h, qm, dm, scratch);
      for (int i = 0; i < 2; ++i) {
        EXPECT_NEAR(qd(i), (qp(i) - qm(i)) / (2 * h), 1e-8 * std::max(1.0, std::abs(qd(i)))) << t;
        EXPECT_NEAR(qdd(i), (dp(i) - dm(i)) / (2 * h), 1e-6 * std::max(1.0, std::abs(qdd(i)))) << t;
      }
    }
  }
  // The circle: radius 5 cm about (0, 0.3), one turn per second; the quintic rests at both ends.
  VectorXd q(2), qd(2), qdd(2);
  circle.evaluate(0.25, q, qd, qdd);
  EXPECT_NEAR(q(0), 0.0, 1e-15);
  EXPECT_NEAR(q(1), 0.35, 1e-15);
  EXPECT_NEAR(qd.norm(), 2 * 3.14159265358979 * 0.05, 1e-12);
  quintic.evaluate(1.5, q, qd, qdd);
  EXPECT_EQ(q, (VectorXd(2) << 0.5, -1.0).finished());
  EXPECT_EQ(qd.norm() + qdd.norm(), 0.0);
}

TEST(Simulator, RejectsBadOptions) {
  auto model = mechgen::runtime::make_model("rr");
  mechgen::runtime::SimulationOptions opt;
  opt.duration = 0;
  EXPECT_THROW(mechgen::runtime::Simulator(*model, opt), std::invalid_argument);
  opt.duration = 1;
  opt.dt = -1;
  EXPECT_THROW(mechgen::runtime::Simulator(*model, opt), std::invalid_argument);
  opt.dt = std::nan("");
  EXPECT_THROW(mechgen::runtime::Simulator(*model, opt), std::invalid_argument);
}

// The work bound (runtime/work_bound.hpp) is checked before the first step, in double: 1e12
// samples, or 1e300 control updates, are refused at once instead of overflowing a long (undefined
// behaviour) or stepping for ever. Were the bound broken, the observer's first call (t = 0)
// would end the run: the test fails instead of hanging.
TEST(Simulator, RefusesMoreWorkThanItsBoundBeforeTheFirstStep) {
  struct Started {};
  const auto fail_if_started = [](const mechgen::runtime::Sample&) { throw Started{}; };
  auto model = mechgen::runtime::make_model("rr");
  mechgen::runtime::SimulationOptions opt;
  opt.duration = 1e9;
  mechgen::runtime::Simulator many_samples(*model, opt);
  many_samples.set_initial_state(VectorXd::Zero(2), VectorXd::Zero(2));
  EXPECT_THROW(many_samples.run(nullptr, nullptr, fail_if_started), std::invalid_argument);
  opt.duration = 1;
  opt.control_period = 1e-300;
  mechgen::runtime::Simulator many_updates(*model, opt);
  many_updates.set_initial_state(VectorXd::Zero(2), VectorXd::Zero(2));
  mechgen::runtime::ComputedTorque ctc(*model, mechgen::runtime::ControlGains{});
  const mechgen::runtime::JointSine sine(VectorXd::Zero(2), VectorXd::Constant(2, 0.1), VectorXd::Ones(2),
                                         VectorXd::Zero(2));
  EXPECT_THROW(many_updates.run(&ctc, &sine, fail_if_started), std::invalid_argument);
  // Free motion has no control updates: the same period asks for nothing.
  EXPECT_THROW(many_updates.run(nullptr, nullptr, fail_if_started), Started);
}

// DP5 stops at its budget of attempted steps beyond one per event: a swing of rr at 1e-13 takes
// some hundreds of steps in 1 s, which 20 beyond its 3 events (samples at 0, 0.5 and 1 s) do
// not allow: 23 in all.
TEST(Simulator, Dp5StopsAtItsStepBudget) {
  auto model = mechgen::runtime::make_model("rr");
  mechgen::runtime::SimulationOptions opt;
  opt.integrator = mechgen::runtime::Integrator::dopri5;
  opt.duration = 1;
  opt.dt = 0.5;
  opt.abs_tol = opt.rel_tol = 1e-13;
  const VectorXd q0 = (VectorXd(2) << 0.3, -0.7).finished();
  mechgen::runtime::Simulator unbounded(*model, opt);
  unbounded.set_initial_state(q0, VectorXd::Zero(2));
  const auto stats = unbounded.run(nullptr, nullptr);
  EXPECT_GT(stats.steps, 100);
  opt.max_adaptive_steps = 20;
  mechgen::runtime::Simulator bounded(*model, opt);
  bounded.set_initial_state(q0, VectorXd::Zero(2));
  try {
    bounded.run(nullptr, nullptr);
    ADD_FAILURE() << "no error after " << stats.steps << " steps";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("the DP5 integrator took 23 steps by t = ", 0), 0u) << e.what();
  }
}

}  // namespace
