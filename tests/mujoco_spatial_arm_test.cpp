// mujoco_spatial_arm_test — the spatial_arm kernels against MuJoCo, an independent engine
// (an independent engine): MuJoCo's joint-space mass matrix (mj_fullM) against M#, its bias forces
// (qfrc_bias) against v# + g#, and its forward accelerations (qacc under qfrc_applied) against
// runtime::forward_dynamics, at several states, to 5e-13 relative; the tip against MuJoCo's site.
//
// The MJCF arm is built from the model's own parameter values (tests/mujoco_models.hpp): hinges
// about z, y, y; full inertia tensors; the forearm's tensor turned by a3 about x by MuJoCo itself
// (a welded child body with axisangle), not by us, so the orientation handling of the generator
// is checked against an independent implementation.
//
// Tolerance, 5e-13 relative (to the largest entry): both sides evaluate the same quantities in
// double precision, each entry through a few hundred operations on values of order 1e-3..10, the
// accelerations through a 3 x 3 solve whose condition number is below 1e3 at these states, so
// rounding differences stay near 1e-13 relative at most (measured: 4.5e-15 at most, printed;
// 5e-13 is about 100 times that), far below what a modelling difference makes: MuJoCo's forearm
// without its turn (a3 = 0 in the MJCF only) is off by more than 1e-3 (ComparisonSeesTheForearmTurn).
// The tensors go to MuJoCo as principal moments and axes (Eigen's eigen-decomposition): MuJoCo
// 2.2.2's own decomposition of fullinertia (mju_eig3) is only good to about 3e-7 relative of the
// moments, which puts M off by about 2e-8 relative (FullInertiaAgreesToMujocosDecomposition,
// MujocosEig3IsWhereFullInertiaLosesDigits). The fullinertia form is compared at 5e-13 too, with
// our parameters set to the tensors MuJoCo loaded (FullInertiaAgreesWithTheTensorsMujocoLoaded).
#include "runtime/dynamics.hpp"
#include "runtime/registry.hpp"

#include "mujoco_models.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

using mechgen::runtime::Model;
using mechgen::runtime::RowMatrix;
using Eigen::VectorXd;

using mechgen::mujoco::spatial_arm_mjcf;

constexpr double kRelative = 5e-13;

class MujocoArm {
 public:
  explicit MujocoArm(const std::string& mjcf) : instance_(mjcf), model_(instance_.model()), data_(instance_.data()) {}

  const mjModel& model() const { return *model_; }
  int nv() const { return model_->nv; }

  struct Result {
    RowMatrix M;
    VectorXd bias, qacc, tip;
  };

  Result evaluate(const VectorXd& q, const VectorXd& qd, const VectorXd& tau) {
    for (int i = 0; i < nv(); ++i) {
      data_->qpos[i] = q(i);
      data_->qvel[i] = qd(i);
      data_->qfrc_applied[i] = tau(i);
    }
    mj_forward(model_, data_);
    Result r{RowMatrix(nv(), nv()), VectorXd(nv()), VectorXd(nv()), VectorXd(3)};
    mj_fullM(model_, r.M.data(), data_->qM);  // dense, row-major
    for (int i = 0; i < nv(); ++i) {
      r.bias(i) = data_->qfrc_bias[i];
      r.qacc(i) = data_->qacc[i];
    }
    const int tip = mj_name2id(model_, mjOBJ_SITE, "tip");
    for (int k = 0; k < 3; ++k) r.tip(k) = data_->site_xpos[3 * tip + k];
    return r;
  }

 private:
  mechgen::mujoco::Instance instance_;
  mjModel* model_;
  mjData* data_;
};

// max |actual - expected| / max |expected|: the measure the tolerance bounds.
double relative_error(const Eigen::MatrixXd& actual, const Eigen::MatrixXd& expected) {
  return (actual - expected).cwiseAbs().maxCoeff() / expected.cwiseAbs().maxCoeff();
}

// |actual - expected| <= rel * max|expected|, entry by entry; returns the relative error.
double expect_close(const Eigen::MatrixXd& actual, const Eigen::MatrixXd& expected, double rel,
                    const std::string& what) {
  EXPECT_EQ(actual.rows(), expected.rows()) << what;
  EXPECT_EQ(actual.cols(), expected.cols()) << what;
  if (actual.rows() != expected.rows() || actual.cols() != expected.cols()) return INFINITY;
  const double e = relative_error(actual, expected);
  EXPECT_LE(e, rel) << what << "\n  ours\n" << actual << "\n  MuJoCo\n" << expected;
  return e;
}

// Large angles (beyond pi/2 and pi), fast rates, and random states, each with its torques.
std::vector<std::array<double, 9>> states() {
  std::vector<std::array<double, 9>> s{
      {0.3, -0.7, 1.2, -0.5, 0.4, 2.0, 0.5, -1.0, 0.3},
      {2.8, 1.9, -2.6, 3.0, -2.5, 4.0, -2.0, 3.0, 1.5},
      {-1.7, 3.1, 0.4, -4.0, 1.5, -3.5, 1.0, 0.0, -2.0},
      {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
      {M_PI, -M_PI / 2, M_PI, 1.0, 1.0, 1.0, 0.2, 0.2, 0.2},
      {-3.0, -2.2, 2.9, 6.0, -5.0, 7.0, 3.0, -3.0, 3.0}};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-5, 5), torque(-4, 4);
  for (int i = 0; i < 6; ++i)
    s.push_back({angle(rng), angle(rng), angle(rng), rate(rng), rate(rng), rate(rng), torque(rng), torque(rng),
                 torque(rng)});
  return s;
}

// The largest relative differences over the states, ours (model) against MuJoCo (mjcf).
struct Deviation {
  double M = 0, bias = 0, qacc = 0, tip = 0;
};

Deviation compare(const Model& model, const std::string& mjcf, double rel) {
  MujocoArm arm(mjcf);
  mechgen::runtime::Workspace ws(model);
  RowMatrix Mr(3, 3);
  VectorXd vr(3), gr(3), qdd(3), tip(3);
  Deviation worst;
  for (const auto& s : states()) {
    const VectorXd q = (VectorXd(3) << s[0], s[1], s[2]).finished();
    const VectorXd qd = (VectorXd(3) << s[3], s[4], s[5]).finished();
    const VectorXd tau = (VectorXd(3) << s[6], s[7], s[8]).finished();
    std::ostringstream label;
    label << "q = " << q.transpose() << ", qd = " << qd.transpose() << ", tau = " << tau.transpose();

    const auto mujoco = arm.evaluate(q, qd, tau);
    model.reduced_model(q.data(), qd.data(), Mr.data(), vr.data(), gr.data());
    model.point_positions(q.data(), tip.data());
    EXPECT_TRUE(mechgen::runtime::forward_dynamics(model, ws, q, qd, tau, qdd)) << label.str();

    worst.M = std::max(worst.M, expect_close(Mr, mujoco.M, rel, "M# vs mj_fullM at " + label.str()));
    worst.bias = std::max(worst.bias, expect_close(vr + gr, mujoco.bias, rel, "v# + g# vs qfrc_bias at " + label.str()));
    worst.qacc = std::max(worst.qacc, expect_close(qdd, mujoco.qacc, rel, "forward_dynamics vs qacc at " + label.str()));
    worst.tip = std::max(worst.tip, expect_close(tip, mujoco.tip, rel, "tip vs MuJoCo's site at " + label.str()));
  }
  return worst;
}

// The description's tensor {Ikxx, ..., Ikyz} of body k.
Eigen::Matrix3d tensor(const Model& m, int k) {
  const char digit = static_cast<char>('0' + k);
  const auto p = [&](char a, char b) { return m.parameter(std::string{'I', digit, a, b}); };
  Eigen::Matrix3d I;
  I << p('x', 'x'), p('x', 'y'), p('x', 'z'), p('x', 'y'), p('y', 'y'), p('y', 'z'), p('x', 'z'), p('y', 'z'), p('z', 'z');
  return I;
}

// What MuJoCo loaded is the arm we describe: three hinges about z, y, y, one dof each; bodies
// column, upper_arm, forearm (massless: it carries the joint) and forearm_axes (the forearm's
// mass and tensor, a welded child at c3); their masses and the total; and each body's tensor,
// rebuilt from MuJoCo's principal moments (body_inertia) and axes (body_iquat), the
// description's (to rounding for principal moments and axes; to MuJoCo 2.2.2's decomposition,
// measured 2.5e-9 kg m^2, for fullinertia).
void expect_the_arm_we_describe(const Model& arm, mechgen::mujoco::InertiaForm form, double tensor_bound) {
  MujocoArm mj(spatial_arm_mjcf(arm, form));
  const mjModel& m = mj.model();
  ASSERT_EQ(m.nq, arm.n_coordinates());
  ASSERT_EQ(m.nv, arm.n_coordinates());
  ASSERT_EQ(m.njnt, 3);
  ASSERT_EQ(m.nbody, 5);  // world and four bodies
  const double axes[3][3] = {{0, 0, 1}, {0, 1, 0}, {0, 1, 0}};
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(m.jnt_type[j], mjJNT_HINGE);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(m.jnt_axis[3 * j + k], axes[j][k]) << "joint " << j;
  }
  double total = 0;
  for (int b = 0; b < m.nbody; ++b) total += m.body_mass[b];
  const double m1 = arm.parameter("m1"), m2 = arm.parameter("m2"), m3 = arm.parameter("m3");
  EXPECT_NEAR(total, m1 + m2 + m3, 1e-15 * (m1 + m2 + m3));
  const char* bodies[4] = {"column", "upper_arm", "forearm", "forearm_axes"};
  const double masses[4] = {m1, m2, 0.0, m3};
  const int tensor_of[4] = {1, 2, 0, 3};  // which description tensor each body carries
  for (int i = 0; i < 4; ++i) {
    const int b = mj_name2id(&m, mjOBJ_BODY, bodies[i]);
    ASSERT_GE(b, 0) << bodies[i];
    EXPECT_EQ(m.body_mass[b], masses[i]) << bodies[i];
    if (tensor_of[i] == 0) continue;
    Eigen::Matrix<double, 3, 3, Eigen::RowMajor> R;
    mju_quat2Mat(R.data(), m.body_iquat + 4 * b);
    const Eigen::Vector3d moments(m.body_inertia[3 * b], m.body_inertia[3 * b + 1], m.body_inertia[3 * b + 2]);
    const Eigen::Matrix3d loaded = R * moments.asDiagonal() * R.transpose();
    const Eigen::Matrix3d ours = tensor(arm, tensor_of[i]);
    EXPECT_LE((loaded - ours).cwiseAbs().maxCoeff(), tensor_bound) << bodies[i] << "\n" << loaded << "\n" << ours;
    // And MuJoCo's centre of mass in that body: at c (column, upper arm), at the origin of
    // forearm_axes (which MuJoCo places at c3 in forearm coordinates).
    const int k = tensor_of[i];
    const char digit = static_cast<char>('0' + k);
    for (int c = 0; c < 3; ++c) {
      const char axis = static_cast<char>('x' + c);
      const double com = k == 3 ? 0.0 : (k == 1 && c < 2) ? 0.0 : arm.parameter(std::string{'c', digit, axis});
      EXPECT_EQ(m.body_ipos[3 * b + c], com) << bodies[i] << " com " << axis;
    }
  }
  const int axes_body = mj_name2id(&m, mjOBJ_BODY, "forearm_axes");
  EXPECT_EQ(m.body_parentid[axes_body], mj_name2id(&m, mjOBJ_BODY, "forearm"));
  EXPECT_EQ(m.body_dofnum[axes_body], 0);
  EXPECT_EQ(m.body_pos[3 * axes_body], arm.parameter("c3x"));
  EXPECT_EQ(m.body_pos[3 * axes_body + 1], arm.parameter("c3y"));
  EXPECT_EQ(m.body_pos[3 * axes_body + 2], arm.parameter("c3z"));
  // ... turned by a3 about x (MuJoCo's quaternion of the axisangle: cos a3/2, sin a3/2 x).
  const double a3 = arm.parameter("a3");
  const double turn[4] = {std::cos(a3 / 2), std::sin(a3 / 2), 0, 0};
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(m.body_quat[4 * axes_body + c], turn[c], 1e-15) << "forearm_axes quat " << c;
  EXPECT_EQ(m.opt.gravity[2], -arm.parameter("g"));
}

TEST(MujocoSpatialArm, LoadsTheArmWeDescribe) {
  auto arm = mechgen::runtime::make_model("spatial_arm");
  ASSERT_NE(arm, nullptr);
  expect_the_arm_we_describe(*arm, mechgen::mujoco::InertiaForm::principal, 1e-16);
  expect_the_arm_we_describe(*arm, mechgen::mujoco::InertiaForm::full, 1e-8);
  // The description's forearm is turned: the comparisons below see its orientation.
  EXPECT_GT(std::abs(arm->parameter("a3")), 0.1);
}

TEST(MujocoSpatialArm, MassMatrixBiasAndAccelerationsAgree) {
  auto arm = mechgen::runtime::make_model("spatial_arm");
  ASSERT_EQ(arm->n_coordinates(), 3);
  ASSERT_EQ(arm->n_independent(), 3);  // serial: q# = q, so MuJoCo's joint space is ours
  ASSERT_EQ(arm->n_constraints(), 0);
  const Deviation d = compare(*arm, spatial_arm_mjcf(*arm), kRelative);
  std::printf("spatial_arm vs MuJoCo, %zu states: max relative error M# %.2g, v# + g# %.2g, qdd %.2g, tip %.2g\n",
              states().size(), d.M, d.bias, d.qacc, d.tip);
}

// Other parameter values (the MJCF follows them): no accidental agreement at the defaults.
TEST(MujocoSpatialArm, AgreesWithOtherParameters) {
  auto arm = mechgen::runtime::make_model("spatial_arm");
  arm->set_parameter("a3", -1.1);
  arm->set_parameter("I3xx", 0.0016);
  arm->set_parameter("I3xy", -0.0006);
  arm->set_parameter("I2xx", 0.003);
  arm->set_parameter("I2yz", -0.0003);
  arm->set_parameter("c1z", 0.05);
  arm->set_parameter("c3y", 0.03);
  arm->set_parameter("h", 0.45);
  arm->set_parameter("g", 3.7);
  const Deviation d = compare(*arm, spatial_arm_mjcf(*arm), kRelative);
  std::printf("spatial_arm (changed parameters) vs MuJoCo: max relative error M# %.2g, v# + g# %.2g, qdd %.2g\n",
              d.M, d.bias, d.qacc);
}

// The tensors as MuJoCo's fullinertia (its own reading of xx yy zz xy xz yz, its own
// decomposition): the same arm to the looseness of that decomposition (tensors off by up to
// 2.5e-9 kg m^2, 3e-7 of the forearm's largest moment). Measured: M# 2.0e-8, v# + g# 5.6e-8, qdd
// 1.5e-7 relative; the bound 1e-6 is well below a convention error (a product of inertia with the
// wrong sign or in the wrong place moves M# by 1e-3 or more).
TEST(MujocoSpatialArm, FullInertiaAgreesToMujocosDecomposition) {
  auto arm = mechgen::runtime::make_model("spatial_arm");
  const Deviation d = compare(*arm, spatial_arm_mjcf(*arm, mechgen::mujoco::InertiaForm::full), 1e-6);
  std::printf("spatial_arm vs MuJoCo with fullinertia: max relative error M# %.2g, v# + g# %.2g, qdd %.2g\n", d.M,
              d.bias, d.qacc);
}

// The fullinertia model to kRelative after all: the tensors MuJoCo holds (rebuilt from its compiled
// body_inertia and body_iquat, i.e. after its own decomposition) put into our parameters, and
// the same fullinertia MJCF compared at kRelative. What is left of the 1e-6 above is then only
// the decomposition's error in the tensors (bounded here by 1e-8 kg m^2, so that the tensors
// copied are the description's); frames, the forearm's turn, and the places and signs of the
// products of inertia then agree to rounding. Measured: M# 1.4e-15, v# + g# 3.6e-15, qdd 4.5e-15.
TEST(MujocoSpatialArm, FullInertiaAgreesWithTheTensorsMujocoLoaded) {
  auto arm = mechgen::runtime::make_model("spatial_arm");
  const std::string mjcf = spatial_arm_mjcf(*arm, mechgen::mujoco::InertiaForm::full);
  double moved = 0;  // how far MuJoCo's tensors are from the description's
  {
    MujocoArm mj(mjcf);
    const mjModel& m = mj.model();
    const std::pair<const char*, char> carriers[3] = {{"column", '1'}, {"upper_arm", '2'}, {"forearm_axes", '3'}};
    for (const auto& [body, digit] : carriers) {
      const int b = mj_name2id(&m, mjOBJ_BODY, body);
      ASSERT_GE(b, 0) << body;
      Eigen::Matrix<double, 3, 3, Eigen::RowMajor> R;
      mju_quat2Mat(R.data(), m.body_iquat + 4 * b);
      const Eigen::Vector3d moments(m.body_inertia[3 * b], m.body_inertia[3 * b + 1], m.body_inertia[3 * b + 2]);
      const Eigen::Matrix3d loaded = R * moments.asDiagonal() * R.transpose();
      const int k = digit - '0';
      moved = std::max(moved, (loaded - tensor(*arm, k)).cwiseAbs().maxCoeff());
      const char* axes = "xyz";
      const std::pair<int, int> entries[6] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
      for (const auto& [i, j] : entries)
        arm->set_parameter(std::string{'I', digit, axes[i], axes[j]}, 0.5 * (loaded(i, j) + loaded(j, i)));
    }
  }
  EXPECT_GT(moved, 1e-10);  // the parameters did change: this is not the principal comparison again
  // ... by the decomposition's looseness only: a product of inertia misplaced in the MJCF's
  // fullinertia would move them by 1e-4 and be copied into ours unseen without this bound.
  EXPECT_LT(moved, 1e-8);
  const Deviation d = compare(*arm, mjcf, kRelative);
  std::printf("spatial_arm vs MuJoCo, fullinertia with the tensors MuJoCo loaded (moved %.2g kg m^2): "
              "M# %.2g, v# + g# %.2g, qdd %.2g\n", moved, d.M, d.bias, d.qacc);
}

// Why fullinertia gets 1e-6 and not kRelative: MuJoCo's own mju_eig3, which its compiler uses on a
// fullinertia, stops while the tensor it rebuilds from its moments and axes is still off by
// 6e-10..2.5e-9 kg m^2 (measured; 5 iterations each) on these tensors, far above rounding (1e-18).
// If a MuJoCo release decomposes to rounding, this fails and the fullinertia bound above should
// drop to kRelative.
TEST(MujocoSpatialArm, MujocosEig3IsWhereFullInertiaLosesDigits) {
  auto arm = mechgen::runtime::make_model("spatial_arm");
  double loosest = 0;
  for (const char digit : {'1', '2', '3'}) {
    const auto I = [&](char a, char b) { return arm->parameter(std::string{'I', digit, a, b}); };
    const mjtNum tensor[9] = {I('x', 'x'), I('x', 'y'), I('x', 'z'), I('x', 'y'), I('y', 'y'),
                              I('y', 'z'), I('x', 'z'), I('y', 'z'), I('z', 'z')};
    mjtNum moments[3], axes[9], quat[4];
    mju_eig3(moments, axes, quat, tensor);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        double rebuilt = 0;
        for (int k = 0; k < 3; ++k) rebuilt += axes[3 * i + k] * moments[k] * axes[3 * j + k];
        loosest = std::max(loosest, std::abs(rebuilt - tensor[3 * i + j]));
      }
  }
  std::printf("mju_eig3 rebuilds the arm's tensors to %.2g kg m^2\n", loosest);
  EXPECT_GT(loosest, 1e-10);  // the looseness the fullinertia bound allows for is still there
  EXPECT_LT(loosest, 1e-8);   // ... and no larger than measured (tensor_bound of LoadsTheArmWeDescribe)
}

// The comparison can fail: MuJoCo's forearm without its turn (a3 = 0 in the MJCF only) differs
// from ours by far more than the tolerance.
TEST(MujocoSpatialArm, ComparisonSeesTheForearmTurn) {
  auto arm = mechgen::runtime::make_model("spatial_arm");
  auto unturned = mechgen::runtime::make_model("spatial_arm");
  unturned->set_parameter("a3", 0.0);
  // The deviations only, without failing on them: compared at an infinite tolerance.
  const Deviation d = compare(*arm, spatial_arm_mjcf(*unturned), INFINITY);
  std::printf("spatial_arm vs MuJoCo without the forearm's turn: M# %.2g, qdd %.2g\n", d.M, d.qacc);
  EXPECT_GT(d.M, 1e-4);
  EXPECT_GT(d.qacc, 1e-4);
}

}  // namespace
