// singular_stop_test — how mechsim ends a run that threw (tools/singular_stop.hpp), and the typed
// exception the runtime throws at a singular posture (runtime::SingularPosture) that the policy
// reads instead of the message's text:
//   - a run without a sample, or one that failed away from a singular posture, fails;
//   - a run that threw SingularPosture, or failed with A° nearly singular (reciprocal condition
//     below 1e-2: the five-bar's leg 1 within 0.06 degrees of stretched), stops, naming where;
//   - a point path out of reach throws SingularPosture, and so does the simulator's projection
//     where a leg of the five-bar is stretched.
#include "tools/input_error.hpp"
#include "tools/singular_stop.hpp"

#include "runtime/registry.hpp"
#include "runtime/simulation.hpp"
#include "runtime/singularity.hpp"
#include "runtime/trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

namespace {

using mechgen::runtime::Model;
using mechgen::runtime::SingularPosture;
using mechgen::tools::RunFailure;

std::unique_ptr<Model> five_bar() {
  auto m = mechgen::runtime::make_model("five_bar");
  EXPECT_NE(m, nullptr);
  return m;
}

Eigen::VectorXd assembly_guess(const Model& m) {
  Eigen::VectorXd q(m.n_coordinates());
  for (int k = 0; k < m.n_coordinates(); ++k) q(k) = m.assembly_guess()[static_cast<std::size_t>(k)];
  return q;
}

// A series of one sample at t.
mechgen::runtime::TrackingSeries one_sample(const Model& m, double t) {
  mechgen::runtime::TrackingSeries series("run", m);
  const Eigen::VectorXd q = assembly_guess(m), qd = Eigen::VectorXd::Zero(m.n_coordinates()),
                        u = Eigen::VectorXd::Zero(m.n_actuators()), ref = Eigen::VectorXd::Zero(m.n_independent());
  series.add(mechgen::runtime::Sample{t, q, qd, u, ref, ref, 0.0, 0.0});
  return series;
}

// The policy's message, or its InputError's.
std::string outcome(const Model& m, const mechgen::runtime::TrackingSeries& series, const Eigen::VectorXd& last_q,
                    const RunFailure& failure) {
  try {
    return mechgen::tools::stop_or_fail(m, series, last_q, failure);
  } catch (const mechgen::tools::InputError& e) {
    return std::string("error: ") + e.what();
  }
}

TEST(SingularStop, ARunWithoutSamplesFails) {
  const auto m = five_bar();
  const mechgen::runtime::TrackingSeries none("run", *m);
  EXPECT_EQ(outcome(*m, none, assembly_guess(*m), {"why", true}), "error: simulation failed: why");
}

TEST(SingularStop, AFailureAwayFromASingularityFails) {
  const auto m = five_bar();
  const Eigen::VectorXd q = assembly_guess(*m);
  ASSERT_GE(mechgen::runtime::constraint_rcond(*m, q), mechgen::tools::kNearSingularRcond);
  // The text says "singular", the type does not: the text is not read.
  EXPECT_EQ(outcome(*m, one_sample(*m, 0.5), q, {"the mass matrix is singular", false}),
            "error: simulation failed: the mass matrix is singular");
}

TEST(SingularStop, TheRuntimesTypeStopsTheRun) {
  const auto m = five_bar();
  const Eigen::VectorXd q = assembly_guess(*m);
  char rcond[32];
  std::snprintf(rcond, sizeof rcond, "%.2g", mechgen::runtime::constraint_rcond(*m, q));
  EXPECT_EQ(outcome(*m, one_sample(*m, 0.25), q, {"the loops cannot be closed", true}),
            std::string("singular posture at t=0.25 (the loops cannot be closed; constraint Jacobian reciprocal "
                        "condition number ") + rcond + " at the last sample)");
}

TEST(SingularStop, AFailureNearASingularityStopsTheRun) {
  const auto m = five_bar();
  Eigen::VectorXd q = assembly_guess(*m);
  q(mechgen::runtime::index_of(m->coordinate_names(), "th12")) = 1e-3;  // leg 1 nearly stretched
  ASSERT_LT(mechgen::runtime::constraint_rcond(*m, q), mechgen::tools::kNearSingularRcond);
  const std::string stopped = outcome(*m, one_sample(*m, 0.25), q, {"Newton did not converge", false});
  EXPECT_EQ(stopped.rfind("singular posture at t=0.25 (Newton did not converge; ", 0), 0u) << stopped;
}

TEST(SingularPostureType, APointPathOutOfReachThrowsIt) {
  const auto arm = mechgen::runtime::make_model("spatial_arm");
  ASSERT_NE(arm, nullptr);
  Eigen::VectorXd centre(3);
  centre << 0.9, 0.1, 0.0;  // the arm reaches 0.65 m from its shoulder
  EXPECT_THROW(mechgen::runtime::PointPath(*arm, "tip", mechgen::runtime::PointTarget::circle(centre, 0.05, 1.0)),
               SingularPosture);
}

// The effector placed where leg 1 is stretched (at l1 + l2 from its base joint, 60 degrees up):
// the projection's Newton converges only linearly there, a singular A°, which the simulator
// throws as SingularPosture. (A free fall into a folded leg, `mechsim simulate five_bar --controller
// none`, fails earlier: Newton does not converge at all, and the policy's conditioning rule stops it.)
TEST(SingularPostureType, TheSimulatorThrowsItAtAStretchedLeg) {
  const auto m = five_bar();
  const double l1 = m->parameter("l1"), l2 = m->parameter("l2"), d = m->parameter("d");
  Eigen::VectorXd xy(2);
  xy << -d / 2 + (l1 + l2) * 0.5, (l1 + l2) * std::sqrt(0.75);
  ASSERT_LT(std::hypot(xy(0) - d / 2, xy(1)), l1 + l2);  // leg 2 reaches it
  mechgen::runtime::Simulator sim(*m, mechgen::runtime::SimulationOptions{});
  EXPECT_THROW(sim.set_initial_state(xy, Eigen::VectorXd::Zero(2)), SingularPosture);
}

}  // namespace
