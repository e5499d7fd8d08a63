#!/usr/bin/env bash
# Runs the benchmarks once (one binary, one run, so that the ratios compare like with like) with
# repetitions, writes build/bench.json (Google Benchmark's JSON) and prints the table of docs/performance.md:
# CPU-time medians and the ratios the performance targets are stated in.
#   scripts/bench.sh [REPETITIONS]     (default 5)
set -euo pipefail
cd "$(dirname "$0")/.."
repetitions="${1:-5}"
./scripts/bootstrap.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j2 --target mechgen_bench >/dev/null
build/bench/mechgen_bench --benchmark_repetitions="$repetitions" --benchmark_report_aggregates_only=true \
  --benchmark_min_time=0.3 --benchmark_out=build/bench.json --benchmark_out_format=json >/dev/null
jq -r -f scripts/bench_table.jq build/bench.json
