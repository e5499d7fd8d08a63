#!/usr/bin/env bash
# The whole suite under AddressSanitizer (with LeakSanitizer) and UndefinedBehaviorSanitizer, in
# its own build folder build-asan (Debug). Any report fails the run. Reports from third-party
# libraries that are not ours are suppressed, entry by entry, in tests/lsan.supp and
# tests/ubsan.supp (each entry says why).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/bootstrap.sh
flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
# Exported before the build too: gtest_discover_tests runs the test programs while building.
root=$(pwd)
export ASAN_OPTIONS="detect_leaks=1:fast_unwind_on_malloc=0:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
export LSAN_OPTIONS="suppressions=$root/tests/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$root/tests/ubsan.supp"
cmake --build build-asan -j"$(nproc)"
# A per-test limit: a hang fails its test instead of the CI job. Speed assertions (tests named
# ...FasterThanRealTime) measure the Release build and mean nothing under the sanitizers (Debug,
# ~30x slower), and the 60 s long run (LongRun.*: 600 000 steps) needs more than the limit there
# while its heap check reads glibc's allocator, which ASan replaces: both are left to
# scripts/test.sh.
ctest --test-dir build-asan --output-on-failure --timeout 600 -j"$(nproc)" -E 'FasterThanRealTime|LongRun'
