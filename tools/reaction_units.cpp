// reaction_units.cpp — see reaction_units.hpp.
#include "tools/reaction_units.hpp"

#include <string>

namespace mechgen::tools {

const char* reaction_unit(std::string_view constraint_name) noexcept {
  // Point names ("subsystem.point") hold no space: a coupling's name never starts so.
  if (constraint_name.starts_with("constraint ")) return nullptr;
  if (constraint_name.starts_with("|")) return "N/m";
  return "N";
}

Json reaction_units_json(const runtime::Model& model) {
  Json out = Json::object();
  for (std::string_view name : model.constraint_names()) {
    const char* unit = reaction_unit(name);
    out[std::string(name)] = unit != nullptr ? Json(unit) : Json(nullptr);
  }
  return out;
}

}  // namespace mechgen::tools
