// coordinate_units_test — a coordinate's unit is read from how the kinematics use it, never from
// its name (generator/coordinate_units.hpp, docs/format.md "Coordinate units").
#include "coordinate_units.hpp"
#include "load_description.hpp"

#include <gtest/gtest.h>

#include <string>

namespace mechgen {
namespace {

// One subsystem whose coordinates are named against their use: `x` turns a link, `th` slides a
// frame, `u`, `w` place a point, `c` appears both ways, `k` only in a constraint.
const char* const kUses = R"(mechanism: uses
parameters: {l: 0.5, m: 1.0, g: 9.81}
gravity: [0, -g]
subsystems:
  arm:
    coordinates: [x, th, u, w, c, k, s]
    frames:
      B1: {parent: ground, angle: x}
      S: {parent: B1, offset: th}
      P: {parent: ground, origin: [u, w]}
      Q: {parent: ground, origin: [l*cos(c), c]}
      R: {parent: ground, origin: [l*sin(s), l*cos(s)]}
    masses:
      p1: {frame: S, mass: m}
      p2: {frame: P, mass: m}
      p3: {frame: Q, mass: m}
      p4: {frame: R, mass: m}
constraints:
  - k - x
actuators: {t1: x, t2: th, t3: u, t4: w, t5: c, t6: s}
independent: [x, th, u, w, c, s]
assembly: {k: 0}
)";

std::string unit_of(const Description& d, const std::string& name) {
  for (const Coordinate& c : d.subsystems[0].coordinates)
    if (c.name == name) return coordinate_unit(d.subsystems[0], c.symbol);
  ADD_FAILURE() << "no coordinate " << name;
  return "?";
}

TEST(CoordinateUnits, FollowTheKinematicsNotTheNames) {
  const Description d = parse_description(kUses, "uses.yaml");
  EXPECT_EQ(unit_of(d, "x"), "rad");  // a frame's angle
  EXPECT_EQ(unit_of(d, "th"), "m");   // an offset along a direction
  EXPECT_EQ(unit_of(d, "u"), "m");    // an origin
  EXPECT_EQ(unit_of(d, "w"), "m");
  EXPECT_EQ(unit_of(d, "s"), "rad");  // only inside sin and cos of a position
  EXPECT_EQ(unit_of(d, "c"), "");     // both an angle and a length
  EXPECT_EQ(unit_of(d, "k"), "");     // only in a constraint
}

// Parameters named against their roles: `a` is a mass, `b` a length, `c` an inertia, `d` an
// angle, `gz` gravity; `f` a length in sqrt(3)/2 f; `rho` and `L` only in a product; `k` a mass
// and a length; `n` a squared length; `u` in no role.
const char* const kRoles = R"(mechanism: roles
parameters: {a: 1, b: 1, c: 1, d: 1, gz: 9.81, f: 1, rho: 1, L: 1, k: 1, n: 1, u: 1}
gravity: [0, -gz]
subsystems:
  arm:
    coordinates: [th]
    frames:
      B1: {parent: ground, angle: th + d}
      B2: {parent: B1, origin: [2*b + sqrt(3)/2*f*cos(th), k]}
    bodies:
      link: {frame: B1, mass: a, com: [b, n^2], inertia: c}
      rod: {frame: B2, mass: rho*L + k, com: [0, 0], inertia: c}
actuators: {t: th}
balance: {unknowns: [u], fix: [u - 1]}
)";

TEST(ParameterUnits, FollowTheirRolesAndAreLeftOutWhenAmbiguous) {
  const Description d = parse_description(kRoles, "roles.yaml");
  auto unit = [&](const std::string& name) {
    for (const Parameter& p : d.parameters)
      if (p.name == name) return parameter_unit(d, p.symbol);
    ADD_FAILURE() << "no parameter " << name;
    return std::string("?");
  };
  EXPECT_EQ(unit("a"), "kg");
  EXPECT_EQ(unit("b"), "m");
  EXPECT_EQ(unit("c"), "kg m^2");
  EXPECT_EQ(unit("d"), "rad");
  EXPECT_EQ(unit("gz"), "m/s^2");
  EXPECT_EQ(unit("f"), "m");  // times a constant and a cosine
  EXPECT_EQ(unit("rho"), "");
  EXPECT_EQ(unit("L"), "");
  EXPECT_EQ(unit("k"), "");  // a mass and a length
  EXPECT_EQ(unit("n"), "");
  EXPECT_EQ(unit("u"), "");
}

}  // namespace
}  // namespace mechgen
