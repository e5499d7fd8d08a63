// study.hpp — the adaptive-balancing study (mechgen_study, tools/balancing_study.cpp).
//
// The five-bar's effector tracks the default circle (r 5 cm, 1 Hz, centre (0, 0.3), starting
// 1 cm off it in x, with the reference's rates) under one model-based sliding-mode controller
// (ModelSlidingMode, the same gains in every case), while the payload mP at the effector steps
// from 0 to `payload` at t_step in the PLANT only: the controller's model keeps mP = 0.
//
//   unbalanced         plant and model five_bar;
//   balanced for 0 kg  plant and model five_bar_counter_masses with L11..L22 at five_bar_balanced's
//                      balanced values for mP = 0 (the counter-masses stay there after the step);
//   re-balanced        plant five_bar_balanced: at the step mP = payload and balance() moves the
//                      counter-masses; model five_bar_balanced with mP = 0.
//
// The step: the simulator runs to t_step, the plant's mP is set (and the plant re-balanced: a
// no-op for the first two), and the run continues from the end state for duration - t_step with
// the reference shifted by t_step (TimeShifted). The first run's sample at t_step (its u computed
// before the step) is dropped; the second run's first sample (u computed at t_step) is kept.
#pragma once

#include "runtime/control.hpp"
#include "runtime/simulation.hpp"
#include "runtime/tracking.hpp"

#include <string>
#include <vector>

namespace mechgen::tools {

struct StudyOptions {
  double duration = 3.0;
  double t_step = 1.0;
  double payload = 0.5;      // kg, plant only, from t_step
  double dt = 1e-3;          // RK4 step and sample interval
  double control_period = 1e-3;
  runtime::ControlGains gains = default_study_gains();

  static runtime::ControlGains default_study_gains() {
    runtime::ControlGains g;
    g.lambda = 10.0;
    g.k = 10.0;
    g.boundary_layer = 0.05;
    return g;
  }
};

struct StudyCase {
  std::string name;             // "unbalanced", "balanced for 0 kg", "re-balanced at the step"
  std::string slug;             // for file names: unbalanced, balanced_0kg, rebalanced
  std::string plant, model;     // mechanism names
  runtime::TrackingSeries series;
  runtime::SimulationStats stats;        // both runs added up
  double wall_time_s = 0;
};

// The five_bar_balanced counter-mass positions for mP (names balance_unknowns(): L11..L22).
std::vector<std::pair<std::string, double>> balanced_counter_masses(double mP);

// Runs the three cases. Throws std::runtime_error when a simulation fails.
std::vector<StudyCase> run_balancing_study(const StudyOptions& options = {});

}  // namespace mechgen::tools
