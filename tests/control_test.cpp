// control_test — the controllers of runtime/control at one state: the paper's sliding-mode law
// as corrected in docs/method.md §5 and §6 (u, the closed-loop q'' and s'), and the model-based
// laws' defining identities (s#' = -k sgn(s#), computed torque's error dynamics), with no allocation.
#include "runtime/assembly.hpp"
#include "runtime/control.hpp"
#include "runtime/dynamics.hpp"
#include "runtime/registry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

namespace {

using mechgen::runtime::Model;
using Eigen::VectorXd;

VectorXd vec(std::initializer_list<double> v) {
  VectorXd out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) out(i++) = x;
  return out;
}

void expect_near(const VectorXd& got, const VectorXd& want, double tol, const char* what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (Eigen::Index i = 0; i < got.size(); ++i)
    EXPECT_NEAR(got(i), want(i), tol * std::max(1.0, std::abs(want(i)))) << what << "[" << i << "]";
}

// The paper's balanced five-bar (docs/method.md §4.2): five_bar_balanced with a massless effector,
// re-balanced.
std::unique_ptr<Model> papers_five_bar() {
  auto model = mechgen::runtime::make_model("five_bar_balanced");
  model->set_parameter("mP", 0.0);
  model->balance();
  return model;
}

// The state 5R-1 (x, y) = (0, 0.3), (x', y') = (0.1, -0.2), closed from the assembly guess.
void state_5r1(const Model& model, VectorXd& q, VectorXd& qd) {
  mechgen::runtime::AssemblyWorkspace aws(model);
  q.resize(6);
  for (int k = 0; k < 6; ++k) q(k) = model.assembly_guess()[static_cast<std::size_t>(k)];
  q(0) = 0.0;
  q(1) = 0.3;
  const bool fixed[6] = {true, true, false, false, false, false};
  ASSERT_TRUE(mechgen::runtime::assemble(model, aws, q, fixed).ok);
  qd = VectorXd::Zero(6);
  qd(0) = 0.1;
  qd(1) = -0.2;
  ASSERT_TRUE(mechgen::runtime::complete_rates(model, aws, q, qd, fixed).ok);
}

TEST(ExamPaperControl, BalancedFiveBarIsThePapers) {
  auto model = papers_five_bar();
  EXPECT_NEAR(model->parameter("L11"), -0.24, 1e-15);
  EXPECT_NEAR(model->parameter("L12"), -0.08, 1e-15);
  VectorXd q, qd;
  state_5r1(*model, q, qd);
  expect_near(q, vec({0, 0.3, 2.1351228961908681, -1.7721542475852274, 1.0064697573989251, 1.7721542475852274}),
              1e-12, "q");
  mechgen::runtime::Workspace ws(*model);
  VectorXd u(2);
  ASSERT_TRUE(mechgen::runtime::inverse_dynamics(*model, ws, q, qd, vec({0.5, 1.0}), u));
  EXPECT_NEAR(ws.Mr(0, 0), 8.5331743663380781, 1e-12);
  EXPECT_NEAR(ws.Mr(0, 1), 0.0, 1e-12);
  EXPECT_NEAR(ws.Mr(1, 1), 1.7734923003285886, 1e-12);
  expect_near(ws.vr, vec({7.9754389797590350e-1, 4.2411048737994398e-1}), 1e-12, "v5");
  expect_near(ws.gr, vec({0, 0}), 1e-12, "g5");
  expect_near(u, vec({-1.4215136793098393, 9.4607975672620923e-2}), 1e-12, "u");
}

TEST(ExamPaperControl, PaperLawAtOneState) {
  auto model = papers_five_bar();
  VectorXd q, qd;
  state_5r1(*model, q, qd);
  mechgen::runtime::ControlGains gains;
  gains.lambda = 10;
  gains.k = 2;
  mechgen::runtime::PaperSlidingMode law(*model, gains);
  VectorXd u(2);
  ASSERT_TRUE(law.compute(q, qd, vec({0.01, 0.29}), vec({0.02, 0.1}), vec({0.2, -0.3}), u));
  const double tol = 1e-12;
  expect_near(law.q_d(), vec({1.0000000000000000e-2, 2.9000000000000000e-1, 2.1098946139300970,
                              -1.8032850487994159, 9.5356413936572574e-1, 1.8363048435791920}), tol, "q_d");
  expect_near(law.qd_d(), vec({2.0000000000000000e-2, 1.0000000000000000e-1, -2.0244684416310392e-1,
                               5.1300179643431595e-1, 6.4981156910751491e-2, -4.5100352857204528e-1}), tol, "qdot_d");
  expect_near(law.qdd_d(), vec({2.0000000000000000e-1, -3.0000000000000000e-1, -5.0097597503534709e-1,
                                -9.6006412005348404e-1, -1.0534525346832621, 1.6238751570284493}), tol, "qdd_d");
  expect_near(law.e(), vec({1.0000000000000000e-2, -1.0000000000000000e-2, -2.5228282260771145e-2,
                            -3.1130801214188516e-2, -5.2905618033199364e-2, 6.4150595993964557e-2}), tol, "e");
  expect_near(law.ed(), vec({-8.0000000000000000e-2, 3.0000000000000000e-1, -1.1069513462696694e-1,
                             1.3294983773620420, 7.3652876356015971e-1, -1.5940987418708617}), tol, "edot");
  expect_near(law.s(), vec({-2.0000000000000000e-2, -2.0000000000000000e-1, 3.6297795723467839e-1,
                            -1.0181903652201568, -2.0747258322816608e-1, 9.5259278193121615e-1}), tol, "s");
  expect_near(law.u_prime(), vec({1.4000000000000000, 4.7000000000000000, -3.6079273213050165,
                                  1.4334919653566936e+1, 8.3118351009183351, -1.6317112261680168e+1}), tol, "u'");
  expect_near(u, vec({-1.5488233533306278, 2.9271202066144835}), tol, "u");

  // The closed loop: [C^T M; A] q'' = [Q u - C^T (v + g); -b] (the plant: the same model).
  mechgen::runtime::StackedWorkspace sws(*model);
  VectorXd qdd(6);
  ASSERT_TRUE(mechgen::runtime::forward_dynamics_stacked(*model, sws, q, qd, u, qdd));
  expect_near(qdd, vec({-7.0991273188254649e-1, 3.4190866184834550, -3.0867583779120750,
                        1.6271166384086339e+1, 7.8001976794114573, -1.8459092204494545e+1}), tol, "qdd");
  const VectorXd sdot = qdd - law.qdd_d() - gains.lambda * law.ed();
  expect_near(sdot, vec({-1.0991273188254649e-1, 7.1908661848345497e-1, -1.4788310566070585,
                         3.9362467305194031, 1.4883625784931222, -4.1419799428143775}), tol, "sdot");
}

// With an exact model the model-based law gives s#' = -k sgn(s#) (sign, and sat in the layer),
// and computed torque e#'' + Kd e#' + Kp e# = 0; on the unbalanced five-bar, where v#, g# != 0.
// Consistency check: the law and forward_dynamics use the same kernels, so this sees the laws'
// algebra, not the model; the model's torques are checked independently by five_bar_dynamics_test
// (the open tree with multipliers, computed torque on its reference included).
TEST(ModelBasedControl, ReachingLawAndErrorDynamicsAreExact) {
  auto model = mechgen::runtime::make_model("five_bar");
  model->set_parameter("mP", 0.3);
  VectorXd q, qd;
  state_5r1(*model, q, qd);
  const VectorXd qr = vec({0.01, 0.29}), qdr = vec({0.02, 0.1}), qddr = vec({0.2, -0.3});
  mechgen::runtime::Workspace ws(*model);
  VectorXd u(2), qdd(6);
  for (double phi : {0.0, 0.5, 10.0}) {
    mechgen::runtime::ControlGains gains;
    gains.boundary_layer = phi;
    mechgen::runtime::ModelSlidingMode law(*model, gains);
    Eigen::internal::set_is_malloc_allowed(false);
    const bool ok = law.compute(q, qd, qr, qdr, qddr, u);
    Eigen::internal::set_is_malloc_allowed(true);
    ASSERT_TRUE(ok);
    ASSERT_TRUE(mechgen::runtime::forward_dynamics(*model, ws, q, qd, u, qdd));
    for (int i = 0; i < 2; ++i) {
      const double e = qr(i) - q(i), ed = qdr(i) - qd(i), s = -(ed + gains.lambda * e);
      ASSERT_NEAR(law.s()(i), s, 1e-15);
      const double sdot = qdd(i) - qddr(i) - gains.lambda * ed;
      const double sgn = phi > 0 ? std::clamp(s / phi, -1.0, 1.0) : (s > 0) - (s < 0);
      EXPECT_NEAR(sdot, -gains.k * sgn, 1e-12) << "phi " << phi << " i " << i;
    }
  }
  mechgen::runtime::ControlGains gains;
  gains.kp = 100;
  gains.kd = 20;
  gains.torque_limit = vec({1e6, 1e6});
  mechgen::runtime::ComputedTorque ctc(*model, gains);
  ASSERT_TRUE(ctc.compute(q, qd, qr, qdr, qddr, u));
  ASSERT_TRUE(mechgen::runtime::forward_dynamics(*model, ws, q, qd, u, qdd));
  for (int i = 0; i < 2; ++i) {
    const double e = qr(i) - q(i), ed = qdr(i) - qd(i), edd = qddr(i) - qdd(i);
    EXPECT_NEAR(edd + gains.kd * ed + gains.kp * e, 0.0, 1e-12);
  }
  // Torque limits clamp.
  gains.torque_limit = vec({0.1, 0.1});
  mechgen::runtime::ComputedTorque limited(*model, gains);
  ASSERT_TRUE(limited.compute(q, qd, qr, qdr, qddr, u));
  EXPECT_LE(u.cwiseAbs().maxCoeff(), 0.1);
}

TEST(PaperControl, AllocationFree) {
  auto model = papers_five_bar();
  VectorXd q, qd;
  state_5r1(*model, q, qd);
  mechgen::runtime::PaperSlidingMode law(*model);
  VectorXd u(2);
  const VectorXd qr = vec({0.01, 0.29}), qdr = vec({0.02, 0.1}), qddr = vec({0.2, -0.3});
  Eigen::internal::set_is_malloc_allowed(false);
  const bool ok1 = law.compute(q, qd, qr, qdr, qddr, u);
  const bool ok2 = law.compute(q, qd, qr, qdr, qddr, u);  // warm-started
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_TRUE(ok1 && ok2);
  EXPECT_NEAR(u(0), -1.5488233533306278, 1e-12);
}

}  // namespace
