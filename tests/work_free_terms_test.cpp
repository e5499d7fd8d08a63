// work_free_terms_test — the velocity terms that do no work, against formulas written out here.
// Energy conservation (simulation_test, delta_dynamics_test) cannot see a force perpendicular to
// the motion: the gyroscopic moment w x I w (w . (w x I w) = 0), or the centripetal pull on a
// point turning about a fixed axis. Flipping the recursion's w x I w left the energy drift where
// it was; these tests fail on it. Each is checked on the kernels' recursion
// (generator/recursive_dynamics.hpp) and on the expanded Gibbs-Appell derivation:
//   * an asymmetric body in a gimbal (tests/data/recursion/gimbal.yaml), its centre of mass at the
//     axes' common point: turning at a constant rate about the ground's z, a non-principal axis, it
//     needs the moment w x I w, of which v is the projection on the joint axes; and its torque-free
//     motion (q'' = -M^-1 v) satisfies Euler's equations J w_b' + w_b x J w_b = 0 in body axes;
//   * a slider on a turning arm (turning_slider.yaml), its centre of mass off the rail: the
//     textbook centripetal -m r th'^2 and Coriolis 2 m r r' th', by both algebras (planar and
//     spatial).
// Tolerance: 1e-13 of the size of the terms compared: exact expressions evaluated in double, a
// few dozen operations each; measured at most 7.2e-16 (printed), and a wrong sign of any of these
// terms is off by order 1 (flipping w x I w: 1.9; w x (w x c): 0.08; the parent's turn w_p x w:
// 3.0).
#include "exam_support.hpp"
#include "recursive_dynamics.hpp"
#include "shared_expressions.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace {

using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;
using mechgen::exam::Derived;

constexpr double kRelative = 1e-13;

// A state and the parameters' defaults, to evaluate the derivation's expressions at.
GiNaC::exmap state(const Derived& x, const VectorXd& q, const VectorXd& qd) {
  GiNaC::exmap at;
  for (std::size_t i = 0; i < x.model.coordinates.size(); ++i) {
    at[x.model.coordinates[i].symbol] = q(static_cast<Eigen::Index>(i));
    at[x.model.coordinates[i].rate] = qd(static_cast<Eigen::Index>(i));
  }
  for (const mechgen::Parameter& p : x.d.parameters) at[p.symbol] = p.default_value;
  return at;
}

MatrixXd value(const GiNaC::matrix& m, const GiNaC::exmap& at) {
  MatrixXd r(m.rows(), m.cols());
  for (unsigned i = 0; i < m.rows(); ++i)
    for (unsigned j = 0; j < m.cols(); ++j) {
      const GiNaC::ex e = GiNaC::evalf(mechgen::unshared(m(i, j)).subs(at));
      if (!GiNaC::is_a<GiNaC::numeric>(e)) throw std::runtime_error("not a number at the state");
      r(i, j) = GiNaC::ex_to<GiNaC::numeric>(e).to_double();
    }
  return r;
}

// ---- the gimbal ------------------------------------------------------------------------------

// gimbal.yaml's central tensor of the rotor, in its frame's basis.
const Matrix3d kRotorTensor = (Matrix3d() << 0.02, 0.004, -0.003, 0.004, 0.05, 0.006, -0.003, 0.006, 0.08).finished();

// The gimbal's kinematics, from its rotations: R = Rz(q1) Rx(q2) Ry(q3); the joint axes in the
// ground's basis, S = [z, Rz x, Rz Rx y], so that w = S q'; and the part of w' in the rates alone,
// each axis turned by the frames before it: (z q1') x (s2 q2') + (z q1' + s2 q2') x (s3 q3').
struct GimbalMotion {
  Matrix3d R, S, I;  // I = R J R^T: the tensor in the ground's basis
  Vector3d w, w_rate_part;
};

GimbalMotion gimbal_motion(const Vector3d& q, const Vector3d& qd) {
  auto turn = [](const Vector3d& axis, double angle) { return Eigen::AngleAxisd(angle, axis).toRotationMatrix(); };
  const Matrix3d R1 = turn(Vector3d::UnitZ(), q(0)), R2 = R1 * turn(Vector3d::UnitX(), q(1));
  GimbalMotion m;
  m.R = R2 * turn(Vector3d::UnitY(), q(2));
  m.S << Vector3d::UnitZ(), R1 * Vector3d::UnitX(), R2 * Vector3d::UnitY();
  m.I = m.R * kRotorTensor * m.R.transpose();
  m.w = m.S * qd;
  const Vector3d w1 = m.S.col(0) * qd(0), w2 = w1 + m.S.col(1) * qd(1);
  m.w_rate_part = w1.cross(m.S.col(1) * qd(1)) + w2.cross(m.S.col(2) * qd(2));
  return m;
}

const std::vector<Vector3d> kPostures = {{0.3, 0.4, -0.2}, {-1.1, 0.9, 0.7}, {2.0, -0.5, 1.4}};

// Turning steadily about z (only q1' nonzero), w' = 0: v = S^T (w x I w), its first entry 0.
TEST(WorkFreeTerms, GimbalTurningAboutANonPrincipalAxisNeedsOmegaCrossIOmega) {
  const Derived x(MECHGEN_TEST_DATA_DIR "/recursion/gimbal.yaml");
  const Vector3d qd(2.5, 0, 0);
  double worst = 0;
  for (const Vector3d& q : kPostures) {
    const GimbalMotion g = gimbal_motion(q, qd);
    const Vector3d gyroscopic = g.w.cross(g.I * g.w);
    ASSERT_GT(gyroscopic.norm(), 0.05 * g.w.squaredNorm() * kRotorTensor.norm()) << "z is a principal axis here";
    const Vector3d expected = g.S.transpose() * gyroscopic;
    const GiNaC::exmap at = state(x, q, qd);
    const double recursion = (value(x.model.evaluation.v, at) - expected).norm() / gyroscopic.norm();
    const double gibbs_appell = (value(x.model.v, at) - expected).norm() / gyroscopic.norm();
    EXPECT_LE(recursion, kRelative) << "recursion at q = " << q.transpose();
    EXPECT_LE(gibbs_appell, kRelative) << "Gibbs-Appell at q = " << q.transpose();
    worst = std::max({worst, recursion, gibbs_appell});
  }
  std::printf("gimbal turning about z: v against S^T (w x I w), worst %.3g of |w x I w|\n", worst);
}

// Free of torque (its weight acts at the fixed point), the body's motion from the model's M and v
// satisfies Euler's equations in its own axes, w_b = R^T w, w_b' = R^T w' (R^T carries w' into
// the body's basis: the rate of R^T w is R^T w' since w x w = 0).
TEST(WorkFreeTerms, GimbalTorqueFreeMotionFollowsEulersEquations) {
  const Derived x(MECHGEN_TEST_DATA_DIR "/recursion/gimbal.yaml");
  const std::vector<Vector3d> rates = {{1.2, -0.8, 2.1}, {-0.4, 1.7, 0.6}, {3.0, 0.5, -1.5}};
  double worst = 0;
  for (std::size_t k = 0; k < kPostures.size(); ++k) {
    const Vector3d& q = kPostures[k];
    const GimbalMotion g = gimbal_motion(q, rates[k]);
    const GiNaC::exmap at = state(x, q, rates[k]);
    for (const auto* model : {&x.model.evaluation.M, &x.model.M}) {
      const bool recursion = model == &x.model.evaluation.M;
      const Matrix3d M = value(*model, at);
      const Vector3d v = value(recursion ? x.model.evaluation.v : x.model.v, at);
      const Vector3d gravity = value(recursion ? x.model.evaluation.g : x.model.g, at);
      const Vector3d qdd = -M.lu().solve(v + gravity);
      const Vector3d wb = g.R.transpose() * g.w, wb_rate = g.R.transpose() * (g.S * qdd + g.w_rate_part);
      const Vector3d gyroscopic = wb.cross(kRotorTensor * wb);
      ASSERT_GT(gyroscopic.norm(), 1e-3);
      const double residual = (kRotorTensor * wb_rate + gyroscopic).norm() / gyroscopic.norm();
      EXPECT_LE(residual, kRelative) << (recursion ? "recursion" : "Gibbs-Appell") << " at q = " << q.transpose();
      worst = std::max(worst, residual);
    }
  }
  std::printf("gimbal, torque-free: Euler's equations' residual, worst %.3g of |w_b x J w_b|\n", worst);
}

// ---- the turning slider ----------------------------------------------------------------------

// q = [th, r]: T = m ((r' - h th')^2 + r^2 th'^2) / 2 + J th'^2 / 2, so (Lagrange, q'' = 0)
// v = [2 m r r' th', -m r th'^2]; M = [[J + m (r^2 + h^2), -m h], [-m h, m]].
struct SliderTerms {
  Eigen::Matrix2d M;
  Eigen::Vector2d v;
};

double parameter(const Derived& x, const std::string& name) {
  for (const mechgen::Parameter& p : x.d.parameters)
    if (p.name == name) return p.default_value.to_double();
  throw std::runtime_error("no parameter " + name);
}

SliderTerms slider_terms(const Derived& x, const Eigen::Vector2d& q, const Eigen::Vector2d& qd) {
  const double m = parameter(x, "m"), h = parameter(x, "h"), J = parameter(x, "J"), r = q(1);
  SliderTerms t;
  t.M << J + m * (r * r + h * h), -m * h, -m * h, m;
  t.v << 2 * m * r * qd(1) * qd(0), -m * r * qd(0) * qd(0);
  return t;
}

TEST(WorkFreeTerms, TurningSliderCentripetalAndCoriolisByBothAlgebras) {
  const Derived x(MECHGEN_TEST_DATA_DIR "/recursion/turning_slider.yaml");
  const auto spatial = mechgen::recursive_dynamics(x.d.subsystems.at(0), x.d.gravity, 3);
  ASSERT_TRUE(spatial);
  const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> states = {
      {{0.3, 0.4}, {1.3, -0.7}}, {{-2.0, 0.15}, {-2.2, 0.9}}, {{1.0, -0.3}, {0.6, 1.8}}};
  double worst = 0;
  for (const auto& [q, qd] : states) {
    const SliderTerms t = slider_terms(x, q, qd);
    const GiNaC::exmap at = state(x, q, qd);
    for (const auto& [name, M, v] : {std::tuple{"planar recursion", &x.model.evaluation.M, &x.model.evaluation.v},
                                     std::tuple{"spatial recursion", &spatial->M, &spatial->v},
                                     std::tuple{"Gibbs-Appell", &x.model.M, &x.model.v}}) {
      const double v_error = (value(*v, at) - t.v).norm() / t.v.norm();
      const double M_error = (value(*M, at) - t.M).norm() / t.M.norm();
      EXPECT_LE(v_error, kRelative) << name << ": v at q = " << q.transpose();
      EXPECT_LE(M_error, kRelative) << name << ": M at q = " << q.transpose();
      worst = std::max({worst, v_error, M_error});
    }
  }
  std::printf("turning slider: v and M against the hand formulas, worst %.3g (relative)\n", worst);
}

}  // namespace
