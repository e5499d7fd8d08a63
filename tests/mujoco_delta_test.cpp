// mujoco_delta_test — the Delta's kernels against MuJoCo's Delta (tests/mujoco_models.hpp:
// delta_mjcf; MuJoCo 2.2.2 has no distance equality, so each rod hangs from its elbow on a
// universal joint as a dumbbell, mb at mid-rod and mb lb^2/4 across, its loop closed by a
// `connect`). At states assembled over the workspace, from MuJoCo's own M, bias and constraint
// Jacobian: its reduced mass matrix against our M#, and its hard-constrained accelerations (a KKT
// solve, not MuJoCo's soft constraints) against our forward dynamics.
//
// delta_rods (the rods as solid cylinders) is compared the same way, MuJoCo's rod bodies given the
// cylinder's inertia (RodsAsBodiesAgree).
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

#include <memory>
#include <random>
#include <span>
#include <string>
#include <vector>

namespace {

using Eigen::VectorXd;

constexpr double kSpinFraction = 1e-11;

struct DeltaState {
  VectorXd q, qd, u;
};

// Platform positions over the workspace (|x|, |y| up to 0.15 m, z from -0.95 to -0.7), the legs
// (and delta_rods' rods) assembled, rates consistent (q' = C q#'), torques of a few N m.
std::vector<DeltaState> states(const mechgen::runtime::Model& m, int count) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> xy(-0.15, 0.15), z(-0.95, -0.7), rate(-0.8, 0.8), torque(-4, 4);
  mechgen::runtime::AssemblyWorkspace ws(m);
  const int n = m.n_coordinates();
  std::unique_ptr<bool[]> fixed(new bool[static_cast<std::size_t>(n)]());
  fixed[0] = fixed[1] = fixed[2] = true;  // x, y, z
  mechgen::runtime::RowMatrix C(n, 3);
  std::vector<DeltaState> out;
  for (int k = 0; k < count; ++k) {
    DeltaState s{VectorXd(n), VectorXd(n), VectorXd(3)};
    for (int i = 0; i < n; ++i) s.q(i) = m.assembly_guess()[static_cast<std::size_t>(i)];
    s.q.head(3) << xy(rng), xy(rng), z(rng);
    const auto r = mechgen::runtime::assemble(m, ws, s.q, std::span<const bool>(fixed.get(), static_cast<std::size_t>(n)));
    EXPECT_TRUE(r.ok) << r.reason;
    m.complement(s.q.data(), C.data());
    s.qd = C * Eigen::Vector3d(rate(rng), rate(rng), rate(rng));
    s.u << torque(rng), torque(rng), torque(rng);
    out.push_back(s);
  }
  return out;
}

// Our accelerations of x, y, z, th1, th2, th3 (the coordinates MuJoCo's Delta shares with ours).
VectorXd ours(const mechgen::runtime::Model& m, const DeltaState& s) {
  mechgen::runtime::Workspace ws(m);
  VectorXd qdd(m.n_coordinates());
  EXPECT_TRUE(mechgen::runtime::forward_dynamics(m, ws, s.q, s.qd, s.u, qdd));
  return qdd.head(6);
}

// MuJoCo's Delta against ours over the ring, to the bounds above: its loops closed at our states,
// the KKT solve exact, the reduced mass matrix and the accelerations within 1e-10 relative.
void expect_agreement(const mechgen::runtime::Model& model, const mechgen::mujoco::Instance& mj,
                      const std::vector<DeltaState>& ring) {
  double worst_mass = 0, worst_acceleration = 0;
  for (const DeltaState& s : ring) {
    const auto c = mechgen::mujoco::compare_delta(model, mj.model(), mj.data(), s.q, s.qd, s.u, ours(model, s));
    EXPECT_LE(c.loop_gap, 1e-12);
    EXPECT_LE(c.loop_drift, 1e-12);
    EXPECT_LE(c.kkt_residual, 1e-12 * std::max(1.0, c.acceleration_scale));
    EXPECT_LE(c.mass_error, 1e-10);
    EXPECT_LE(c.acceleration_error, 1e-10);
    worst_mass = std::max(worst_mass, c.mass_error);
    worst_acceleration = std::max(worst_acceleration, c.acceleration_error);
  }
  std::printf("%s vs MuJoCo: M# %.2g, accelerations %.2g (relative, worst of %zu states)\n",
              std::string(model.name()).c_str(), worst_mass, worst_acceleration, ring.size());
}

TEST(MujocoDelta, ReducedMassMatrixAndHardConstrainedAccelerationsAgree) {
  const auto model = mechgen::runtime::make_model("delta");
  const double mb = model->parameter("mb"), lb = model->parameter("lb");
  const auto ring = states(*model, 12);
  mechgen::mujoco::Instance mj(mechgen::mujoco::delta_mjcf(*model, ring[0].q, 1e-4, kSpinFraction * mb * lb * lb / 4));
  expect_agreement(*model, mj, ring);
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

// delta_rods: the rods as solid cylinders, MuJoCo's rod bodies given the same inertia
// (delta_rods_mjcf). Only the rods' spin differs: MuJoCo's universal joint sits in the leg's
// frame, ours in the base's, so the rods spin at other rates; the difference is proportional to
// the spin inertia mb rb^2 / 2, made 1e-14 kg m^2 here (rb = 1e-6 m in both) against 1.1e-2
// across the rod (measured: M# 1.3e-13, accelerations 2.4e-13). At the description's rb = 5 mm
// the two differ by 3e-6 relative in M#: the spin, far above rounding, far below the rods'
// inertia. Bounds as above: 1e-10.
TEST(MujocoDelta, RodsAsBodiesAgree) {
  auto model = mechgen::runtime::make_model("delta_rods");
  ASSERT_EQ(model->n_coordinates(), 21);
  ASSERT_EQ(model->n_independent(), 3);
  model->set_parameter("rb", 1e-6);
  const auto ring = states(*model, 12);
  mechgen::mujoco::Instance mj(mechgen::mujoco::delta_rods_mjcf(*model, ring[0].q, 1e-4));
  expect_agreement(*model, mj, ring);
  // At the description's radius the spin parametrisation shows, small but far above rounding.
  auto thick = mechgen::runtime::make_model("delta_rods");
  mechgen::mujoco::Instance mj_thick(mechgen::mujoco::delta_rods_mjcf(*thick, ring[0].q, 1e-4));
  double thick_mass = 0;
  for (const DeltaState& s : states(*thick, 3))
    thick_mass = std::max(thick_mass, mechgen::mujoco::compare_delta(*thick, mj_thick.model(), mj_thick.data(), s.q,
                                                                    s.qd, s.u, ours(*thick, s)).mass_error);
  std::printf("delta_rods vs MuJoCo at rb = %.3g m (spin parametrisations differ): M# %.2g\n", thick->parameter("rb"),
              thick_mass);
  EXPECT_GT(thick_mass, 1e-8);  // the spin is seen: the thin-rod agreement is not an accident
  EXPECT_LT(thick_mass, 1e-4);
}

// The comparison tells rods as bodies from lumped rods: delta_rods against MuJoCo's dumbbells.
TEST(MujocoDelta, RodsAsBodiesAreNotLumpedRods) {
  auto model = mechgen::runtime::make_model("delta_rods");
  model->set_parameter("rb", 1e-6);
  const auto ring = states(*model, 3);
  const double mb = model->parameter("mb"), lb = model->parameter("lb");
  mechgen::mujoco::Instance mj(mechgen::mujoco::delta_mjcf(*model, ring[0].q, 1e-4, kSpinFraction * mb * lb * lb / 4));
  for (const DeltaState& s : ring) {
    const auto c = mechgen::mujoco::compare_delta(*model, mj.model(), mj.data(), s.q, s.qd, s.u, ours(*model, s));
    EXPECT_GT(c.mass_error, 1e-3);
  }
}

}  // namespace
