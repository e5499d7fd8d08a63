// fuzz_targets.hpp — one input through the description loader or the expression parser, and
// what counts as a finding. Shared by the libFuzzer harnesses (fuzz_description.cpp,
// fuzz_expression.cpp) and by tests/fuzz_replay.cpp, which replays the committed regression
// inputs (fuzz/regressions/) through the normally built loader, so that both judge an input
// the same way.
//
// An input is fine when it loads (or parses) or when it is a DescriptionError with a position
// (line and column from 1). An error without a position is Outcome::unpositioned. Any other
// exception is let through: under libFuzzer it ends the process with the stack of the throw;
// the replay catches it and reports it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "expression_parser.hpp"
#include "load_description.hpp"

namespace mechgen::fuzz {

enum class Outcome {
  accepted,      // loaded, or parsed
  error,         // a DescriptionError with a position
  unpositioned,  // a DescriptionError without one: a finding
};

struct Result {
  Outcome outcome;
  std::string message;  // the formatted error, for error and unpositioned
};

inline Result judge(const DescriptionError& e) {
  const Mark& m = e.mark();
  return {m.line < 1 || m.column < 1 ? Outcome::unpositioned : Outcome::error, e.formatted()};
}

// The description harness: the bytes are the text of a description named fuzz.yaml (an
// include: resolves against the working directory).
inline Result run_description(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    parse_description(text, "fuzz.yaml");
  } catch (const DescriptionError& e) {
    return judge(e);
  }
  return {Outcome::accepted, ""};
}

// The expression harness parses with the names of a small arm: parameters l1, m1, g;
// coordinates th1, th2 and their rates th1', th2'.
inline const char* const kExpressionArm = R"(mechanism: arm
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

inline const ExpressionParser& expression_parser() {
  static const Description arm = parse_description(kExpressionArm, "arm.yaml");
  static const ExpressionParser parser(arm);
  return parser;
}

// The expression harness: the first byte picks what the expression may depend on (its value
// modulo 4: constants, parameters, coordinates, rates); the rest is the expression. An empty
// input is accepted without parsing.
inline Result run_expression(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return {Outcome::accepted, ""};
  const auto allowed = static_cast<Allowed>(data[0] % 4);
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    expression_parser().parse(text, Mark{"fuzz.yaml", 1, 1}, allowed);
  } catch (const DescriptionError& e) {
    return judge(e);
  }
  return {Outcome::accepted, ""};
}

}  // namespace mechgen::fuzz
