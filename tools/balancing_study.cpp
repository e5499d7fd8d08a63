// mechgen_study — the adaptive-balancing study (tools/study.hpp): the five-bar tracks its
// circle while a 0.5 kg payload unknown to the controller arrives at t = 1 s; three cases
// (unbalanced, balanced for 0 kg, re-balanced at the step) under the same sliding-mode controller.
//
//   mechgen_study [--out DIR]     (default DIR: out)
//
// Prints a table (stdout): per case and window (before / after the step) peak and RMS torque per
// actuator and RMS / max tracking error. Writes DIR/study_<case>.csv (t, error_mm, tau1, tau2)
// and, through gnuplot, DIR/study_error.svg and DIR/study_torques.svg; without gnuplot it says so
// on stderr and still prints the table. Exit 1 on a failed simulation or an unwritable DIR.
#include "tools/study.hpp"
#include "tools/tracking_csv.hpp"
#include "tools/tracking_plot.hpp"

#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

namespace {

using mechgen::runtime::TrackingStats;
using mechgen::tools::StudyCase;

void row(const char* name, const char* window, const TrackingStats& s) {
  std::printf("%-24s %-13s %9.3f %9.3f %9.3f %9.3f %9.3f %9.3f\n", name, window, s.peak_effort(0),
              s.peak_effort(1), s.rms_effort(0), s.rms_effort(1), 1000 * s.rms_error, 1000 * s.max_error);
}

// The header and the table: per case, the windows before the step, after it, and from 0.5 s
// after it on.
void print_table(const mechgen::tools::StudyOptions& opt, const std::vector<StudyCase>& cases, double wall) {
  std::printf("Adaptive balancing: five-bar on the circle r = 5 cm, 1 Hz, centre (0, 0.3), start 1 cm off;\n"
              "payload mP 0 -> %.2f kg at t = %.2f s in the plant only (the controller's model keeps mP = 0).\n"
              "Model-based sliding mode on (x, y): lambda = %g 1/s, k = %g m/s^2, Phi = %g m/s; "
              "RK4 dt = %g s, control %g Hz.\n",
              opt.payload, opt.t_step, opt.gains.lambda, opt.gains.k, opt.gains.boundary_layer, opt.dt,
              1.0 / opt.control_period);
  std::printf("Counter-mass positions (m):");
  for (const auto& [name, value] : mechgen::tools::balanced_counter_masses(0.0))
    std::printf(" %s %.4f", name.c_str(), value);
  std::printf(" (balanced for 0 kg);");
  for (const auto& [name, value] : mechgen::tools::balanced_counter_masses(opt.payload))
    std::printf(" %s %.4f", name.c_str(), value);
  std::printf(" (re-balanced for %.2f kg)\n\n", opt.payload);

  std::printf("%-24s %-13s %9s %9s %9s %9s %9s %9s\n", "case", "window", "peak tau1", "peak tau2", "rms tau1",
              "rms tau2", "rms e", "max e");
  std::printf("%-24s %-13s %9s %9s %9s %9s %9s %9s\n", "", "", "(N m)", "(N m)", "(N m)", "(N m)", "(mm)", "(mm)");
  char before[32], after[32], settled[32];
  std::snprintf(before, sizeof before, "0-%.1f s", opt.t_step);
  std::snprintf(after, sizeof after, "%.1f-%.1f s", opt.t_step, opt.duration);
  std::snprintf(settled, sizeof settled, "%.1f-%.1f s", opt.t_step + 0.5, opt.duration);
  for (const StudyCase& c : cases) {
    const double eps = 1e-9;
    row(c.name.c_str(), before, c.series.stats(0, opt.t_step - eps));
    row("", after, c.series.stats(opt.t_step - eps, opt.duration + eps));
    row("", settled, c.series.stats(opt.t_step + 0.5 - eps, opt.duration + eps));
  }
  std::printf("\n");
  for (const StudyCase& c : cases)
    std::printf("%-24s plant %-24s %ld RK4 steps, max |phi| %.1e, %.3f s wall\n", c.name.c_str(), c.plant.c_str(),
                c.stats.steps, c.stats.max_constraint_residual, c.wall_time_s);
  std::printf("all three cases: %.3f s wall\n", wall);
}

// DIR/study_<case>.csv and the two plots; false (with a message on stderr) when a file cannot be
// written. Without gnuplot the plots are left out, said on stderr.
bool write_files(const mechgen::tools::StudyOptions& opt, const std::vector<StudyCase>& cases,
                 const std::string& out_dir) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) {
    std::fprintf(stderr, "mechgen_study: error: cannot create '%s': %s\n", out_dir.c_str(), ec.message().c_str());
    return false;
  }
  std::vector<const mechgen::runtime::TrackingSeries*> series;
  for (const StudyCase& c : cases) {
    mechgen::tools::write_csv(out_dir + "/study_" + c.slug + ".csv", c.series, 1000.0, "error_mm");
    series.push_back(&c.series);
  }
  std::printf("wrote %s/study_{unbalanced,balanced_0kg,rebalanced}.csv\n", out_dir.c_str());

  mechgen::tools::PlotOptions po;
  po.marker_t = opt.t_step;
  po.marker_label = "payload step";
  po.title = "Tracking error: payload unknown to the controller";
  po.effort_panels = false;
  std::string reason;
  bool ok = mechgen::tools::plot_tracking_svg(out_dir + "/study_error.svg", series, po, reason);
  if (ok) {
    po.title = "Actuator torques";
    po.error_panel = false;
    po.effort_panels = true;
    ok = mechgen::tools::plot_tracking_svg(out_dir + "/study_torques.svg", series, po, reason);
  }
  if (ok) {
    std::printf("wrote %s/study_error.svg, %s/study_torques.svg\n", out_dir.c_str(), out_dir.c_str());
  } else if (!mechgen::tools::gnuplot_available()) {
    std::fprintf(stderr, "mechgen_study: %s\n", reason.c_str());  // plots are optional
  } else {
    std::fprintf(stderr, "mechgen_study: error: %s\n", reason.c_str());
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_dir = "out";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--out" && i + 1 < argc) {
      out_dir = argv[++i];
    } else {
      std::fprintf(stderr, "usage: mechgen_study [--out DIR]\n");
      return 1;
    }
  }
  try {
    const mechgen::tools::StudyOptions opt;
    const auto start = std::chrono::steady_clock::now();
    const std::vector<StudyCase> cases = mechgen::tools::run_balancing_study(opt);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    print_table(opt, cases, wall);
    return write_files(opt, cases, out_dir) ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mechgen_study: error: %s\n", e.what());
    return 1;
  }
}
