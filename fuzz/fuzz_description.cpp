// fuzz_description.cpp — libFuzzer over the description loader: any text either loads or is a
// DescriptionError (one positioned line); anything else (another exception, a crash, a hang, a
// sanitizer report) is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "load_description.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    mechgen::parse_description(text, "fuzz.yaml");
  } catch (const mechgen::DescriptionError& e) {
    const mechgen::Mark& m = e.mark();
    if (m.line < 1 || m.column < 1) __builtin_trap();  // every error has a position
  }
  return 0;
}
