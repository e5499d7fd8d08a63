// forward_dynamics_bench — time per call of the runtime's forward dynamics through the generated
// kernels: five_bar in reduced form (M# q#'' = Q u - v# - g#, q'' = C q#'' + D) and through the
// seed's stacked system ([C^T M; A] q'' = [Q u - C^T (v + g); -b], one 6 x 6 LU), and the serial
// rr arm. Inputs cycle through a ring of precomputed consistent states, so that no call sees the
// previous one's arguments; every result goes through benchmark::DoNotOptimize.
#include "runtime/assembly.hpp"
#include "runtime/dynamics.hpp"
#include "runtime/registry.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using mechgen::runtime::Model;
using Eigen::VectorXd;

struct State {
  VectorXd q, qd, u;
};

constexpr int kRing = 64;

double parameter(const Model& m, std::string_view name) {
  return m.parameter(mechgen::runtime::index_of(m.parameter_names(), name));
}

// Consistent five_bar states: (x, y) in the workspace above the bases, legs by inverse kinematics
// (METHOD.md §8, the description's assembly mode) polished by assembly, rates through C.
std::vector<State> five_bar_states(const Model& m) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> x(-0.08, 0.08), y(0.22, 0.38), rate(-0.5, 0.5), torque(-3, 3);
  const double l1 = parameter(m, "l1"), l2 = parameter(m, "l2"), d = parameter(m, "d");
  mechgen::runtime::AssemblyWorkspace aws(m);
  const bool fixed[6] = {true, true, false, false, false, false};
  mechgen::runtime::RowMatrix C(6, 2);
  std::vector<State> states;
  for (int k = 0; k < kRing; ++k) {
    State s{VectorXd(6), VectorXd(6), VectorXd(2)};
    s.q << x(rng), y(rng), 0, 0, 0, 0;
    const double base_x[2] = {-d / 2, d / 2}, sigma[2] = {-1, 1};
    for (int i = 0; i < 2; ++i) {
      const double dx = s.q(0) - base_x[i], dy = s.q(1);
      const double q2 = sigma[i] * std::acos((dx * dx + dy * dy - l1 * l1 - l2 * l2) / (2 * l1 * l2));
      s.q(2 + 2 * i) = std::atan2(dy, dx) - std::atan2(l2 * std::sin(q2), l1 + l2 * std::cos(q2));
      s.q(3 + 2 * i) = q2;
    }
    if (!mechgen::runtime::assemble(m, aws, s.q, fixed).ok) throw std::runtime_error("five_bar assembly failed");
    m.complement(s.q.data(), C.data());
    s.qd = C * Eigen::Vector2d(rate(rng), rate(rng));
    s.u << torque(rng), torque(rng);
    states.push_back(s);
  }
  return states;
}

std::vector<State> rr_states() {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-3, 3), torque(-3, 3);
  std::vector<State> states;
  for (int k = 0; k < kRing; ++k) {
    State s{VectorXd(2), VectorXd(2), VectorXd(2)};
    s.q << angle(rng), angle(rng);
    s.qd << rate(rng), rate(rng);
    s.u << torque(rng), torque(rng);
    states.push_back(s);
  }
  return states;
}

template <class Solve>
void run(benchmark::State& bench, const std::vector<State>& states, int n, Solve&& solve) {
  VectorXd qdd(n);
  std::size_t k = 0;
  for (auto _ : bench) {
    const State& s = states[k];
    k = (k + 1) % states.size();
    const bool ok = solve(s, qdd);
    benchmark::DoNotOptimize(ok);
    benchmark::DoNotOptimize(qdd.data());
    benchmark::ClobberMemory();
  }
}

void five_bar_reduced(benchmark::State& bench) {
  const auto model = mechgen::runtime::make_model("five_bar");
  const auto states = five_bar_states(*model);
  mechgen::runtime::Workspace ws(*model);
  run(bench, states, 6, [&](const State& s, VectorXd& qdd) {
    return mechgen::runtime::forward_dynamics(*model, ws, s.q, s.qd, s.u, qdd);
  });
}

void five_bar_stacked(benchmark::State& bench) {
  const auto model = mechgen::runtime::make_model("five_bar");
  const auto states = five_bar_states(*model);
  mechgen::runtime::StackedWorkspace ws(*model);
  run(bench, states, 6, [&](const State& s, VectorXd& qdd) {
    return mechgen::runtime::forward_dynamics_stacked(*model, ws, s.q, s.qd, s.u, qdd);
  });
}

void rr_reduced(benchmark::State& bench) {
  const auto model = mechgen::runtime::make_model("rr");
  const auto states = rr_states();
  mechgen::runtime::Workspace ws(*model);
  run(bench, states, 2, [&](const State& s, VectorXd& qdd) {
    return mechgen::runtime::forward_dynamics(*model, ws, s.q, s.qd, s.u, qdd);
  });
}

BENCHMARK(five_bar_reduced)->Name("five_bar/forward_dynamics/generated");
BENCHMARK(five_bar_stacked)->Name("five_bar/forward_dynamics/stacked");
BENCHMARK(rr_reduced)->Name("rr/forward_dynamics/generated");

}  // namespace
