// tracking.hpp — recording a closed-loop run: the tracking error and the efforts over time, and
// their statistics over a time window. Used by `mechsim simulate` (its summary), mechgen_study
// and a user's own controller; the tools library (tools/tracking_csv.hpp, tools/tracking_plot.hpp)
// writes a series as CSV or plots it.
//
//   TrackingSeries::add(sample)   appends t, |e#| = |q#_d - q#| (the Euclidean norm over the
//                                 independent coordinates: metres for the five-bar's x, y) and u;
//   stats(t0, t1)                 over the samples with t0 <= t <= t1: RMS / max / final |e#|,
//                                 peak |u_a| and RMS u_a per actuator.
#pragma once

#include "runtime/simulation.hpp"

#include <Eigen/Core>

#include <limits>
#include <string>
#include <vector>

namespace mechgen::runtime {

struct TrackingStats {
  long samples = 0;
  double rms_error = 0, max_error = 0, final_error = 0;
  Eigen::VectorXd peak_effort, rms_effort;  // per actuator
};

struct TrackingSeries {
  TrackingSeries() = default;
  TrackingSeries(std::string label, const Model& plant);

  std::string label;
  std::vector<std::string> actuators;  // names, one per effort column
  std::vector<int> independent;        // the plant's independent_indices()
  std::vector<double> t, error;        // error: |q#_d - q#|
  std::vector<std::vector<double>> effort;  // effort[a][i]: u_a at t[i]

  // Appends the sample at s.t + time_offset.
  void add(const Sample& s, double time_offset = 0.0);
  // Room for `samples` samples in every column at once (a long run: no copies as they grow).
  void reserve(std::size_t samples);
  TrackingStats stats(double t0 = -std::numeric_limits<double>::infinity(),
                      double t1 = std::numeric_limits<double>::infinity()) const;
};

}  // namespace mechgen::runtime
