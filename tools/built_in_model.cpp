// built_in_model.cpp — see built_in_model.hpp.
#include "tools/built_in_model.hpp"

#include "tools/compiled_model.hpp"

#include "runtime/registry.hpp"

namespace mechgen::tools {

std::unique_ptr<runtime::Model> find_model(const std::string& name) {
  if (is_description_path(name)) return compiled_model(name);
  auto model = runtime::make_model(name);
  if (!model)
    throw InputError("unknown mechanism '" + name + "' (mechanisms: " + join(runtime::model_names()) + ")");
  return model;
}

void set_parameters(runtime::Model& model, const std::vector<Assignment>& assignments, const char* option) {
  const NameSet parameters{model.parameter_names(), "parameter", "parameters"};
  for (const Assignment& a : assignments) {
    if (runtime::index_of(model.balance_unknowns(), a.name) >= 0)
      throw InputError(std::string(option) + ": '" + a.name + "' is solved by balancing " +
                       std::string(model.name()) + " and cannot be set (set the other parameters; it follows them)");
    model.set_parameter(index_by_name(parameters, a.name, option), a.value);
  }
}

std::vector<std::string_view> independent_names(const runtime::Model& model) {
  std::vector<std::string_view> names;
  for (int i : model.independent_indices()) names.push_back(model.coordinate_names()[static_cast<std::size_t>(i)]);
  return names;
}

}  // namespace mechgen::tools
