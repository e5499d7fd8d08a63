// fuzz_description.cpp — libFuzzer over the description loader: any text either loads or is a
// DescriptionError (one positioned line); anything else (another exception, a crash, a hang, a
// sanitizer report) is a finding. The judgement is fuzz_targets.hpp's, shared with the replay
// of fuzz/regressions/ (tests/fuzz_replay.cpp).
#include <cstddef>
#include <cstdint>

#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (mechgen::fuzz::run_description(data, size).outcome == mechgen::fuzz::Outcome::unpositioned)
    __builtin_trap();  // every error has a position
  return 0;
}
