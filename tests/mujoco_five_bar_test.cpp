// mujoco_five_bar_test — the five_bar released from rest under gravity, ours against MuJoCo, an
// independent engine, for 0.5 s.
//
// MuJoCo: two hinge chains (z axes) from the bases (-d/2, 0) and (d/2, 0), the loop closed by a
// `connect` equality between the ends of the two distal links: a soft constraint (solref time
// constant 2 timesteps = 0.0002 s), so MuJoCo's loop opens by a little; RK4, timestep 1e-4, no contacts. Its
// bodies are written in the assembled pose and each joint's `ref` is that pose's angle, so qpos0
// is the assembled pose (MuJoCo takes the connect's second anchor from qpos0).
// Ours: the reduced model over q# = (x, y) integrated by RK4 with the same step, every stage's
// legs by assembly from (x, y), rates through C; the loop holds to the assembly tolerance.
//
// Unactuated, the unbalanced legs reach a leg singularity (leg 2 folds) at about 0.29 s: that run
// is compared over 0.25 s; a second one, motors holding 98 % of the static torques, over 0.5 s.
// Measured: joint angles within 1.4e-5 rad, MuJoCo's loop gap below 2.2e-6 m, ours below 2e-16;
// the difference scales with MuJoCo's constraint time constant (it is MuJoCo's softness).
#include "runtime/assembly.hpp"
#include "runtime/dynamics.hpp"
#include "runtime/registry.hpp"

#include "check_support.hpp"

#include "mujoco_models.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

namespace {

using mechgen::runtime::Model;
using mechgen::runtime::RowMatrix;
using Eigen::Vector2d;
using Eigen::Vector4d;
using Eigen::VectorXd;

const auto inverse_kinematics = mechgen::check::five_bar_inverse_kinematics;


using mechgen::mujoco::five_bar_mjcf;

class MujocoFiveBar {
 public:
  explicit MujocoFiveBar(const std::string& mjcf) : instance_(mjcf), model_(instance_.model()), data_(instance_.data()) {}

  const mjModel& model() const { return *model_; }
  void step() { mj_step(model_, data_); }
  // Constant torques on the base hinges (dofs of th11 and th21); qfrc_applied persists.
  void apply_base_torques(const Vector2d& u) {
    data_->qfrc_applied[0] = u(0);
    data_->qfrc_applied[2] = u(1);
  }
  // Joint angles in MJCF order: th11, th12, th21, th22.
  Vector4d angles() const { return Vector4d(data_->qpos[0], data_->qpos[1], data_->qpos[2], data_->qpos[3]); }
  // Distance between the two distal links' ends (the loop MuJoCo holds softly).
  double loop_gap(double l2) {
    mj_kinematics(model_, data_);
    double ends[2][3];
    for (int b = 0; b < 2; ++b) {
      const int id = mj_name2id(model_, mjOBJ_BODY, b == 0 ? "leg1_link2" : "leg2_link2");
      const double* pos = data_->xpos + 3 * id;
      const double* R = data_->xmat + 9 * id;  // row-major, body axes in world: column 0 is the link's x
      for (int k = 0; k < 3; ++k) ends[b][k] = pos[k] + R[3 * k] * l2;
    }
    return std::hypot(ends[0][0] - ends[1][0], ends[0][1] - ends[1][1], ends[0][2] - ends[1][2]);
  }

 private:
  mechgen::mujoco::Instance instance_;
  mjModel* model_;
  mjData* data_;
};

// Our five_bar as an ODE in (x, y, x', y'): legs by assembly from (x, y) (Newton from the last
// posture, so the assembly mode is kept), q' = C q#', q'' from forward dynamics with constant u.
class OurFiveBar {
 public:
  OurFiveBar(const Model& model, const Vector2d& u) : model_(model), u_(u), ws_(model), aws_(model), q_(6), qd_(6), qdd_(6), C_(6, 2) {}

  // The full posture at (x, y), starting Newton at `guess`.
  VectorXd posture(const Vector2d& P, const VectorXd& guess) {
    q_ = guess;
    q_.head(2) = P;
    const auto r = mechgen::runtime::assemble_from(model_, aws_, q_, fixed_, guess);
    if (!r.ok) throw std::runtime_error("assembly failed: " + r.reason);
    return q_;
  }

  // d/dt (x, y, x', y'); leaves the posture in last_q().
  Vector4d derivative(const Vector4d& s, const VectorXd& guess) {
    posture(s.head<2>(), guess);
    model_.complement(q_.data(), C_.data());
    qd_ = C_ * s.tail<2>();
    if (!mechgen::runtime::forward_dynamics(model_, ws_, q_, qd_, u_, qdd_))
      throw std::runtime_error("forward dynamics failed");
    return Vector4d(s(2), s(3), qdd_(0), qdd_(1));
  }
  const VectorXd& last_q() const { return q_; }

  double loop_residual(const VectorXd& q) const {
    VectorXd phi(model_.n_constraints());
    model_.constraints(q.data(), phi.data());
    return phi.cwiseAbs().maxCoeff();
  }

 private:
  const Model& model_;
  Vector2d u_;
  mechgen::runtime::Workspace ws_;
  mechgen::runtime::AssemblyWorkspace aws_;
  VectorXd q_, qd_, qdd_;
  RowMatrix C_;
  const bool fixed_[6] = {true, true, false, false, false, false};
};

// Bounds, from the measured values (timestep 1e-4, solref 0.0002): angles within 1.4e-5 rad
// (released) and 7.1e-6 rad (partly held); MuJoCo's loop gap below 2.2e-6 m. The difference is
// MuJoCo's constraint softness: it shrinks about 4x when the time constant halves (last test).
constexpr double kAngleBound = 3e-5;  // rad
constexpr double kGapBound = 5e-6;    // m

// What a run measured: the largest differences and residuals over it.
struct Comparison {
  double worst_angle = 0;        // max over time and joints |ours - MuJoCo| (rad)
  double worst_mujoco_gap = 0;   // MuJoCo's loop gap (m), sampled every 100 steps
  double worst_our_residual = 0; // max |phi| of ours
  double travel = 0;             // largest joint swing from the start (rad)
  double min_sin = 1;            // smallest |sin q_i2| (distance to a leg singularity)
};

// From rest at (x0, y0) under gravity and constant base torques u (tau1, tau2), `steps` steps of
// `timestep` in both engines (MuJoCo's connect time constant: 2 timesteps, its smallest).
Comparison run(const Model& model, double x0, double y0, const Vector2d& u, double duration,
               double timestep = 1e-4) {
  const int steps = static_cast<int>(std::lround(duration / timestep));
  const double kTimestep = timestep;
  OurFiveBar ours(model, u);
  VectorXd q = ours.posture(Vector2d(x0, y0), inverse_kinematics(model, x0, y0));
  const double l2 = model.parameter("l2");

  MujocoFiveBar mujoco(five_bar_mjcf(model, q, timestep));
  EXPECT_EQ(mujoco.model().nq, 4);
  EXPECT_EQ(mujoco.model().neq, 1);
  // qpos0 is the assembled pose, and the loop is closed there.
  EXPECT_LE((mujoco.angles() - q.tail(4)).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LE(mujoco.loop_gap(l2), 1e-15);
  mujoco.apply_base_torques(u);

  Comparison c;
  Vector4d s(x0, y0, 0, 0);
  const Vector4d start_angles = q.tail(4);
  for (int n = 1; n <= steps; ++n) {
    // RK4 on (x, y, x', y'); each stage starts assembly from the last posture.
    const Vector4d k1 = ours.derivative(s, q);
    const Vector4d k2 = ours.derivative(s + 0.5 * kTimestep * k1, ours.last_q());
    const Vector4d k3 = ours.derivative(s + 0.5 * kTimestep * k2, ours.last_q());
    const Vector4d k4 = ours.derivative(s + kTimestep * k3, ours.last_q());
    s += kTimestep / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    q = ours.posture(s.head<2>(), q);
    mujoco.step();

    c.min_sin = std::min({c.min_sin, std::abs(std::sin(q(3))), std::abs(std::sin(q(5)))});
    c.worst_our_residual = std::max(c.worst_our_residual, ours.loop_residual(q));
    c.worst_angle = std::max(c.worst_angle, (mujoco.angles() - q.tail(4)).cwiseAbs().maxCoeff());
    c.travel = std::max(c.travel, (q.tail(4) - start_angles).cwiseAbs().maxCoeff());
    if (n % 100 == 0) c.worst_mujoco_gap = std::max(c.worst_mujoco_gap, mujoco.loop_gap(l2));
  }
  std::printf("five_bar vs MuJoCo over %.3g s from (%g, %g), u = (%.4g, %.4g): joint angles within %.3g rad "
              "(largest swing %.3g rad); MuJoCo loop gap <= %.3g m, ours <= %.3g; legs' |sin q_i2| >= %.3g\n",
              steps * kTimestep, x0, y0, u(0), u(1), c.worst_angle, c.travel, c.worst_mujoco_gap,
              c.worst_our_residual, c.min_sin);
  return c;
}

// Released from rest, unactuated. The unbalanced legs fall and leg 2 folds (q22 -> pi, a leg
// singularity where the reduced model and MuJoCo's soft loop both break down) at about 0.29 s:
// compared over the first 0.25 s.
TEST(MujocoFiveBar, ReleaseFromRestUnderGravityAgrees) {
  auto model = mechgen::runtime::make_model("five_bar");
  ASSERT_EQ(model->parameter("mP"), 0.0);  // no effector body needed in MJCF
  const Comparison c = run(*model, 0.02, 0.3, Vector2d::Zero(), 0.25);
  EXPECT_GT(c.travel, 0.3) << "the mechanism barely moved: the comparison would prove little";
  EXPECT_GT(c.min_sin, 0.1);
  EXPECT_LE(c.worst_our_residual, 1e-13);  // the assembly tolerance (measured 1.4e-16)
  EXPECT_LE(c.worst_mujoco_gap, kGapBound);
  EXPECT_LE(c.worst_angle, kAngleBound);
}

// The full 0.5 s, away from singularities: the base motors hold a constant 98 % of the start
// pose's static torques (the pose is an unstable equilibrium under 100 %), so the mechanism sinks
// under the remaining load. (At 80 % or 90 % it reaches a leg singularity within 0.5 s.)
TEST(MujocoFiveBar, PartlyHeldUnderGravityAgreesForHalfASecond) {
  auto model = mechgen::runtime::make_model("five_bar");
  const double x0 = 0.02, y0 = 0.3;
  mechgen::runtime::Workspace ws(*model);
  const VectorXd q0 = inverse_kinematics(*model, x0, y0);
  Vector2d hold;
  ASSERT_TRUE(mechgen::runtime::inverse_dynamics(*model, ws, q0, VectorXd::Zero(6), Vector2d::Zero(), hold));
  const Comparison c = run(*model, x0, y0, 0.98 * hold, 0.5);
  EXPECT_GT(c.travel, 0.1) << "the mechanism barely moved: the comparison would prove little";
  EXPECT_GT(c.min_sin, 0.1);
  EXPECT_LE(c.worst_our_residual, 1e-13);  // the assembly tolerance (measured 1.4e-16)
  EXPECT_LE(c.worst_mujoco_gap, kGapBound);
  EXPECT_LE(c.worst_angle, kAngleBound);
}

// The difference with MuJoCo is its constraint softness: halving the timestep and with it the
// connect's time constant cuts it (and MuJoCo's loop gap) by about 4 (measured 1.38e-5 -> 3.4e-6).
TEST(MujocoFiveBar, DifferenceShrinksWithMujocoConstraintTimeConstant) {
  auto model = mechgen::runtime::make_model("five_bar");
  const Comparison coarse = run(*model, 0.02, 0.3, Vector2d::Zero(), 0.25, 1e-4);
  const Comparison fine = run(*model, 0.02, 0.3, Vector2d::Zero(), 0.25, 5e-5);
  EXPECT_GT(coarse.worst_angle / fine.worst_angle, 3.0);
  EXPECT_GT(coarse.worst_mujoco_gap / fine.worst_mujoco_gap, 3.0);
}

}  // namespace
