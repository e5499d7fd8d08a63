// generate.cpp — see generate.hpp.
#include "generate.hpp"

#include "balancing.hpp"
#include "fold_parameters.hpp"
#include "mechanism_model.hpp"
#include "regressor.hpp"
#include "report.hpp"

#include <chrono>
#include <utility>

namespace mechgen {

namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

Generated generate(const Description& d, const GenerateOptions& options, const StepObserver& on_step) {
  const auto started = std::chrono::steady_clock::now();
  if (on_step) on_step("derive");
  MechanismModel model = derive_mechanism(d);
  if (options.regressor) derive_regressor(model, d);
  const double derive_ms = ms_since(started);
  Generated out = generate(std::move(model), options, on_step);
  out.derive_ms += derive_ms;
  return out;
}

Generated generate(MechanismModel model, const GenerateOptions& options, const StepObserver& on_step) {
  Generated out;
  const auto started = std::chrono::steady_clock::now();
  const auto step = [&](const char* name) {
    if (on_step) on_step(name);
  };
  std::optional<BalancedMechanism> balanced;
  if (model.balance && options.balance) {
    step("balance");
    balanced = balance_mechanism(model);
  }
  // The report shows the derivation with the parameters as symbols: made before any folding.
  if (options.report) {
    step("report");
    const auto r0 = std::chrono::steady_clock::now();
    out.report = balanced ? derivation_report(model, &balanced->solution, &balanced->model, options.source_name)
                          : derivation_report(model, nullptr, nullptr, options.source_name);
    out.report_ms = ms_since(r0);
  }
  MechanismModel& emitted = balanced ? balanced->model : model;
  if (options.fold_parameters) {
    step("fold");
    fold_parameters(emitted);
  }
  out.derive_ms = ms_since(started) - out.report_ms;
  step("emit");
  out.kernels = emit_kernels(emitted, {options.template_dir, options.source_name, options.fold_parameters},
                             balanced ? &balanced->solution : nullptr);
  return out;
}

}  // namespace mechgen
