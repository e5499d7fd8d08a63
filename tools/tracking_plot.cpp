// tracking_plot.cpp — see tracking_plot.hpp.
#include "tools/tracking_plot.hpp"

#include "tools/atomic_file.hpp"
#include "tools/child_process.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mechgen::tools {

bool gnuplot_available() { return !find_on_path("gnuplot").empty(); }

namespace {

// A gnuplot string constant: single-quoted, so that gnuplot substitutes neither backquoted
// commands nor @macros in it; a quote is doubled, and a control character (which could end the
// command line) becomes a space.
std::string quoted(std::string_view s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += '\'';
    out += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? ' ' : c;
  }
  return out + '\'';
}

// Data blocks: one per series, columns t, error (scaled), efforts.
void write_data_blocks(std::ostringstream& gp, std::span<const runtime::TrackingSeries* const> series,
                       double error_scale) {
  for (std::size_t k = 0; k < series.size(); ++k) {
    gp << "$d" << k << " << EOD\n";
    const runtime::TrackingSeries& s = *series[k];
    for (std::size_t i = 0; i < s.t.size(); ++i) {
      gp << s.t[i] << ' ' << s.error[i] * error_scale;
      for (const auto& column : s.effort) gp << ' ' << column[i];
      gp << '\n';
    }
    gp << "EOD\n";
  }
}

// The script after the data: `panels` panels, the error first, then one per actuator.
void write_panels(std::ostringstream& gp, std::span<const runtime::TrackingSeries* const> series,
                  const PlotOptions& options, std::size_t panels) {
  gp << "set terminal svg size 900," << 60 + 280 * panels << " dynamic enhanced font 'sans,12'\n";
  gp << "set output\n";  // stdout: the file's path never enters the script
  gp << "set grid\nset key outside right top\nset xlabel 'time (s)'\n";
  gp << "set multiplot layout " << panels << ",1 title " << quoted(options.title) << " noenhanced\n";
  auto marker = [&] {
    gp << "unset arrow\nunset label\n";
    if (std::isfinite(options.marker_t)) {
      gp << "set arrow from " << options.marker_t << ", graph 0 to " << options.marker_t
         << ", graph 1 nohead dashtype 2 linecolor rgb 'gray40'\n";
      if (!options.marker_label.empty())
        gp << "set label " << quoted(options.marker_label) << " at " << options.marker_t
           << ", graph 0.95 offset 0.5,0 noenhanced textcolor rgb 'gray40'\n";
    }
  };
  auto curves = [&](int column) {
    gp << "plot ";
    for (std::size_t k = 0; k < series.size(); ++k) {
      if (k > 0) gp << ", ";
      gp << "$d" << k << " using 1:" << column << " with lines linewidth 1.5 title " << quoted(series[k]->label)
         << " noenhanced";
    }
    gp << '\n';
  };
  if (options.error_panel) {
    marker();
    gp << "set ylabel " << quoted(options.error_label) << " noenhanced\n";
    curves(2);
  }
  if (options.effort_panels)
    for (std::size_t a = 0; a < series.front()->effort.size(); ++a) {
      marker();
      gp << "set ylabel " << quoted(series.front()->actuators[a] + " (" + options.effort_unit + ")")
         << " noenhanced\n";
      curves(static_cast<int>(3 + a));
    }
  gp << "unset multiplot\nset output\n";
}

}  // namespace

bool plot_tracking_svg(const std::string& svg_path, std::span<const runtime::TrackingSeries* const> series,
                       const PlotOptions& options, std::string& reason) {
  if (!gnuplot_available()) {
    reason = "gnuplot is not installed (Debian: apt-get install gnuplot-nox); no plot written";
    return false;
  }
  const std::size_t na = series.empty() ? 0 : series.front()->effort.size();
  const std::size_t panels = (options.error_panel ? 1 : 0) + (options.effort_panels ? na : 0);
  if (series.empty() || panels == 0) {
    reason = "nothing to plot";
    return false;
  }
  std::ostringstream gp;
  gp.precision(10);
  write_data_blocks(gp, series, options.error_scale);
  write_panels(gp, series, options, panels);
  try {
    AtomicFile svg(svg_path);
    const int status = run_with_input(find_on_path("gnuplot"), gp.str(), svg.descriptor());
    if (status != 0) {
      reason = "gnuplot failed writing '" + svg_path + "' (exit status " + std::to_string(status) + ")";
      return false;
    }
    svg.commit();
  } catch (const std::exception& e) {
    reason = e.what();
    return false;
  }
  return true;
}

}  // namespace mechgen::tools
