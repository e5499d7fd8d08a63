// recursive_dynamics_test — the kernels' nested M, v and g (composite bodies and Newton-Euler
// over the frames, generator/recursive_dynamics.hpp, planar and spatial) equal the expanded
// Gibbs-Appell ones,
// exactly (every entry's difference vanishes modulo sin^2 + cos^2 = 1): the seed's arms, the
// five-bar's legs, a four-link chain, and a prismatic joint along a slanted direction carrying a
// pendulum whose angle is offset by a parameter (frames given by any expressions).
#include "exam_support.hpp"
#include "shared_expressions.hpp"

#include <gtest/gtest.h>

namespace {

using mechgen::exam::Derived;

// Every entry of a - b vanishes identically: reduced over the coordinates' sines and cosines
// (exam_support.hpp), or, for angles that are not integer combinations of coordinates (th + a),
// with every product of sines and cosines turned into sums (trig.hpp), where sin^2 + cos^2
// cancels as well. Both rewrites are identities, so 0 is a proof.
::testing::AssertionResult same(const GiNaC::matrix& a, const GiNaC::matrix& b, const std::vector<GiNaC::symbol>& angles) {
  for (unsigned i = 0; i < a.rows(); ++i)
    for (unsigned j = 0; j < a.cols(); ++j) {
      const GiNaC::ex d = a(i, j) - b(i, j);
      if (!mechgen::is_identically_zero(d, angles) && !mechgen::linearize_trig(d, angles).is_zero())
        return ::testing::AssertionFailure() << "entry (" << i << "," << j << "): " << a(i, j) << " != " << b(i, j);
    }
  return ::testing::AssertionSuccess();
}

GiNaC::matrix unshared(const GiNaC::matrix& m) {
  GiNaC::matrix r(m.rows(), m.cols());
  for (unsigned i = 0; i < m.rows(); ++i)
    for (unsigned j = 0; j < m.cols(); ++j) r(i, j) = mechgen::unshared(m(i, j));
  return r;
}

void expect_recursion_matches(const std::string& file, bool reduced) {
  const Derived x(file);
  const auto& e = x.model.evaluation;
  EXPECT_TRUE(same(unshared(e.M), x.model.M, x.angles())) << file << ": M";
  EXPECT_TRUE(same(unshared(e.v), x.model.v, x.angles())) << file << ": v";
  EXPECT_TRUE(same(unshared(e.g), x.model.g, x.angles())) << file << ": g";
  if (reduced) {
    EXPECT_TRUE(same(unshared(e.Mr), x.model.Mr, x.angles())) << file << ": M#";
    EXPECT_TRUE(same(unshared(e.vr), x.model.vr, x.angles())) << file << ": v#";
    EXPECT_TRUE(same(unshared(e.gr), x.model.gr, x.angles())) << file << ": g#";
  }
}

TEST(RecursiveDynamics, SerialArm) { expect_recursion_matches(MECHGEN_SOURCE_DIR "/mechanisms/rr.yaml", true); }

TEST(RecursiveDynamics, ArmWithCounterMassesAsSubsystems) {
  expect_recursion_matches(MECHGEN_SOURCE_DIR "/mechanisms/rr_masses.yaml", true);
}

// The reduced model is C^T M C with the same C on both sides: the stacked model decides it.
TEST(RecursiveDynamics, FiveBarLegsAndEffector) {
  expect_recursion_matches(MECHGEN_SOURCE_DIR "/mechanisms/five_bar.yaml", false);
}

TEST(RecursiveDynamics, FourLinkChain) {
  expect_recursion_matches(MECHGEN_SOURCE_DIR "/mechanisms/bench/chain_4.yaml", true);
}

TEST(RecursiveDynamics, PrismaticJointAndOffsetAngle) {
  expect_recursion_matches(MECHGEN_TEST_DATA_DIR "/recursion/slider_pendulum.yaml", true);
}

// Spatial subsystems (spatial_algebra.hpp): omega x I omega, tilted tensors, axes
// that are not x, y or z, a prismatic rail in space.
TEST(RecursiveDynamics, SpatialArm) { expect_recursion_matches(MECHGEN_SOURCE_DIR "/mechanisms/spatial_arm.yaml", true); }

TEST(RecursiveDynamics, DeltaLegsAndPlatform) {
  expect_recursion_matches(MECHGEN_SOURCE_DIR "/mechanisms/delta.yaml", false);
}

TEST(RecursiveDynamics, SpatialRailSlantedAxesAndTiltedTensors) {
  expect_recursion_matches(MECHGEN_TEST_DATA_DIR "/recursion/spatial_slider_arm.yaml", true);
}

TEST(RecursiveDynamics, SpatialAxisGivenInParameters) {
  expect_recursion_matches(MECHGEN_TEST_DATA_DIR "/recursion/tilted_pendulum.yaml", true);
}

// Three parameter angles at once (an axis, an offset of the joint angle, the tensor's
// orientation): they fuse with the coordinates' in ever more angle sums, the case that made the
// expanded derivation slow.
TEST(RecursiveDynamics, ParameterAnglesCompounding) {
  expect_recursion_matches(MECHGEN_TEST_DATA_DIR "/recursion/compound_angles.yaml", true);
}

// The nested forms are not a copy of the expanded ones: something to compare.
TEST(RecursiveDynamics, IsItsOwnForm) {
  const Derived x(MECHGEN_SOURCE_DIR "/mechanisms/bench/chain_4.yaml");
  EXPECT_FALSE(x.model.evaluation.M(0, 0).is_equal(x.model.M(0, 0)));
}

}  // namespace
