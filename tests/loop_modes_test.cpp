// loop_modes_test — each loop keeps its own assembly mode (runtime/assembly: the sign of each
// block of A_free, the rows coupled through the free coordinates they share):
//   * an opposed twin slider-crank (tests/data/assembly/boxer_twin.yaml: rods as long as the
//     crank's arms) has two loops whose branches both cross when the crank stands upright, where
//     both blocks' determinants change sign together. Their product keeps its sign, so one sign
//     for the whole of A_free lets the path through; per loop, the request beyond is refused,
//     naming both loops by their coordinates;
//   * the Delta (mechanisms/delta.yaml) and a planar 3-RRR (tests/data/assembly/three_rrr.yaml,
//     platform coordinates x, y, phi) assembled far from their guesses all over their workspaces,
//     each from the guess, against closed-form inverse kinematics in the guess's mode (the
//     Delta's elbows out, the 3-RRR's elbows on the left of each base-to-platform line);
//   * the Delta asked through the hole above its home (x = y = 0, z from -0.83 to +0.83, reachable
//     at both ends but not in between) is refused where the path met the legs' dead point.
//
// Tolerance 1e-10 against the closed forms, as in assembly_mode_test: Newton leaves the posture at
// rounding level (|phi| <= 1e-13 after a final step); the requests below keep every leg's reach
// at least 2 % from its limits along the whole path, so |A_free^-1| stays below about 1e3 and
// the angles within 1e-10 with margin, far below the distance to the other mode (> 0.1 rad).
#include "runtime/assembly.hpp"
#include "runtime/registry.hpp"

#include "assembly_support.hpp"

#include "boxer_twin_test.hpp"
#include "three_rrr_test.hpp"
#include "delta_support.hpp"
#include "twin_support.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <array>
#include <cmath>
#include <numbers>
#include <string>

namespace {

using mechgen::runtime::AssemblyResult;
using mechgen::runtime::AssemblyStatus;
using mechgen::runtime::AssemblyWorkspace;
using mechgen::runtime::RowMatrix;
using Eigen::Vector3d;
using Eigen::VectorXd;
using BoxerTwin = mechgen::runtime::GeneratedModel<mechgen::boxer_twin_test::Kernels>;
using ThreeRrr = mechgen::runtime::GeneratedModel<mechgen::three_rrr_test::Kernels>;

constexpr double pi = std::numbers::pi;
constexpr double kTolerance = 1e-10;  // see the header

using mechgen::assembly_support::guess_of;
using mechgen::assembly_support::on_turn_of;

// ---- the twin slider-crank: two loops changing mode together ---------------------------------

using mechgen::twin_support::on_guess_branches;

const std::array<bool, 5> crank_fixed{true, false, false, false, false};

TEST(LoopModes, TwinBeforeTheCrossingIsTheGuessesBranches) {
  const BoxerTwin model;
  AssemblyWorkspace ws(model);
  for (double th1 : {0.3, 0.8, 1.2, 1.5, -1.5, -0.7}) {
    VectorXd q = guess_of(model);
    q(0) = th1;
    const AssemblyResult r = mechgen::runtime::assemble(model, ws, q, crank_fixed);
    ASSERT_TRUE(r.ok) << "th1 = " << th1 << ": " << r.reason;
    const VectorXd expected = on_guess_branches(th1, model.parameter("r"));
    for (int k = 1; k < 5; ++k) EXPECT_NEAR(q(k), expected(k), kTolerance) << "th1 = " << th1 << ", k = " << k;
  }
}

// Past the crossing (th1 = 2) the guess's branches go on, closed, with both loops' modes changed
// and the sign of det A_free (their product) unchanged: one global sign would answer it. Per
// loop, the request is refused where the path met the crossing, naming both loops.
TEST(LoopModes, TwinLoopsChangingModeTogetherAreRefused) {
  const BoxerTwin model;
  const double r = model.parameter("r");
  // The posture beyond, by hand: closed, and of the guess's global sign but not its loops'.
  const auto blocks = [&](const VectorXd& q) {
    RowMatrix A(4, 5);
    model.constraint_jacobian(q.data(), A.data());
    const Eigen::Matrix4d free = A.rightCols<4>();  // columns pha, phb, sa, sb
    Eigen::Matrix2d a, b;
    a << free(0, 0), free(0, 2), free(1, 0), free(1, 2);  // coupling a: rows 0, 1; pha, sa
    b << free(2, 1), free(2, 3), free(3, 1), free(3, 3);  // coupling b: rows 2, 3; phb, sb
    return std::array<double, 3>{free.determinant(), a.determinant(), b.determinant()};
  };
  const VectorXd beyond = on_guess_branches(2.0, r);
  VectorXd phi(4);
  model.constraints(beyond.data(), phi.data());
  ASSERT_LE(phi.cwiseAbs().maxCoeff(), 1e-15);
  const auto at_guess = blocks(guess_of(model)), past = blocks(beyond);
  EXPECT_GT(at_guess[0] * past[0], 0) << "the global sign cannot see the double change";
  EXPECT_LT(at_guess[1] * past[1], 0);
  EXPECT_LT(at_guess[2] * past[2], 0);

  AssemblyWorkspace ws(model);
  VectorXd q = guess_of(model);
  q(0) = 2.0;
  const AssemblyResult result = mechgen::runtime::assemble(model, ws, q, crank_fixed);
  ASSERT_FALSE(result.ok) << "answered in the other modes: q = " << q.transpose();
  EXPECT_EQ(result.status, AssemblyStatus::singular) << result.reason;
  std::printf("twin: %s\n", result.reason.c_str());
  EXPECT_NE(result.reason.find("meets a singular posture at th1 = 1.57"), std::string::npos) << result.reason;
  EXPECT_NE(result.reason.find("where loops (pha, sa) and (phb, sb) change mode"), std::string::npos)
      << result.reason;
  // Stopped at the last posture before the crossing, on the guess's branches.
  EXPECT_LT(q(0), pi / 2);
  EXPECT_GT(q(0), pi / 2 - 1e-3);
  const VectorXd expected = on_guess_branches(q(0), r);
  for (int k = 1; k < 5; ++k) EXPECT_NEAR(q(k), expected(k), 1e-8) << "k = " << k;
}

// ---- the Delta far from its guess ------------------------------------------------------------

using mechgen::delta_support::Delta;
using mechgen::delta_support::leg_angle_on_base;

// How deep leg i's reach holds platform P: 1 - |c| / rho of the closed form (0 at a leg's dead
// point, negative beyond).
double leg_margin(const Delta& d, int i, const Vector3d& P) {
  const Vector3d p = Eigen::AngleAxisd(-leg_angle_on_base(i), Vector3d::UnitZ()) * P;
  const double u = d.R - d.r - p.x();
  const double a = 2 * d.la * u, b = 2 * d.la * p.z();
  const double c = d.lb * d.lb - d.la * d.la - u * u - p.y() * p.y() - p.z() * p.z();
  return 1 - std::abs(c) / std::hypot(a, b);
}

// Every leg at least `margin` inside its reach along the straight path from `from` to `to`.
bool delta_path_inside(const Delta& d, const Vector3d& from, const Vector3d& to, double margin) {
  for (int k = 0; k <= 100; ++k) {
    const Vector3d P = from + (to - from) * (k / 100.0);
    for (int i = 0; i < 3; ++i)
      if (leg_margin(d, i, P) < margin) return false;
  }
  return true;
}

TEST(LoopModes, DeltaFarFromTheGuessAllOverTheWorkspace) {
  const auto model = mechgen::runtime::make_model("delta");
  const Delta d(*model);
  AssemblyWorkspace ws(*model);
  const VectorXd guess = guess_of(*model);
  const Vector3d home = guess.head<3>();
  const std::array<bool, 6> platform_fixed{true, true, true, false, false, false};
  int asked = 0, far = 0;
  for (int ix = -6; ix <= 6; ++ix)
    for (int iy = -6; iy <= 6; ++iy)
      for (int iz = 0; iz <= 8; ++iz) {
        const Vector3d P(0.1 * ix, 0.1 * iy, -1.3 + 0.1 * iz);
        if (!delta_path_inside(d, home, P, 0.02)) continue;
        ++asked;
        far += (P - home).norm() > 0.3;
        VectorXd q = guess;
        q.head<3>() = P;
        const AssemblyResult r = mechgen::runtime::assemble(*model, ws, q, platform_fixed);
        ASSERT_TRUE(r.ok) << "P = " << P.transpose() << ": " << r.reason;
        for (int i = 0; i < 3; ++i)  // the elbow-out root, on the guess's turn
          EXPECT_NEAR(q(3 + i), on_turn_of(mechgen::delta_support::leg_inverse_kinematics(d, i, P), guess(3 + i)),
                      kTolerance)
              << "P = " << P.transpose() << ", leg " << i + 1;
      }
  std::printf("delta: %d requests over the workspace, %d more than 0.3 m from the guess\n", asked, far);
  EXPECT_GE(asked, 150);
  EXPECT_GE(far, 100);
}

// From the home posture straight up to its mirror image above the base: every leg reaches both
// ends, but near the base the platform joints come closer to the hinges than lb - la, where no
// elbow reaches: on the z axis the reach ends where |A - H| = lb - la, at z = -sqrt((lb - la)^2 -
// (R - r)^2) = -0.47697 (each elbow beyond its hinge on the line from its platform joint: a dead
// point of all three legs at once).
TEST(LoopModes, DeltaThroughTheHoleAboveHomeIsRefusedWhereThePathMetIt) {
  const auto model = mechgen::runtime::make_model("delta");
  const Delta d(*model);
  AssemblyWorkspace ws(*model);
  VectorXd q = guess_of(*model);
  const Vector3d above(0, 0, 0.83);
  for (int i = 0; i < 3; ++i) ASSERT_GT(leg_margin(d, i, above), 0.02) << "the request has postures";
  q.head<3>() = above;
  const std::array<bool, 6> platform_fixed{true, true, true, false, false, false};
  const AssemblyResult r = mechgen::runtime::assemble(*model, ws, q, platform_fixed);
  ASSERT_FALSE(r.ok) << "q = " << q.transpose();
  EXPECT_EQ(r.status, AssemblyStatus::singular) << r.reason;
  const double dead = -std::sqrt((d.lb - d.la) * (d.lb - d.la) - (d.R - d.r) * (d.R - d.r));
  std::printf("delta: %s\n", r.reason.c_str());
  EXPECT_NE(r.reason.find("meets a singular posture at x = 0, y = 0, z = -0.47"), std::string::npos) << r.reason;
  EXPECT_LT(q(2), dead);
  EXPECT_GT(q(2), dead - 1e-3);
  EXPECT_GT(std::cos(q(3)), 0) << "the elbows stayed out";
}

// ---- the 3-RRR far from its guess ------------------------------------------------------------

struct Leg2 {
  double t1, t2;
  double reach;  // |C - B|
};

// Leg i's angles for the platform (x, y, phi): the elbow where the circles of radius l1 about the
// base joint B_i and l2 about the platform joint C_i meet, on the left of B_i -> C_i (the guess's).
Leg2 three_rrr_leg(const mechgen::runtime::Model& m, int i, double x, double y, double phi) {
  const double Rb = m.parameter("Rb"), rp = m.parameter("rp"), l1 = m.parameter("l1"), l2 = m.parameter("l2");
  const double a = pi / 2 + 2 * pi * i / 3;
  const double bx = Rb * std::cos(a), by = Rb * std::sin(a);
  const double cx = x + rp * std::cos(a + phi), cy = y + rp * std::sin(a + phi);
  const double ex = cx - bx, ey = cy - by, L = std::hypot(ex, ey);
  const double along = (L * L + l1 * l1 - l2 * l2) / (2 * L), h = std::sqrt(l1 * l1 - along * along);
  const double jx = bx + (along * ex - h * ey) / L, jy = by + (along * ey + h * ex) / L;
  return {std::atan2(jy - by, jx - bx), std::atan2(cy - jy, cx - jx), L};
}

TEST(LoopModes, ThreeRrrFarFromTheGuessAllOverTheWorkspace) {
  const ThreeRrr model;
  AssemblyWorkspace ws(model);
  const VectorXd guess = guess_of(model);
  const double reach = model.parameter("l1") + model.parameter("l2");
  const std::array<bool, 9> platform_fixed{true, true, true, false, false, false, false, false, false};
  int asked = 0, far = 0;
  for (int ix = -4; ix <= 4; ++ix)
    for (int iy = -4; iy <= 4; ++iy)
      for (int ip = -4; ip <= 4; ++ip) {
        const double x = 0.06 * ix, y = 0.06 * iy, phi = 0.35 * ip;
        bool inside = true;  // every leg between 2 % of its reach and 98 % along the path
        for (int k = 0; k <= 100 && inside; ++k)
          for (int i = 0; i < 3; ++i) {
            const double L = three_rrr_leg(model, i, x * k / 100, y * k / 100, phi * k / 100).reach;
            inside = inside && L > 0.02 * reach && L < 0.98 * reach;
          }
        if (!inside) continue;
        ++asked;
        far += std::hypot(x, y) > 0.1 || std::abs(phi) > 0.5;
        VectorXd q = guess;
        q.head<3>() << x, y, phi;
        const AssemblyResult r = mechgen::runtime::assemble(model, ws, q, platform_fixed);
        ASSERT_TRUE(r.ok) << "(" << x << ", " << y << ", " << phi << "): " << r.reason;
        for (int i = 0; i < 3; ++i) {
          const Leg2 leg = three_rrr_leg(model, i, x, y, phi);
          EXPECT_NEAR(q(3 + 2 * i), on_turn_of(leg.t1, guess(3 + 2 * i)), kTolerance) << "leg " << i + 1;
          EXPECT_NEAR(q(4 + 2 * i), on_turn_of(leg.t2, guess(4 + 2 * i)), kTolerance) << "leg " << i + 1;
        }
      }
  std::printf("3-RRR: %d requests over the workspace, %d far from the guess\n", asked, far);
  EXPECT_GE(asked, 150);
  EXPECT_GE(far, 100);
}

}  // namespace
