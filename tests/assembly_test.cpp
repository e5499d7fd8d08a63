// assembly_test — closing the loops of five_bar (runtime/assembly):
//   * exam: from its assembly_guess with x, y held at the reference states 5R-1..3 (docs/method.md §7),
//     Newton gives |phi| <= 1e-13 and the cases' q; the cases' rates and accelerations follow from
//     x', y' and x'', y'' (kinematics only: l1 = l2 = 0.25, bases at (-0.1, 0) and (0.1, 0));
//   * check: holding the actuated angles th11, th21 instead gives the same posture; consistent
//     over-determined input is accepted, inconsistent input is rejected naming the constraint;
//   * errors: too few coordinates held, a singular posture (a leg stretched), out of reach;
//   * assemble, complete_rates and complete_accelerations never touch the heap (this file links
//     mechgen_runtime_checked, where Eigen's allocation guard is armed).
#include "runtime/assembly.hpp"
#include "runtime/registry.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <fstream>
#include <memory>
#include <string>

#ifndef EIGEN_RUNTIME_NO_MALLOC
#error "this test must be built with EIGEN_RUNTIME_NO_MALLOC (link mechgen_runtime_checked)"
#endif

namespace {

using mechgen::runtime::AssemblyResult;
using mechgen::runtime::AssemblyStatus;
using mechgen::runtime::AssemblyWorkspace;
using mechgen::runtime::Model;
using Eigen::VectorXd;

// q = [x, y, th11, th12, th21, th22]
constexpr int X = 0, Y = 1, TH11 = 2, TH12 = 3, TH21 = 4, TH22 = 5;
using Mask = std::array<bool, 6>;
constexpr Mask xy_fixed{true, true, false, false, false, false};
constexpr Mask actuated_fixed{false, false, true, false, true, false};
constexpr Mask all_fixed{true, true, true, true, true, true};

const nlohmann::json& five_bar_cases() {
  static const nlohmann::json data = [] {
    std::ifstream in(std::string(MECHGEN_TEST_DATA_DIR) + "/cases.json");
    if (!in) throw std::runtime_error("cannot open " MECHGEN_TEST_DATA_DIR "/cases.json");
    return nlohmann::json::parse(in)["cases"]["five_bar"];
  }();
  return data;
}

VectorXd to_vector(const nlohmann::json& values) {
  VectorXd v(static_cast<Eigen::Index>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i) v(static_cast<Eigen::Index>(i)) = values[i].get<double>();
  return v;
}

// The reference cases' rule: 1e-12 relative per entry, an absolute floor of 1e-12 times the largest entry.
void expect_matches_case(const VectorXd& actual, const VectorXd& expected, const std::string& what) {
  ASSERT_EQ(actual.size(), expected.size()) << what;
  const double floor = 1e-12 * expected.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < expected.size(); ++i)
    EXPECT_NEAR(actual(i), expected(i), std::max(1e-12 * std::abs(expected(i)), floor))
        << what << "[" << i << "]";
}

std::unique_ptr<Model> five_bar() {
  auto model = mechgen::runtime::make_model("five_bar");
  if (!model) throw std::runtime_error("five_bar is not built in");
  return model;
}

// The guess with the held entries of `given` put in.
VectorXd start_from(const Model& model, const VectorXd& given, const Mask& fixed) {
  VectorXd q(model.n_coordinates());
  for (int k = 0; k < model.n_coordinates(); ++k)
    q(k) = fixed[static_cast<std::size_t>(k)] ? given(k) : model.assembly_guess()[static_cast<std::size_t>(k)];
  return q;
}

double max_phi(const Model& model, const VectorXd& q) {
  VectorXd phi(model.n_constraints());
  model.constraints(q.data(), phi.data());
  return phi.cwiseAbs().maxCoeff();
}

// The leg tips from the angles alone (docs/method.md §4.2), independently of the kernels.
std::array<double, 4> leg_tips(const VectorXd& q, double l1 = 0.25, double l2 = 0.25, double d = 0.2) {
  return {-d / 2 + l1 * std::cos(q(TH11)) + l2 * std::cos(q(TH11) + q(TH12)),
          l1 * std::sin(q(TH11)) + l2 * std::sin(q(TH11) + q(TH12)),
          d / 2 + l1 * std::cos(q(TH21)) + l2 * std::cos(q(TH21) + q(TH22)),
          l1 * std::sin(q(TH21)) + l2 * std::sin(q(TH21) + q(TH22))};
}

TEST(Assembly, CasesAreForThisGeometry) {
  const auto model = five_bar();
  const auto& cases = five_bar_cases();
  EXPECT_EQ(cases["bases"], nlohmann::json::parse("[[-0.1, 0.0], [0.1, 0.0]]"));
  EXPECT_EQ(model->parameter("d"), 0.2);
  EXPECT_EQ(model->parameter("l1"), 0.25);
  EXPECT_EQ(model->parameter("l2"), 0.25);
}

// ---- exam: reference cases 5R-1..3 ---------------------------------------------------------------

TEST(Assembly, PositionsFromXYMatchCases) {
  const auto model = five_bar();
  AssemblyWorkspace ws(*model);
  int n = 0;
  for (const auto& state : five_bar_cases()["states"]) {
    const std::string what = "5R-" + std::to_string(++n);
    const VectorXd expected = to_vector(state["q"]);
    VectorXd q = start_from(*model, expected, xy_fixed);
    const AssemblyResult r = mechgen::runtime::assemble(*model, ws, q, xy_fixed);
    ASSERT_TRUE(r.ok) << what << ": " << r.reason;
    EXPECT_EQ(r.status, AssemblyStatus::ok);
    EXPECT_LE(r.residual, 1e-13) << what;
    EXPECT_LE(max_phi(*model, q), 1e-13) << what;
    // Quadratic convergence: closing the guess, then the step(s) to the case, 2 to 5 iterations each.
    EXPECT_LT(r.iterations, 20) << what;
    EXPECT_EQ(q(X), expected(X)) << what;  // held values are untouched
    EXPECT_EQ(q(Y), expected(Y)) << what;
    expect_matches_case(q, expected, what + " q");
  }
}

TEST(Assembly, PositionsFromActuatedAnglesAreConsistent) {
  const auto model = five_bar();
  AssemblyWorkspace ws(*model);
  for (const auto& state : five_bar_cases()["states"]) {
    const VectorXd expected = to_vector(state["q"]);
    VectorXd q = start_from(*model, expected, actuated_fixed);
    const AssemblyResult r = mechgen::runtime::assemble(*model, ws, q, actuated_fixed);
    ASSERT_TRUE(r.ok) << r.reason;
    EXPECT_LE(r.residual, 1e-13);
    EXPECT_EQ(q(TH11), expected(TH11));
    EXPECT_EQ(q(TH21), expected(TH21));
    // The same assembly mode as the reference state: the same posture.
    for (int k : {X, Y, TH12, TH22}) EXPECT_NEAR(q(k), expected(k), 1e-12) << k;
    const auto tips = leg_tips(q);
    EXPECT_NEAR(tips[0], q(X), 1e-13);
    EXPECT_NEAR(tips[1], q(Y), 1e-13);
    EXPECT_NEAR(tips[2], q(X), 1e-13);
    EXPECT_NEAR(tips[3], q(Y), 1e-13);
  }
}

TEST(Assembly, RatesAndAccelerationsMatchCases) {
  const auto model = five_bar();
  AssemblyWorkspace ws(*model);
  int n = 0;
  for (const auto& state : five_bar_cases()["states"]) {
    const std::string what = "5R-" + std::to_string(++n);
    const VectorXd q = to_vector(state["q"]);
    VectorXd qd = VectorXd::Constant(6, 123.0);  // free entries are overwritten
    qd(X) = state["Pd"][0].get<double>();
    qd(Y) = state["Pd"][1].get<double>();
    const AssemblyResult r = mechgen::runtime::complete_rates(*model, ws, q, qd, xy_fixed);
    ASSERT_TRUE(r.ok) << what << ": " << r.reason;
    EXPECT_LE(r.residual, 1e-14) << what;
    expect_matches_case(qd, to_vector(state["qdot"]), what + " qdot");

    VectorXd qdd = VectorXd::Zero(6);
    qdd(X) = state["Pdd"][0].get<double>();
    qdd(Y) = state["Pdd"][1].get<double>();
    const AssemblyResult a = mechgen::runtime::complete_accelerations(*model, ws, q, qd, qdd, xy_fixed);
    ASSERT_TRUE(a.ok) << what << ": " << a.reason;
    expect_matches_case(qdd, to_vector(state["qdd"]), what + " qdd");
  }
}

TEST(Assembly, RatesFromActuatedAnglesAreConsistent) {
  const auto model = five_bar();
  AssemblyWorkspace ws(*model);
  for (const auto& state : five_bar_cases()["states"]) {
    const VectorXd q = to_vector(state["q"]);
    const VectorXd expected = to_vector(state["qdot"]);
    VectorXd qd = VectorXd::Zero(6);
    qd(TH11) = expected(TH11);
    qd(TH21) = expected(TH21);
    const AssemblyResult r = mechgen::runtime::complete_rates(*model, ws, q, qd, actuated_fixed);
    ASSERT_TRUE(r.ok) << r.reason;
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(qd(k), expected(k), 1e-12) << k;
  }
}

// ---- over-determined input ------------------------------------------------------------------

TEST(Assembly, ConsistentOverDeterminedInputIsAccepted) {
  const auto model = five_bar();
  AssemblyWorkspace ws(*model);
  const VectorXd expected = to_vector(five_bar_cases()["states"][1]["q"]);
  for (const Mask& fixed : {all_fixed, Mask{true, true, true, false, false, false},
                            Mask{true, false, true, false, true, true}}) {
    VectorXd q = start_from(*model, expected, fixed);
    const AssemblyResult r = mechgen::runtime::assemble(*model, ws, q, fixed);
    ASSERT_TRUE(r.ok) << r.reason;
    EXPECT_LE(r.residual, 1e-13);
    for (int k = 0; k < 6; ++k) {
      if (fixed[static_cast<std::size_t>(k)]) {
        EXPECT_EQ(q(k), expected(k)) << k;  // held: untouched
      }
      EXPECT_NEAR(q(k), expected(k), 1e-12) << k;
    }
  }
  // Rates too: all given, and x, y, th11 given.
  const VectorXd q = expected;
  const VectorXd qd_expected = to_vector(five_bar_cases()["states"][1]["qdot"]);
  for (const Mask& fixed : {all_fixed, Mask{true, true, true, false, false, false}}) {
    VectorXd qd = VectorXd::Zero(6);
    for (int k = 0; k < 6; ++k)
      if (fixed[static_cast<std::size_t>(k)]) qd(k) = qd_expected(k);
    const AssemblyResult r = mechgen::runtime::complete_rates(*model, ws, q, qd, fixed);
    ASSERT_TRUE(r.ok) << r.reason;
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(qd(k), qd_expected(k), 1e-12) << k;
  }
}

TEST(Assembly, InconsistentInputIsRejectedNamingTheConstraint) {
  const auto model = five_bar();
  AssemblyWorkspace ws(*model);
  const VectorXd expected = to_vector(five_bar_cases()["states"][0]["q"]);
  VectorXd q = expected;
  q(TH22) += 0.01;  // leg 2's tip moves off the effector
  AssemblyResult r = mechgen::runtime::assemble(*model, ws, q, all_fixed);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.status, AssemblyStatus::inconsistent);
  EXPECT_NE(r.reason.find("inconsistent"), std::string::npos) << r.reason;
  ASSERT_GE(r.worst_constraint, 2);  // a leg 2 row
  EXPECT_NE(model->constraint_names()[static_cast<std::size_t>(r.worst_constraint)].find("leg2.tip"),
            std::string_view::npos);
  EXPECT_GT(r.residual, 1e-3);
  EXPECT_EQ(q, [&] { VectorXd v = expected; v(TH22) += 0.01; return v; }());  // left as given

  // Partly over-determined: x, y and a wrong th11.
  const Mask xy_th11{true, true, true, false, false, false};
  q = start_from(*model, expected, xy_th11);
  q(TH11) += 0.02;
  r = mechgen::runtime::assemble(*model, ws, q, xy_th11);
  EXPECT_EQ(r.status, AssemblyStatus::inconsistent) << r.reason;
  EXPECT_GT(r.residual, 1e-3);

  // Rates: all given, one off.
  VectorXd qd = to_vector(five_bar_cases()["states"][0]["qdot"]);
  qd(TH12) += 0.1;
  r = mechgen::runtime::complete_rates(*model, ws, expected, qd, all_fixed);
  EXPECT_EQ(r.status, AssemblyStatus::inconsistent) << r.reason;
  EXPECT_NE(r.reason.find("rates are inconsistent"), std::string::npos) << r.reason;
  EXPECT_LT(r.worst_constraint, 2);  // a leg 1 row
}

// ---- errors ---------------------------------------------------------------------------------

TEST(Assembly, TooFewFixedCoordinatesAreReported) {
  const auto model = five_bar();
  AssemblyWorkspace ws(*model);
  const Mask only_x{true, false, false, false, false, false};
  VectorXd q = start_from(*model, VectorXd::Zero(6), only_x);
  const VectorXd before = q;
  AssemblyResult r = mechgen::runtime::assemble(*model, ws, q, only_x);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.status, AssemblyStatus::underdetermined);
  EXPECT_NE(r.reason.find("do not determine the posture"), std::string::npos) << r.reason;
  EXPECT_EQ(q, before);

  VectorXd qd = VectorXd::Zero(6);
  r = mechgen::runtime::complete_rates(*model, ws, to_vector(five_bar_cases()["states"][0]["q"]), qd,
                                       Mask{});
  EXPECT_EQ(r.status, AssemblyStatus::underdetermined);
  EXPECT_NE(r.reason.find("do not determine the motion"), std::string::npos) << r.reason;
}

TEST(Assembly, StretchedLegIsASingularPosture) {
  const auto model = five_bar();
  AssemblyWorkspace ws(*model);
  // P at distance l1 + l2 = 0.5 from leg 1's base (-0.1, 0), within reach of leg 2.
  const double a = M_PI / 3;
  VectorXd given = VectorXd::Zero(6);
  given(X) = -0.1 + 0.5 * std::cos(a);
  given(Y) = 0.5 * std::sin(a);
  VectorXd q = start_from(*model, given, xy_fixed);
  AssemblyResult r = mechgen::runtime::assemble(*model, ws, q, xy_fixed);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.status, AssemblyStatus::singular) << r.reason;
  EXPECT_NE(r.reason.find("singular posture"), std::string::npos) << r.reason;

  // Exactly stretched, all given: rates from x', y' are not determined.
  VectorXd qs = VectorXd::Zero(6);
  qs << -0.1 + 0.5 * std::cos(a), 0.5 * std::sin(a), a, 0, 0, 0;
  VectorXd qd = VectorXd::Zero(6);
  qd(X) = 0.1;
  r = mechgen::runtime::complete_rates(*model, ws, qs, qd, xy_fixed);
  EXPECT_EQ(r.status, AssemblyStatus::singular) << r.reason;
}

TEST(Assembly, OutOfReachIsReported) {
  const auto model = five_bar();
  AssemblyWorkspace ws(*model);
  VectorXd given = VectorXd::Zero(6);
  given(Y) = 0.6;  // farther than l1 + l2 from both bases
  VectorXd q = start_from(*model, given, xy_fixed);
  const AssemblyResult r = mechgen::runtime::assemble(*model, ws, q, xy_fixed);
  EXPECT_FALSE(r.ok);
  // The continuation from the guess stops where both legs stretch, at y = sqrt(0.5^2 - 0.1^2).
  EXPECT_EQ(r.status, AssemblyStatus::out_of_reach) << r.reason;
  EXPECT_NE(r.reason.find("0.110102 short"), std::string::npos) << r.reason;
}

// ---- hot paths under EIGEN_RUNTIME_NO_MALLOC --------------------------------------------------

TEST(AssemblyNoMallocDeathTest, GuardIsArmed) {
  EXPECT_DEATH(
      {
        Eigen::internal::set_is_malloc_allowed(false);
        VectorXd v(64);
        v.setZero();
      },
      "heap allocation is forbidden");
}

TEST(AssemblyNoMalloc, AssembleAndCompleteDoNotAllocate) {
  const auto model = five_bar();
  AssemblyWorkspace ws(*model);
  const auto& state = five_bar_cases()["states"][2];
  const VectorXd expected = to_vector(state["q"]);
  const VectorXd start_xy = start_from(*model, expected, xy_fixed);
  const VectorXd start_act = start_from(*model, expected, actuated_fixed);
  const VectorXd start_over = start_from(*model, expected, Mask{true, true, true, false, false, false});
  VectorXd q(6), qd(6), qdd(6);
  bool ok = true;

  Eigen::internal::set_is_malloc_allowed(false);
  for (int i = 0; i < 3; ++i) {
    q = start_xy;
    ok = ok && mechgen::runtime::assemble(*model, ws, q, xy_fixed).ok;
    q = start_act;
    ok = ok && mechgen::runtime::assemble(*model, ws, q, actuated_fixed).ok;
    q = start_over;
    ok = ok && mechgen::runtime::assemble(*model, ws, q, Mask{true, true, true, false, false, false}).ok;
    ok = ok && mechgen::runtime::assemble(*model, ws, q, all_fixed).ok;
    qd.setZero();
    qd(X) = 0.25;
    qd(Y) = 0.4;
    ok = ok && mechgen::runtime::complete_rates(*model, ws, q, qd, xy_fixed).ok;
    ok = ok && mechgen::runtime::complete_rates(*model, ws, q, qd, all_fixed).ok;
    ok = ok && mechgen::runtime::complete_rates(*model, ws, q, qd, Mask{true, true, true, false, false, false}).ok;
    qdd.setZero();
    qdd(X) = 1.5;
    ok = ok && mechgen::runtime::complete_accelerations(*model, ws, q, qd, qdd, xy_fixed).ok;
  }
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_TRUE(ok);
}

}  // namespace
