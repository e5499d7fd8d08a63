// singularity_test — the five-bar's singular postures are recognised, not divided through:
// a leg stretched (th12 = 0) and the distal links aligned (an actuation singularity).
#include "runtime/assembly.hpp"
#include "runtime/registry.hpp"
#include "runtime/singularity.hpp"

#include <gtest/gtest.h>

#include <array>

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

}  // namespace
