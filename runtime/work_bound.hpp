// work_bound.hpp — the most work one simulation run may ask for, counted before it starts.
//
// A run's events are counted in double, so that a request of 1e300 is refused instead of
// overflowing an integer: samples, duration / dt (RK4 takes a step per sample interval, and one
// more at each control time between samples), and controller updates, duration / control period
// (zero-order hold). Each may be at most max_run_events = 1e7, chosen from what a run keeps:
// mechsim stores every sample for the summary's statistics and --plot (t, |e#| and one effort per
// actuator, 8 bytes each: 40 bytes for the three actuators of the Delta, spatial_arm and
// delta_rods, the most of the built-in mechanisms, so 400 MB at the bound; its --csv rows go to
// disk as they come), and 1e7 RK4 steps take about 15 s (rr: 1.4 us a step here), 1 min
// (five_bar) or 8 min (delta_rods: 50 us): a long run, never an endless one nor one that fills
// the memory.
//
// DP5 chooses its steps as it goes, so its bound is checked as it goes: at most
// SimulationOptions::max_adaptive_steps (default max_run_events) attempted steps, accepted or
// rejected, beyond one per sample and control time; and a rejected step may not shrink below
// 1e-14 of max(1, t) (there rounding stops moving t). Past either, the run throws.
#pragma once

namespace mechgen::runtime {

inline constexpr double max_run_events = 1e7;

struct RunEvents {
  double samples = 0;          // duration / dt
  double control_updates = 0;  // duration / control_period; 0 when control_period is 0 (none)
};

inline RunEvents run_events(double duration, double dt, double control_period) {
  return {duration / dt, control_period > 0 ? duration / control_period : 0.0};
}

// Both counts at most max_run_events (false for NaN too).
inline bool within_work_bound(const RunEvents& e) {
  return e.samples <= max_run_events && e.control_updates <= max_run_events;
}

}  // namespace mechgen::runtime
