// reactions_test — the constraint multipliers of runtime/reactions.hpp and `mechsim eval`'s
// `reactions` (docs/runtime.md, docs/cli.md):
//   - against the maximal-coordinate Lagrange system [M -A^T; A 0][q''; lambda] = [E u - v - g; -b],
//     solved densely here (five_bar, the test-only four_bar_test and slider_crank_test, and the
//     Delta, whose rows are distances), for forward and inverse dynamics at consistent random
//     states, 1e-12 relative;
//   - statics by hand: the five-bar at rest holding a payload, the coupling forces at its
//     effector from the two distal links' moment balances; the slider-crank's slider normal force;
//   - a loop closed by free-form constraint rows (tests/data/reactions/four_bar_free_form.yaml):
//     against the Lagrange system, the same forces as the four-bar closed by a coupling, and the
//     statics of its coupler and rocker by hand;
//   - a posture where A loses its row rank throws SingularPosture; the solves never allocate;
//   - mechsim eval's `reactions` and `reaction_unit`: one entry per constraint name, the runtime's
//     values; mechsim simulate's reaction_ columns of the CSV against the Lagrange system at the
//     rows' own states and efforts; its ReactionLog never allocates and keeps the peaks.
#include "runtime/assembly.hpp"
#include "runtime/reactions.hpp"
#include "runtime/registry.hpp"
#include "runtime/singularity.hpp"

#include "tools/reaction_log.hpp"
#include "tools/reaction_units.hpp"

#include "four_bar_free_form_test.hpp"
#include "four_bar_test.hpp"
#include "slider_crank_test.hpp"

#include "csv_support.hpp"
#include "process_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <random>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace {

using mechgen::runtime::Model;
using FourBar = mechgen::runtime::GeneratedModel<mechgen::four_bar_test::Kernels>;
using SliderCrank = mechgen::runtime::GeneratedModel<mechgen::slider_crank_test::Kernels>;
using FreeFormFourBar = mechgen::runtime::GeneratedModel<mechgen::four_bar_free_form_test::Kernels>;
using Eigen::MatrixXd;
using Eigen::VectorXd;

std::unique_ptr<Model> five_bar(double payload) {
  auto model = mechgen::runtime::make_model("five_bar");
  model->set_parameter("mP", payload);
  return model;
}

// A consistent state near the description's assembly: independent coordinates moved by up to
// `spread`, the rest assembled; rates q' = C q#' with q#' random. Postures near a singular one
// (A°'s reciprocal condition number below 0.05, runtime/singularity.hpp: there the accelerations
// and forces grow without bound, and rounding with them) and postures out of reach are drawn again.
struct State {
  VectorXd q, qd;
};

std::optional<State> draw_state(const Model& model, std::mt19937& rng, double spread);

State random_state(const Model& model, std::mt19937& rng, double spread) {
  for (int draw = 0; draw < 1000; ++draw)
    if (auto s = draw_state(model, rng, spread); s && mechgen::runtime::constraint_rcond(model, s->q) > 0.05) return *s;
  throw std::runtime_error("no well-conditioned posture drawn");
}

std::optional<State> draw_state(const Model& model, std::mt19937& rng, double spread) {
  std::uniform_real_distribution<double> uniform(-1, 1);
  mechgen::runtime::AssemblyWorkspace aws(model);
  State s{VectorXd(model.n_coordinates()), VectorXd(model.n_coordinates())};
  for (int k = 0; k < model.n_coordinates(); ++k) s.q(k) = model.assembly_guess()[static_cast<std::size_t>(k)];
  std::vector<char> fixed(static_cast<std::size_t>(model.n_coordinates()), 0);
  for (const int k : model.independent_indices()) {
    s.q(k) += spread * uniform(rng);
    fixed[static_cast<std::size_t>(k)] = 1;
  }
  const std::unique_ptr<bool[]> mask(new bool[fixed.size()]);
  for (std::size_t k = 0; k < fixed.size(); ++k) mask[k] = fixed[k] != 0;
  if (!mechgen::runtime::assemble(model, aws, s.q, {mask.get(), fixed.size()}).ok) return std::nullopt;  // out of reach
  MatrixXd C(model.n_coordinates(), model.n_independent());
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Crow(C.rows(), C.cols());
  model.complement(s.q.data(), Crow.data());
  VectorXd rates(model.n_independent());
  for (int k = 0; k < rates.size(); ++k) rates(k) = uniform(rng);
  s.qd = Crow * rates;
  return s;
}

// The independent computation: the Lagrange system in every coordinate, one dense LU.
struct Lagrange {
  VectorXd qdd, lambda;
};

Lagrange lagrange_system(const Model& model, const VectorXd& q, const VectorXd& qd, const VectorXd& u) {
  const int n = model.n_coordinates();
  const int m = model.n_constraints();
  using RowMatrix = mechgen::runtime::RowMatrix;
  RowMatrix M(n, n), A(m, n);
  VectorXd v(n), g(n), b(m);
  model.model(q.data(), qd.data(), M.data(), v.data(), g.data());
  model.constraint_jacobian(q.data(), A.data());
  model.constraint_bias(q.data(), qd.data(), b.data());
  MatrixXd E = MatrixXd::Zero(n, model.n_actuators());
  for (int a = 0; a < model.n_actuators(); ++a) E(model.actuator_coordinates()[static_cast<std::size_t>(a)], a) = 1;
  MatrixXd K = MatrixXd::Zero(n + m, n + m);
  K.topLeftCorner(n, n) = M;
  K.topRightCorner(n, m) = -A.transpose();
  K.bottomLeftCorner(m, n) = A;
  VectorXd rhs(n + m);
  rhs << E * u - v - g, -b;
  const VectorXd x = K.fullPivLu().solve(rhs);
  return {x.head(n), x.tail(m)};
}

// Both sides solve linear systems of at most ten unknowns from the same kernel values, with
// condition numbers below 1e3 at these states: their difference is rounding, ~1e-13 of the
// largest entry; 1e-12 of it leaves a factor of ten.
void expect_close(const VectorXd& actual, const VectorXd& expected, const char* what) {
  const double scale = std::max(1.0, expected.cwiseAbs().maxCoeff());
  EXPECT_LE((actual - expected).cwiseAbs().maxCoeff(), 1e-12 * scale) << what << "\n"
                                                                      << actual.transpose() << "\n"
                                                                      << expected.transpose();
}

void check_against_lagrange(const Model& model, unsigned seed, double spread = 0.2) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-2, 2);
  mechgen::runtime::ReactionWorkspace ws(model);
  for (int trial = 0; trial < 20; ++trial) {
    const State s = random_state(model, rng, spread);
    VectorXd u(model.n_actuators());
    for (int a = 0; a < u.size(); ++a) u(a) = uniform(rng);
    VectorXd qdd(model.n_coordinates()), lambda(model.n_constraints());
    ASSERT_TRUE(mechgen::runtime::forward_reactions(model, ws, s.q, s.qd, u, qdd, lambda));
    const Lagrange expected = lagrange_system(model, s.q, s.qd, u);
    expect_close(qdd, expected.qdd, "forward q''");
    expect_close(lambda, expected.lambda, "forward lambda");

    // Inverse dynamics: the independent accelerations of that motion give back u and lambda.
    VectorXd qdd_independent(model.n_independent());
    for (int k = 0; k < qdd_independent.size(); ++k) qdd_independent(k) = qdd(model.independent_indices()[k]);
    VectorXd u_back(model.n_actuators()), lambda_back(model.n_constraints());
    ASSERT_TRUE(mechgen::runtime::inverse_reactions(model, ws, s.q, s.qd, qdd_independent, u_back, lambda_back));
    expect_close(u_back, u, "inverse u");
    expect_close(lambda_back, expected.lambda, "inverse lambda");
  }
}

TEST(Reactions, FiveBarAgreesWithTheLagrangeSystem) { check_against_lagrange(*five_bar(0.4), 1); }
TEST(Reactions, FourBarAgreesWithTheLagrangeSystem) { check_against_lagrange(FourBar(), 2); }
TEST(Reactions, SliderCrankAgreesWithTheLagrangeSystem) { check_against_lagrange(SliderCrank(), 3); }
// The Delta's legs close by distances (|r_a - r_b|^2 - l^2 rows): spatial, with multipliers in N/m.
TEST(Reactions, DeltaAgreesWithTheLagrangeSystem) {
  check_against_lagrange(*mechgen::runtime::make_model("delta"), 7, 0.02);
}

// The five-bar at rest with gravity-compensating torques, payload mP at the effector P. Each
// distal link j (mass m2, centre lg2 from its elbow, length l2, absolute angle a_j = th_j1 + th_j2)
// turns freely about its elbow, so the moment about the elbow of the force -lambda_j that the
// effector exerts at its tip balances its weight:
//   l2 (cos a, sin a) x (-lambda_j) + lg2 (cos a, sin a) x (0, -m2 g) = 0
//   =>  n_j . lambda_j = k_j,  n_j = (sin a, -cos a),  k_j = (lg2 / l2) m2 g cos a.
// The effector (mass mP, no actuator) balances its weight with the two couplings:
//   lambda_1 + lambda_2 = (0, mP g).
// With lambda_j = alpha_j t_j + k_j n_j (t_j = (cos a, sin a)), alpha by Cramer's rule.
TEST(Reactions, FiveBarHoldingAPayloadSharesItAsStaticsSays) {
  const double mP = 0.7;
  auto model = five_bar(mP);
  const double l2 = model->parameter(model->parameter_index("l2"));
  const double lg2 = model->parameter(model->parameter_index("lg2"));
  const double m2 = model->parameter(model->parameter_index("m2"));
  const double g = model->parameter(model->parameter_index("g"));
  std::mt19937 rng(4);
  mechgen::runtime::ReactionWorkspace ws(*model);
  for (int trial = 0; trial < 10; ++trial) {
    State s = random_state(*model, rng, 0.03);
    s.qd.setZero();
    const VectorXd rest = VectorXd::Zero(model->n_independent());
    VectorXd u(model->n_actuators()), lambda(model->n_constraints());
    ASSERT_TRUE(mechgen::runtime::inverse_reactions(*model, ws, s.q, s.qd, rest, u, lambda));

    auto at = [&](const char* name) { return s.q(mechgen::runtime::index_of(model->coordinate_names(), name)); };
    const double a[2] = {at("th11") + at("th12"), at("th21") + at("th22")};
    Eigen::Vector2d t[2], n[2];
    double k[2];
    Eigen::Vector2d r(0, mP * g);
    for (int j = 0; j < 2; ++j) {
      t[j] = {std::cos(a[j]), std::sin(a[j])};
      n[j] = {std::sin(a[j]), -std::cos(a[j])};
      k[j] = lg2 / l2 * m2 * g * std::cos(a[j]);
      r -= k[j] * n[j];
    }
    auto cross = [](const Eigen::Vector2d& p, const Eigen::Vector2d& w) { return p.x() * w.y() - p.y() * w.x(); };
    const double det = cross(t[0], t[1]);
    const double alpha[2] = {cross(r, t[1]) / det, cross(t[0], r) / det};
    VectorXd expected(4);
    expected << alpha[0] * t[0] + k[0] * n[0], alpha[1] * t[1] + k[1] * n[1];
    // Rows: effector.P = leg1.tip (x), (y), effector.P = leg2.tip (x), (y).
    ASSERT_EQ(std::string(model->constraint_names()[0]), "effector.P = leg1.tip (x)");
    ASSERT_EQ(std::string(model->constraint_names()[3]), "effector.P = leg2.tip (y)");
    expect_close(lambda, expected, "five-bar coupling forces");
  }
}

// The slider-crank at rest, crank held by its torque: the slider (mass m, on the x axis, free
// along it) is pushed only by the rod at P and gravity, so the rod's force on it has no x
// component and carries the part of its weight the guide does not: the coupling
// [crank.P, slider.P] puts -lambda on the slider: -lambda_x = 0. The rod (free at the crank pin,
// centre at l/2) balances moments about the pin: (P - pin) x lambda + (l/2)(cos ph, sin ph) x
// (0, -m g) = 0, lambda_x = 0  =>  l cos(ph) lambda_y = (l/2) m g cos(ph): lambda_y = m g / 2.
TEST(Reactions, SliderCrankAtRestAsStaticsSays) {
  SliderCrank model;
  const double m = model.parameter(model.parameter_index("m"));
  const double g = model.parameter(model.parameter_index("g"));
  std::mt19937 rng(5);
  mechgen::runtime::ReactionWorkspace ws(model);
  for (int trial = 0; trial < 10; ++trial) {
    State s = random_state(model, rng, 0.5);
    s.qd.setZero();
    VectorXd u(model.n_actuators()), lambda(model.n_constraints());
    ASSERT_TRUE(
        mechgen::runtime::inverse_reactions(model, ws, s.q, s.qd, VectorXd::Zero(model.n_independent()), u, lambda));
    ASSERT_EQ(lambda.size(), model.n_dimensions());  // the coupling's rows only: s moves along x
    VectorXd expected(2);
    expected << 0, m * g / 2;
    expect_close(lambda, expected, "slider-crank rod force");
  }
}

// ---- a loop closed by free-form rows ---------------------------------------------------------

TEST(Reactions, FreeFormRowsAgreeWithTheLagrangeSystem) { check_against_lagrange(FreeFormFourBar(), 8); }

// The free-form rows are the pin's x and y, coupler's end minus rocker's, as the coupling
// [crank.B, rocker.B] of four_bar_test writes them (same links and masses): the same multipliers
// at the same states, 1e-12 (rounding of two different kernel sets).
TEST(Reactions, FreeFormRowsCarryTheCouplingsForces) {
  FourBar coupled;
  FreeFormFourBar free_form;
  ASSERT_EQ(std::string(free_form.constraint_names()[0]).rfind("constraint 1 (line ", 0), 0u);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> uniform(-2, 2);
  mechgen::runtime::ReactionWorkspace ws_coupled(coupled), ws_free(free_form);
  for (int trial = 0; trial < 10; ++trial) {
    const State s = random_state(coupled, rng, 3.0);  // th1 anywhere: the crank turns fully
    const VectorXd u = VectorXd::Constant(1, uniform(rng));
    VectorXd qdd(3), lambda_coupled(2), lambda_free(2);
    ASSERT_TRUE(mechgen::runtime::forward_reactions(coupled, ws_coupled, s.q, s.qd, u, qdd, lambda_coupled));
    ASSERT_TRUE(mechgen::runtime::forward_reactions(free_form, ws_free, s.q, s.qd, u, qdd, lambda_free));
    expect_close(lambda_free, lambda_coupled, "free-form rows against the coupling");
  }
}

// At rest, crank held by its torque, with three different masses. The pin force F = lambda acts
// on the coupler (the rows are its end minus the rocker's), -F on the rocker. The coupler (angle
// th2, centre at b/2) turns freely about the crank pin, the rocker (th3, centre at c/2) about its
// pivot; their moment balances, p x w = p_x w_y - p_y w_x:
//   b (cos th2, sin th2) x F + (b/2)(cos th2, sin th2) x (0, -m2 g) = 0
//        => -sin th2 F_x + cos th2 F_y =  m2 g cos th2 / 2
//   c (cos th3, sin th3) x (-F) + (c/2)(cos th3, sin th3) x (0, -m3 g) = 0
//        => -sin th3 F_x + cos th3 F_y = -m3 g cos th3 / 2
// solved by Cramer's rule (determinant sin(th3 - th2), away from zero off the dead points).
TEST(Reactions, FreeFormRowsAtRestAsStaticsSays) {
  FreeFormFourBar model;
  model.params().m1 = 0.4;
  model.params().m2 = 0.7;
  model.params().m3 = 1.3;
  const double g = model.params().g, m2 = model.params().m2, m3 = model.params().m3;
  std::mt19937 rng(10);
  mechgen::runtime::ReactionWorkspace ws(model);
  for (int trial = 0; trial < 10; ++trial) {
    State s = random_state(model, rng, 3.0);
    s.qd.setZero();
    VectorXd u(1), lambda(2);
    ASSERT_TRUE(mechgen::runtime::inverse_reactions(model, ws, s.q, s.qd, VectorXd::Zero(1), u, lambda));
    const double th2 = s.q(1), th3 = s.q(2);
    const Eigen::Matrix2d K{{-std::sin(th2), std::cos(th2)}, {-std::sin(th3), std::cos(th3)}};
    const Eigen::Vector2d w(m2 * g * std::cos(th2) / 2, -m3 * g * std::cos(th3) / 2);
    const double det = K.determinant();
    ASSERT_GT(std::abs(det), 0.05) << "near a dead point";
    const Eigen::Vector2d F((w(0) * K(1, 1) - K(0, 1) * w(1)) / det, (K(0, 0) * w(1) - w(0) * K(1, 0)) / det);
    expect_close(lambda, F, "pin force at rest");
  }
}

// The four-bar's A (2 x 3) at th = 0 for crank, coupler and rocker: every column along y, rank 1.
TEST(Reactions, LostRowRankThrowsSingularPosture) {
  FourBar model;
  mechgen::runtime::ReactionWorkspace ws(model);
  const VectorXd zero = VectorXd::Zero(model.n_coordinates());
  VectorXd lambda(model.n_constraints());
  EXPECT_THROW(mechgen::runtime::constraint_multipliers(model, ws, zero, zero, zero,
                                                        VectorXd::Zero(model.n_actuators()), lambda),
               mechgen::runtime::SingularPosture);
}

TEST(Reactions, SolvesWithoutAllocating) {
  auto model = five_bar(0.3);
  std::mt19937 rng(6);
  const State s = random_state(*model, rng, 0.1);
  mechgen::runtime::ReactionWorkspace ws(*model);
  VectorXd u = VectorXd::Constant(model->n_actuators(), 0.5), qdd(model->n_coordinates());
  VectorXd lambda(model->n_constraints()), rest = VectorXd::Zero(model->n_independent());
  Eigen::internal::set_is_malloc_allowed(false);
  const bool forward = mechgen::runtime::forward_reactions(*model, ws, s.q, s.qd, u, qdd, lambda);
  const bool inverse = mechgen::runtime::inverse_reactions(*model, ws, s.q, s.qd, rest, u, lambda);
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_TRUE(forward && inverse);
}

// ---- mechsim simulate's log of the reactions ----------------------------------------------------

// A sample as the simulator hands it over.
struct SampleData {
  double t = 0;
  VectorXd q, qd, u, q_ref, qd_ref;
  mechgen::runtime::Sample view() const { return {t, q, qd, u, q_ref, qd_ref, 0.0, 0.0}; }
};

TEST(ReactionLog, GivesTheMultipliersAndTheirPeaksWithoutAllocating) {
  auto model = five_bar(0.3);
  std::mt19937 rng(11);
  mechgen::tools::ReactionLog log(*model);
  mechgen::runtime::ReactionWorkspace ws(*model);
  VectorXd peak = VectorXd::Zero(model->n_constraints()), qdd(model->n_coordinates());
  for (int k = 0; k < 5; ++k) {
    const State s = random_state(*model, rng, 0.1);
    const SampleData sample{0.1 * k, s.q, s.qd, VectorXd::Constant(2, 0.4 - 0.2 * k), VectorXd::Zero(2),
                            VectorXd::Zero(2)};
    Eigen::internal::set_is_malloc_allowed(false);
    log.add(sample.view());
    Eigen::internal::set_is_malloc_allowed(true);
    VectorXd lambda(model->n_constraints());
    ASSERT_TRUE(mechgen::runtime::forward_reactions(*model, ws, s.q, s.qd, sample.u, qdd, lambda));
    EXPECT_EQ(log.lambda(), lambda);  // the same computation
    peak = peak.cwiseMax(lambda.cwiseAbs());
    EXPECT_EQ(log.peak(), peak);
  }
}

// The unit follows the kind of row: couplings N, distances N/m, free-form rows none.
TEST(ReactionUnits, FollowTheKindOfRow) {
  for (std::string_view name : five_bar(0)->constraint_names())
    EXPECT_STREQ(mechgen::tools::reaction_unit(name), "N") << name;
  for (std::string_view name : mechgen::runtime::make_model("delta")->constraint_names())
    EXPECT_STREQ(mechgen::tools::reaction_unit(name), "N/m") << name;
  for (std::string_view name : FreeFormFourBar().constraint_names())
    EXPECT_EQ(mechgen::tools::reaction_unit(name), nullptr) << name;
}

// ---- mechsim eval ----------------------------------------------------------------------------

// `mechsim eval ARGS` (ARGS: words separated by spaces), its JSON.
nlohmann::json mechsim_eval(const std::string& args) {
  std::vector<std::string> words{"eval"};
  std::istringstream in(args);
  for (std::string w; in >> w;) words.push_back(w);
  const process_support::RunResult r = process_support::run(MECHSIM_PATH, words);
  EXPECT_EQ(r.exit_code, 0) << args << ": " << r.err;
  return nlohmann::json::parse(r.out);
}

VectorXd values(const nlohmann::json& object, std::span<const std::string_view> names) {
  VectorXd v(static_cast<Eigen::Index>(names.size()));
  for (std::size_t k = 0; k < names.size(); ++k) v(static_cast<Eigen::Index>(k)) = object.at(std::string(names[k]));
  return v;
}

// mechsim prints 17 significant digits and solves the same way: the runtime at the printed state
// agrees to rounding of the printed values, 1e-12 of the largest multiplier.
TEST(ReactionsCli, EvalGivesOneMultiplierPerConstraintRow) {
  auto model = five_bar(0.5);
  for (const std::string dynamics : {"--tau tau1=0.3,tau2=-0.2", "--qdd x=0.1,y=-0.2"}) {
    const auto out = mechsim_eval("five_bar --param mP=0.5 --q x=0.02,y=0.3 --qd x=0.1,y=0.05 " + dynamics);
    ASSERT_TRUE(out.contains("reactions")) << dynamics;
    const auto& reactions = out["reactions"];
    ASSERT_EQ(reactions.size(), static_cast<std::size_t>(model->n_constraints()));
    const VectorXd q = values(out["q"], model->coordinate_names());
    const VectorXd qd = values(out["qd"], model->coordinate_names());
    const VectorXd qdd = values(out["qdd"], model->coordinate_names());
    const VectorXd u = dynamics.starts_with("--tau") ? VectorXd(Eigen::Vector2d(0.3, -0.2))
                                                     : values(out["tau"], model->actuator_names());
    mechgen::runtime::ReactionWorkspace ws(*model);
    VectorXd lambda(model->n_constraints());
    mechgen::runtime::constraint_multipliers(*model, ws, q, qd, qdd, u, lambda);
    expect_close(values(reactions, model->constraint_names()), lambda, dynamics.c_str());
  }
  EXPECT_EQ(mechsim_eval("five_bar --q x=0.02,y=0.3 --qdd x=0,y=0")["reaction_unit"]["effector.P = leg1.tip (x)"],
            "N");
  // Without dynamics there is no q'' and no multiplier; a serial mechanism has no constraint.
  EXPECT_FALSE(mechsim_eval("five_bar --q x=0.02,y=0.3").contains("reactions"));
  EXPECT_FALSE(mechsim_eval("rr --q th1=0.1,th2=0.2 --tau tau1=1").contains("reactions"));
}

}  // namespace

// ---- mechsim simulate ------------------------------------------------------------------------

namespace {

// The rows of `table` named `prefix` + each of `names`, at row i.
VectorXd row_values(const csv_support::Table& table, std::size_t i, const std::string& prefix,
                    std::span<const std::string_view> names) {
  VectorXd v(static_cast<Eigen::Index>(names.size()));
  for (std::size_t k = 0; k < names.size(); ++k)
    v(static_cast<Eigen::Index>(k)) = table.rows[i][table.column(prefix + std::string(names[k]))];
  return v;
}

}  // namespace

// Every row of `mechsim simulate five_bar --csv` (a payload the controller does not know, so that
// the efforts are not the model's): its reaction_ columns are the Lagrange system's multipliers
// at the row's own q, q' and u. The CSV's 17 digits give back the doubles written, so the two
// differ by the solves' rounding as above: 1e-12 of the largest multiplier.
TEST(ReactionsCli, SimulateCsvRowsAgreeWithTheLagrangeSystem) {
  std::string folder = (std::filesystem::temp_directory_path() / "reactions_csv_XXXXXX").string();
  ASSERT_NE(mkdtemp(folder.data()), nullptr);
  const std::filesystem::path csv = std::filesystem::path(folder) / "run.csv";
  const process_support::RunResult r =
      process_support::run(MECHSIM_PATH, {"simulate", "five_bar", "--duration", "0.3", "--param", "mP=0",
                                          "--plant-param", "mP=0.5", "--csv", csv.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const csv_support::Table table = csv_support::read_csv(csv);
  std::filesystem::remove_all(folder);
  ASSERT_EQ(table.rows.size(), 301u);
  auto plant = five_bar(0.5);
  double largest = 0;
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const VectorXd q = row_values(table, i, "", plant->coordinate_names());
    const VectorXd qd = row_values(table, i, "d_", plant->coordinate_names());
    const VectorXd u = row_values(table, i, "", plant->actuator_names());
    const VectorXd lambda = row_values(table, i, "reaction_", plant->constraint_names());
    expect_close(lambda, lagrange_system(*plant, q, qd, u).lambda, ("row " + std::to_string(i)).c_str());
    largest = std::max(largest, lambda.cwiseAbs().maxCoeff());
  }
  EXPECT_GT(largest, 1.0);  // the payload's weight alone is 4.9 N
}
