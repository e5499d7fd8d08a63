// study_test — the adaptive-balancing study's premises and its outcome (tools/study):
//   (a) the re-balanced five-bar holds any posture at rest with zero torque: the plant
//       five_bar_counter_masses (the balanced description without its balancing: counter-mass
//       positions are parameters) carrying mP = 0.5 with the counter-masses five_bar_balanced
//       puts there for it, at 20 random assembled postures, u = 0, q' = 0 gives q'' = 0 to 1e-12
//       of the unbalanced five_bar's (which falls: |q''| far from 0). The balanced kernel set
//       itself cannot be asked: its g# is the literal 0, so its q'' = 0 whatever the masses;
//   (b) the model-based sliding mode with +-20 % mass errors in its model satisfies the sliding
//       condition s_i s_i' <= -eta |s_i| outside the boundary layer (|s_i| > Phi), s_i' by central
//       differences of s between samples (1 ms), eta stated below;
//   (c) the study's three cases run (shortened: 1.5 s, the step at 0.5 s) and the re-balanced
//       five-bar needs less peak torque after the step than the unbalanced one.
#include "tools/study.hpp"

#include "runtime/assembly.hpp"
#include "runtime/control.hpp"
#include "runtime/dynamics.hpp"
#include "runtime/registry.hpp"
#include "runtime/simulation.hpp"
#include "runtime/trajectory.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <vector>

namespace {

using mechgen::runtime::Model;
using Eigen::VectorXd;


// The largest |q''| of every coordinate at rest with u = 0, at posture q.
double rest_acceleration(const Model& m, const VectorXd& q) {
  mechgen::runtime::Workspace ws(m);
  VectorXd qdd(m.n_coordinates());
  EXPECT_TRUE(mechgen::runtime::forward_dynamics(m, ws, q, VectorXd::Zero(m.n_coordinates()),
                                                 VectorXd::Zero(m.n_actuators()), qdd));
  return qdd.cwiseAbs().maxCoeff();
}

TEST(Balancing, TheReBalancedFiveBarHoldsAnyPostureAtRestWithZeroTorque) {
  const double payload = 0.5;
  auto plant = mechgen::runtime::make_model("five_bar_counter_masses");
  plant->set_parameter("mP", payload);
  for (const auto& [name, value] : mechgen::tools::balanced_counter_masses(payload)) plant->set_parameter(name, value);
  auto unbalanced = mechgen::runtime::make_model("five_bar");
  unbalanced->set_parameter("mP", payload);
  ASSERT_NE(plant->parameter("L11"), plant->default_parameter(plant->parameter_index("L11")));  // moved for 0.5 kg

  std::mt19937 rng(20261213);
  std::uniform_real_distribution<double> ux(-0.1, 0.1), uy(0.2, 0.4);  // the effector's workspace
  const auto n_coordinates = static_cast<std::size_t>(plant->n_coordinates());
  std::unique_ptr<bool[]> held = std::make_unique<bool[]>(n_coordinates);  // q# held, the rest solved
  for (int i : plant->independent_indices()) held[static_cast<std::size_t>(i)] = true;
  mechgen::runtime::AssemblyWorkspace aws(*plant);
  double worst_balanced = 0, least_unbalanced = INFINITY;
  for (int n = 0; n < 20; ++n) {
    VectorXd q(plant->n_coordinates());
    for (int k = 0; k < q.size(); ++k) q(k) = plant->assembly_guess()[static_cast<std::size_t>(k)];
    q(plant->independent_indices()[0]) = ux(rng);
    q(plant->independent_indices()[1]) = uy(rng);
    const auto r = mechgen::runtime::assemble(*plant, aws, q, {held.get(), n_coordinates});
    ASSERT_TRUE(r.ok) << r.reason;
    worst_balanced = std::max(worst_balanced, rest_acceleration(*plant, q));
    least_unbalanced = std::min(least_unbalanced, rest_acceleration(*unbalanced, q));  // same geometry
  }
  EXPECT_GE(least_unbalanced, 1.0);
  EXPECT_LE(worst_balanced, 1e-12 * least_unbalanced);
  std::printf("at rest, u = 0, 20 postures: re-balanced plant max |q''| %.3g, unbalanced min max|q''| %.3g\n",
              worst_balanced, least_unbalanced);
}

TEST(SlidingMode, TheSlidingConditionHoldsOutsideTheBoundaryLayerWithMassErrors) {
  auto plant = mechgen::runtime::make_model("five_bar");
  plant->set_parameter("mP", 0.3);
  auto wrong = mechgen::runtime::make_model("five_bar");  // +-20 % on every mass and inertia
  wrong->set_parameter("mP", 0.3 * 1.2);
  wrong->set_parameter("m1", plant->parameter("m1") * 1.2);
  wrong->set_parameter("m2", plant->parameter("m2") * 0.8);
  wrong->set_parameter("Jz1", plant->parameter("Jz1") * 0.8);
  wrong->set_parameter("Jz2", plant->parameter("Jz2") * 1.2);

  const auto gains = mechgen::tools::StudyOptions::default_study_gains();  // lambda 10, k 10, Phi 0.05
  mechgen::runtime::ModelSlidingMode smc(*wrong, gains);
  const mechgen::runtime::Circle circle(VectorXd::Zero(2), 0, 1, 0.0, 0.3, 0.05, 1.0);
  mechgen::runtime::SimulationOptions opt;
  opt.duration = 1.0;
  opt.dt = 1e-3;
  opt.control_period = 1e-3;
  mechgen::runtime::Simulator sim(*plant, opt);
  VectorXd q(2), qd(2), qdd(2);
  circle.evaluate(0, q, qd, qdd);
  q(0) += 0.01;  // 1 cm off, at rest: s# = (0.1, -0.31) m/s, both outside the layer
  sim.set_initial_state(q, VectorXd::Zero(2));
  std::vector<double> t;
  std::vector<std::array<double, 2>> s;
  sim.run(&smc, &circle, [&](const mechgen::runtime::Sample& x) {
    t.push_back(x.t);
    std::array<double, 2> si{};
    for (int i = 0; i < 2; ++i)
      si[static_cast<std::size_t>(i)] = -((x.qd_ref(i) - x.qd(i)) + gains.lambda * (x.q_ref(i) - x.q(i)));
    s.push_back(si);
  });
  // eta_measured = min over samples outside the layer of -s s' / |s| = -sign(s) s'.
  const double eta = 5.0;  // k = 10 m/s^2 less what the model errors cost (a few m/s^2)
  double eta_measured = INFINITY;
  long outside = 0;
  for (std::size_t n = 1; n + 1 < t.size(); ++n)
    for (std::size_t i = 0; i < 2; ++i) {
      if (std::abs(s[n][i]) <= gains.boundary_layer) continue;
      const double sd = (s[n + 1][i] - s[n - 1][i]) / (t[n + 1] - t[n - 1]);
      eta_measured = std::min(eta_measured, -(s[n][i] > 0 ? 1.0 : -1.0) * sd);
      ++outside;
    }
  ASSERT_GT(outside, 10) << "the run never left the layer: nothing checked";
  EXPECT_GE(eta_measured, eta);
  std::printf("sliding condition: %ld samples outside |s| > %.2g, min -sgn(s) s' = %.3g m/s^2 (eta %.3g, k %.3g)\n",
              outside, gains.boundary_layer, eta_measured, eta, gains.k);
}

TEST(Study, TheReBalancedFiveBarNeedsLessPeakTorqueAfterThePayloadStep) {
  mechgen::tools::StudyOptions opt;
  opt.duration = 1.5;
  opt.t_step = 0.5;
  const auto cases = mechgen::tools::run_balancing_study(opt);
  ASSERT_EQ(cases.size(), 3u);
  double peak_after[3] = {0, 0, 0};
  for (std::size_t c = 0; c < 3; ++c) {
    const auto& series = cases[c].series;
    ASSERT_EQ(series.t.size(), 1501u) << cases[c].name;  // 0, 1 ms, ..., 1.5 s, the step once
    EXPECT_NEAR(series.t.back(), 1.5, 1e-12);
    const auto after = series.stats(0.5 - 1e-9, 1.5 + 1e-9);
    peak_after[c] = after.peak_effort.maxCoeff();
    EXPECT_LE(after.max_error, 0.006) << cases[c].name << ": stops tracking after the step";
    EXPECT_LE(cases[c].stats.max_constraint_residual, 1e-12);
    std::printf("%-24s after the step: peak |tau| %.3f N m, max error %.3f mm\n", cases[c].name.c_str(),
                peak_after[c], 1000 * after.max_error);
  }
  EXPECT_LT(peak_after[2], peak_after[0]);  // re-balanced < unbalanced
}

}  // namespace
