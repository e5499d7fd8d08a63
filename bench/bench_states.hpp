// bench_states.hpp — the inputs the benchmarks cycle through: rings of precomputed states, so that
// no call sees the previous call's arguments, and a loop that consumes every result.
#pragma once

#include "runtime/assembly.hpp"
#include "runtime/dynamics.hpp"
#include "runtime/registry.hpp"

#include "five_bar_kinematics.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>
#include <span>
#include <stdexcept>
#include <vector>

namespace mechgen::bench {

struct State {
  Eigen::VectorXd q, qd, u, qdd_independent;
};

constexpr int kRing = 64;

// Consistent five_bar states: (x, y) in the workspace above the bases, legs by inverse kinematics
// (docs/method.md §4.2, the description's assembly mode) polished by assembly, rates through C.
inline std::vector<State> five_bar_states(const runtime::Model& m) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> x(-0.08, 0.08), y(0.22, 0.38), rate(-0.5, 0.5), torque(-3, 3);
  runtime::AssemblyWorkspace aws(m);
  const bool fixed[6] = {true, true, false, false, false, false};
  runtime::RowMatrix C(6, 2);
  std::vector<State> states;
  for (int k = 0; k < kRing; ++k) {
    State s{Eigen::VectorXd(6), Eigen::VectorXd(6), Eigen::VectorXd(2), Eigen::VectorXd(2)};
    const double px = x(rng), py = y(rng);
    s.q = check::five_bar_inverse_kinematics(m, px, py);
    if (!runtime::assemble(m, aws, s.q, fixed).ok) throw std::runtime_error("five_bar assembly failed");
    m.complement(s.q.data(), C.data());
    s.qd = C * Eigen::Vector2d(rate(rng), rate(rng));
    s.u << torque(rng), torque(rng);
    s.qdd_independent << rate(rng), rate(rng);
    states.push_back(s);
  }
  return states;
}

// Consistent delta states: the platform (x, y, z) in a box around the description's assembly
// (x = y = 0, z = -0.83), the legs' angles th_i solved by the runtime assembly (Newton from the
// description's guess, elbows out), rates q' = C q#' from platform velocities (A q' = 0).
inline std::vector<State> delta_states(const runtime::Model& m) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> xy(-0.08, 0.08), z(-0.9, -0.76), rate(-0.5, 0.5), torque(-3, 3);
  runtime::AssemblyWorkspace aws(m);
  const int n = m.n_coordinates();  // x, y, z, th1, th2, th3 (delta_rods: and the rods')
  const std::unique_ptr<bool[]> fixed(new bool[static_cast<std::size_t>(n)]());
  fixed[0] = fixed[1] = fixed[2] = true;
  runtime::RowMatrix C(n, 3);
  const auto guess = m.assembly_guess();
  std::vector<State> states;
  for (int k = 0; k < kRing; ++k) {
    State s{Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(3), Eigen::VectorXd(3)};
    for (int i = 0; i < n; ++i) s.q(i) = guess[static_cast<std::size_t>(i)];
    s.q.head(3) << xy(rng), xy(rng), z(rng);
    const auto r = runtime::assemble(m, aws, s.q, std::span<const bool>(fixed.get(), static_cast<std::size_t>(n)));
    if (!r.ok) throw std::runtime_error("delta assembly failed: " + r.reason);
    m.complement(s.q.data(), C.data());
    s.qd = C * Eigen::Vector3d(rate(rng), rate(rng), rate(rng));
    s.u << torque(rng), torque(rng), torque(rng);
    s.qdd_independent << rate(rng), rate(rng), rate(rng);
    states.push_back(s);
  }
  return states;
}

inline std::vector<State> rr_states() {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-3, 3), torque(-3, 3);
  std::vector<State> states;
  for (int k = 0; k < kRing; ++k) {
    State s{Eigen::VectorXd(2), Eigen::VectorXd(2), Eigen::VectorXd(2), Eigen::VectorXd(2)};
    s.q << angle(rng), angle(rng);
    s.qd << rate(rng), rate(rng);
    s.u << torque(rng), torque(rng);
    s.qdd_independent << rate(rng), rate(rng);
    states.push_back(s);
  }
  return states;
}

// Calls f(state) once per iteration on the next state of the ring; f returns what it computed
// (a pointer to its output), which the loop consumes.
template <class F>
void cycle(benchmark::State& bench, const std::vector<State>& states, F&& f) {
  std::size_t k = 0;
  for (auto _ : bench) {
    const State& s = states[k];
    k = (k + 1) % states.size();
    const auto* out = f(s);
    benchmark::DoNotOptimize(out);
    benchmark::ClobberMemory();
  }
}

}  // namespace mechgen::bench
