// mujoco_rr_test — the rr kernels against MuJoCo, an independent engine:
// MuJoCo's joint-space mass matrix (mj_fullM), bias forces (qfrc_bias = v# + g#) and forward
// accelerations (qacc under qfrc_applied) against ours, at several states, 3e-13 relative: both
// sides are rounding apart (measured 4.4e-16 for M# and v# + g#, 3e-15 for the accelerations,
// printed; the bound is about 100 times that), while a length or mass the two arms disagree on
// moves them by its own relative size.
//
// The MJCF arm is built from the rr model's own parameter values, so the two always describe the
// same arm: hinges about z at the base and at l1 along link 1, each link's CoM at lg along its x
// axis, gravity -g along y, no contacts, damping or armature.
#include "runtime/dynamics.hpp"
#include "runtime/registry.hpp"

#include "mujoco_models.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

using mechgen::runtime::Model;
using mechgen::runtime::RowMatrix;
using Eigen::VectorXd;


// MuJoCo model and data of the MJCF arm (tests/mujoco_models.hpp).
using mechgen::mujoco::rr_mjcf;

class MujocoArm {
 public:
  explicit MujocoArm(const std::string& mjcf) : instance_(mjcf), model_(instance_.model()), data_(instance_.data()) {}

  int nv() const { return model_->nv; }

  struct Result {
    RowMatrix M;
    VectorXd bias, qacc;
  };

  Result evaluate(const VectorXd& q, const VectorXd& qd, const VectorXd& tau) {
    for (int i = 0; i < nv(); ++i) {
      data_->qpos[i] = q(i);
      data_->qvel[i] = qd(i);
      data_->qfrc_applied[i] = tau(i);
    }
    mj_forward(model_, data_);
    Result r{RowMatrix(nv(), nv()), VectorXd(nv()), VectorXd(nv())};
    mj_fullM(model_, r.M.data(), data_->qM);  // dense, row-major
    for (int i = 0; i < nv(); ++i) {
      r.bias(i) = data_->qfrc_bias[i];
      r.qacc(i) = data_->qacc[i];
    }
    return r;
  }

 private:
  mechgen::mujoco::Instance instance_;
  mjModel* model_;
  mjData* data_;
};

constexpr double kRelative = 3e-13;

// |actual - expected| <= rel * max|expected|, entry by entry.
void expect_close(const Eigen::MatrixXd& actual, const Eigen::MatrixXd& expected, double rel,
                  const std::string& what) {
  ASSERT_EQ(actual.rows(), expected.rows()) << what;
  ASSERT_EQ(actual.cols(), expected.cols()) << what;
  const double tol = rel * expected.cwiseAbs().maxCoeff();
  EXPECT_LE((actual - expected).cwiseAbs().maxCoeff(), tol)
      << what << "\n  ours\n" << actual << "\n  MuJoCo\n" << expected;
}

// max |actual - expected| / max |expected|: what expect_close bounds.
double deviation(const Eigen::MatrixXd& actual, const Eigen::MatrixXd& expected) {
  return (actual - expected).cwiseAbs().maxCoeff() / expected.cwiseAbs().maxCoeff();
}

TEST(MujocoRR, LoadsTheArmWeDescribe) {
  auto rr = mechgen::runtime::make_model("rr");
  MujocoArm arm(rr_mjcf(*rr));
  EXPECT_EQ(arm.nv(), rr->n_coordinates());
}

TEST(MujocoRR, MassMatrixBiasAndAccelerationsAgree) {
  auto rr = mechgen::runtime::make_model("rr");
  ASSERT_EQ(rr->n_coordinates(), 2);
  ASSERT_EQ(rr->n_independent(), 2);  // serial: q# = q, so MuJoCo's joint space is ours
  MujocoArm arm(rr_mjcf(*rr));
  mechgen::runtime::Workspace ws(*rr);

  // The reference cases' postures (docs/method.md §7), a stretched and a folded arm, and random states.
  std::vector<std::array<double, 6>> states{
      {0.3, -0.7, 1.2, -0.5, 0.4, 2.0},  {1.1, 0.9, -2.0, 3.0, -1.5, 0.25},
      {-0.6, 2.4, 0.75, 1.8, 3.0, -2.2}, {0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
      {0.2, M_PI, -1.0, 2.0, 0.5, -0.5}};
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-4, 4), torque(-3, 3);
  for (int i = 0; i < 5; ++i)
    states.push_back({angle(rng), angle(rng), rate(rng), rate(rng), torque(rng), torque(rng)});

  RowMatrix Mr(2, 2);
  VectorXd vr(2), gr(2), qdd(2);
  double worst_M = 0, worst_bias = 0, worst_qdd = 0;
  for (const auto& s : states) {
    const VectorXd q = (VectorXd(2) << s[0], s[1]).finished();
    const VectorXd qd = (VectorXd(2) << s[2], s[3]).finished();
    const VectorXd tau = (VectorXd(2) << s[4], s[5]).finished();
    std::ostringstream label;
    label << "q = " << q.transpose() << ", qd = " << qd.transpose() << ", tau = " << tau.transpose();

    const auto mujoco = arm.evaluate(q, qd, tau);
    rr->reduced_model(q.data(), qd.data(), Mr.data(), vr.data(), gr.data());
    ASSERT_TRUE(mechgen::runtime::forward_dynamics(*rr, ws, q, qd, tau, qdd));

    expect_close(Mr, mujoco.M, kRelative, "M# vs mj_fullM at " + label.str());
    expect_close(vr + gr, mujoco.bias, kRelative, "v# + g# vs qfrc_bias at " + label.str());
    expect_close(qdd, mujoco.qacc, kRelative, "forward_dynamics vs qacc at " + label.str());
    worst_M = std::max(worst_M, deviation(Mr, mujoco.M));
    worst_bias = std::max(worst_bias, deviation(vr + gr, mujoco.bias));
    worst_qdd = std::max(worst_qdd, deviation(qdd, mujoco.qacc));
  }
  std::printf("rr vs MuJoCo, %zu states: max relative error M# %.2g, v# + g# %.2g, qdd %.2g\n", states.size(),
              worst_M, worst_bias, worst_qdd);
}

}  // namespace
