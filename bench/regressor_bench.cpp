// regressor_bench — the five-bar's regressor kernel Y(q, q', q#'') in base parameters against its
// inverse dynamics from the same kernels (tau# = M# q#'' + v# + g#, one reduced_model call and the
// product), over the same ring of consistent states (docs/performance.md).
#include "bench_states.hpp"

#include "five_bar.hpp"

#include <Eigen/Core>

namespace {

namespace K = mechgen::five_bar;
using mechgen::bench::cycle;
using mechgen::bench::State;

void five_bar_regressor(benchmark::State& bench) {
  const auto model = mechgen::runtime::make_model("five_bar");
  const K::Params P;
  Eigen::Matrix<double, K::n_independent, K::n_base_parameters, Eigen::RowMajor> Y;
  cycle(bench, mechgen::bench::five_bar_states(*model), [&](const State& s) {
    K::regressor(P, s.q.data(), s.qd.data(), s.qdd_independent.data(), Y.data());
    return Y.data();
  });
}

void five_bar_reduced_inverse(benchmark::State& bench) {
  const auto model = mechgen::runtime::make_model("five_bar");
  const K::Params P;
  Eigen::Matrix<double, K::n_independent, K::n_independent, Eigen::RowMajor> Mr;
  Eigen::Matrix<double, K::n_independent, 1> vr, gr, tau;
  cycle(bench, mechgen::bench::five_bar_states(*model), [&](const State& s) {
    K::reduced_model(P, s.q.data(), s.qd.data(), Mr.data(), vr.data(), gr.data());
    tau.noalias() = Mr * s.qdd_independent;
    tau += vr + gr;
    return tau.data();
  });
}

}  // namespace

BENCHMARK(five_bar_regressor)->Name("five_bar/regressor/generated");
BENCHMARK(five_bar_reduced_inverse)->Name("five_bar/reduced_inverse_dynamics/generated");
