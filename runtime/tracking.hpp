// tracking.hpp — recording a closed-loop run for reports: the tracking error and the efforts
// over time, their statistics over a time window, CSV, and SVG plots through gnuplot.
// Shared by `mechsim simulate` (its summary and --plot) and mechgen_study (runtime/study).
//
//   TrackingSeries::add(sample)   appends t, |e#| = |q#_d - q#| (the Euclidean norm over the
//                                 independent coordinates: metres for the five-bar's x, y) and u;
//   stats(t0, t1)                 over the samples with t0 <= t <= t1: RMS / max / final |e#|,
//                                 peak |u_a| and RMS u_a per actuator;
//   write_csv                     t, error, one column per actuator (17 digits), written whole
//                                 or not at all (runtime/atomic_file.hpp);
//   plot_tracking_svg             gnuplot (SVG terminal), data inline: an error panel and/or one
//                                 panel per actuator, one curve per series. gnuplot runs without a
//                                 shell and writes the SVG to its stdout, which is the file's
//                                 temporary: no path enters the script, and every label is a
//                                 single-quoted string (no command substitution). gnuplot_available()
//                                 says whether `gnuplot` is on PATH; plotting without it fails with
//                                 a one-line reason.
#pragma once

#include "runtime/simulation.hpp"

#include <Eigen/Core>

#include <limits>
#include <span>
#include <string>
#include <string_view>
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

// Throws std::runtime_error when the file cannot be written. error_scale multiplies the error
// column (1000: metres to millimetres), named `error_column`.
void write_csv(const std::string& path, const TrackingSeries& series, double error_scale = 1.0,
               std::string_view error_column = "error");

bool gnuplot_available();

struct PlotOptions {
  std::string title;
  bool error_panel = true;
  bool effort_panels = true;
  double error_scale = 1000.0;             // metres -> mm
  std::string error_label = "tracking error |e#| (mm)";
  std::string effort_unit = "N m";
  double marker_t = std::numeric_limits<double>::quiet_NaN();  // a dashed vertical line (an event)
  std::string marker_label;
};

// Writes `svg_path`. Returns false with `reason` set (one line) when gnuplot is missing or fails.
bool plot_tracking_svg(const std::string& svg_path, std::span<const TrackingSeries* const> series,
                       const PlotOptions& options, std::string& reason);

}  // namespace mechgen::runtime
