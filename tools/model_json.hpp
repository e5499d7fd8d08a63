// model_json.hpp — what mechsim says about a model: its names (the keys info and eval share), its
// parameters, its balancing, and `mechsim info` whole.
#pragma once

#include "tools/result_json.hpp"

#include "runtime/model.hpp"

namespace mechgen::tools {

// mechanism, coordinates, independent, actuators.
Json names_of(const runtime::Model& model);

// Every parameter by name: its default (`defaults`) or its current value.
Json parameters_json(const runtime::Model& model, bool defaults);

// The balancing unknowns and their current values (after balance()).
Json balance_json(const runtime::Model& model);

// `mechsim info NAME`: the names, the default parameters and, for a balanced model, its unknowns,
// their closed forms, what fixes them, and whether M# is constant and v# vanishes (null: not
// decided symbolically).
Json info_json(const runtime::Model& model);

}  // namespace mechgen::tools
