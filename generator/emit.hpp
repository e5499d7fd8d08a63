// emit.hpp — a derived mechanism as C++ text: the kernels of docs/method.md §1.8, from the Mustache
// templates in templates/. Deterministic: the same model gives the same bytes.
#pragma once

#include "balancing.hpp"
#include "cse.hpp"
#include "mechanism_model.hpp"

#include <string>
#include <vector>

namespace mechgen {

struct EmitOptions {
  std::string template_dir;
  std::string source_name;  // how the header names its description (no machine-specific path)
  bool parameters_folded = false;  // the model's parameters were replaced by their values
};

struct FunctionStats {
  std::string name;
  OperationCounts counts;
};

struct EmittedKernels {
  std::string header_name, source_name;  // <mechanism>.hpp, <mechanism>.cpp
  std::string header, source;
  std::vector<FunctionStats> stats;
  double cse_ms = 0, render_ms = 0;  // nesting, CSE and code of every function; the templates
};

// `balance`: the solved balancing of a mechanism with a balance: section (model is then the
// balanced model), or nullptr.
EmittedKernels emit_kernels(const MechanismModel& model, const EmitOptions& options,
                            const BalanceSolution* balance = nullptr);

}  // namespace mechgen
