// balanced_plant_test — static balancing checked on the physics. A balanced kernel set cannot show
// that balancing works: it emits g# as the literal 0 (and rr_balanced an M# that does not read q),
// whatever the counter-masses weigh. Here each balanced description's unbalanced plant (generated
// with --no-balance, so that the counter-mass positions are plain parameters) gets the balancing
// solution put into its parameters, and its own kernels are evaluated:
//   * rr: rr_counter_masses (rr_balanced.yaml, --no-balance; tests/CMakeLists.txt) with the L1, L2
//     of rr_balanced's balance(), which equal the reference case BAL (tests/data/cases.json, an
//     independent SymPy derivation): g# = 0 and v# = 0 at 200 random states, M# the same at all of
//     them and equal to BAL's exact M#, and the torques of BAL-1..3; with l2 = 0.3, the corrected
//     L1 balances it and the paper's printed one leaves BAL-discriminating's g#;
//   * five-bar: five_bar_counter_masses with five_bar_balanced's L11..L22 for five payloads (for no
//     payload they are BAL's again: each leg the balanced rr): g# = 0 at 100 random postures each;
//   * with the counter-masses somewhere else (the descriptions' defaults, or the positions for a
//     payload the effector does not carry) the same plants have a g# far from 0: the checks tell.
//
// Tolerances. g#: balancing makes the counter-masses' moments cancel those of everything else,
// so the scale of its rounding is the moment cancelled: the largest |g#| of the same plant, over
// the same postures, with the balance unknowns at 0 (each counter-mass at its joint, where its
// weight has no moment). The check is the project's 1e-12 rule for exact-versus-numeric relative
// to it (the kernels leave a few 1e-16). v# = C^T (M D + v) likewise against the magnitude of its
// terms, |C|^T (|M| |D| + |v|) from the plant's own kernels. M# against BAL and against itself at
// another posture, and the torques: 1e-12 relative per entry (tests/check_support.hpp's rule).
#include "check_support.hpp"
#include "rr_counter_masses.hpp"

#include "runtime/registry.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cstdio>
#include <memory>
#include <random>
#include <span>
#include <string>
#include <vector>

namespace {

using mechgen::runtime::Model;
using Eigen::VectorXd;
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

constexpr double kRelative = 1e-12;

const nlohmann::json& cases() { return mechgen::check::cases(MECHGEN_TEST_DATA_DIR); }

std::unique_ptr<Model> rr_plant() {
  return std::make_unique<mechgen::runtime::GeneratedModel<mechgen::rr_counter_masses::Kernels>>();
}

// The balanced model's solved unknowns (its balance() at its current parameters) put into the
// plant, which must have every other parameter of the balanced model at the same value.
void put_balance_into(const Model& balanced, Model& plant) {
  for (std::string_view name : balanced.balance_unknowns()) plant.set_parameter(name, balanced.parameter(name));
  for (std::string_view name : balanced.parameter_names())
    ASSERT_EQ(plant.parameter(name), balanced.parameter(name)) << name;
}

// A reduced quantity as the plant's reduced kernel gives it, with the magnitude of the terms it
// sums (|C|^T |x| for C^T x): the scale its rounding error is measured against.
struct Reduced {
  VectorXd value, magnitude;
  double tolerance() const { return kRelative * magnitude.maxCoeff(); }
};

VectorXd reduced_gravity(const Model& m, const VectorXd& q) {
  VectorXd gr(m.n_independent());
  m.reduced_gravity(q.data(), gr.data());
  return gr;
}

// The plant's largest |g#| over `n` postures (posture(k): the k-th, from the plant's current
// parameters), as its parameters are, and with the balance unknowns at 0: the moment balancing
// must cancel, the scale of the first's rounding.
struct GravityCheck {
  double largest = 0, cancelled = 0;
  double tolerance() const { return kRelative * cancelled; }
};

template <class Posture>
GravityCheck check_gravity(Model& plant, std::span<const std::string_view> unknowns, int n, const Posture& posture) {
  std::vector<double> solution;
  for (std::string_view name : unknowns) solution.push_back(plant.parameter(name));
  GravityCheck out;
  for (int k = 0; k < n; ++k) {
    for (std::string_view name : unknowns) plant.set_parameter(name, 0.0);
    out.cancelled = std::max(out.cancelled, reduced_gravity(plant, posture(k)).cwiseAbs().maxCoeff());
    for (std::size_t j = 0; j < unknowns.size(); ++j) plant.set_parameter(unknowns[j], solution[j]);
    out.largest = std::max(out.largest, reduced_gravity(plant, posture(k)).cwiseAbs().maxCoeff());
  }
  return out;
}

Reduced reduced_velocity_terms(const Model& m, const VectorXd& q, const VectorXd& qd) {
  const int n = m.n_coordinates(), ni = m.n_independent();
  VectorXd v(n), D(n), vr(ni);
  RowMatrix M(n, n), C(n, ni);
  m.mass_matrix(q.data(), M.data());
  m.velocity_terms(q.data(), qd.data(), v.data());
  m.complement(q.data(), C.data());
  m.complement_bias(q.data(), qd.data(), D.data());
  m.reduced_velocity_terms(q.data(), qd.data(), vr.data());
  return {vr, C.cwiseAbs().transpose() * (M.cwiseAbs() * D.cwiseAbs() + v.cwiseAbs())};
}

RowMatrix reduced_mass_matrix(const Model& m, const VectorXd& q) {
  RowMatrix Mr(m.n_independent(), m.n_independent());
  m.reduced_mass_matrix(q.data(), Mr.data());
  return Mr;
}

// The rr plant at (th1, th2) with the counter-masses' coordinates where the arm's points P1, P2
// put them (from the plant's own point kernel: they depend on th1, th2 only).
VectorXd rr_posture(const Model& m, double th1, double th2) {
  VectorXd q = VectorXd::Zero(m.n_coordinates());
  q(0) = th1;
  q(1) = th2;
  RowMatrix r(m.n_points(), m.n_dimensions());
  m.point_positions(q.data(), r.data());
  const auto p1 = static_cast<Eigen::Index>(mechgen::runtime::index_of(m.point_names(), "P1"));
  const auto p2 = static_cast<Eigen::Index>(mechgen::runtime::index_of(m.point_names(), "P2"));
  q.segment(2, 2) = r.row(p1).transpose();
  q.segment(4, 2) = r.row(p2).transpose();
  VectorXd phi(m.n_constraints());
  m.constraints(q.data(), phi.data());
  EXPECT_LE(phi.cwiseAbs().maxCoeff(), 1e-15) << "the posture does not close the couplings";
  return q;
}

TEST(BalancedPlant, RRBalanceSolutionIsTheReferenceCase) {
  auto balanced = mechgen::runtime::make_model("rr_balanced");
  ASSERT_TRUE(balanced);
  balanced->balance();
  const auto& bal = cases()["cases"]["balance"];
  for (const char* L : {"L1", "L2"})
    EXPECT_NEAR(balanced->parameter(L), bal[L].get<double>(), kRelative * std::abs(bal[L].get<double>())) << L;
}

TEST(BalancedPlant, RRWithTheSolutionPutInHasNoGravityTermsInAnyPosture) {
  auto balanced = mechgen::runtime::make_model("rr_balanced");
  auto plant = rr_plant();
  ASSERT_TRUE(balanced);
  std::mt19937 rng(57);
  std::uniform_real_distribution<double> angle(-3.1, 3.1);
  std::vector<std::array<double, 2>> angles(200);
  for (auto& th : angles) {
    th[0] = angle(rng);
    th[1] = angle(rng);
  }
  const auto posture = [&](int k) {
    const auto& th = angles[static_cast<std::size_t>(k)];
    return rr_posture(*plant, th[0], th[1]);
  };
  // The plant's defaults (rr_masses' positions) do not balance it: at rest it needs torque.
  const GravityCheck defaults = check_gravity(*plant, balanced->balance_unknowns(), 200, posture);
  EXPECT_GT(defaults.largest, 0.1 * defaults.cancelled);

  put_balance_into(*balanced, *plant);
  const GravityCheck g = check_gravity(*plant, balanced->balance_unknowns(), 200, posture);
  ASSERT_GT(g.cancelled, 1.0);  // N m: the weights are there, only balanced
  EXPECT_LE(g.largest, g.tolerance());
  std::printf("rr plant, balanced, 200 postures: max |g#| %.3g N m, moment cancelled %.3g N m\n", g.largest,
              g.cancelled);
}

TEST(BalancedPlant, RRWithTheSolutionPutInHasTheConstantMassMatrixAndNoVelocityTerms) {
  auto balanced = mechgen::runtime::make_model("rr_balanced");
  auto plant = rr_plant();
  ASSERT_TRUE(balanced);
  ASSERT_EQ(balanced->mass_matrix_constant(), 1);  // what the balanced kernels claim
  ASSERT_EQ(balanced->velocity_terms_vanish(), 1);
  put_balance_into(*balanced, *plant);
  const VectorXd Mh = mechgen::check::to_vector(cases()["cases"]["balance"]["Mh"]);

  std::mt19937 rng(58);
  std::uniform_real_distribution<double> angle(-3.1, 3.1), rate(-5.0, 5.0);
  for (int n = 0; n < 200; ++n) {
    const double th1 = angle(rng), th2 = angle(rng);  // in this order: arguments' is unspecified
    const VectorXd q = rr_posture(*plant, th1, th2);
    const RowMatrix Mr = reduced_mass_matrix(*plant, q);
    mechgen::check::expect_matches_case(Mr.reshaped<Eigen::RowMajor>(), Mh, "M# at n = " + std::to_string(n));
    RowMatrix C(plant->n_coordinates(), plant->n_independent());
    plant->complement(q.data(), C.data());
    Eigen::Vector2d qd_independent;
    qd_independent(0) = rate(rng);
    qd_independent(1) = rate(rng);
    const VectorXd qd = C * qd_independent;  // q' = C q#': the counter-masses' rates too
    const Reduced v = reduced_velocity_terms(*plant, q, qd);
    ASSERT_GT(v.magnitude.maxCoeff(), 0.0);
    EXPECT_LE(v.value.cwiseAbs().maxCoeff(), v.tolerance()) << "at n = " << n;
    // The balanced kernel's M# does not read q; its constant must still be BAL's.
    mechgen::check::expect_matches_case(reduced_mass_matrix(*balanced, q)
                                            .reshaped<Eigen::RowMajor>(),
                                        Mh, "rr_balanced's M#");
  }
  // Unbalanced (the plant's defaults), M# changes with th2: constancy is the balancing's doing.
  auto defaults = rr_plant();
  EXPECT_GT((reduced_mass_matrix(*defaults, rr_posture(*defaults, 0.3, -0.7)) -
             reduced_mass_matrix(*defaults, rr_posture(*defaults, 0.3, 1.1))).cwiseAbs().maxCoeff(),
            1e-3);
}

// BAL-1..3: tau = M# q#'' + v# + g# of the plant with the solution put in (Q = I: the actuators
// drive th1, th2), against the reference torques.
TEST(BalancedPlant, RRWithTheSolutionPutInGivesTheReferenceTorques) {
  auto balanced = mechgen::runtime::make_model("rr_balanced");
  auto plant = rr_plant();
  ASSERT_TRUE(balanced);
  put_balance_into(*balanced, *plant);
  int checked = 0;
  for (const auto& state : cases()["cases"]["balanced_states"]) {
    const VectorXd th = mechgen::check::to_vector(state["theta"]);
    const VectorXd q = rr_posture(*plant, th(0), th(1));
    RowMatrix C(plant->n_coordinates(), plant->n_independent());
    plant->complement(q.data(), C.data());
    const VectorXd qd = C * mechgen::check::to_vector(state["dtheta"]);
    RowMatrix Mr(2, 2), Q(2, 2);
    VectorXd vr(2), gr(2);
    plant->reduced_model(q.data(), qd.data(), Mr.data(), vr.data(), gr.data());
    plant->actuation(q.data(), Q.data());
    ASSERT_TRUE(Q.isIdentity(0.0)) << Q;
    const VectorXd tau = Mr * mechgen::check::to_vector(state["ddtheta"]) + vr + gr;
    mechgen::check::expect_matches_case(tau, mechgen::check::to_vector(state["tau"]), "tau");
    ++checked;
  }
  EXPECT_EQ(checked, 3);
}

// BAL-discriminating: with l2 = 0.3 the paper's printed (57) gives another L1 than the corrected
// one. The corrected solution balances the plant at RR-1's posture; the printed one leaves the
// reference's g#.
TEST(BalancedPlant, RRWithALongerForearmTellsTheCorrectedSolutionFromThePrinted) {
  const auto& dis = cases()["cases"]["balance_discriminating"];
  const VectorXd th = mechgen::check::to_vector(cases()["cases"]["RR"][0]["theta"]);
  auto balanced = mechgen::runtime::make_model("rr_balanced");
  auto plant = rr_plant();
  ASSERT_TRUE(balanced);
  balanced->set_parameter("l2", dis["l2"].get<double>());
  balanced->balance();
  const double L1 = dis["L1_correct"].get<double>(), L1_printed = dis["L1_printed"].get<double>();
  EXPECT_NEAR(balanced->parameter("L1"), L1, kRelative * std::abs(L1));
  plant->set_parameter("l2", dis["l2"].get<double>());
  put_balance_into(*balanced, *plant);
  const auto posture = [&](int) { return rr_posture(*plant, th(0), th(1)); };
  const GravityCheck corrected = check_gravity(*plant, balanced->balance_unknowns(), 1, posture);
  ASSERT_GT(corrected.cancelled, 1.0);
  EXPECT_LE(corrected.largest, corrected.tolerance());
  plant->set_parameter("L1", L1_printed);
  mechgen::check::expect_matches_case(reduced_gravity(*plant, posture(0)),
                                      mechgen::check::to_vector(dis["gh_printed_L1"]), "g# with the printed L1");
}

// The rest of the five-bar's coordinates by the closed-form inverse kinematics (not the runtime's
// assembly), effector in its workspace.
VectorXd five_bar_posture(const Model& m, std::mt19937& rng) {
  std::uniform_real_distribution<double> ux(-0.08, 0.08), uy(0.22, 0.34);
  const double x = ux(rng), y = uy(rng);
  return mechgen::check::five_bar_inverse_kinematics(m, x, y);
}

TEST(BalancedPlant, FiveBarBalancedForNoPayloadHasTheBalancedRRLegs) {
  auto balanced = mechgen::runtime::make_model("five_bar_balanced");
  ASSERT_TRUE(balanced);
  balanced->set_parameter("mP", 0.0);
  balanced->balance();
  const auto& bal = cases()["cases"]["balance"];
  const double L1 = bal["L1"].get<double>(), L2 = bal["L2"].get<double>();
  for (const char* name : {"L11", "L21"}) EXPECT_NEAR(balanced->parameter(name), L1, kRelative * std::abs(L1));
  for (const char* name : {"L12", "L22"}) EXPECT_NEAR(balanced->parameter(name), L2, kRelative * std::abs(L2));
}

TEST(BalancedPlant, FiveBarWithTheSolutionPutInHasNoGravityTermsForEveryPayload) {
  auto balanced = mechgen::runtime::make_model("five_bar_balanced");
  auto plant = mechgen::runtime::make_model("five_bar_counter_masses");
  ASSERT_TRUE(balanced && plant);
  std::mt19937 rng(64);
  std::vector<VectorXd> postures(100);
  for (auto& q : postures) q = five_bar_posture(*plant, rng);
  const auto posture = [&](int k) { return postures[static_cast<std::size_t>(k)]; };
  for (double payload : {0.0, 0.2, 0.5, 1.0, 2.5}) {
    balanced->set_parameter("mP", payload);
    balanced->balance();
    plant->set_parameter("mP", payload);
    put_balance_into(*balanced, *plant);
    const GravityCheck g = check_gravity(*plant, balanced->balance_unknowns(), 100, posture);
    ASSERT_GT(g.cancelled, 1.0);
    EXPECT_LE(g.largest, g.tolerance()) << "payload " << payload << " kg";
    std::printf("five-bar plant, balanced for %.1f kg, 100 postures: max |g#| %.3g N, moment cancelled %.3g N\n",
                payload, g.largest, g.cancelled);
  }
}

// Balanced for no payload, carrying half a kilogram: the payload's weight is all that is left,
// g# = (0, mP g) on q# = (x, y), at every posture.
TEST(BalancedPlant, FiveBarWithCounterMassesForAnotherPayloadHasThePayloadsWeight) {
  auto balanced = mechgen::runtime::make_model("five_bar_balanced");
  auto plant = mechgen::runtime::make_model("five_bar_counter_masses");
  ASSERT_TRUE(balanced && plant);
  balanced->set_parameter("mP", 0.0);
  balanced->balance();
  plant->set_parameter("mP", 0.0);
  put_balance_into(*balanced, *plant);
  const double mP = 0.5, weight = mP * plant->parameter("g");
  plant->set_parameter("mP", mP);
  std::mt19937 rng(65);
  for (int n = 0; n < 20; ++n) {
    const VectorXd gr = reduced_gravity(*plant, five_bar_posture(*plant, rng));
    EXPECT_NEAR(gr(0), 0.0, kRelative * weight);
    EXPECT_NEAR(gr(1), weight, kRelative * weight);
  }
}

}  // namespace
