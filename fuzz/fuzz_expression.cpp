// fuzz_expression.cpp — libFuzzer over the expression parser, with the names of a small arm
// (parameters l1, m1, g; coordinates th1, th2; their rates). The first byte picks what the
// expression may depend on; the rest is the expression. It either parses or is a positioned
// DescriptionError; anything else is a finding. The judgement is fuzz_targets.hpp's, shared
// with the replay of fuzz/regressions/ (tests/fuzz_replay.cpp).
#include <cstddef>
#include <cstdint>

#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (mechgen::fuzz::run_expression(data, size).outcome == mechgen::fuzz::Outcome::unpositioned)
    __builtin_trap();  // every error has a position
  return 0;
}
