// fuzz_expression.cpp — libFuzzer over the expression parser, with the names of a small arm
// (parameters l1, m1, g; coordinates th1, th2; their rates). The first byte picks what the
// expression may depend on; the rest is the expression. It either parses or is a
// DescriptionError; anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "expression_parser.hpp"
#include "load_description.hpp"

namespace {

const char* const kArm = R"(mechanism: arm
parameters: {l1: 0.25, m1: 1.0, g: 9.81}
gravity: [0, -g]
subsystems:
  arm:
    coordinates: [th1, th2]
    frames:
      B1: {parent: ground, angle: th1}
      B2: {parent: B1, angle: th2, origin: [l1, 0]}
    bodies:
      link1: {frame: B1, mass: m1, inertia: 0.01}
      link2: {frame: B2, mass: m1, inertia: 0.01}
)";

const mechgen::Description& arm() {
  static const mechgen::Description d = mechgen::parse_description(kArm, "arm.yaml");
  return d;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const mechgen::ExpressionParser parser(arm());
  const auto allowed = static_cast<mechgen::Allowed>(data[0] % 4);
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    parser.parse(text, mechgen::Mark{"fuzz.yaml", 1, 1}, allowed);
  } catch (const mechgen::DescriptionError& e) {
    if (e.mark().line < 1 || e.mark().column < 1) __builtin_trap();
  }
  return 0;
}
