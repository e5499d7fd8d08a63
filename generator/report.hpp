// report.hpp — the derivation of a mechanism as a document: Markdown with LaTeX display math,
// in the order of the paper's sections (the mechanism; per subsystem its coordinates, speeds,
// kinematics, acceleration energy and model; the coupling constraints and the orthogonal
// complement; the reduced model; the static balancing). Byte-identical in every run.
#pragma once

#include "balancing.hpp"
#include "mechanism_model.hpp"

#include <cstddef>
#include <string>

namespace mechgen {

// An expression with more terms than this, multiplied out, is given by its number of terms:
// the five-bar family's reduced models have entries of 46 to 784 terms, a wall no one reads.
inline constexpr std::size_t report_max_terms = 40;

// The widest display line, in latex_width letters (latex.hpp): A4 with 2 cm margins holds about
// 95 at 10 pt; the rest is room for the estimate's error (the report_pdf tests measure the
// typeset lines). Longer sums and products are broken over lines.
inline constexpr double report_line_width = 78;
// Displays are split below this many characters: some forges refuse to render longer math.
inline constexpr std::size_t report_max_math_chars = 1000;

// `derived`: the model as derived (before balancing). With a balance: section, `balance` is its
// solution and `balanced` the model with the solution put in (what the kernels compute);
// otherwise both are null. `source_name` names the description (no machine-specific path).
std::string derivation_report(const MechanismModel& derived, const BalanceSolution* balance,
                              const MechanismModel* balanced, const std::string& source_name);

}  // namespace mechgen
