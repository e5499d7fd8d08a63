// built_in_model.hpp — the mechanism named on the command line: a built-in one
// (runtime/registry.hpp) by its name, or any description by its path (tools/compiled_model.hpp),
// with the parameters the command line sets.
#pragma once

#include "tools/assignments.hpp"

#include "runtime/model.hpp"

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace mechgen::tools {

// A new model with its default parameters: of the description at `name` when it is a path
// (is_description_path), else of the built-in mechanism; InputError listing the built-in
// mechanisms when the name is unknown.
std::unique_ptr<runtime::Model> find_model(const std::string& name);

// Sets each named parameter; InputError for an unknown one, or one the model's balancing solves
// (it follows the others). `option` names the option in messages ("--param").
void set_parameters(runtime::Model& model, const std::vector<Assignment>& assignments, const char* option);

// The names of the independent coordinates q#, in order.
std::vector<std::string_view> independent_names(const runtime::Model& model);

}  // namespace mechgen::tools
