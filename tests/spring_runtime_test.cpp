// spring_runtime_test — the spring-held arm's kernels at run time, against hand formulas:
//   * the torque that holds the arm at rest (inverse dynamics) is the statics by hand,
//     (m g l - k a b) cos th, for the plant spring_arm (stiffness free);
//   * free motion conserves T + Ep with Ep = m g l sin th + 1/2 k |A - P|^2 written by hand, and
//     T + W (the simulator's integrated work of g#, which carries the spring's);
//   * spring_arm_balanced follows its parameters: balance() gives k = m g l / (a b), and that k in
//     the plant leaves no torque in any posture.
#include "runtime/dynamics.hpp"
#include "runtime/registry.hpp"
#include "runtime/simulation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace {

using Eigen::VectorXd;
using mechgen::runtime::Model;

// The spring's fixed end A = (0, a), its moving end P = b (cos th, sin th), the centre of mass at l.
double hand_potential(const Model& m, double th) {
  const double a = m.parameter("a"), b = m.parameter("b");
  const double dx = b * std::cos(th), dy = b * std::sin(th) - a;
  return m.parameter("m") * m.parameter("g") * m.parameter("l") * std::sin(th) +
         m.parameter("k") * (dx * dx + dy * dy) / 2;
}

double hand_holding_torque(const Model& m, double th) {
  return (m.parameter("m") * m.parameter("g") * m.parameter("l") -
          m.parameter("k") * m.parameter("a") * m.parameter("b")) *
         std::cos(th);
}

// Tolerance for the kernels against the hand formulas: 1e-12 relative to the weight's moment
// m g l (2.9 N m): both are a few products and a cosine in double.
TEST(SpringArm, HoldingTorqueIsTheStaticsByHand) {
  auto arm = mechgen::runtime::make_model("spring_arm");
  ASSERT_TRUE(arm);
  mechgen::runtime::Workspace ws(*arm);
  const double scale = arm->parameter("m") * arm->parameter("g") * arm->parameter("l");
  VectorXd u(1), zero = VectorXd::Zero(1);
  for (double k : {0.0, 150.0, 400.0}) {
    arm->set_parameter("k", k);
    for (double th = -3; th <= 3; th += 0.25) {
      const VectorXd q = VectorXd::Constant(1, th);
      ASSERT_TRUE(mechgen::runtime::inverse_dynamics(*arm, ws, q, zero, zero, u));
      EXPECT_NEAR(u[0], hand_holding_torque(*arm, th), 1e-12 * scale) << "k " << k << ", th " << th;
    }
  }
}

// DP5 at 1e-12 from rest at th = 0.3 for 2 s; the bound is that of simulation_test's free motions
// (about 100 times what they measure), relative to the largest kinetic energy.
TEST(SpringArm, FreeMotionConservesGravityAndSpringEnergy) {
  auto arm = mechgen::runtime::make_model("spring_arm");
  ASSERT_TRUE(arm);
  mechgen::runtime::SimulationOptions opt;
  opt.integrator = mechgen::runtime::Integrator::dopri5;
  opt.duration = 2.0;
  opt.dt = 1e-2;
  opt.abs_tol = opt.rel_tol = 1e-12;
  mechgen::runtime::Simulator sim(*arm, opt);
  sim.set_initial_state(VectorXd::Constant(1, 0.3), VectorXd::Zero(1));
  double e0 = 0, t0 = 0, max_kinetic = 0, drift_hand = 0, drift_work = 0, spring_swing = 0;
  double spring_min = 1e300, spring_max = -1e300;
  bool first = true;
  sim.run(nullptr, nullptr, [&](const mechgen::runtime::Sample& s) {
    const double e = s.kinetic_energy + hand_potential(*arm, s.q[0]);
    if (first) e0 = e, t0 = s.kinetic_energy, first = false;
    drift_hand = std::max(drift_hand, std::abs(e - e0));
    drift_work = std::max(drift_work, std::abs(s.kinetic_energy + s.gravity_work - t0));
    max_kinetic = std::max(max_kinetic, s.kinetic_energy);
    const double spring = hand_potential(*arm, s.q[0]) -
                          arm->parameter("m") * arm->parameter("g") * arm->parameter("l") * std::sin(s.q[0]);
    spring_min = std::min(spring_min, spring);
    spring_max = std::max(spring_max, spring);
  });
  spring_swing = spring_max - spring_min;
  ASSERT_GT(max_kinetic, 0.1);          // it really moves
  ASSERT_GT(spring_swing, 0.1);         // and its spring's energy changes: the spring does work
  EXPECT_LE(drift_hand / max_kinetic, 1e-10);
  EXPECT_LE(drift_work / max_kinetic, 1e-10);
  std::printf("spring_arm 2 s: T max %.3g J, spring energy swing %.3g J, drift %.3g (hand Ep), %.3g (work)\n",
              max_kinetic, spring_swing, drift_hand / max_kinetic, drift_work / max_kinetic);
}

TEST(SpringArm, BalancedStiffnessFollowsTheParametersAndHoldsEveryPosture) {
  auto balanced = mechgen::runtime::make_model("spring_arm_balanced");
  auto plant = mechgen::runtime::make_model("spring_arm");
  ASSERT_TRUE(balanced && plant);
  ASSERT_EQ(balanced->balance_unknowns().size(), 1u);
  for (double mass : {1.5, 3.0, 0.2}) {
    balanced->set_parameter("m", mass);
    balanced->balance();
    const double k = mass * balanced->parameter("g") * balanced->parameter("l") /
                     (balanced->parameter("a") * balanced->parameter("b"));
    EXPECT_NEAR(balanced->parameter("k"), k, 1e-12 * k);
    plant->set_parameter("m", mass);
    plant->set_parameter("k", balanced->parameter("k"));
    std::mt19937 rng(15);
    std::uniform_real_distribution<double> angle(-3.1, 3.1);
    double g_balanced = 0, g_plant = 0;
    for (int n = 0; n < 200; ++n) {
      const double th = angle(rng);
      balanced->reduced_gravity(&th, &g_balanced);
      plant->reduced_gravity(&th, &g_plant);
      EXPECT_EQ(g_balanced, 0.0);  // emitted as the exact 0 of the balanced model
      // The plant's weight and spring cancel to rounding: 1e-14 of the weight's moment.
      EXPECT_LE(std::abs(g_plant), 1e-14 * mass * 9.81 * 0.2) << th;
    }
  }
}

}  // namespace
