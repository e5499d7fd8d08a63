// control_bench — the five-bar's other per-step costs, to set against its forward dynamics
// (forward_dynamics_bench): one inverse-dynamics call (u from q, q', q#''), one step of the
// model-based sliding-mode controller, and one RK4 step of the simulator with its projection
// (four evaluations of x', each assembling the legs from q# by warm-started Newton, completing
// the rates and solving the forward dynamics).
#include "bench_states.hpp"

#include "runtime/control.hpp"
#include "runtime/simulation.hpp"

#include <boost/numeric/odeint.hpp>

namespace {

using mechgen::bench::cycle;
using mechgen::bench::State;
using Eigen::VectorXd;

void five_bar_inverse(benchmark::State& bench) {
  const auto model = mechgen::runtime::make_model("five_bar");
  mechgen::runtime::Workspace ws(*model);
  VectorXd u(2);
  cycle(bench, mechgen::bench::five_bar_states(*model), [&](const State& s) {
    if (!mechgen::runtime::inverse_dynamics(*model, ws, s.q, s.qd, s.qdd_independent, u))
      throw std::runtime_error("actuation singular");
    return u.data();
  });
}

// References near the state (a tracking controller a few millimetres off its path).
void five_bar_smc(benchmark::State& bench) {
  const auto model = mechgen::runtime::make_model("five_bar");
  mechgen::runtime::ControlGains gains;
  gains.k = 10;
  gains.boundary_layer = 0.05;
  mechgen::runtime::ModelSlidingMode smc(*model, gains);
  VectorXd u(2), q_ref(2), qd_ref(2), qdd_ref(2);
  cycle(bench, mechgen::bench::five_bar_states(*model), [&](const State& s) {
    q_ref = s.q.head(2) + Eigen::Vector2d(0.003, -0.002);
    qd_ref = s.qd.head(2) * 0.9;
    qdd_ref = s.qdd_independent;
    if (!smc.compute(s.q, s.qd, q_ref, qd_ref, qdd_ref, u)) throw std::runtime_error("controller failed");
    return u.data();
  });
}

// One RK4 step of 1 ms, from states along the free fall of the five-bar from rest at (0, 0.3)
// (64 consecutive steps, well before it reaches a singular posture at about 0.29 s), so that the
// projection's Newton starts from the previous posture, as in a simulation.
void five_bar_rk4(benchmark::State& bench) {
  const auto model = mechgen::runtime::make_model("five_bar");
  mechgen::runtime::SimulationOptions options;
  options.dt = 1e-3;
  mechgen::runtime::Simulator sim(*model, options);
  sim.set_initial_state(Eigen::Vector2d(0.0, 0.3), Eigen::Vector2d::Zero());
  auto system = [&](const std::vector<double>& x, std::vector<double>& dxdt, double t) {
    sim.derivative(x, dxdt, t);
  };
  boost::numeric::odeint::runge_kutta4<std::vector<double>> rk4;
  std::vector<std::vector<double>> ring;
  std::vector<double> x = {0.0, 0.3, 0.0, 0.0, 0.0};
  for (int k = 0; k < mechgen::bench::kRing; ++k) {
    ring.push_back(x);
    rk4.do_step(system, x, 0.001 * k, options.dt);
  }
  std::size_t k = 0;
  for (auto _ : bench) {
    x = ring[k];
    k = (k + 1) % ring.size();
    rk4.do_step(system, x, 0.0, options.dt);
    benchmark::DoNotOptimize(x.data());
    benchmark::ClobberMemory();
  }
}

BENCHMARK(five_bar_inverse)->Name("five_bar/inverse_dynamics/generated");
BENCHMARK(five_bar_smc)->Name("five_bar/smc_step/generated");
BENCHMARK(five_bar_rk4)->Name("five_bar/rk4_step/generated");

}  // namespace
