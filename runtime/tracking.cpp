// tracking.cpp — see tracking.hpp.
#include "runtime/tracking.hpp"

#include "runtime/atomic_file.hpp"
#include "runtime/child_process.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mechgen::runtime {

TrackingSeries::TrackingSeries(std::string label_in, const Model& plant)
    : label(std::move(label_in)), independent(plant.independent_indices().begin(), plant.independent_indices().end()),
      effort(static_cast<std::size_t>(plant.n_actuators())) {
  for (std::string_view a : plant.actuator_names()) actuators.emplace_back(a);
}

void TrackingSeries::add(const Sample& s, double time_offset) {
  double e2 = 0;
  for (std::size_t i = 0; i < independent.size(); ++i) {
    const double e = s.q_ref(static_cast<Eigen::Index>(i)) - s.q(independent[i]);
    e2 += e * e;
  }
  t.push_back(s.t + time_offset);
  error.push_back(std::sqrt(e2));
  for (std::size_t a = 0; a < effort.size(); ++a) effort[a].push_back(s.u(static_cast<Eigen::Index>(a)));
}

void TrackingSeries::reserve(std::size_t samples) {
  t.reserve(samples);
  error.reserve(samples);
  for (auto& column : effort) column.reserve(samples);
}

TrackingStats TrackingSeries::stats(double t0, double t1) const {
  TrackingStats out;
  const auto na = static_cast<Eigen::Index>(effort.size());
  out.peak_effort = Eigen::VectorXd::Zero(na);
  out.rms_effort = Eigen::VectorXd::Zero(na);
  double sum_e2 = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t0 || t[i] > t1) continue;
    ++out.samples;
    sum_e2 += error[i] * error[i];
    out.max_error = std::max(out.max_error, error[i]);
    out.final_error = error[i];
    for (Eigen::Index a = 0; a < na; ++a) {
      const double u = effort[static_cast<std::size_t>(a)][i];
      out.peak_effort(a) = std::max(out.peak_effort(a), std::abs(u));
      out.rms_effort(a) += u * u;
    }
  }
  if (out.samples > 0) {
    const double n = static_cast<double>(out.samples);
    out.rms_error = std::sqrt(sum_e2 / n);
    out.rms_effort = (out.rms_effort / n).cwiseSqrt();
  }
  return out;
}

void write_csv(const std::string& path, const TrackingSeries& series, double error_scale,
               std::string_view error_column) {
  std::ostringstream csv;
  csv << "t," << error_column;
  for (const std::string& a : series.actuators) csv << ',' << a;
  csv << '\n';
  csv.precision(17);
  for (std::size_t i = 0; i < series.t.size(); ++i) {
    csv << series.t[i] << ',' << series.error[i] * error_scale;
    for (const auto& column : series.effort) csv << ',' << column[i];
    csv << '\n';
  }
  AtomicFile file(path);
  file.write(csv.str());
  file.commit();
}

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

}  // namespace

bool plot_tracking_svg(const std::string& svg_path, std::span<const TrackingSeries* const> series,
                       const PlotOptions& options, std::string& reason) {
  if (!gnuplot_available()) {
    reason = "gnuplot is not installed (Debian: apt-get install gnuplot-nox); no plot written";
    return false;
  }
  if (series.empty()) {
    reason = "nothing to plot";
    return false;
  }
  const std::size_t na = series.front()->effort.size();
  const std::size_t panels = (options.error_panel ? 1 : 0) + (options.effort_panels ? na : 0);
  if (panels == 0) {
    reason = "nothing to plot";
    return false;
  }

  std::ostringstream gp;
  gp.precision(10);
  // Data blocks: one per series, columns t, error (scaled), efforts.
  for (std::size_t k = 0; k < series.size(); ++k) {
    gp << "$d" << k << " << EOD\n";
    const TrackingSeries& s = *series[k];
    for (std::size_t i = 0; i < s.t.size(); ++i) {
      gp << s.t[i] << ' ' << s.error[i] * options.error_scale;
      for (const auto& column : s.effort) gp << ' ' << column[i];
      gp << '\n';
    }
    gp << "EOD\n";
  }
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
      gp << "$d" << k << " using 1:" << column << " with lines linewidth 1.5 title "
         << quoted(series[k]->label) << " noenhanced";
    }
    gp << '\n';
  };
  if (options.error_panel) {
    marker();
    gp << "set ylabel " << quoted(options.error_label) << " noenhanced\n";
    curves(2);
  }
  if (options.effort_panels)
    for (std::size_t a = 0; a < na; ++a) {
      marker();
      gp << "set ylabel " << quoted(series.front()->actuators[a] + " (" + options.effort_unit + ")")
         << " noenhanced\n";
      curves(static_cast<int>(3 + a));
    }
  gp << "unset multiplot\nset output\n";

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

}  // namespace mechgen::runtime
