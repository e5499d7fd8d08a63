// runtime_dynamics_test — the runtime's dynamics through the generated kernels:
//   * exam: the RR reference cases of docs/method.md §7 (M#, v#, g#, tau), 1e-12 relative;
//   * check: M# symmetric positive definite at random states; forward then inverse dynamics
//     gives back the efforts, also for non-square actuation and a constrained model (C, D not
//     trivial);
//   * exam: the RR-with-counter-masses cases RRM-1..3 through the rr_masses kernels;
//   * check: the stacked system [C^T M; A] q'' = [Q u - C^T (v + g); -b] gives the reduced
//     form's q'' (five_bar, rr_masses, rr, circle) at random consistent states, 1e-12;
//   * the hot paths (forward_dynamics, forward_dynamics_stacked, inverse_dynamics) never touch the heap, under Eigen's
//     allocation guard (this file links mechgen_runtime_checked, where the guard is armed).
#include "runtime/assembly.hpp"
#include "runtime/dynamics.hpp"
#include "runtime/registry.hpp"

#include "check_support.hpp"
#include "rr.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#ifndef EIGEN_RUNTIME_NO_MALLOC
#error "this test must be built with EIGEN_RUNTIME_NO_MALLOC (link mechgen_runtime_checked)"
#endif

namespace {

using mechgen::runtime::GeneratedModel;
using mechgen::runtime::Model;
using mechgen::runtime::RowMatrix;
using mechgen::runtime::Workspace;
using Eigen::VectorXd;

// ---- helpers ------------------------------------------------------------------------------

const nlohmann::json& cases() { return mechgen::check::cases(MECHGEN_TEST_DATA_DIR); }
using mechgen::check::expect_matches_case;
using mechgen::check::to_vector;

// Norm-wise relative agreement (for round trips, where no entry is special).
void expect_close(const Eigen::Ref<const VectorXd>& actual, const Eigen::Ref<const VectorXd>& expected,
                  double rel, const std::string& what) {
  ASSERT_EQ(actual.size(), expected.size()) << what;
  const double scale = std::max(expected.cwiseAbs().maxCoeff(), 1e-300);
  EXPECT_LE((actual - expected).cwiseAbs().maxCoeff(), rel * scale)
      << what << "\n  actual   " << actual.transpose() << "\n  expected " << expected.transpose();
}

std::unique_ptr<Model> rr_with_case_parameters() {
  auto model = mechgen::runtime::make_model("rr");
  for (const auto& [name, value] : cases()["parameters"].items()) {
    const int i = mechgen::runtime::index_of(model->parameter_names(), name);
    if (i >= 0) model->set_parameter(i, std::stod(value.get<std::string>()));
  }
  return model;
}

VectorXd independent_part(const Model& model, const VectorXd& all) {
  VectorXd part(model.n_independent());
  for (int k = 0; k < model.n_independent(); ++k) part(k) = all(model.independent_indices()[k]);
  return part;
}

// ---- test-only models: the runtime must not assume C = I, D = 0 or a square Q ------------------

// The RR arm driven at the elbow only (acrobot): Q is 2 x 1, inverse dynamics is least squares.
struct AcrobotKernels : mechgen::rr::Kernels {
  static constexpr std::string_view mechanism_name = "acrobot";
  static constexpr int n_actuators = 1;
  static constexpr std::array<std::string_view, 1> actuator_names{"tau2"};
  static constexpr std::array<int, 1> actuator_coordinates{1};
  static void actuation(const Params&, const double*, double* Q) noexcept { Q[0] = 0; Q[1] = 1; }
  // The rr kernel set's own would write rr's Q.
  static void reduced_dynamics(const Params& P, const double* q, const double* qd, double* Mr, double* vr,
                               double* gr, double* Q, double* C, double* D) noexcept {
    reduced_model(P, q, qd, Mr, vr, gr);
    actuation(P, q, Q);
    complement(P, q, C);
    complement_bias(P, q, qd, D);
  }
};

// The RR arm with two motors on the elbow: Q is 2 x 3, inverse dynamics gives minimum-norm efforts.
struct RedundantRRKernels : mechgen::rr::Kernels {
  static constexpr std::string_view mechanism_name = "redundant_rr";
  static constexpr int n_actuators = 3;
  static constexpr std::array<std::string_view, 3> actuator_names{"tau1", "tau2", "tau2b"};
  static constexpr std::array<int, 3> actuator_coordinates{0, 1, 1};
  static void actuation(const Params&, const double*, double* Q) noexcept {
    Q[0] = 1; Q[1] = 0; Q[2] = 0;
    Q[3] = 0; Q[4] = 1; Q[5] = 1;
  }
  // The rr kernel set's own would write rr's Q.
  static void reduced_dynamics(const Params& P, const double* q, const double* qd, double* Mr, double* vr,
                               double* gr, double* Q, double* C, double* D) noexcept {
    reduced_model(P, q, qd, Mr, vr, gr);
    actuation(P, q, Q);
    complement(P, q, C);
    complement_bias(P, q, qd, D);
  }
};

// A point mass on the circle x^2 + y^2 = R^2 (a pendulum in Cartesian coordinates), q = [x, y],
// q# = [x], pushed along x: a closed-form instance of the constrained model (valid for y != 0).
//   phi = x^2 + y^2 - R^2,  A = [2x, 2y],  b = 2 (x'^2 + y'^2)
//   C = [1; -x/y],  D = [0; -(x'^2 + y'^2)/y],  Q = C^T e_x = 1
//   M# = m (1 + x^2/y^2),  v# = C^T M D = m x (x'^2 + y'^2)/y^2,  g# = C^T [0; m g] = -m g x/y
struct CircleKernels {
  struct Params {
    double m = 1.5;
    double g = 9.81;
    double R = 0.7;
  };
  static constexpr std::string_view mechanism_name = "circle";
  static constexpr int n_coordinates = 2, n_independent = 1, n_constraints = 1, n_actuators = 1,
                       n_parameters = 3, n_points = 0, n_dimensions = 2;
  static constexpr std::array<std::string_view, 2> coordinate_names{"x", "y"};
  static constexpr std::array<int, 1> independent_indices{0};
  static constexpr std::array<std::string_view, 1> actuator_names{"fx"};
  static constexpr std::array<int, 1> actuator_coordinates{0};
  static constexpr std::array<std::string_view, 3> parameter_names{"m", "g", "R"};
  static constexpr std::array<std::string_view, 0> point_names{};
  static constexpr std::array<double, 2> assembly_guess{1.0, 0.0};
  static constexpr std::array<std::string_view, 1> constraint_names{"on the circle"};
  static constexpr std::array<std::string_view, 0> balance_unknowns{}, balance_closed_forms{}, balance_fixed_by{};
  static constexpr int mass_matrix_constant = -1, velocity_terms_vanish = -1;
  static void balance(Params&) noexcept {}
  static double get_parameter(const Params& P, int i) noexcept { return i == 0 ? P.m : i == 1 ? P.g : P.R; }
  static void set_parameter(Params& P, int i, double value) noexcept {
    (i == 0 ? P.m : i == 1 ? P.g : P.R) = value;
  }
  static double speed2(const double* qd) noexcept { return qd[0] * qd[0] + qd[1] * qd[1]; }
  static void mass_matrix(const Params& P, const double*, double* M) noexcept {
    M[0] = P.m; M[1] = 0; M[2] = 0; M[3] = P.m;
  }
  static void velocity_terms(const Params&, const double*, const double*, double* v) noexcept { v[0] = v[1] = 0; }
  static void gravity(const Params& P, const double*, double* g) noexcept { g[0] = 0; g[1] = P.m * P.g; }
  static void model(const Params& P, const double* q, const double* qd, double* M, double* v, double* g) noexcept {
    mass_matrix(P, q, M); velocity_terms(P, q, qd, v); gravity(P, q, g);
  }
  static void constraints(const Params& P, const double* q, double* phi) noexcept {
    phi[0] = q[0] * q[0] + q[1] * q[1] - P.R * P.R;
  }
  static void constraint_jacobian(const Params&, const double* q, double* A) noexcept { A[0] = 2 * q[0]; A[1] = 2 * q[1]; }
  static void constraint_bias(const Params&, const double*, const double* qd, double* b) noexcept { b[0] = 2 * speed2(qd); }
  static void complement(const Params&, const double* q, double* C) noexcept { C[0] = 1; C[1] = -q[0] / q[1]; }
  static void complement_bias(const Params&, const double* q, const double* qd, double* D) noexcept {
    D[0] = 0; D[1] = -speed2(qd) / q[1];
  }
  static void actuation(const Params&, const double*, double* Q) noexcept { Q[0] = 1; }
  static void reduced_mass_matrix(const Params& P, const double* q, double* Mr) noexcept {
    Mr[0] = P.m * (1 + q[0] * q[0] / (q[1] * q[1]));
  }
  static void reduced_velocity_terms(const Params& P, const double* q, const double* qd, double* vr) noexcept {
    vr[0] = P.m * q[0] * speed2(qd) / (q[1] * q[1]);
  }
  static void reduced_gravity(const Params& P, const double* q, double* gr) noexcept { gr[0] = -P.m * P.g * q[0] / q[1]; }
  static void reduced_model(const Params& P, const double* q, const double* qd, double* Mr, double* vr, double* gr) noexcept {
    reduced_mass_matrix(P, q, Mr); reduced_velocity_terms(P, q, qd, vr); reduced_gravity(P, q, gr);
  }
  static void point_positions(const Params&, const double*, double*) noexcept {}
  static void point_jacobian(const Params&, const double*, double*) noexcept {}
  static void point_bias(const Params&, const double*, const double*, double*) noexcept {}
};

// A random admissible state of a model: for the circle, on the lower half circle, moving along it.
struct State {
  VectorXd q, qd, u;
};

State random_state(const Model& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-3, 3), effort(-5, 5);
  State s{VectorXd(model.n_coordinates()), VectorXd(model.n_coordinates()), VectorXd(model.n_actuators())};
  if (model.name() == "circle") {
    const double R = model.parameter(2);
    const double theta = std::uniform_real_distribution<double>(-M_PI + 0.3, -0.3)(rng);
    const double omega = rate(rng);
    s.q << R * std::cos(theta), R * std::sin(theta);
    s.qd << -R * std::sin(theta) * omega, R * std::cos(theta) * omega;
  } else if (model.n_constraints() > 0) {
    // A closed chain: a consistent state near the assembly guess (independent coordinates
    // moved by up to 0.05, the rest assembled; rates through A q' = 0).
    std::uniform_real_distribution<double> nudge(-0.05, 0.05);
    mechgen::runtime::AssemblyWorkspace aws(model);
    const auto n = static_cast<std::size_t>(model.n_coordinates());
    std::unique_ptr<bool[]> fixed(new bool[n]());  // std::vector<bool> has no span
    for (int i : model.independent_indices()) fixed[static_cast<std::size_t>(i)] = true;
    const std::span<const bool> mask(fixed.get(), n);
    // Bounded: a broken assembly fails the test here instead of hanging it.
    constexpr int kAttempts = 100;
    int attempt = 0;
    for (; attempt < kAttempts; ++attempt) {
      for (int i = 0; i < model.n_coordinates(); ++i) s.q(i) = model.assembly_guess()[static_cast<std::size_t>(i)];
      for (int i : model.independent_indices()) s.q(i) += nudge(rng), s.qd(i) = rate(rng);
      if (mechgen::runtime::assemble(model, aws, s.q, mask).ok &&
          mechgen::runtime::complete_rates(model, aws, s.q, s.qd, mask).ok)
        break;
    }
    if (attempt == kAttempts)
      throw std::runtime_error(std::string(model.name()) + ": no consistent random state in " +
                               std::to_string(kAttempts) + " attempts near the assembly guess");
  } else {
    for (int i = 0; i < model.n_coordinates(); ++i) s.q(i) = angle(rng), s.qd(i) = rate(rng);
  }
  for (int i = 0; i < model.n_actuators(); ++i) s.u(i) = effort(rng);
  return s;
}

std::vector<std::unique_ptr<Model>> every_model() {
  std::vector<std::unique_ptr<Model>> models;
  for (std::string_view name : mechgen::runtime::model_names()) models.push_back(mechgen::runtime::make_model(name));
  models.push_back(std::make_unique<GeneratedModel<AcrobotKernels>>());
  models.push_back(std::make_unique<GeneratedModel<RedundantRRKernels>>());
  models.push_back(std::make_unique<GeneratedModel<CircleKernels>>());
  return models;
}

// ---- registry -----------------------------------------------------------------------------

TEST(Registry, KnowsTheBuiltInMechanisms) {
  const auto& names = mechgen::runtime::model_names();
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  for (std::string_view name : {"point_mass", "rr"}) {
    ASSERT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
    auto model = mechgen::runtime::make_model(name);
    ASSERT_NE(model, nullptr) << name;
    EXPECT_EQ(model->name(), name);
  }
  EXPECT_EQ(mechgen::runtime::make_model("no_such_mechanism"), nullptr);
}

TEST(Registry, RRDefaultsAreTheCasesParameters) {
  auto model = mechgen::runtime::make_model("rr");
  for (int i = 0; i < model->n_parameters(); ++i) {
    const std::string name(model->parameter_names()[i]);
    ASSERT_TRUE(cases()["parameters"].contains(name)) << name;
    EXPECT_EQ(model->default_parameter(i), std::stod(cases()["parameters"][name].get<std::string>())) << name;
    EXPECT_EQ(model->parameter(i), model->default_parameter(i)) << name;
  }
  EXPECT_THROW(model->parameter(model->n_parameters()), std::out_of_range);
  EXPECT_THROW(model->set_parameter(-1, 0.0), std::out_of_range);
}

// ---- exam: reference cases RR-1..3 ---------------------------------------------------------

TEST(ExamPaperRR, RuntimeReducedModelAndTorquesMatchCases) {
  auto model = rr_with_case_parameters();
  Workspace ws(*model);
  const auto& rr_cases = cases()["cases"]["RR"];
  ASSERT_EQ(rr_cases.size(), 3u);
  for (std::size_t k = 0; k < rr_cases.size(); ++k) {
    const auto& c = rr_cases[k];
    const std::string name = "RR-" + std::to_string(k + 1) + " ";
    const VectorXd q = to_vector(c["theta"]), qd = to_vector(c["dtheta"]), qdd = to_vector(c["ddtheta"]);

    RowMatrix Mr(2, 2);
    VectorXd vr(2), gr(2);
    model->reduced_model(q.data(), qd.data(), Mr.data(), vr.data(), gr.data());
    expect_matches_case(Eigen::Map<const VectorXd>(Mr.data(), 4), to_vector(c["Mh"]), name + "M#");  // row-major
    expect_matches_case(vr, to_vector(c["vh"]), name + "v#");
    expect_matches_case(gr, to_vector(c["gh"]), name + "g#");

    // The separate kernels agree with the combined one.
    RowMatrix Mr_alone(2, 2);
    VectorXd vr_alone(2), gr_alone(2);
    model->reduced_mass_matrix(q.data(), Mr_alone.data());
    model->reduced_velocity_terms(q.data(), qd.data(), vr_alone.data());
    model->reduced_gravity(q.data(), gr_alone.data());
    EXPECT_EQ(Mr_alone, Mr) << name;
    EXPECT_EQ(vr_alone, vr) << name;
    EXPECT_EQ(gr_alone, gr) << name;

    VectorXd tau(2);
    ASSERT_TRUE(mechgen::runtime::inverse_dynamics(*model, ws, q, qd, qdd, tau)) << name;
    expect_matches_case(tau, to_vector(c["tau"]), name + "tau");
  }
}

TEST(ExamPointMass, MassAndGravity) {
  auto model = mechgen::runtime::make_model("point_mass");
  const double m = model->parameter("m");
  const double g = model->parameter("g");
  const VectorXd q = VectorXd::Random(2), qd = VectorXd::Random(2);
  RowMatrix Mr(2, 2);
  VectorXd vr(2), gr(2);
  model->reduced_model(q.data(), qd.data(), Mr.data(), vr.data(), gr.data());
  EXPECT_EQ(Mr, m * RowMatrix::Identity(2, 2));
  EXPECT_EQ(vr, VectorXd::Zero(2));
  EXPECT_EQ(gr, (VectorXd(2) << 0, m * g).finished());
}

// ---- check: invariants at random states -----------------------------------------------------

TEST(CheckRandomPostures, ReducedMassMatrixIsSymmetricPositiveDefinite) {
  std::mt19937 rng(20240611);
  for (const auto& model : every_model()) {
    const int n = model->n_independent();
    RowMatrix Mr(n, n);
    for (int trial = 0; trial < 100; ++trial) {
      const State s = random_state(*model, rng);
      model->reduced_mass_matrix(s.q.data(), Mr.data());
      const double scale = Mr.cwiseAbs().maxCoeff();
      EXPECT_LE((Mr - Mr.transpose()).cwiseAbs().maxCoeff(), 1e-15 * scale) << model->name();
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(Mr);
      EXPECT_GT(eig.eigenvalues().minCoeff(), 1e-9 * scale) << model->name() << " q = " << s.q.transpose();
    }
  }
}

TEST(CheckRandomPostures, ForwardThenInverseDynamicsRoundTrip) {
  std::mt19937 rng(7);
  for (const auto& model : every_model()) {
    Workspace ws(*model);
    VectorXd qdd(model->n_coordinates()), u_back(model->n_actuators());
    for (int trial = 0; trial < 100; ++trial) {
      const State s = random_state(*model, rng);
      ASSERT_TRUE(mechgen::runtime::forward_dynamics(*model, ws, s.q, s.qd, s.u, qdd)) << model->name();
      ASSERT_TRUE(mechgen::runtime::inverse_dynamics(*model, ws, s.q, s.qd, independent_part(*model, qdd), u_back))
          << model->name();
      // Q u is what the dynamics sees; u itself is unique only when Q has full column rank.
      expect_close(ws.Q * u_back, ws.Q * s.u, 1e-12, std::string(model->name()) + " Q u");
      if (model->n_actuators() <= model->n_independent())
        expect_close(u_back, s.u, 1e-12, std::string(model->name()) + " u");
    }
  }
}

TEST(CheckRandomPostures, RedundantActuationGivesMinimumNormEfforts) {
  GeneratedModel<RedundantRRKernels> model;
  Workspace ws(model);
  std::mt19937 rng(3);
  VectorXd qdd(2), u(3);
  for (int trial = 0; trial < 20; ++trial) {
    const State s = random_state(model, rng);
    ASSERT_TRUE(mechgen::runtime::forward_dynamics(model, ws, s.q, s.qd, s.u, qdd));
    ASSERT_TRUE(mechgen::runtime::inverse_dynamics(model, ws, s.q, s.qd, qdd, u));
    // The two elbow motors share the elbow torque equally.
    EXPECT_NEAR(u(1), u(2), 1e-12 * u.cwiseAbs().maxCoeff());
    EXPECT_NEAR(u(0), s.u(0), 1e-12 * s.u.cwiseAbs().maxCoeff());
    EXPECT_NEAR(u(1) + u(2), s.u(1) + s.u(2), 1e-12 * s.u.cwiseAbs().maxCoeff());
  }
}

// For efforts no actuator set can produce exactly (underactuated) or produce in many ways
// (redundant), inverse dynamics is Eigen's least-squares, minimum-norm solution.
TEST(CheckRandomPostures, NonSquareInverseDynamicsIsLeastSquares) {
  std::mt19937 rng(13);
  const std::vector<std::unique_ptr<Model>> models = [] {
    std::vector<std::unique_ptr<Model>> m;
    m.push_back(std::make_unique<GeneratedModel<AcrobotKernels>>());
    m.push_back(std::make_unique<GeneratedModel<RedundantRRKernels>>());
    return m;
  }();
  for (const auto& model : models) {
    Workspace ws(*model);
    VectorXd u(model->n_actuators());
    for (int trial = 0; trial < 20; ++trial) {
      const State s = random_state(*model, rng);
      const VectorXd qdd = VectorXd::Random(model->n_independent()) * 10;
      ASSERT_TRUE(mechgen::runtime::inverse_dynamics(*model, ws, s.q, s.qd, qdd, u));
      const VectorXd effort = ws.Mr * qdd + ws.vr + ws.gr;
      const VectorXd expected = Eigen::MatrixXd(ws.Q).completeOrthogonalDecomposition().solve(effort);
      expect_close(u, expected, 1e-12, std::string(model->name()) + " least-squares u");
    }
  }
}

// Forward dynamics of the constrained model obeys the constraints and Newton's law with a
// constraint force normal to the circle: evidence that C and D are used as docs/method.md §1.7 says.
TEST(CheckRandomPostures, ConstrainedForwardDynamicsIsPhysical) {
  GeneratedModel<CircleKernels> model;
  Workspace ws(model);
  std::mt19937 rng(11);
  VectorXd qdd(2), b(1), g(2);
  RowMatrix A(1, 2), M(2, 2);
  for (int trial = 0; trial < 100; ++trial) {
    const State s = random_state(model, rng);
    ASSERT_TRUE(mechgen::runtime::forward_dynamics(model, ws, s.q, s.qd, s.u, qdd));
    model.constraint_jacobian(s.q.data(), A.data());
    model.constraint_bias(s.q.data(), s.qd.data(), b.data());
    EXPECT_NEAR((A * qdd + b)(0), 0.0, 1e-12 * (A.cwiseAbs() * qdd.cwiseAbs() + b.cwiseAbs())(0));

    model.mass_matrix(s.q.data(), M.data());
    model.gravity(s.q.data(), g.data());
    const VectorXd applied = (VectorXd(2) << s.u(0), 0).finished();
    const VectorXd reaction = M * qdd + g - applied;  // must be along the normal (x, y)
    const double cross = reaction(0) * s.q(1) - reaction(1) * s.q(0);
    EXPECT_NEAR(cross, 0.0, 1e-12 * reaction.norm() * s.q.norm() + 1e-14);
  }
}

TEST(Dynamics, NonPositiveDefiniteMassMatrixIsReported) {
  GeneratedModel<mechgen::rr::Kernels> model;
  model.params().Jz1 = model.params().Jz2 = 0;  // massless arm: M# = 0
  model.params().m1 = model.params().m2 = 0;
  Workspace ws(model);
  VectorXd qdd(2);
  EXPECT_FALSE(mechgen::runtime::forward_dynamics(model, ws, VectorXd::Zero(2), VectorXd::Zero(2),
                                                  VectorXd::Ones(2), qdd));
}

TEST(Dynamics, SizeMismatchThrows) {
  auto model = mechgen::runtime::make_model("rr");
  Workspace ws(*model);
  VectorXd qdd(2), u(2);
  EXPECT_THROW((void)mechgen::runtime::forward_dynamics(*model, ws, VectorXd::Zero(3), VectorXd::Zero(2), u, qdd),
               std::invalid_argument);
  EXPECT_THROW((void)mechgen::runtime::inverse_dynamics(*model, ws, VectorXd::Zero(2), VectorXd::Zero(2),
                                                        VectorXd::Zero(1), u),
               std::invalid_argument);
  GeneratedModel<CircleKernels> other;
  EXPECT_THROW((void)mechgen::runtime::forward_dynamics(other, ws, VectorXd::Zero(2), VectorXd::Zero(2),
                                                        VectorXd::Zero(1), qdd),
               std::invalid_argument);
}

// ---- hot paths under EIGEN_RUNTIME_NO_MALLOC ------------------------------------------------

// The guard is armed in this build (else the next test would prove nothing).
TEST(NoMallocDeathTest, GuardIsArmed) {
  EXPECT_DEATH(
      {
        Eigen::internal::set_is_malloc_allowed(false);
        VectorXd v(64);
        v.setZero();
      },
      "heap allocation is forbidden");
}

TEST(NoMalloc, ForwardAndInverseDynamicsDoNotAllocate) {
  std::mt19937 rng(5);
  for (const auto& model : every_model()) {
    Workspace ws(*model);
    const State s = random_state(*model, rng);
    VectorXd qdd(model->n_coordinates()), u(model->n_actuators());
    const VectorXd qdd_independent = VectorXd::Random(model->n_independent());

    Eigen::internal::set_is_malloc_allowed(false);
    bool forward_ok = true, inverse_ok = true;
    for (int i = 0; i < 10; ++i) {
      forward_ok = forward_ok && mechgen::runtime::forward_dynamics(*model, ws, s.q, s.qd, s.u, qdd);
      inverse_ok = inverse_ok && mechgen::runtime::inverse_dynamics(*model, ws, s.q, s.qd, qdd_independent, u);
    }
    Eigen::internal::set_is_malloc_allowed(true);
    EXPECT_TRUE(forward_ok) << model->name();
    EXPECT_TRUE(inverse_ok) << model->name();
  }
}

// ---- exam: reference cases RRM-1..3 (rr_masses, counter-masses at L1 = -0.15, L2 = -0.05) -----------

// A consistent posture from the independent coordinates: the dependent ones by assembly (Newton
// from `guess`), the rates through C (q' = C q#').
struct ConsistentState {
  VectorXd q, qd;
};

ConsistentState consistent_state(const Model& model, VectorXd guess, const VectorXd& q_independent,
                                 const VectorXd& qd_independent) {
  const auto n = static_cast<std::size_t>(model.n_coordinates());
  const auto fixed = std::make_unique<bool[]>(n);  // all false
  for (int k = 0; k < model.n_independent(); ++k) {
    guess(model.independent_indices()[k]) = q_independent(k);
    fixed[static_cast<std::size_t>(model.independent_indices()[k])] = true;
  }
  mechgen::runtime::AssemblyWorkspace aws(model);
  // From the guess given (a random posture: its mode), not the description's.
  const auto r = mechgen::runtime::assemble_from(model, aws, guess, std::span<const bool>(fixed.get(), n), guess);
  if (!r.ok) throw std::runtime_error("assembly failed: " + r.reason);
  RowMatrix C(model.n_coordinates(), model.n_independent());
  model.complement(guess.data(), C.data());
  return {guess, C * qd_independent};
}

TEST(ExamPaperRRMasses, RuntimeReducedModelAndTorquesMatchCases) {
  auto model = mechgen::runtime::make_model("rr_masses");
  for (const auto& [name, value] : cases()["parameters"].items()) {
    const int i = mechgen::runtime::index_of(model->parameter_names(), name);
    if (i >= 0) model->set_parameter(i, std::stod(value.get<std::string>()));
  }
  const auto& rrm = cases()["cases"]["RR_masses_unbalanced"];
  model->set_parameter("L1", rrm["L1"].get<double>());
  model->set_parameter("L2", rrm["L2"].get<double>());
  ASSERT_EQ(model->n_independent(), 2);
  ASSERT_EQ(model->independent_indices()[0], 0);  // q# = [th1, th2]
  ASSERT_EQ(model->independent_indices()[1], 1);
  Workspace ws(*model);
  ASSERT_EQ(rrm["states"].size(), 3u);
  for (std::size_t k = 0; k < rrm["states"].size(); ++k) {
    const auto& c = rrm["states"][k];
    const std::string name = "RRM-" + std::to_string(k + 1) + " ";
    const VectorXd theta = to_vector(c["theta"]), dtheta = to_vector(c["dtheta"]), ddtheta = to_vector(c["ddtheta"]);
    // Counter-mass positions by assembly from th1, th2 (the constraints are linear in them).
    const ConsistentState s = consistent_state(*model, VectorXd::Zero(6), theta, dtheta);

    RowMatrix Mr(2, 2);
    VectorXd vr(2), gr(2);
    model->reduced_model(s.q.data(), s.qd.data(), Mr.data(), vr.data(), gr.data());
    expect_matches_case(Eigen::Map<const VectorXd>(Mr.data(), 4), to_vector(c["Mh"]), name + "M#");
    expect_matches_case(vr, to_vector(c["vh"]), name + "v#");
    expect_matches_case(gr, to_vector(c["gh"]), name + "g#");

    VectorXd tau(2);
    ASSERT_TRUE(mechgen::runtime::inverse_dynamics(*model, ws, s.q, s.qd, ddtheta, tau)) << name;
    expect_matches_case(tau, to_vector(c["tau"]), name + "tau");

    // The counter-mass velocities are the paper's p9 entries 6..9 (xdot_M1, ydot_M1, xdot_M2, ydot_M2).
    expect_matches_case(s.qd.tail(4), to_vector(c["p9"]).tail(4), name + "counter-mass rates");
  }
}

// ---- check: the stacked system agrees with the reduced form ---------------------------------

// Five-bar posture by inverse kinematics: the assembly guess, which assembly then polishes.
const auto five_bar_guess = mechgen::check::five_bar_inverse_kinematics;

// A random consistent state of a model with its coordinates' named structure.
ConsistentState random_consistent_state(const Model& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-3, 3);
  const int ni = model.n_independent();
  VectorXd qi(ni), qdi(ni);
  if (model.name() == "five_bar") {
    qi << std::uniform_real_distribution<double>(-0.08, 0.08)(rng), std::uniform_real_distribution<double>(0.22, 0.38)(rng);
    qdi << std::uniform_real_distribution<double>(-0.5, 0.5)(rng), std::uniform_real_distribution<double>(-0.5, 0.5)(rng);
    return consistent_state(model, five_bar_guess(model, qi(0), qi(1)), qi, qdi);
  }
  if (model.name() == "circle") {
    const double R = model.parameter(2);
    const double theta = std::uniform_real_distribution<double>(-M_PI + 0.3, -0.3)(rng);
    qi << R * std::cos(theta);
    qdi << rate(rng);
    return consistent_state(model, (VectorXd(2) << R * std::cos(theta), R * std::sin(theta)).finished(), qi, qdi);
  }
  for (int k = 0; k < ni; ++k) qi(k) = angle(rng), qdi(k) = rate(rng);
  return consistent_state(model, VectorXd::Zero(model.n_coordinates()), qi, qdi);
}

TEST(CheckRandomPostures, StackedSystemAgreesWithReducedForm) {
  std::vector<std::unique_ptr<Model>> models;
  for (std::string_view name : {"five_bar", "rr_masses", "rr"}) models.push_back(mechgen::runtime::make_model(name));
  models.push_back(mechgen::runtime::make_model("five_bar"));  // with an effector mass
  models.back()->set_parameter("mP", 0.3);
  models.push_back(std::make_unique<GeneratedModel<CircleKernels>>());
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> effort(-5, 5);
  for (const auto& model : models) {
    Workspace ws(*model);
    mechgen::runtime::StackedWorkspace sws(*model);
    VectorXd qdd(model->n_coordinates()), qdd_stacked(model->n_coordinates()), u(model->n_actuators()), phi;
    RowMatrix A(model->n_constraints(), model->n_coordinates());
    VectorXd b(model->n_constraints());
    for (int trial = 0; trial < 50; ++trial) {
      const ConsistentState s = random_consistent_state(*model, rng);
      for (int k = 0; k < model->n_actuators(); ++k) u(k) = effort(rng);
      ASSERT_TRUE(mechgen::runtime::forward_dynamics(*model, ws, s.q, s.qd, u, qdd)) << model->name();
      ASSERT_TRUE(mechgen::runtime::forward_dynamics_stacked(*model, sws, s.q, s.qd, u, qdd_stacked)) << model->name();
      expect_close(qdd_stacked, qdd, 1e-12, std::string(model->name()) + " stacked vs reduced q''");
      // Both satisfy the acceleration constraint.
      model->constraint_jacobian(s.q.data(), A.data());
      model->constraint_bias(s.q.data(), s.qd.data(), b.data());
      if (model->n_constraints() > 0) {
        const double scale = (A.cwiseAbs() * qdd.cwiseAbs() + b.cwiseAbs()).maxCoeff();
        EXPECT_LE((A * qdd + b).cwiseAbs().maxCoeff(), 1e-12 * scale) << model->name();
        EXPECT_LE((A * qdd_stacked + b).cwiseAbs().maxCoeff(), 1e-12 * scale) << model->name();
      }
    }
  }
}

// The circle with its constraint counted twice: 1 independent + 2 constraints for 2 coordinates.
struct OverConstrainedCircleKernels : CircleKernels {
  static constexpr int n_constraints = 2;
  static constexpr std::array<std::string_view, 2> constraint_names{"on the circle", "again"};
};

TEST(Dynamics, StackedWorkspaceNeedsASquareSystem) {
  // The acrobot keeps rr's shape (2 coordinates, 2 independent, no constraints): square.
  EXPECT_NO_THROW(mechgen::runtime::StackedWorkspace(GeneratedModel<AcrobotKernels>()));
  EXPECT_THROW(mechgen::runtime::StackedWorkspace(GeneratedModel<OverConstrainedCircleKernels>()), std::invalid_argument);
  auto rr = mechgen::runtime::make_model("rr");
  auto five_bar = mechgen::runtime::make_model("five_bar");
  mechgen::runtime::StackedWorkspace sws(*rr);
  VectorXd qdd(6);
  EXPECT_THROW((void)mechgen::runtime::forward_dynamics_stacked(*five_bar, sws, VectorXd::Zero(6), VectorXd::Zero(6),
                                                                VectorXd::Zero(2), qdd),
               std::invalid_argument);
}

TEST(NoMalloc, StackedForwardDynamicsDoesNotAllocate) {
  std::mt19937 rng(17);
  for (std::string_view name : {"five_bar", "rr_masses", "rr"}) {
    auto model = mechgen::runtime::make_model(name);
    mechgen::runtime::StackedWorkspace sws(*model);
    const ConsistentState s = random_consistent_state(*model, rng);
    const VectorXd u = VectorXd::Ones(model->n_actuators());
    VectorXd qdd(model->n_coordinates());
    Eigen::internal::set_is_malloc_allowed(false);
    bool ok = true;
    for (int i = 0; i < 10; ++i) ok = ok && mechgen::runtime::forward_dynamics_stacked(*model, sws, s.q, s.qd, u, qdd);
    Eigen::internal::set_is_malloc_allowed(true);
    EXPECT_TRUE(ok) << name;
  }
}

}  // namespace
