// simulate_command.hpp — `mechsim simulate NAME`: a closed-loop (or free) run of a built-in
// mechanism (runtime/simulation, runtime/control, the trajectory of tools/trajectory_spec.hpp),
// summarised as JSON, with its samples as CSV (--csv) and its plot (--plot).
//
// Summary keys: rms_error, max_error, final_error (the norm of e# = q#_d - q#: metres when q# is an
// effector's x, y or the trajectory a point's path, else radians; error_unit says which),
// peak_torque and rms_torque (per actuator), on a closed chain peak_reaction (max |lambda| per
// constraint row over the samples, tools/reaction_log.hpp) and reaction_unit (its unit,
// tools/reaction_units.hpp), max_constraint_residual (max |phi| over every evaluation),
// energy_drift (only with --controller none: tools/energy_log.hpp), steps,
// control_updates, wall_time_s and realtime_factor (duration / wall time of the integration),
// cpu_time_s (its processor time: what a loaded machine does not inflate). A run that stops at a
// singular posture (tools/singular_stop.hpp) has "stopped", its statistics cover the samples
// before it, and max_constraint_residual (and energy_drift) are null.
//
// The work a run may ask for is refused before it starts (runtime/work_bound.hpp). The files are
// written once the summary is known to be printable: the plot, then the CSV, committed last so
// that a run failing anywhere before leaves no CSV (and the file at its path as it was).
#pragma once

#include "tools/result_json.hpp"

#include <string>
#include <vector>

namespace mechgen::tools {

struct SimulateOptions {
  std::string mechanism;
  std::vector<std::string> param, plant_param;  // K=V lists: both models; the plant only
  std::string controller = "smc";               // smc, smc-paper, ctc, none
  std::string trajectory;                       // empty: the mechanism's default
  double duration = 2.0, dt = 1e-3, control_rate = 1000.0;
  std::string csv;
  std::string plot;  // SVG through gnuplot: tracking error and torques over time
  std::string integrator = "rk4";               // rk4, dp5
  double tol = 1e-10;
  double lambda = 10.0, k = 2.0, phi = 0.0, kp = 100.0, kd = 20.0;
  double torque_limit = 0.0;  // 0: none
};

// The summary (checked: every number finite); InputError on bad input or a failed run. A stopped
// run returns its summary with "stopped" (the caller exits 1).
Json simulate_command(const SimulateOptions& options);

}  // namespace mechgen::tools
