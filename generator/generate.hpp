// generate.hpp — the whole generation of a description, each step once: derive, balance (when
// asked), report (when asked, from the model before folding), fold (when asked), emit. mechgen,
// the generation benchmarks and the tests all call this.
#pragma once

#include "description.hpp"
#include "emit.hpp"
#include "mechanism_model.hpp"

#include <functional>
#include <optional>
#include <string>

namespace mechgen {

struct GenerateOptions {
  std::string template_dir;
  std::string source_name;  // how the emitted files and the report name the description
  bool balance = true;      // false: ignore a balance: section (--no-balance)
  bool fold_parameters = false;
  bool report = false;
  bool regressor = false;   // also derive and emit the regressor in base parameters (--regressor)
};

// Called with each step's name as it starts: "derive", "balance", "report", "fold", "emit".
using StepObserver = std::function<void(const std::string&)>;

struct Generated {
  EmittedKernels kernels;
  std::optional<std::string> report;
  double derive_ms = 0, report_ms = 0;  // derive: derivation, balancing and folding
};

// Throws DescriptionError for an error the derivation or the balancing finds.
Generated generate(const Description& description, const GenerateOptions& options,
                   const StepObserver& on_step = {});
// The same from a derived model, which needs its description no more (options.regressor is then
// ignored: the model has its regressor when derive_regressor was called on it).
Generated generate(MechanismModel model, const GenerateOptions& options, const StepObserver& on_step = {});

}  // namespace mechgen
