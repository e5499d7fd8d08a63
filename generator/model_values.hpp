// model_values.hpp — what the derived model keeps of its description, as values: the names,
// parameters, coordinates, actuators and parts that emission, the report, balancing and folding
// print or bind. Copied out when the model is derived, so that the model outlives the
// Description it came from (GiNaC symbols are reference-counted: a copy is the same symbol).
#pragma once

#include "description.hpp"

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <vector>

namespace mechgen {

struct ModelParameter {
  std::string name;
  GiNaC::symbol symbol;
  GiNaC::numeric default_value;  // exact
  std::string unit;  // "kg", "m", "rad", ... or "" (parameter_unit, coordinate_units.hpp)
};

struct ModelCoordinate {
  std::string name;
  GiNaC::symbol symbol;  // q
  GiNaC::symbol rate;    // q'
  std::size_t subsystem = 0;  // index of the subsystem it belongs to
  std::optional<GiNaC::ex> assembly_guess;  // the description's number, when it gives one
  std::string unit;  // "rad", "m" or "" (coordinate_units.hpp)
  GiNaC::symbol acceleration;  // q''
};

struct ModelActuator {
  std::string name;
  int coordinate = 0;  // index into q of the coordinate it drives
};

// A subsystem's parts as described, and its frames in dependency order: what the report lists.
struct SubsystemParts {
  std::vector<std::string> frames;
  std::vector<RigidBody> bodies;
  std::vector<PointMass> masses;
  std::vector<Point> points;
  Forces forces;
};

std::vector<ModelParameter> model_parameters(const Description& d);
// Every subsystem's coordinates, in order, with their assembly guesses.
std::vector<ModelCoordinate> model_coordinates(const Description& d);
// Each actuator with the index into `coordinates` of the coordinate it drives.
std::vector<ModelActuator> model_actuators(const Description& d, const std::vector<ModelCoordinate>& coordinates);
SubsystemParts subsystem_parts(const Subsystem& s);

}  // namespace mechgen
