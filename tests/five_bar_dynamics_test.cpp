// five_bar_dynamics_test — the generated five_bar against independent routes:
//   * exam: the 5R-1..3 reference cases' kinematics (docs/method.md §7) through the kernels: assembly from (x, y) gives the
//     cases' q, and C, A, b and q'' = C q#'' + D match, 1e-12 relative with the cases' zero floor.
//     (The 5R cases are for balanced legs; q, C, A, b, D depend on the kinematics only, which
//     five_bar shares: l1 = l2 = 0.25, bases at (-0.1, 0) and (0.1, 0).)
//   * check: inverse dynamics against the open tree with Lagrange multipliers (docs/method.md §4.1's rr
//     closed forms for each leg, a point mass for the effector), 1e-13 relative, with mP = 0 and
//     mP = 0.3; computed torque on its reference gives the same torques. Both routes are some
//     hundred double operations and one small solve: measured 3.5e-16 and 7.3e-16 (printed), the
//     bound about 100 times that; a modelling slip (a mass or length wrong) is order 1e-2 or more.
#include "runtime/assembly.hpp"
#include "runtime/control.hpp"
#include "runtime/dynamics.hpp"
#include "runtime/registry.hpp"

#include "check_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {

using mechgen::runtime::Model;
using mechgen::runtime::RowMatrix;
using Eigen::Matrix2d;
using Eigen::Vector2d;
using Eigen::VectorXd;

const nlohmann::json& cases() { return mechgen::check::cases(MECHGEN_TEST_DATA_DIR); }
using mechgen::check::expect_matches_case;
using mechgen::check::to_vector;

// q from (x, y): inverse kinematics (docs/method.md §4.2; leg 1 elbow out to the left, q12 < 0, leg 2 to
// the right, q22 > 0) as the guess, polished by the runtime's assembly with x, y held.
VectorXd assemble_five_bar(const Model& model, double x, double y) {
  VectorXd q = mechgen::check::five_bar_inverse_kinematics(model, x, y);
  mechgen::runtime::AssemblyWorkspace aws(model);
  const bool fixed[6] = {true, true, false, false, false, false};
  const auto r = mechgen::runtime::assemble(model, aws, q, fixed);
  if (!r.ok) throw std::runtime_error("five_bar assembly failed: " + r.reason);
  return q;
}

// ---- exam: the 5R reference cases' kinematics -------------------------------------------

TEST(ExamFiveBar, KinematicsMatchCases) {
  auto model = mechgen::runtime::make_model("five_bar");
  const auto& fb = cases()["cases"]["five_bar"];
  ASSERT_EQ(model->parameter("l1"), 0.25);
  ASSERT_EQ(model->parameter("l2"), 0.25);
  ASSERT_EQ(-model->parameter("d") / 2, fb["bases"][0][0].get<double>());
  ASSERT_EQ(model->parameter("d") / 2, fb["bases"][1][0].get<double>());
  ASSERT_EQ(fb["states"].size(), 3u);
  RowMatrix C(6, 2), A(4, 6);
  VectorXd b(4), D(6);
  for (std::size_t k = 0; k < fb["states"].size(); ++k) {
    const auto& c = fb["states"][k];
    const std::string name = "5R-" + std::to_string(k + 1) + " ";
    const VectorXd P = to_vector(c["P"]), Pd = to_vector(c["Pd"]), Pdd = to_vector(c["Pdd"]);
    const VectorXd q_case = to_vector(c["q"]), qd_case = to_vector(c["qdot"]);

    // Assembly from (x, y) finds the cases' posture.
    expect_matches_case(assemble_five_bar(*model, P(0), P(1)), q_case, name + "assembled q");

    // The kernels at the cases' q and q'.
    model->complement(q_case.data(), C.data());
    model->constraint_jacobian(q_case.data(), A.data());
    model->constraint_bias(q_case.data(), qd_case.data(), b.data());
    model->complement_bias(q_case.data(), qd_case.data(), D.data());
    expect_matches_case(Eigen::Map<const VectorXd>(C.data(), 12), to_vector(c["C"]), name + "C");
    expect_matches_case(Eigen::Map<const VectorXd>(A.data(), 24), to_vector(c["A"]), name + "A");
    expect_matches_case(b, to_vector(c["b"]), name + "b");
    expect_matches_case(C * Pd, qd_case, name + "q' = C q#'");
    expect_matches_case(C * Pdd + D, to_vector(c["qdd"]), name + "q'' = C q#'' + D");
  }
}

// ---- check: inverse dynamics against the open tree with Lagrange multipliers ----------------

// One rr leg in its own joint space (docs/method.md §4.1, rr closed forms; absolute th1, relative th2):
// M_leg q'' + h_leg = [tau; 0] + J^T lambda, h = v# + g#, J = d(tip)/d(th1, th2), lambda the
// force the effector exerts on the leg's tip.
struct Leg {
  Matrix2d M, J, Jdot;
  Vector2d h;
};

Leg leg_terms(const Model& model, double th1, double th2, double w1, double w2) {
  const double l1 = model.parameter("l1"), l2 = model.parameter("l2"), lg1 = model.parameter("lg1"),
               lg2 = model.parameter("lg2"), m1 = model.parameter("m1"), m2 = model.parameter("m2"),
               Jz1 = model.parameter("Jz1"), Jz2 = model.parameter("Jz2"), g = model.parameter("g");
  const double c1 = std::cos(th1), c2 = std::cos(th2), s2 = std::sin(th2);
  const double c12 = std::cos(th1 + th2), s1 = std::sin(th1), s12 = std::sin(th1 + th2);
  Leg leg;
  leg.M << Jz1 + Jz2 + m1 * lg1 * lg1 + m2 * (l1 * l1 + 2 * l1 * lg2 * c2 + lg2 * lg2),
      Jz2 + m2 * lg2 * (l1 * c2 + lg2), Jz2 + m2 * lg2 * (l1 * c2 + lg2), Jz2 + m2 * lg2 * lg2;
  const Vector2d v(-m2 * l1 * lg2 * s2 * (2 * w1 * w2 + w2 * w2), m2 * l1 * lg2 * s2 * w1 * w1);
  const Vector2d gr = g * Vector2d(m1 * lg1 * c1 + m2 * (l1 * c1 + lg2 * c12), m2 * lg2 * c12);
  leg.h = v + gr;
  leg.J << -(l1 * s1 + l2 * s12), -l2 * s12, l1 * c1 + l2 * c12, l2 * c12;
  const double w12 = w1 + w2;
  leg.Jdot << -(l1 * c1 * w1 + l2 * c12 * w12), -l2 * c12 * w12, -(l1 * s1 * w1 + l2 * s12 * w12), -l2 * s12 * w12;
  return leg;
}

// Base torques [tau1; tau2] and multipliers [lambda1; lambda2] of the open tree, given the
// effector's (x, y), rates and accelerations and the legs' angles. Leg rates and accelerations by
// the legs' own kinematics: J q' = P', J q'' + J' q' = P''. Unknowns z = [tau1, tau2, lambda1,
// lambda2] (6), equations (6):
//   leg i:     [tau_i; 0] + J_i^T lambda_i = M_i q_i'' + h_i
//   effector:  mP P'' + mP g [0; 1] = -lambda1 - lambda2   (the legs push back on it)
VectorXd open_tree_torques(const Model& model, const VectorXd& q, const Vector2d& Pd, const Vector2d& Pdd) {
  const double mP = model.parameter("mP"), g = model.parameter("g");
  Eigen::Matrix<double, 6, 6> K = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> rhs;
  for (int i = 0; i < 2; ++i) {
    const double th1 = q(2 + 2 * i), th2 = q(3 + 2 * i);
    // Rates first (J depends on angles only), then the leg's terms at those rates.
    const Leg at_rest = leg_terms(model, th1, th2, 0, 0);
    const Vector2d w = at_rest.J.lu().solve(Pd);
    const Leg leg = leg_terms(model, th1, th2, w(0), w(1));
    const Vector2d wd = leg.J.lu().solve(Pdd - leg.Jdot * w);
    K(2 * i, i) = 1;  // tau_i on the base joint only
    K.block<2, 2>(2 * i, 2 + 2 * i) = leg.J.transpose();
    rhs.segment<2>(2 * i) = leg.M * wd + leg.h;
  }
  K.block<2, 2>(4, 2) = Matrix2d::Identity();
  K.block<2, 2>(4, 4) = Matrix2d::Identity();
  rhs.segment<2>(4) = -(mP * Pdd + mP * g * Vector2d(0, 1));
  return K.fullPivLu().solve(rhs);
}

void check_inverse_dynamics_against_open_tree(Model& model, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(-0.08, 0.08), y(0.22, 0.38), rate(-0.6, 0.6), acc(-3, 3);
  // The 5R reference cases' positions, rates and accelerations, then random ones.
  std::vector<std::array<double, 6>> states;
  for (const auto& c : cases()["cases"]["five_bar"]["states"])
    states.push_back({c["P"][0].get<double>(), c["P"][1].get<double>(), c["Pd"][0].get<double>(),
                      c["Pd"][1].get<double>(), c["Pdd"][0].get<double>(), c["Pdd"][1].get<double>()});
  states.push_back({0.02, 0.3, 0, 0, 0, 0});  // at rest: gravity (and mP's weight) only
  for (int k = 0; k < 8; ++k) states.push_back({x(rng), y(rng), rate(rng), rate(rng), acc(rng), acc(rng)});

  mechgen::runtime::Workspace ws(model);
  mechgen::runtime::ComputedTorque ctc(model);
  RowMatrix C(6, 2);
  VectorXd u(2), u_ctc(2);
  double worst = 0, worst_ctc = 0;
  for (const auto& s : states) {
    const VectorXd q = assemble_five_bar(model, s[0], s[1]);
    const Vector2d Pd(s[2], s[3]), Pdd(s[4], s[5]);
    model.complement(q.data(), C.data());
    const VectorXd qd = C * Pd;
    ASSERT_TRUE(mechgen::runtime::inverse_dynamics(model, ws, q, qd, Pdd, u));
    const VectorXd z = open_tree_torques(model, q, Pd, Pdd);
    const double scale = z.head(2).cwiseAbs().maxCoeff();
    worst = std::max(worst, (u - z.head(2)).cwiseAbs().maxCoeff() / scale);
    EXPECT_LE((u - z.head(2)).cwiseAbs().maxCoeff(), 1e-13 * scale)
        << "mP = " << model.parameter("mP") << ", P = (" << s[0] << ", " << s[1] << "), P' = " << Pd.transpose()
        << ", P'' = " << Pdd.transpose() << "\n  runtime   " << u.transpose() << "\n  open tree "
        << z.head(2).transpose();
    // Computed torque on its reference (no error to correct) asks for the same torques: the law
    // itself against the open tree (simulation_test's exact tracking only checks it against its
    // own plant).
    ASSERT_TRUE(ctc.compute(q, qd, q.head(2), qd.head(2), Pdd, u_ctc));
    EXPECT_LE((u_ctc - z.head(2)).cwiseAbs().maxCoeff(), 1e-13 * scale) << "computed torque";
    worst_ctc = std::max(worst_ctc, (u_ctc - z.head(2)).cwiseAbs().maxCoeff() / scale);
  }
  std::printf("five_bar (mP = %g) vs the open tree, %zu states: inverse dynamics %.3g, computed torque %.3g "
              "(relative to max |u|)\n", model.parameter("mP"), states.size(), worst, worst_ctc);
}

TEST(CheckFiveBar, InverseDynamicsMatchesOpenTreeWithMultipliers) {
  auto model = mechgen::runtime::make_model("five_bar");
  ASSERT_EQ(model->parameter("mP"), 0.0);
  check_inverse_dynamics_against_open_tree(*model, 1);
}

TEST(CheckFiveBar, InverseDynamicsMatchesOpenTreeWithEffectorMass) {
  auto model = mechgen::runtime::make_model("five_bar");
  model->set_parameter("mP", 0.3);
  check_inverse_dynamics_against_open_tree(*model, 2);

  // The effector mass matters: the torques differ from the massless effector's by its weight and
  // inertia, seen through the legs.
  auto massless = mechgen::runtime::make_model("five_bar");
  mechgen::runtime::Workspace ws(*model), ws0(*massless);
  const VectorXd q = assemble_five_bar(*model, 0.02, 0.3), qd = VectorXd::Zero(6);
  VectorXd u(2), u0(2);
  ASSERT_TRUE(mechgen::runtime::inverse_dynamics(*model, ws, q, qd, Vector2d(0.5, -1.0), u));
  ASSERT_TRUE(mechgen::runtime::inverse_dynamics(*massless, ws0, q, qd, Vector2d(0.5, -1.0), u0));
  EXPECT_GT((u - u0).cwiseAbs().maxCoeff(), 0.1 * u0.cwiseAbs().maxCoeff());
}

}  // namespace
