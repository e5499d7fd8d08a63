// mode_change_stop_test — a simulation stopped where its loops would change mode
// (runtime/simulation: every projection keeps each loop's mode; tools/singular_stop: mechsim's
// summary of a run stopped at a singular posture).
//
// The opposed twin slider-crank (tests/data/assembly/boxer_twin.yaml, rods as long as the crank's
// arms), without gravity, its crank started at th1 = 0 turning at w0: it turns freely up to
// th1 = pi/2, where both loops' branches cross and both change mode together (one sign for the
// whole of A_free would keep its sign there). The run must stop there with SingularPosture, the
// reason naming both loops, every sample before it on the guess's branches, and mechsim's
// summary "singular posture at t=...". Where: energy is conserved, so the crank reaches pi/2 at
//   t* = integral over [0, pi/2] of sqrt(I(th) / (I(0) w0^2)) dth
// (I the reduced inertia by hand, tests/twin_support.hpp, checked against the kernels' M# first);
// the last sample lies within two steps before t* (the step whose stages cross pi/2 is refused,
// and a stage reaches half a step ahead).
#include "tools/singular_stop.hpp"

#include "runtime/simulation.hpp"
#include "runtime/singularity.hpp"
#include "runtime/tracking.hpp"

#include "boxer_twin_test.hpp"
#include "twin_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

namespace {

using BoxerTwin = mechgen::runtime::GeneratedModel<mechgen::boxer_twin_test::Kernels>;
using mechgen::twin_support::on_guess_branches;
using mechgen::twin_support::reduced_inertia;

constexpr double pi = std::numbers::pi;

// t* of the header: Simpson's rule on 2000 intervals (the integrand is smooth; error ~1e-13 s).
double time_to_upright(double r, double m, double J, double w0) {
  const int n = 2000;
  const double h = (pi / 2) / n, i0 = reduced_inertia(0, r, m, J);
  double sum = 0;
  for (int k = 0; k <= n; ++k) {
    const double f = std::sqrt(reduced_inertia(k * h, r, m, J) / i0) / w0;
    sum += (k == 0 || k == n ? 1 : (k % 2 ? 4 : 2)) * f;
  }
  return sum * h / 3;
}

TEST(ModeChangeStop, HandInertiaIsTheKernels) {
  const BoxerTwin model;
  const double r = model.parameter("r"), m = model.parameter("m"), J = model.parameter("J");
  for (double th1 : {0.0, 0.4, 1.1, 1.5}) {
    const Eigen::VectorXd q = on_guess_branches(th1, r);
    double Mr = 0;
    model.reduced_mass_matrix(q.data(), &Mr);
    EXPECT_NEAR(Mr, reduced_inertia(th1, r, m, J), 1e-12 * Mr) << "th1 = " << th1;
  }
}

TEST(ModeChangeStop, FreeTwinStopsWhereBothLoopsWouldChangeMode) {
  BoxerTwin model;
  model.set_parameter("g", 0.0);
  const double r = model.parameter("r"), w0 = 2.0;
  mechgen::runtime::SimulationOptions options;
  options.duration = 2.0;  // the crank would pass pi/2 at about 0.9 s
  options.dt = 1e-3;
  mechgen::runtime::Simulator sim(model, options);
  sim.set_initial_state(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, w0));
  mechgen::runtime::TrackingSeries series("run", model);
  Eigen::VectorXd last_q;
  double worst_off_branch = 0;
  const auto observer = [&](const mechgen::runtime::Sample& s) {
    series.add(s);
    last_q = s.q;
    worst_off_branch = std::max(worst_off_branch, (s.q - on_guess_branches(s.q(0), r)).cwiseAbs().maxCoeff());
  };
  mechgen::tools::RunFailure failure;
  try {
    sim.run(nullptr, nullptr, observer);
  } catch (const mechgen::runtime::SingularPosture& e) {
    failure = {e.what(), true};
  }
  ASSERT_TRUE(failure.singular_posture) << "the run went on to t = " << series.t.back() << ", th1 = " << last_q(0);
  EXPECT_NE(failure.why.find("where loops (pha, sa) and (phb, sb) change mode"), std::string::npos) << failure.why;
  EXPECT_LE(worst_off_branch, 1e-10) << "every sample on the guess's branches";

  const double t_star = time_to_upright(r, model.parameter("m"), model.parameter("J"), w0);
  std::printf("stopped: last sample t = %.6f, th1 = %.6f; t* = %.6f\n", series.t.back(), last_q(0), t_star);
  EXPECT_LE(series.t.back(), t_star);
  EXPECT_GT(series.t.back(), t_star - 2 * options.dt);
  EXPECT_LT(last_q(0), pi / 2);
  EXPECT_GT(last_q(0), pi / 2 - 2 * options.dt * w0);

  const std::string summary = mechgen::tools::stop_or_fail(model, series, last_q, failure);
  EXPECT_EQ(summary.rfind("singular posture at t=", 0), 0u) << summary;
  EXPECT_NE(summary.find("change mode"), std::string::npos) << summary;
}

}  // namespace
