// singularity_test — singular postures are recognised, not divided through: the five-bar's leg
// stretched (th12 = 0) and distal links aligned (an actuation singularity), the Delta's three
// legs stretched at once (its A° stays well conditioned: diagonal and uniformly small).
#include "runtime/assembly.hpp"
#include "runtime/registry.hpp"
#include "runtime/singularity.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace {

using Eigen::VectorXd;

VectorXd assembled(const mechgen::runtime::Model& m, std::array<bool, 6> fixed, const VectorXd& given) {
  VectorXd q(6);
  for (int k = 0; k < 6; ++k) q[k] = fixed[static_cast<std::size_t>(k)] ? given[k] : m.assembly_guess()[static_cast<std::size_t>(k)];
  mechgen::runtime::AssemblyWorkspace ws(m);
  const auto r = mechgen::runtime::assemble(m, ws, q, fixed);
  EXPECT_TRUE(r.ok) << r.reason;
  return q;
}

TEST(Singularity, AnOrdinaryPostureIsNotSingular) {
  auto m = mechgen::runtime::make_model("five_bar");
  VectorXd given = VectorXd::Zero(6);
  given << 0.0, 0.3, 0, 0, 0, 0;
  const VectorXd q = assembled(*m, {true, true, false, false, false, false}, given);
  const auto s = mechgen::runtime::check_posture(*m, q, true);
  EXPECT_FALSE(s.singular) << s.what;
  EXPECT_GT(s.rcond, 1e-3);
}

TEST(Singularity, ALegStretchedIsSingular) {
  auto m = mechgen::runtime::make_model("five_bar");
  VectorXd given = VectorXd::Zero(6);
  given[2] = 1.2;  // th11
  given[3] = 0.0;  // th12: leg 1 stretched; x, y and leg 2 follow
  const VectorXd q = assembled(*m, {false, false, true, true, false, false}, given);
  const auto s = mechgen::runtime::check_posture(*m, q, false);
  EXPECT_TRUE(s.singular);
  EXPECT_NE(s.what.find("leg stretched or folded"), std::string::npos) << s.what;
}

TEST(Singularity, DistalLinksAlignedIsAnActuationSingularity) {
  // Elbows at (-0.25, 0.2) and (0.25, 0.2), the effector between them at (0, 0.2): both distal
  // links on one line. The posture is fine for the dynamics, not for the actuators.
  auto m = mechgen::runtime::make_model("five_bar");
  VectorXd given = VectorXd::Zero(6);
  given << 0.0, 0.2, 0, 0, 0, 0;
  const VectorXd q = assembled(*m, {true, true, false, false, false, false}, given);
  EXPECT_FALSE(mechgen::runtime::check_posture(*m, q, false).singular);
  const auto s = mechgen::runtime::check_posture(*m, q, true);
  EXPECT_TRUE(s.singular);
  EXPECT_NE(s.what.find("distal links aligned"), std::string::npos) << s.what;
}

// x = y = 0 and each proximal link in line with its rod: cos th = (r - R)/(la + lb),
// z = -(la + lb) sin th, the bottom of the workspace.
TEST(Singularity, DeltaWithEveryLegStretchedIsSingular) {
  auto m = mechgen::runtime::make_model("delta");
  const double R = m->parameter("R"), r = m->parameter("r"), la = m->parameter("la"), lb = m->parameter("lb");
  const double th = std::acos((r - R) / (la + lb));
  VectorXd q(6);
  q << 0, 0, -(la + lb) * std::sin(th), th, th, th;
  const auto s = mechgen::runtime::check_posture(*m, q, false);
  EXPECT_TRUE(s.singular) << s.rcond;
  EXPECT_NE(s.what.find("leg stretched or folded"), std::string::npos) << s.what;
  // A micrometre above it the posture is near singular (what mechsim reports when a simulation
  // stops there), although A° there is diagonal with three equal entries: rcond(A°) = 1.
  VectorXd near(6);
  near << 0, 0, q[2] + 1e-6, th - 0.01, th - 0.01, th - 0.01;
  mechgen::runtime::AssemblyWorkspace near_ws(*m);
  const std::array<bool, 6> platform{true, true, true, false, false, false};
  ASSERT_TRUE(mechgen::runtime::assemble(*m, near_ws, near, platform).ok);
  EXPECT_LT(near[3], th);  // the elbow-out branch, short of stretched
  EXPECT_LT(mechgen::runtime::constraint_rcond(*m, near), 1e-2);
  // Its assembly posture is not.
  VectorXd home(6);
  for (int k = 0; k < 6; ++k) home[k] = m->assembly_guess()[static_cast<std::size_t>(k)];
  mechgen::runtime::AssemblyWorkspace ws(*m);
  ASSERT_TRUE(mechgen::runtime::assemble(*m, ws, home, platform).ok);
  const auto ok = mechgen::runtime::check_posture(*m, home, true);
  EXPECT_FALSE(ok.singular) << ok.what;
  EXPECT_GT(ok.rcond, 1e-2);
}

}  // namespace
