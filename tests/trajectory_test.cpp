// trajectory_test — runtime/trajectory's PointPath: task-space paths of a named point through
// inverse kinematics.
//   * rr's tip on a circle (centre (0.3, 0.1), r 0.05, 1 Hz) and on a line (back and forth,
//     quintic): r(q#) = r_d to 2e-14, and q#', q#'' (analytic in PointPath) against central finite
//     differences of the IK positions taken here (h = 1e-5: an independent check);
//   * the five-bar's effector point P (a closed chain: dependent coordinates assembled);
//   * spatial: spatial_arm's tip on a horizontal circle and a slanted line, the Delta's platform
//     joint on a circle (a closed spatial chain);
//   * computed torque with the exact model (continuous law, DP5 at 1e-12) keeps rr's tip on the
//     circle to 2e-13 m (a consistency check: the plant is the controller's own model);
//   * a point / dimension mismatch, an unknown point and an unreachable circle: clear errors.
#include "runtime/control.hpp"
#include "runtime/registry.hpp"
#include "runtime/simulation.hpp"
#include "runtime/trajectory.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace {

using mechgen::runtime::Model;
using mechgen::runtime::PointPath;
using mechgen::runtime::PointTarget;
using Eigen::VectorXd;

VectorXd vec2(double x, double y) {
  VectorXd v(2);
  v << x, y;
  return v;
}

VectorXd vec3(double x, double y, double z) {
  VectorXd v(3);
  v << x, y, z;
  return v;
}

// Full coordinates from q# (serial: q = q#; closed chains: PointPath's own assembled last_q).
VectorXd point_of(const Model& m, const VectorXd& q_full, int point) {
  VectorXd r(m.n_points() * m.n_dimensions());
  m.point_positions(q_full.data(), r.data());
  return r.segment(point * m.n_dimensions(), m.n_dimensions());
}

// IK positions against the target, and the analytic rates against central differences of the IK
// positions: q#' with h = 1e-5, q#'' with h = 1e-4 (the second difference's rounding, ~eps/h^2,
// would swamp h = 1e-5). Bounds: r(q#) to 2e-14 m, about 100 times the 1.7e-16 measured (printed);
// the differences' own errors set the others: q#' to 1e-6 (measured up to 8.6e-9), q#'' to 1e-5
// (measured up to 5.3e-6, on the quintic line: the truncation h^2 q#''''/12), not the analytic
// rates (exact formulas, rounding only).
void check_path(const Model& m, const char* point, const PointTarget& target, double t_end) {
  PointPath path(m, point, target);
  const int n = path.size();
  VectorXd q(n), qd(n), qdd(n), qp(n), qm(n), qp2(n), qm2(n), dummy1(n), dummy2(n), r(m.n_dimensions()),
      rd(m.n_dimensions()), rdd(m.n_dimensions());
  const double h = 1e-5, h2 = 1e-4;
  double worst_pos = 0, worst_rate = 0, worst_acc = 0;
  for (int k = 0; k <= 40; ++k) {
    // Off the line's turning points (multiples of T), where the jerk jumps and a second
    // difference across them is only O(h) accurate.
    const double t = t_end * (k + 0.37) / 40;
    path.solve(t - h2, qm2, dummy1, dummy2);
    path.solve(t - h, qm, dummy1, dummy2);
    path.solve(t + h, qp, dummy1, dummy2);
    path.solve(t + h2, qp2, dummy1, dummy2);
    path.solve(t, q, qd, qdd);
    target.evaluate(t, r, rd, rdd);
    worst_pos = std::max(worst_pos, (point_of(m, path.last_q(), path.point_index()) - r).cwiseAbs().maxCoeff());
    worst_rate = std::max(worst_rate, ((qp - qm) / (2 * h) - qd).cwiseAbs().maxCoeff());
    worst_acc = std::max(worst_acc, ((qp2 - 2 * q + qm2) / (h2 * h2) - qdd).cwiseAbs().maxCoeff());
  }
  EXPECT_LE(worst_pos, 2e-14);
  EXPECT_LE(worst_rate, 1e-6);
  EXPECT_LE(worst_acc, 1e-5);
  std::printf("%s %s: |r - r_d| %.3g m, q#' %.3g, q#'' %.3g (vs finite differences)\n",
              std::string(m.name()).c_str(), point, worst_pos, worst_rate, worst_acc);
}

// A one-coordinate model with a planar point: n_dimensions (2) != n_independent (1).
class StubModel final : public Model {
 public:
  StubModel() : Model(description()) {}
  void balance() noexcept override {}
  double parameter(int) const override { return 0; }
  double default_parameter(int) const override { return 0; }
  void set_parameter(int, double) override {}
  void mass_matrix(const double*, double* M) const noexcept override { M[0] = 1; }
  void velocity_terms(const double*, const double*, double* v) const noexcept override { v[0] = 0; }
  void gravity(const double*, double* g) const noexcept override { g[0] = 0; }
  void model(const double*, const double*, double* M, double* v, double* g) const noexcept override {
    M[0] = 1, v[0] = 0, g[0] = 0;
  }
  void constraints(const double*, double*) const noexcept override {}
  void constraint_jacobian(const double*, double*) const noexcept override {}
  void constraint_system(const double*, double*, double*) const noexcept override {}
  void constraint_bias(const double*, const double*, double*) const noexcept override {}
  void complement(const double*, double* C) const noexcept override { C[0] = 1; }
  void complement_bias(const double*, const double*, double* D) const noexcept override { D[0] = 0; }
  void actuation(const double*, double* Q) const noexcept override { Q[0] = 1; }
  void reduced_mass_matrix(const double*, double* Mr) const noexcept override { Mr[0] = 1; }
  void reduced_velocity_terms(const double*, const double*, double* vr) const noexcept override { vr[0] = 0; }
  void reduced_gravity(const double*, double* gr) const noexcept override { gr[0] = 0; }
  void reduced_model(const double*, const double*, double* Mr, double* vr, double* gr) const noexcept override {
    Mr[0] = 1, vr[0] = 0, gr[0] = 0;
  }
  void reduced_dynamics(const double*, const double*, double* Mr, double* vr, double* gr, double* Q, double* C,
                        double* D) const noexcept override {
    Mr[0] = 1, vr[0] = 0, gr[0] = 0, Q[0] = 1, C[0] = 1, D[0] = 0;
  }
  void point_positions(const double* q, double* r) const noexcept override { r[0] = q[0], r[1] = 0; }
  void point_jacobian(const double*, double* J) const noexcept override { J[0] = 1, J[1] = 0; }
  void point_bias(const double*, const double*, double* c) const noexcept override { c[0] = c[1] = 0; }

 private:
  static constexpr std::string_view coordinates_[1] = {"x"};
  static constexpr int independent_[1] = {0};
  static constexpr std::string_view points_[1] = {"p"};
  static constexpr double guess_[1] = {0.0};
  static Description description() {
    return Description{"stub", 0, 2, coordinates_, independent_, coordinates_, independent_, {}, points_,
                       guess_, {}, {}};
  }
};

TEST(PointPath, RrTipCircleIkAndAnalyticRates) {
  auto rr = mechgen::runtime::make_model("rr");
  ASSERT_TRUE(rr);
  check_path(*rr, "tip", PointTarget::circle(vec2(0.3, 0.1), 0.05, 1.0), 1.0);
}

TEST(PointPath, RrTipLineIkAndAnalyticRates) {
  auto rr = mechgen::runtime::make_model("rr");
  ASSERT_TRUE(rr);
  // T = 0.5: there and back in 1 s; t over [0, 1.5] crosses both turning points.
  check_path(*rr, "tip", PointTarget::line(vec2(0.25, 0.05), vec2(0.35, 0.2), 0.5), 1.5);
}

TEST(PointPath, FiveBarEffectorCircleClosedChain) {
  auto fb = mechgen::runtime::make_model("five_bar");
  ASSERT_TRUE(fb);
  ASSERT_EQ(fb->n_dimensions(), fb->n_independent());
  check_path(*fb, "leg1.tip", PointTarget::circle(vec2(0.0, 0.3), 0.03, 1.0), 1.0);
}

// Spatial: the arm's tip on a horizontal circle and on a slanted segment (three coordinates,
// three dimensions), and the Delta's platform joint A1 (a closed spatial chain: the legs assembled
// at every Newton step) on a circle about its assembled height.
TEST(PointPath, SpatialArmTipCircleAndLine) {
  auto arm = mechgen::runtime::make_model("spatial_arm");
  ASSERT_TRUE(arm);
  ASSERT_EQ(arm->n_dimensions(), 3);
  check_path(*arm, "tip", PointTarget::circle(vec3(0.35, 0.15, 0.05), 0.05, 1.0), 1.0);
  check_path(*arm, "tip", PointTarget::line(vec3(0.3, 0.1, 0.0), vec3(0.4, -0.1, 0.2), 0.5), 1.5);
}

TEST(PointPath, DeltaPlatformJointCircle) {
  auto delta = mechgen::runtime::make_model("delta");
  ASSERT_TRUE(delta);
  ASSERT_EQ(delta->n_independent(), 3);
  check_path(*delta, "A1", PointTarget::circle(vec3(0.05, 0.0, -0.83), 0.05, 1.0), 1.0);
}

// Consistency check: plant and controller are the same rr kernels; what it sees is PointPath's
// inverse kinematics and rates feeding the law through a whole run. Independent checks: rr's
// model by exam_paper_rr (the paper's equations) and mujoco_rr_test; the path's rates by the
// finite differences above.
TEST(PointPath, ComputedTorqueTracksRrTipCircle) {
  auto plant = mechgen::runtime::make_model("rr");
  auto controller_model = mechgen::runtime::make_model("rr");
  const PointTarget target = PointTarget::circle(vec2(0.3, 0.1), 0.05, 1.0);
  PointPath path(*controller_model, "tip", target);
  mechgen::runtime::SimulationOptions opt;
  opt.integrator = mechgen::runtime::Integrator::dopri5;
  opt.duration = 1.0;
  opt.dt = 1e-3;
  opt.abs_tol = opt.rel_tol = 1e-12;
  opt.continuous_control = true;
  mechgen::runtime::Simulator sim(*plant, opt);
  VectorXd q(2), qd(2), qdd(2), r(2), rd(2), rdd(2);
  path.evaluate(0, q, qd, qdd);
  sim.set_initial_state(q, qd);
  mechgen::runtime::ComputedTorque ctc(*controller_model);
  double max_error = 0;
  long samples = 0;
  sim.run(&ctc, &path, [&](const mechgen::runtime::Sample& s) {
    target.evaluate(s.t, r, rd, rdd);
    max_error = std::max(max_error, (point_of(*plant, s.q, 0) - r).norm());
    ++samples;
  });
  EXPECT_TRUE(path.failure().empty()) << path.failure();
  EXPECT_GT(samples, 900);
  EXPECT_LE(max_error, 2e-13);  // about 100 times the 2.1e-15 m measured (printed)
  std::printf("ctc exact, rr tip circle: max |r - r_d| %.3g m\n", max_error);
}

TEST(PointPath, Errors) {
  auto rr = mechgen::runtime::make_model("rr");
  ASSERT_TRUE(rr);
  // Unknown point.
  try {
    PointPath p(*rr, "elbow", PointTarget::circle(vec2(0.3, 0.1), 0.05, 1.0));
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no point 'elbow'"), std::string::npos) << e.what();
  }
  // Dimension mismatch: a planar point of a one-coordinate model.
  {
    StubModel stub;
    try {
      PointPath p(stub, "p", PointTarget::circle(vec2(0.0, 0.0), 0.05, 1.0));
      FAIL() << "expected std::invalid_argument";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("point 'p' has 2 dimensions but stub has 1 independent"),
                std::string::npos) << e.what();
    }
  }
  // A target of the wrong size.
  EXPECT_THROW(PointPath(*rr, "tip", PointTarget::circle(VectorXd::Zero(3), 0.05, 1.0)), std::invalid_argument);
  // Unreachable: rr reaches 0.5 m; a circle about (0.8, 0).
  try {
    PointPath p(*rr, "tip", PointTarget::circle(vec2(0.8, 0.0), 0.05, 1.0));
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_TRUE(what.find("singular posture") != std::string::npos ||
                what.find("cannot reach") != std::string::npos) << what;
    EXPECT_NE(what.find("'tip'"), std::string::npos) << what;
    std::printf("unreachable: %s\n", what.c_str());
  }
  // Partly unreachable: the circle crosses the outer boundary.
  EXPECT_THROW(PointPath(*rr, "tip", PointTarget::circle(vec2(0.45, 0.0), 0.1, 1.0)), std::runtime_error);
}

}  // namespace
