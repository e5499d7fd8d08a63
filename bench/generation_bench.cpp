// generation_bench — whole generation in process (parse -> derive -> balance -> CSE -> emit, no
// file written) of the planar N-link chains mechanisms/bench/chain_N.yaml, N = 2 ... 10, and of
// every mechanism of the paper. Counters: the operations of the emitted model kernel (M, v and g
// together, after CSE: add + mul + div + trig calls) and, where the issue gives it, the same count
// of SymPy's Kane's-method C code (CSE'd) and our ratio to it.
#include "generate.hpp"
#include "load_description.hpp"

#include <benchmark/benchmark.h>

#include <map>
#include <string>

namespace {

mechgen::EmittedKernels generate(const std::string& path) {
  return mechgen::generate(mechgen::load_description(path), {MECHGEN_TEMPLATE_DIR, path}).kernels;
}

int model_operations(const mechgen::EmittedKernels& k) {
  for (const auto& f : k.stats)
    if (f.name == "model") return f.counts.add + f.counts.mul + f.counts.div + f.counts.trig + f.counts.call;
  throw std::runtime_error("no model kernel in the statistics");
}

void run(benchmark::State& bench, const std::string& path, int sympy_operations) {
  int operations = 0;
  for (auto _ : bench) {
    const mechgen::EmittedKernels k = generate(path);
    benchmark::DoNotOptimize(k.source.data());
    operations = model_operations(k);
  }
  bench.counters["operations"] = operations;
  if (sympy_operations > 0) {
    bench.counters["sympy_operations"] = sympy_operations;
    bench.counters["ratio_to_sympy"] = static_cast<double>(operations) / sympy_operations;
  }
}

// SymPy's KanesMethod, CSE'd C code of M and the forcing vector (issue #6).
const std::map<int, int> kSympyOperations = {{6, 686}, {8, 1442}, {10, 2591}};

void register_all() {
  const std::string root = MECHGEN_SOURCE_DIR "/mechanisms/";
  for (int n = 2; n <= 10; ++n) {
    const auto it = kSympyOperations.find(n);
    const int sympy = it == kSympyOperations.end() ? 0 : it->second;
    benchmark::RegisterBenchmark(("chain_" + std::to_string(n) + "/generate").c_str(),
                                 [=](benchmark::State& s) { run(s, root + "bench/chain_" + std::to_string(n) + ".yaml", sympy); })
        ->Unit(benchmark::kMillisecond);
  }
  for (const char* name : {"rr", "rr_masses", "rr_balanced", "point_mass", "five_bar", "five_bar_balanced"})
    benchmark::RegisterBenchmark((std::string(name) + "/generate").c_str(),
                                 [=](benchmark::State& s) { run(s, root + name + ".yaml", 0); })
        ->Unit(benchmark::kMillisecond);
}

const int registered = (register_all(), 0);

}  // namespace
