// assembly_mode_test — assembly keeps the description's mode (runtime/assembly: continuation):
//   * a Grashof crank-rocker four-bar (tests/data/assembly/four_bar.yaml) at 72 crank angles over a
//     full turn, each from the description's guess, and again warm-started step by step: every
//     posture is the closed form's in the guess's mode, on the guess's turn;
//   * a slider-crank (tests/data/assembly/slider_crank.yaml) all round: the slider always ahead of
//     the crank's pivot, as in the guess;
//   * across a stretched posture: the slider-crank with a crank longer than its rod asked at a
//     crank angle reachable only through the rod's dead point is refused, where the path met it;
//     with rod and crank of equal length, asked past the point where the rod folds onto the crank
//     (two branches cross, each changing mode there), likewise; the five-bar asked beyond its
//     stretched legs is refused as out of reach, how far short;
//   * a guess that is itself singular is refused as such;
//   * the continuation never touches the heap (Eigen's allocation guard: mechgen_runtime_checked).
//
// Tolerance 1e-10 against the closed forms: Newton stops at |phi| <= 1e-13 after a final step that
// leaves the posture at rounding level; the error in the angles is |A_free^-1| |phi|, and along
// both sweeps the dependent block stays well conditioned (the four-bar's transmission angle stays
// within [0.37, 2.08] rad, the slider-crank's rod within 0.34 rad of the axis), so |A_free^-1|
// stays below about 30 / m: 1e-10 leaves two orders of margin over the 3e-12 that gives, and is
// far below the size of the other mode (the mirrored posture differs by more than 0.1 rad).
#include "runtime/assembly.hpp"
#include "runtime/registry.hpp"

#include "assembly_support.hpp"

#include "four_bar_test.hpp"
#include "slider_crank_test.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <string>

#ifndef EIGEN_RUNTIME_NO_MALLOC
#error "this test must be built with EIGEN_RUNTIME_NO_MALLOC (link mechgen_runtime_checked)"
#endif

namespace {

using mechgen::runtime::AssemblyResult;
using mechgen::runtime::AssemblyStatus;
using mechgen::runtime::AssemblyWorkspace;
using Eigen::VectorXd;
using FourBar = mechgen::runtime::GeneratedModel<mechgen::four_bar_test::Kernels>;
using SliderCrank = mechgen::runtime::GeneratedModel<mechgen::slider_crank_test::Kernels>;

constexpr double pi = std::numbers::pi;
constexpr double kTolerance = 1e-10;  // see the header
constexpr int kAngles = 72;

// q = [th1, th2, th3]; the coupler and rocker joint B where the circles of radius b about the crank
// pin A and c about the rocker pivot D meet, on the left of A -> D (sigma = +1) or on its right.
std::array<double, 3> four_bar_closed_form(double th1, double sigma, double a = 0.1, double b = 0.35,
                                           double c = 0.3, double d = 0.4) {
  const double ax = a * std::cos(th1), ay = a * std::sin(th1);
  const double ex = d - ax, ey = -ay, L = std::hypot(ex, ey);
  const double along = (L * L + b * b - c * c) / (2 * L), h = std::sqrt(b * b - along * along);
  const double ux = ex / L, uy = ey / L;
  const double bx = ax + along * ux - sigma * h * uy, by = ay + along * uy + sigma * h * ux;
  return {th1, std::atan2(by - ay, bx - ax), std::atan2(by, bx - d)};
}

using mechgen::assembly_support::guess_of;
using mechgen::assembly_support::on_turn_of;

const std::array<bool, 3> crank_fixed{true, false, false};

// ---- the four-bar: every crank angle, in the guess's mode -----------------------------------------

TEST(AssemblyMode, FourBarAllRoundFromTheGuess) {
  const FourBar model;
  AssemblyWorkspace ws(model);
  const VectorXd guess = guess_of(model);
  int in_mode = 0;
  for (int k = 0; k < kAngles; ++k) {
    const double th1 = 2 * pi * k / kAngles;
    VectorXd q = guess;
    q(0) = th1;
    const AssemblyResult r = mechgen::runtime::assemble(model, ws, q, crank_fixed);
    ASSERT_TRUE(r.ok) << "th1 = " << th1 << ": " << r.reason;
    EXPECT_EQ(q(0), th1);  // the held value is untouched
    const auto expected = four_bar_closed_form(th1, +1);
    const bool here = std::abs(q(1) - on_turn_of(expected[1], guess(1))) <= kTolerance &&
                      std::abs(q(2) - on_turn_of(expected[2], guess(2))) <= kTolerance;
    EXPECT_TRUE(here) << "th1 = " << th1 << ": q = " << q.transpose() << ", the guess's mode: "
                      << expected[1] << " " << expected[2];
    in_mode += here;
  }
  EXPECT_EQ(in_mode, kAngles);
}

TEST(AssemblyMode, FourBarStepByStepFromThePreviousPosture) {
  const FourBar model;
  AssemblyWorkspace ws(model);
  const VectorXd guess = guess_of(model);
  VectorXd previous = guess, q = guess;
  ASSERT_TRUE(mechgen::runtime::assemble(model, ws, previous, crank_fixed).ok);
  // Two turns backwards: the coupler and the rocker oscillate, so they stay on the guess's turn.
  for (int k = 1; k <= 2 * kAngles; ++k) {
    const double th1 = -2 * pi * k / kAngles;
    q(0) = th1;
    const AssemblyResult r = mechgen::runtime::assemble_from(model, ws, q, crank_fixed, previous);
    ASSERT_TRUE(r.ok) << "th1 = " << th1 << ": " << r.reason;
    const auto expected = four_bar_closed_form(th1, +1);
    EXPECT_NEAR(q(1), on_turn_of(expected[1], guess(1)), kTolerance) << "th1 = " << th1;
    EXPECT_NEAR(q(2), on_turn_of(expected[2], guess(2)), kTolerance) << "th1 = " << th1;
    previous = q;
  }
}

// ---- the slider-crank: the slider stays ahead of the pivot -------------------------------------

TEST(AssemblyMode, SliderCrankAllRoundOnTheGuessSide) {
  const SliderCrank model;
  AssemblyWorkspace ws(model);
  const VectorXd guess = guess_of(model);
  const double r = 0.1, l = 0.3;
  int ahead = 0;
  for (int k = 0; k < kAngles; ++k) {
    const double th1 = 2 * pi * k / kAngles;
    VectorXd q = guess;
    q(0) = th1;
    const AssemblyResult result = mechgen::runtime::assemble(model, ws, q, crank_fixed);
    ASSERT_TRUE(result.ok) << "th1 = " << th1 << ": " << result.reason;
    const double ph = std::asin(-r * std::sin(th1) / l);  // cos ph > 0: the guess's side
    const double s = r * std::cos(th1) + l * std::cos(ph);
    EXPECT_NEAR(q(1), ph, kTolerance) << "th1 = " << th1;
    EXPECT_NEAR(q(2), s, kTolerance) << "th1 = " << th1;
    ahead += q(2) > 0;
  }
  EXPECT_EQ(ahead, kAngles);
}

// ---- refusals -----------------------------------------------------------------------------------

// A crank longer than its rod (r = 0.4, l = 0.3) reaches only |sin th1| <= l / r: from th1 = 0 the
// rod stands upright (a singular posture) at th1 = asin(0.75). th1 = pi has postures again, but only
// beyond that gap: refused, with q at the last posture reached, next to the dead point.
TEST(AssemblyMode, SliderCrankAcrossTheDeadPointIsRefused) {
  SliderCrank model;
  model.set_parameter("r", 0.4);
  AssemblyWorkspace ws(model);
  VectorXd q = guess_of(model);
  q(0) = pi;
  const AssemblyResult r = mechgen::runtime::assemble(model, ws, q, crank_fixed);
  ASSERT_FALSE(r.ok);
  EXPECT_EQ(r.status, AssemblyStatus::singular) << r.reason;
  EXPECT_NE(r.reason.find("meets a singular posture at th1 = 0.84"), std::string::npos) << r.reason;
  // Stopped short of the dead point, never past it (the continuation's last accepted step).
  EXPECT_LE(q(0), std::asin(0.75));
  EXPECT_GT(q(0), std::asin(0.75) - 1e-3);
  EXPECT_GT(std::cos(q(1)), 0) << "the slider stayed on the guess's side";
}

// Rod and crank of equal length (r = l = 0.3): at th1 = pi/2 the rod can fold back onto the crank
// (ph = -pi/2, s = 0), where the guess's branch (ph = -th1) crosses the folded one (ph = pi + th1)
// and det A_free = l cos ph changes sign along both. Past it, th1 = 2 has postures on either
// branch, each in the other mode: refused, where the path met the crossing, not answered.
TEST(AssemblyMode, SliderCrankThroughTheFoldedCrossingIsRefused) {
  SliderCrank model;
  model.set_parameter("r", 0.3);
  AssemblyWorkspace ws(model);
  VectorXd q = guess_of(model);
  q(0) = 2.0;
  const AssemblyResult r = mechgen::runtime::assemble(model, ws, q, crank_fixed);
  ASSERT_FALSE(r.ok) << "q = " << q.transpose();
  EXPECT_EQ(r.status, AssemblyStatus::singular) << r.reason;
  EXPECT_NE(r.reason.find("meets a singular posture at th1 = 1.57"), std::string::npos) << r.reason;
  EXPECT_LT(q(0), pi / 2);
  EXPECT_GT(std::cos(q(1)), 0) << "still the guess's mode";
}

// The five-bar's effector beyond both stretched legs ((0, 0.55): 0.559 from each base, the legs
// reach 0.5): out of reach, short by the distance from the boundary along the path.
TEST(AssemblyMode, FiveBarBeyondItsStretchedLegsIsOutOfReach) {
  const auto model = mechgen::runtime::make_model("five_bar");
  AssemblyWorkspace ws(*model);
  VectorXd q = guess_of(*model);
  q(0) = 0;
  q(1) = 0.55;
  const std::array<bool, 6> xy_fixed{true, true, false, false, false, false};
  const AssemblyResult r = mechgen::runtime::assemble(*model, ws, q, xy_fixed);
  ASSERT_FALSE(r.ok);
  EXPECT_EQ(r.status, AssemblyStatus::out_of_reach) << r.reason;
  EXPECT_NE(r.reason.find("out of reach"), std::string::npos) << r.reason;
  // The path x = 0 meets the boundary at y = sqrt(0.5^2 - 0.1^2) = 0.4899: 0.0601 short.
  const double boundary = std::sqrt(0.25 - 0.01);
  EXPECT_NEAR(q(1), boundary, 1e-3);
  EXPECT_NE(r.reason.find("(0.060"), std::string::npos) << r.reason;
}

// A start that is itself singular (the slider-crank's guess moved to the dead point of r = l:
// the rod folded back on the crank, th1 = pi/2, ph = -pi/2) cannot choose a mode: refused.
TEST(AssemblyMode, SingularStartIsRefused) {
  SliderCrank model;
  model.set_parameter("r", 0.3);
  AssemblyWorkspace ws(model);
  const VectorXd start = (VectorXd(3) << pi / 2, -pi / 2, 0).finished();
  VectorXd q = start;
  q(0) = 0.1;
  const AssemblyResult r = mechgen::runtime::assemble_from(model, ws, q, crank_fixed, start);
  ASSERT_FALSE(r.ok);
  EXPECT_EQ(r.status, AssemblyStatus::singular) << r.reason;
  EXPECT_NE(r.reason.find("the start posture does not close"), std::string::npos) << r.reason;
}

// ---- no allocation ----------------------------------------------------------------------------

TEST(AssemblyMode, ContinuationDoesNotAllocate) {
  const FourBar model;
  AssemblyWorkspace ws(model);
  VectorXd q = guess_of(model), previous = q;
  ASSERT_TRUE(mechgen::runtime::assemble(model, ws, previous, crank_fixed).ok);
  Eigen::internal::set_is_malloc_allowed(false);
  bool ok = true;
  for (int k = 1; k <= kAngles; ++k) {
    q(0) = 2 * pi * k / kAngles;
    ok = ok && mechgen::runtime::assemble(model, ws, q, crank_fixed).ok;  // the whole way from the guess
    ok = ok && mechgen::runtime::assemble_from(model, ws, q, crank_fixed, previous).ok;
    previous = q;
  }
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_TRUE(ok);
}

}  // namespace
