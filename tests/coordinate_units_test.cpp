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

}  // namespace
}  // namespace mechgen
