// coordinate_units.hpp — whether a coordinate is an angle or a length, read from how the
// description's kinematics use it, so that tools can label and default by unit, not by name.
#pragma once

#include "description.hpp"

#include <string>

namespace mechgen {

// "rad" for a coordinate used only as an angle (a frame's or a body's rotation, or the argument of
// a sine, cosine or tangent), "m" for one used only as a length (elsewhere in an origin, an offset
// along a direction, a centre of mass or a point), "" when it is used as both or as neither (only
// in constraints).
std::string coordinate_unit(const Subsystem& subsystem, const GiNaC::symbol& coordinate);

// A parameter's unit (SI), read from the roles the description gives it: "kg" for a mass, "kg m^2"
// for a moment or product of inertia, "m" for a length (in an origin, an offset, a centre of mass,
// a point or a distance, outside sines and cosines), "rad" for an angle (a rotation, or inside a
// sine or cosine), "m/s^2" for gravity. A role counts only where the parameter is a term on its
// own (times numbers, and in a position times sines and cosines): l1 in [l1 + lg cos(a), 0] is a
// length, rho in rho*L is nothing. "" when it has no such role, two different ones, or is used
// otherwise as well (a product of parameters, a power).
std::string parameter_unit(const Description& description, const GiNaC::symbol& parameter);

}  // namespace mechgen
