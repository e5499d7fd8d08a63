#!/usr/bin/env bash
# libFuzzer over the description loader and the expression parser, SECONDS in all (default 60),
# split equally between the two harnesses. Builds with clang into build-fuzz
# (-fsanitize=fuzzer,address,undefined). Seeds: mechanisms/*.yaml and tests/data/**/*.yaml (for
# the expression harness, the expressions of those files' lines), and the committed regression
# corpus fuzz/regressions/<harness>/, always replayed first. Corpora grow in build-fuzz/corpus/.
#
# A crash, a leak, a hang (-timeout=5) or -rss_limit_mb=4096 exceeded fails the run. The input
# is left in build-fuzz/artifacts/ (emptied at the start of each run) and copied into
# fuzz/regressions/<harness>/; the script prints what to do with it: fix the loader or the
# parser, check with the replay test (ctest -R fuzz_replay), and commit the input with the fix.
# fuzz/found/ holds inputs found and not fixed yet: neither this script nor ctest replays them.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
./scripts/bootstrap.sh
cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build-fuzz -j"$(nproc)"

root=$(pwd)
rm -rf build-fuzz/seeds build-fuzz/artifacts
mkdir -p build-fuzz/seeds/description build-fuzz/seeds/expression build-fuzz/artifacts \
         build-fuzz/corpus/description build-fuzz/corpus/expression \
         fuzz/regressions/description fuzz/regressions/expression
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
  # The committed regression inputs are replayed with the seeds (libFuzzer writes new inputs
  # only into the first folder, build-fuzz/corpus/<harness>).
  ./build-fuzz/fuzz_$h build-fuzz/corpus/$h build-fuzz/seeds/$h fuzz/regressions/$h \
    -max_total_time="$half" -timeout=5 -rss_limit_mb=4096 -max_len=8192 \
    -artifact_prefix=build-fuzz/artifacts/$h- -print_final_stats=1 2>build-fuzz/$h.log || {
      status=1
      tail -n 60 build-fuzz/$h.log >&2
    }
  grep -E '^(#[0-9]+.*DONE|stat::number_of_executed_units|stat::peak_rss_mb)' build-fuzz/$h.log >&2 || true
  # Keep what it found: into the regression corpus, named as libFuzzer named it.
  for a in build-fuzz/artifacts/$h-{crash,leak,timeout,oom}-*; do
    kept=fuzz/regressions/$h/${a#build-fuzz/artifacts/$h-}
    cp "$a" "$kept"
    cat >&2 <<EOF
fuzz: $h found $(basename "$kept" | cut -d- -f1): the input is now $kept (log: build-fuzz/$h.log).
  Reproduce it:  ./build-fuzz/fuzz_$h $kept
  Then fix the loader or the parser, check that ctest -R fuzz_replay passes (it replays every
  input of fuzz/regressions/), and commit the fix with $kept. Until it is fixed, every run of
  this script fails on it at once; to park it, move it to fuzz/found/$h/ and describe it in
  fuzz/found/README.md.
EOF
  done
done
exit $status
