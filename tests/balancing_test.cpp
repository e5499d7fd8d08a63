// balancing_test — the balanced kernels at run time: gravity does no work in any assembled
// posture of the balanced five-bar, for several payloads, each after re-balancing (C^T g from its
// stacked gravity and complement kernels, which do read the counter-masses); and the balanced
// five-bar's counter-masses follow its parameters (adaptive balancing). The balanced kernels'
// reduced g# (and rr_balanced's M#, v#) are emitted as constants: what is checked of them here is
// consistency only; tests/balanced_plant_test.cpp checks the same claims on the unbalanced plants.
#include "runtime/assembly.hpp"
#include "runtime/registry.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

namespace {

using mechgen::runtime::Model;
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Assembles the model with the effector at (x, y), from its assembly guess.
Eigen::VectorXd assembled(const Model& m, double x, double y) {
  Eigen::VectorXd q(m.n_coordinates());
  for (int k = 0; k < m.n_coordinates(); ++k) q[k] = m.assembly_guess()[static_cast<std::size_t>(k)];
  q[0] = x;
  q[1] = y;
  std::array<bool, 6> fixed{true, true, false, false, false, false};
  mechgen::runtime::AssemblyWorkspace ws(m);
  const auto r = mechgen::runtime::assemble(m, ws, q, fixed);
  EXPECT_TRUE(r.ok) << r.reason;
  return q;
}

// g# = C^T g from the stacked gravity kernel and the complement: does not use the reduced
// gravity kernel, which a balanced mechanism emits as an exact 0.
Eigen::VectorXd projected_gravity(const Model& m, const Eigen::VectorXd& q) {
  Eigen::VectorXd g(m.n_coordinates());
  RowMatrix C(m.n_coordinates(), m.n_independent());
  m.gravity(q.data(), g.data());
  m.complement(q.data(), C.data());
  return C.transpose() * g;
}

TEST(Balancing, FiveBarGravityDoesNoWorkInAnyPostureForEveryPayload) {
  auto balanced = mechgen::runtime::make_model("five_bar_balanced");
  auto plain = mechgen::runtime::make_model("five_bar");
  ASSERT_TRUE(balanced && plain);
  ASSERT_EQ(balanced->n_coordinates(), 6);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(-0.08, 0.08), uy(0.22, 0.34);
  for (double payload : {0.0, 0.2, 0.5, 1.0, 2.5}) {
    balanced->set_parameter("mP", payload);
    balanced->balance();
    plain->set_parameter("mP", payload);
    for (int n = 0; n < 100; ++n) {
      const double x = ux(rng), y = uy(rng);
      const Eigen::VectorXd q = assembled(*balanced, x, y);
      const Eigen::VectorXd g_balanced = projected_gravity(*balanced, q);
      Eigen::VectorXd g_plain(2);
      plain->reduced_gravity(assembled(*plain, x, y).data(), g_plain.data());
      // The unbalanced five-bar must hold itself up: its g# is far from zero here.
      ASSERT_GT(g_plain.norm(), 1.0) << "payload " << payload;
      // Balanced: zero to rounding, 1e-12 relative to the unbalanced gravity vector.
      EXPECT_LE(g_balanced.norm(), 1e-12 * g_plain.norm()) << "payload " << payload << " at " << x << ", " << y;
      // Consistency only: the balanced kernel emits g# as the literal 0 (it cannot fail).
      Eigen::VectorXd g_emitted(2);
      balanced->reduced_gravity(q.data(), g_emitted.data());
      EXPECT_EQ(g_emitted.norm(), 0.0);
    }
  }
}

TEST(Balancing, CounterMassesMoveWithThePayload) {
  auto m = mechgen::runtime::make_model("five_bar_balanced");
  ASSERT_TRUE(m);
  const int mP = m->parameter_index("mP"), L12 = m->parameter_index("L12"), L22 = m->parameter_index("L22");
  m->set_parameter(mP, 0.0);
  m->balance();
  const double before = m->parameter(L12);
  m->set_parameter(mP, 1.0);
  m->balance();
  // L12 = -(m2 lg2 + mP l2 / 2) / M12: one kilogram more moves it by l2 / (2 M12).
  const double l2 = m->parameter("l2"), M12 = m->parameter("M12");
  EXPECT_NEAR(m->parameter(L12) - before, -l2 / (2 * M12), 1e-15);
  EXPECT_DOUBLE_EQ(m->parameter(L12), m->parameter(L22));
}

// A consistency check, not one of the physics: the kernels emit the reduced forms the generator
// decided (an M# that does not read q, v# and g# the literal 0), so they agree with the claims
// whatever the counter-masses weigh. balanced_plant_test puts the solution into the unbalanced
// plant (rr_balanced.yaml with --no-balance) and checks the claims there, against the case BAL.
TEST(Balancing, BalancedRRKernelsAreTheConstantFormsTheyClaim) {
  auto m = mechgen::runtime::make_model("rr_balanced");
  ASSERT_TRUE(m);
  EXPECT_EQ(m->mass_matrix_constant(), 1);
  EXPECT_EQ(m->velocity_terms_vanish(), 1);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), rate(-5.0, 5.0);
  Eigen::Matrix2d first = Eigen::Matrix2d::Constant(NAN);
  for (int n = 0; n < 20; ++n) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(6), qd = Eigen::VectorXd::Zero(6);
    q[0] = angle(rng);
    q[1] = angle(rng);
    qd[0] = rate(rng);
    qd[1] = rate(rng);
    Eigen::Matrix<double, 2, 2, Eigen::RowMajor> Mr;
    Eigen::Vector2d vr, gr;
    m->reduced_model(q.data(), qd.data(), Mr.data(), vr.data(), gr.data());
    if (n == 0) first = Mr;
    EXPECT_EQ((Mr - first).norm(), 0.0);
    EXPECT_EQ(vr.norm(), 0.0);
    EXPECT_EQ(gr.norm(), 0.0);
  }
}

}  // namespace
