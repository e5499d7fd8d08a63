#!/usr/bin/env bash
# libFuzzer over the description loader and the expression parser, SECONDS in all (default 60),
# split equally between the two harnesses. Builds with clang into build-fuzz
# (-fsanitize=fuzzer,address,undefined). Seeds: mechanisms/*.yaml and tests/data/**/*.yaml (for
# the expression harness, the expressions of those files' lines). Corpora grow in
# build-fuzz/corpus/; a crash, a leak, a hang (-timeout=5) or -rss_limit_mb=4096 exceeded fails
# the run and leaves the input as build-fuzz/artifacts/<kind>-<hash>: fix the loader or the parser
# and keep the input as a regression case in tests/data/bad/ (or as a good case).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
./scripts/bootstrap.sh
cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build-fuzz -j"$(nproc)"

root=$(pwd)
mkdir -p build-fuzz/seeds/description build-fuzz/seeds/expression build-fuzz/artifacts \
         build-fuzz/corpus/description build-fuzz/corpus/expression
shopt -s globstar nullglob
i=0
for f in mechanisms/*.yaml mechanisms/**/*.yaml tests/data/**/*.yaml; do
  cp "$f" "build-fuzz/seeds/description/$(printf '%04d' $i)_$(basename "$f")"
  i=$((i + 1))
done
# Expression seeds: the first byte picks the level (3: rates), then the text after `key: `.
grep -hIoE ':[[:space:]]*[^#{}\[]*[A-Za-z0-9)][^#{}]*$' mechanisms/*.yaml mechanisms/**/*.yaml tests/data/**/*.yaml \
  | sed -E 's/^:[[:space:]]*//' | sort -u | head -400 | {
  n=0
  while IFS= read -r line; do
    printf '\003%s' "$line" > "build-fuzz/seeds/expression/$(printf '%04d' $n)"
    n=$((n + 1))
  done
}

# Full malloc stacks (CLN has no frame pointers), so that tests/lsan.supp matches precisely.
export ASAN_OPTIONS="detect_leaks=1:fast_unwind_on_malloc=0"
export LSAN_OPTIONS="suppressions=$root/tests/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
half=$(( (seconds + 1) / 2 ))
status=0
for h in description expression; do
  echo "fuzz: $h for ${half} s" >&2
  ./build-fuzz/fuzz_$h build-fuzz/corpus/$h build-fuzz/seeds/$h \
    -max_total_time="$half" -timeout=5 -rss_limit_mb=4096 -max_len=8192 \
    -artifact_prefix=build-fuzz/artifacts/$h- -print_final_stats=1 2>build-fuzz/$h.log || {
      status=1
      tail -n 60 build-fuzz/$h.log >&2
    }
  grep -E '^(#[0-9]+.*DONE|stat::number_of_executed_units|stat::peak_rss_mb)' build-fuzz/$h.log >&2 || true
done
exit $status
