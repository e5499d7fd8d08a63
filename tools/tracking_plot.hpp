// tracking_plot.hpp — tracking series (runtime/tracking.hpp) as SVG plots through gnuplot.
//
//   plot_tracking_svg   gnuplot (SVG terminal), data inline: an error panel and/or one panel per
//                       actuator, one curve per series. gnuplot runs without a shell
//                       (tools/child_process.hpp) and writes the SVG to its stdout, which is the
//                       file's temporary (tools/atomic_file.hpp): no path enters the script, and
//                       every label is a single-quoted string (no command substitution).
//   gnuplot_available   whether `gnuplot` is on PATH; plotting without it fails with a one-line
//                       reason.
#pragma once

#include "runtime/tracking.hpp"

#include <limits>
#include <span>
#include <string>

namespace mechgen::tools {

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
bool plot_tracking_svg(const std::string& svg_path, std::span<const runtime::TrackingSeries* const> series,
                       const PlotOptions& options, std::string& reason);

}  // namespace mechgen::tools
