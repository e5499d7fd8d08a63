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

}  // namespace mechgen
