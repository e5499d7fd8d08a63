// model_values.cpp — see model_values.hpp.
#include "model_values.hpp"

#include "coordinate_units.hpp"

#include <stdexcept>

namespace mechgen {

std::vector<ModelParameter> model_parameters(const Description& d) {
  std::vector<ModelParameter> out;
  for (const Parameter& p : d.parameters) out.push_back({p.name, p.symbol, p.default_value, parameter_unit(d, p.symbol)});
  return out;
}

std::vector<ModelCoordinate> model_coordinates(const Description& d) {
  std::vector<ModelCoordinate> out;
  for (std::size_t si = 0; si < d.subsystems.size(); ++si)
    for (const Coordinate& c : d.subsystems[si].coordinates) {
      const auto guess = d.assembly.find(c.name);
      out.push_back({c.name, c.symbol, c.rate, si,
                     guess == d.assembly.end() ? std::nullopt : std::optional<GiNaC::ex>(guess->second.value),
                     coordinate_unit(d.subsystems[si], c.symbol), c.acceleration});
    }
  return out;
}

std::vector<ModelActuator> model_actuators(const Description& d, const std::vector<ModelCoordinate>& coordinates) {
  std::vector<ModelActuator> out;
  for (const Actuator& a : d.actuators) {
    int index = -1;
    for (std::size_t k = 0; k < coordinates.size(); ++k)
      if (coordinates[k].name == a.coordinate) index = static_cast<int>(k);
    // The loader refuses an actuator on an unknown coordinate.
    if (index < 0) throw std::logic_error("actuator '" + a.name + "' drives no coordinate of the model");
    out.push_back({a.name, index});
  }
  return out;
}

SubsystemParts subsystem_parts(const Subsystem& s) {
  SubsystemParts out{{}, s.bodies, s.masses, s.points, s.forces};
  for (const Frame& f : s.frames) out.frames.push_back(f.name);
  return out;
}

}  // namespace mechgen
