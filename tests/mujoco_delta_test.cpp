// mujoco_delta_test — the Delta's kernels against MuJoCo's Delta (tests/mujoco_models.hpp:
// delta_mjcf; MuJoCo 2.2.2 has no distance equality, so each rod hangs from its elbow on a
// universal joint as a dumbbell, mb at mid-rod and mb lb^2/4 across, its loop closed by a
// `connect`). At states assembled over the workspace, from MuJoCo's own M, bias and constraint
// Jacobian: its reduced mass matrix against our M#, and its hard-constrained accelerations (a KKT
// solve, not MuJoCo's soft constraints) against our forward dynamics.
//
// Tolerance: the rod's spin inertia along its own axis must be positive for MuJoCo and is not in
// the lumped model. The errors it causes are linear in it: at 1e-9 of the across-rod inertia they
// reach 5e-11 (mass matrix) and 7e-11 (accelerations) over these states, at the 1e-11 used here
// below 1e-12; everything else is rounding (1e-15). Bounds: 1e-10 for both.
#include "runtime/assembly.hpp"
#include "runtime/dynamics.hpp"
#include "runtime/registry.hpp"

#include "mujoco_models.hpp"

#include <gtest/gtest.h>

#include <random>

namespace {

using Eigen::VectorXd;

constexpr double kSpinFraction = 1e-11;

struct DeltaState {
  VectorXd q, qd, u;
};

// Platform positions over the workspace (|x|, |y| up to 0.15 m, z from -0.95 to -0.7), the legs
// assembled, rates consistent (q' = C q#'), torques of a few N m.
std::vector<DeltaState> states(const mechgen::runtime::Model& m, int count) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> xy(-0.15, 0.15), z(-0.95, -0.7), rate(-0.8, 0.8), torque(-4, 4);
  mechgen::runtime::AssemblyWorkspace ws(m);
  const bool fixed[6] = {true, true, true, false, false, false};
  mechgen::runtime::RowMatrix C(6, 3);
  std::vector<DeltaState> out;
  for (int k = 0; k < count; ++k) {
    DeltaState s{VectorXd(6), VectorXd(6), VectorXd(3)};
    for (int i = 0; i < 6; ++i) s.q(i) = m.assembly_guess()[static_cast<std::size_t>(i)];
    s.q.head(3) << xy(rng), xy(rng), z(rng);
    const auto r = mechgen::runtime::assemble(m, ws, s.q, fixed);
    EXPECT_TRUE(r.ok) << r.reason;
    m.complement(s.q.data(), C.data());
    s.qd = C * Eigen::Vector3d(rate(rng), rate(rng), rate(rng));
    s.u << torque(rng), torque(rng), torque(rng);
    out.push_back(s);
  }
  return out;
}

VectorXd ours(const mechgen::runtime::Model& m, const DeltaState& s) {
  mechgen::runtime::Workspace ws(m);
  VectorXd qdd(6);
  EXPECT_TRUE(mechgen::runtime::forward_dynamics(m, ws, s.q, s.qd, s.u, qdd));
  return qdd;
}

TEST(MujocoDelta, ReducedMassMatrixAndHardConstrainedAccelerationsAgree) {
  const auto model = mechgen::runtime::make_model("delta");
  const double mb = model->parameter("mb"), lb = model->parameter("lb");
  const auto ring = states(*model, 12);
  mechgen::mujoco::Instance mj(mechgen::mujoco::delta_mjcf(*model, ring[0].q, 1e-4, kSpinFraction * mb * lb * lb / 4));
  double worst_mass = 0, worst_acceleration = 0;
  for (const DeltaState& s : ring) {
    const auto c = mechgen::mujoco::compare_delta(*model, mj.model(), mj.data(), s.q, s.qd, s.u, ours(*model, s));
    EXPECT_LE(c.loop_gap, 1e-12);
    EXPECT_LE(c.loop_drift, 1e-12);
    EXPECT_LE(c.kkt_residual, 1e-12 * std::max(1.0, c.acceleration_scale));
    EXPECT_LE(c.mass_error, 1e-10);
    EXPECT_LE(c.acceleration_error, 1e-10);
    worst_mass = std::max(worst_mass, c.mass_error);
    worst_acceleration = std::max(worst_acceleration, c.acceleration_error);
  }
  std::printf("delta vs MuJoCo: M# %.2g, accelerations %.2g (relative, worst of %zu states)\n", worst_mass,
              worst_acceleration, ring.size());
}

// The comparison sees a different mechanism: MuJoCo's rods at half their mass.
TEST(MujocoDelta, ARodOfTheWrongMassIsSeen) {
  const auto model = mechgen::runtime::make_model("delta");
  const double lb = model->parameter("lb");
  auto light = mechgen::runtime::make_model("delta");
  light->set_parameter("mb", model->parameter("mb") / 2);
  const auto ring = states(*model, 3);
  mechgen::mujoco::Instance mj(
      mechgen::mujoco::delta_mjcf(*light, ring[0].q, 1e-4, kSpinFraction * light->parameter("mb") * lb * lb / 4));
  for (const DeltaState& s : ring) {
    const auto c = mechgen::mujoco::compare_delta(*model, mj.model(), mj.data(), s.q, s.qd, s.u, ours(*model, s));
    EXPECT_GT(c.mass_error, 1e-3);
    EXPECT_GT(c.acceleration_error, 1e-3);
  }
}

}  // namespace
