// three_link_controller — sliding-mode tracking of a balanced three-link arm that carries a
// payload its controller does not know; built against an installed mechgen only.
//
// The controller's model is three_link_balanced, balanced for no payload: its counter-masses sit
// where gravity does no work (g# = 0 in every posture). The plant is the same arm (its kernels
// generated with --no-balance, so its counter-masses are ordinary parameters) with the counter-
// masses left there and a payload of kPayload at the tip, which unbalances it. The law is the
// runtime's model-based sliding mode on q# (runtime/control.hpp ModelSlidingMode) with a boundary
// layer: s# = -(e#' + lambda e#), u = M# (q#_d'' + lambda e#' - k sat(s# / Phi)) + v# + g#.
// Once |s_i| <= Phi (reached in finite time while k exceeds the model error in acceleration),
// e_i' + lambda e_i = -s_i keeps |e_i| <= Phi / lambda: |e#| <= sqrt(3) Phi / lambda = 8.7 mrad.
// The largest model error is the payload's weight on the light last link, m_P g l3 / M#33 = 0.196
// N m / 0.0125 kg m^2 = 16 rad/s^2 (measured: k = 15 loses the track of th3, k = 20 keeps it);
// k = 40 has twice that, and k T / Phi = 0.8 < 1 keeps the layer stable when sampled at 1 kHz.
//
// Prints three lines; the last is the result, key=value:
//   tracking_error unit=rad final=... max=... settled_max=... settled_from=... bound=...
// settled_max is the largest |e#| from settled_from on, bound = sqrt(3) Phi / lambda. Exit 0.
#include "three_link_balanced.hpp"
#include "three_link_plant.hpp"

#include "runtime/control.hpp"
#include "runtime/model.hpp"
#include "runtime/simulation.hpp"
#include "runtime/tracking.hpp"
#include "runtime/trajectory.hpp"

#include <Eigen/Core>

#include <cmath>
#include <cstdio>
#include <exception>

namespace {

constexpr double kPayload = 0.1;        // kg, at the tip of the plant only
constexpr double kLambda = 10.0;        // 1/s
constexpr double kSwitching = 40.0;     // rad/s^2
constexpr double kBoundaryLayer = 0.05; // rad/s
constexpr double kDuration = 3.0;       // s
constexpr double kSettledFrom = 1.0;    // s: the reaching phase and the decay of e# are over
constexpr double kInitialError = 0.05;  // rad, on th1

}  // namespace

int main() try {
  using namespace mechgen;
  runtime::GeneratedModel<three_link_balanced::Kernels> model;  // balanced for mP = 0
  runtime::GeneratedModel<three_link_plant::Kernels> plant;     // counter-masses free
  plant.params().L1 = model.params().L1;
  plant.params().L2 = model.params().L2;
  plant.params().L3 = model.params().L3;
  plant.params().mP = kPayload;
  std::printf("three_link_balanced: L1=%.6g L2=%.6g L3=%.6g m (balanced for mP=%g kg)\n",
              model.params().L1, model.params().L2, model.params().L3, model.params().mP);

  // A sine on every joint about a bent posture.
  const Eigen::Vector3d bias(0.3, 0.6, -0.4), amplitude(0.4, 0.4, 0.4), frequency(0.5, 0.5, 0.5);
  const runtime::JointSine reference(bias, amplitude, frequency, Eigen::Vector3d::Zero());

  // The balanced model's gravity at the start: zero, whatever the posture.
  Eigen::Vector3d q0, qd0, qdd0, g0;
  reference.evaluate(0.0, q0, qd0, qdd0);
  model.reduced_gravity(q0.data(), g0.data());

  runtime::ControlGains gains;
  gains.lambda = kLambda;
  gains.k = kSwitching;
  gains.boundary_layer = kBoundaryLayer;
  runtime::ModelSlidingMode controller(model, gains);

  runtime::SimulationOptions options;
  options.duration = kDuration;
  options.dt = 1e-3;              // RK4 step and sample interval
  options.control_period = 1e-3;  // 1 kHz, zero-order hold
  runtime::Simulator simulator(plant, options);
  q0(0) += kInitialError;
  simulator.set_initial_state(q0, qd0);

  runtime::TrackingSeries series("three_link", plant);
  simulator.run(&controller, &reference, [&](const runtime::Sample& s) { series.add(s); });
  const runtime::TrackingStats all = series.stats();
  const runtime::TrackingStats settled = series.stats(kSettledFrom);

  std::printf("plant: payload %g kg; sliding mode lambda=%g 1/s k=%g rad/s^2 Phi=%g rad/s; "
              "balanced |g#| at t=0: %.3g N m\n",
              kPayload, kLambda, kSwitching, kBoundaryLayer, g0.norm());
  std::printf("tracking_error unit=rad final=%.6e max=%.6e settled_max=%.6e settled_from=%g bound=%.6e\n",
              all.final_error, all.max_error, settled.max_error, kSettledFrom,
              std::sqrt(3.0) * kBoundaryLayer / kLambda);
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "three_link_controller: %s\n", e.what());
  return 1;
}
