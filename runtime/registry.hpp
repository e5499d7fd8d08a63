// registry.hpp — the mechanisms built into this runtime (generated/), by name.
#pragma once

#include "runtime/model.hpp"

#include <memory>
#include <string_view>
#include <vector>

namespace mechgen::runtime {

// Names of the built-in mechanisms, sorted.
const std::vector<std::string_view>& model_names();

// A new model with its description's default parameters; nullptr when the name is unknown.
std::unique_ptr<Model> make_model(std::string_view name);

}  // namespace mechgen::runtime
