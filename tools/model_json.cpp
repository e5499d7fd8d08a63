// model_json.cpp — see model_json.hpp.
#include "tools/model_json.hpp"

#include "tools/built_in_model.hpp"

#include <string>

namespace mechgen::tools {

namespace {

// 1 / 0 / -1 (not decided symbolically) as true / false / null.
Json tristate(int v) { return v < 0 ? Json(nullptr) : Json(v == 1); }

}  // namespace

Json names_of(const runtime::Model& model) {
  Json out;
  out["mechanism"] = std::string(model.name());
  out["coordinates"] = names_json(model.coordinate_names());
  out["coordinate_units"] = names_json(model.coordinate_units());
  out["independent"] = names_json(independent_names(model));
  out["actuators"] = names_json(model.actuator_names());
  return out;
}

Json parameters_json(const runtime::Model& model, bool defaults) {
  Json out = Json::object();
  for (int i = 0; i < model.n_parameters(); ++i)
    out[std::string(model.parameter_names()[static_cast<std::size_t>(i)])] =
        defaults ? model.default_parameter(i) : model.parameter(i);
  return out;
}

Json balance_json(const runtime::Model& model) {
  Json out = Json::object();
  for (std::string_view name : model.balance_unknowns()) out[std::string(name)] = model.parameter(name);
  return out;
}

Json info_json(const runtime::Model& model) {
  Json out = names_of(model);
  // The values the kernels compute with: the description's defaults, and a balanced mechanism's
  // unknowns solved from them (the description's number for an unknown is only a placeholder).
  out["parameters"] = parameters_json(model, /*defaults=*/false);
  if (!model.balance_unknowns().empty()) {
    Json b;
    b["unknowns"] = names_json(model.balance_unknowns());
    b["values"] = balance_json(model);
    b["closed_forms"] = names_json(model.balance_closed_forms());
    b["fixed_by"] = names_json(model.balance_fixed_by());
    b["mass_matrix_constant"] = tristate(model.mass_matrix_constant());
    b["velocity_terms_vanish"] = tristate(model.velocity_terms_vanish());
    out["balance"] = b;
  }
  return out;
}

}  // namespace mechgen::tools
