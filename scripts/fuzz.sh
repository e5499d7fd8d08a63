#!/usr/bin/env bash
# libFuzzer over the description loader and the expression parser, SECONDS in all (default 60),
# split equally between the two harnesses. Builds with clang into build-fuzz
# (-fsanitize=fuzzer,address,undefined).
#
# Each harness runs with its dictionary (fuzz/description.dict, fuzz/expression.dict: the
# format's words) and long inputs (-max_len: 65536 bytes for descriptions, 16384 for
# expressions). Seeds: mechanisms/**/*.yaml and tests/data/**/*.yaml (for the expression harness,
# the expressions of those files' lines), a few long structured inputs written below (deep
# nesting, long alias chains, many parameters, huge exponents), and the committed regression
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

# ---- long structured seeds: what mutation of short files rarely builds -------------------------
# repeat TEXT N: TEXT N times.
repeat() { local s=''; for ((k = 0; k < $2; k++)); do s+=$1; done; printf '%s' "$s"; }
# A one-link description around VALUE (the link's angle), with TOP added at the top level.
arm() {
  printf 'mechanism: seed\nparameters: {l1: 0.5, m1: 1.0}\n%s\nsubsystems:\n  arm:\n' "${2:-}"
  printf '    coordinates: [th1]\n    frames:\n      B1: {parent: ground, angle: %s}\n' "$1"
  printf '    bodies:\n      link1: {frame: B1, mass: m1, com: [l1, 0], inertia: 0.01}\n'
}
ds=build-fuzz/seeds/description
es=build-fuzz/seeds/expression
# Nesting just within the parser's limit (100 levels) and beyond it.
for depth in 99 150; do
  arm "$(repeat '(' $depth)th1$(repeat ')' $depth)" > $ds/long_nested_$depth.yaml
  arm "$(repeat 'sin(' $depth)th1$(repeat ')' $depth)" > $ds/long_nested_calls_$depth.yaml
  printf '\002%s' "$(repeat '(' $depth)th1$(repeat ')' $depth)" > $es/long_nested_$depth
  printf '\002%s' "$(repeat 'atan2(1,' $depth)th1$(repeat ')' $depth)" > $es/long_nested_calls_$depth
  printf '\002%s' "$(repeat '-(' $depth)th1$(repeat ')' $depth)" > $es/long_nested_signs_$depth
done
# Many parameters, and a mass that sums them all.
{
  printf 'mechanism: many\nparameters:\n'
  for ((k = 0; k < 600; k++)); do printf '  p%d: %d.5\n' $k $k; done
  printf 'subsystems:\n  arm:\n    coordinates: [th1]\n    frames:\n      B1: {parent: ground, angle: th1}\n'
  printf '    bodies:\n      link1: {frame: B1, mass: p0'
  for ((k = 1; k < 600; k++)); do printf ' + p%d' $k; done
  printf ', inertia: 0.01}\n'
} > $ds/long_parameters.yaml
# Many frames, each the child of the one before.
{
  printf 'mechanism: chain\nparameters: {l: 0.1}\nsubsystems:\n  arm:\n    coordinates: [th1]\n'
  printf '    frames:\n      F0: {parent: ground, angle: th1}\n'
  for ((k = 1; k < 300; k++)); do printf '      F%d: {parent: F%d, origin: [l, 0]}\n' $k $((k - 1)); done
  printf '    bodies:\n      link1: {frame: F299, mass: 1, inertia: 0.01}\n'
} > $ds/long_frame_chain.yaml
# Alias chains: each anchor's list holds the previous one twice (2^40 leaves once expanded), at
# the top and as an item the loader reads; 100 merge keys (<<:), each on the one before; and
# 300 aliases of one expression.
aliases() {
  printf '%s&a0 [th1, th1]%s' "$1" "$2"
  for ((k = 1; k < 40; k++)); do printf '%s&a%d [*a%d, *a%d]%s' "$1" $k $((k - 1)) $((k - 1)) "$2"; done
}
arm th1 "$(aliases 'x: ' $'\n' | awk '{ sub(/^x:/, "x" NR ":"); print }')" > $ds/long_alias_chain_top.yaml
arm th1 "constraints: [th1 - 1, $(aliases '' ', ')*a39]" > $ds/long_alias_chain_constraints.yaml
{
  printf 'mechanism: aliases\nparameters: {l1: 0.5}\nsubsystems:\n  arm:\n    coordinates: [th1]\n'
  printf '    frames:\n      B0: &f0 {parent: ground, angle: th1}\n'
  for ((k = 1; k < 100; k++)); do printf '      B%d: &f%d {<<: *f%d, origin: [l1, 0]}\n' $k $k $((k - 1)); done
  printf '    bodies:\n      link1: {frame: B99, mass: 1, inertia: 0.01}\n'
} > $ds/long_alias_merge.yaml
arm th1 "constraints: [&c th1 - 1$(repeat ', *c' 300)]" > $ds/long_alias_many.yaml
# Huge exponents and numbers, written in each form the pre-lexer reads; a product of powers whose
# exact numbers exceed the parser's bound (60 of them took 5.5 s before it was bounded).
arm '(9^1024)^1024 * 10^1000 * 1e999999 * th1' > $ds/long_exponents.yaml
arm "th1 * $(repeat '(2^999)^999 * ' 60)1" > $ds/long_exponent_product.yaml
arm "th1 * 0.$(repeat 0 900)1 + $(repeat 9 5000)" > $ds/long_digits.yaml
printf '\000%s' "(9^1024)^1024 * 10^1000 * 1e999999" > $es/long_exponents
printf '\000%s' "$(repeat '(2^999)^999 * ' 60)1" > $es/long_exponent_product
printf '\000%s' "$(repeat '2^(' 99)2$(repeat ')' 99)" > $es/long_power_tower
printf '\001%s' "0.$(repeat 0 5000)1 + $(repeat 9 8000)" > $es/long_digits
printf '\003%s' "l1*cos(th1)$(repeat " + l1*m1*sin(th1')^2 - g*th2" 300)" > $es/long_sum

# Full malloc stacks (CLN has no frame pointers), so that tests/lsan.supp matches precisely.
export ASAN_OPTIONS="detect_leaks=1:fast_unwind_on_malloc=0"
export LSAN_OPTIONS="suppressions=$root/tests/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
half=$(( (seconds + 1) / 2 ))
declare -A max_len=([description]=65536 [expression]=16384)
status=0
for h in description expression; do
  echo "fuzz: $h for ${half} s" >&2
  # The committed regression inputs are replayed with the seeds (libFuzzer writes new inputs
  # only into the first folder, build-fuzz/corpus/<harness>).
  ./build-fuzz/fuzz_$h build-fuzz/corpus/$h build-fuzz/seeds/$h fuzz/regressions/$h \
    -dict=fuzz/$h.dict -max_len="${max_len[$h]}" \
    -max_total_time="$half" -timeout=5 -rss_limit_mb=4096 \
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
fuzz: fuzz_$h found an input (kind: $(basename "$kept" | cut -d- -f1)), kept as
    $kept
  (log: build-fuzz/$h.log). Reproduce it:
    ./build-fuzz/fuzz_$h $kept
  Fix the loader or the parser, check that ctest -R fuzz_replay passes (it replays every input
  of fuzz/regressions/), and commit the input with the fix. Until then every run of this script
  fails on it at once; to park it, move it to fuzz/found/$h/ and describe it in
  fuzz/found/README.md.
EOF
  done
done
exit $status
