// recursive_dynamics_test — the kernels' nested M, v and g (composite bodies and Newton-Euler
// over the frames, generator/recursive_dynamics.hpp, planar and spatial) equal the expanded
// Gibbs-Appell ones,
// exactly (every entry's difference vanishes modulo sin^2 + cos^2 = 1): the paper's arms, the
// five-bar's legs, a four-link chain, and a prismatic joint along a slanted direction carrying a
// pendulum whose angle is offset by a parameter (frames given by any expressions). The recursion
// is written once over two algebras: the spatial one run on a planar subsystem gives the planar
// one's M, v and g, and the planar algebra's products build what the planar recursion built.
#include "exam_support.hpp"
#include "planar_algebra.hpp"
#include "recursive_dynamics.hpp"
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

// A planar subsystem is a spatial one with every axis z and tensors with only zz: the spatial
// algebra's recursion (3-vector angular velocities, omega x I omega, 3x3 composite inertias) gives
// the planar algebra's M, v and g.
void expect_algebras_agree(const std::string& file) {
  const Derived x(file);
  ASSERT_TRUE(x.d.planar) << file;
  for (const mechgen::Subsystem& s : x.d.subsystems) {
    const auto planar = mechgen::recursive_dynamics(s, x.d.gravity, 2);
    const auto spatial = mechgen::recursive_dynamics(s, x.d.gravity, 3);
    ASSERT_TRUE(planar && spatial) << file << ": " << s.name;
    EXPECT_TRUE(same(unshared(spatial->M), unshared(planar->M), x.angles())) << file << ": " << s.name << ": M";
    EXPECT_TRUE(same(unshared(spatial->v), unshared(planar->v), x.angles())) << file << ": " << s.name << ": v";
    EXPECT_TRUE(same(unshared(spatial->g), unshared(planar->g), x.angles())) << file << ": " << s.name << ": g";
  }
}

TEST(RecursiveDynamics, SpatialAlgebraOnPlanarSubsystems) {
  expect_algebras_agree(MECHGEN_SOURCE_DIR "/mechanisms/rr_masses.yaml");
  expect_algebras_agree(MECHGEN_SOURCE_DIR "/mechanisms/five_bar.yaml");
  expect_algebras_agree(MECHGEN_SOURCE_DIR "/mechanisms/bench/chain_4.yaml");
  expect_algebras_agree(MECHGEN_TEST_DATA_DIR "/recursion/slider_pendulum.yaml");
}

// The planar kernels are committed byte for byte, and the recursion's w x (w x r) in the plane,
// (w z) x ((w z) x r), must be exactly the expression the planar recursion built, -w^2 r: for a
// shared rate, a sum, a scaled rate, a zero one, and points with sums and numbers in them.
TEST(RecursiveDynamics, PlanarCentripetalIsMinusOmegaSquaredR) {
  using mechgen::recursion::Planar;
  using mechgen::recursion::V2;
  const GiNaC::symbol a("a"), b("b"), q("q"), x("x"), y("y");
  for (const GiNaC::ex& w : {GiNaC::ex(q), mechgen::shared(q + a), -2 * q, a * q, GiNaC::ex(0)})
    for (const V2& r : {V2{x, y}, V2{x + a, 3}, V2{a * b / 2, 0}, V2{-x, 2 * (y - b)}}) {
      const V2 c = Planar::cross(w, Planar::cross(w, r));
      EXPECT_TRUE(c.x.is_equal(-(w * w * r.x))) << w << ", " << r.x;
      EXPECT_TRUE(c.y.is_equal(-(w * w * r.y))) << w << ", " << r.y;
    }
}

// The nested forms are not a copy of the expanded ones: something to compare.
TEST(RecursiveDynamics, IsItsOwnForm) {
  const Derived x(MECHGEN_SOURCE_DIR "/mechanisms/bench/chain_4.yaml");
  EXPECT_FALSE(x.model.evaluation.M(0, 0).is_equal(x.model.M(0, 0)));
}

}  // namespace
