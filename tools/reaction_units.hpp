// reaction_units.hpp — the unit of each constraint multiplier (runtime/reactions.hpp), from the
// kind of row its name tells (generator/mechanism_model.cpp names them):
//   a coupling's row "a = b (x)"            N    (the force on a's subsystem at the point)
//   a distance's row "|a - b| = length"     N/m  (the force on a is 2 lambda (r_a - r_b))
//   a free-form row "constraint K (line N)" none: lambda is in J divided by the unit of phi
//                                           (N when phi is a length, N m when it is an angle),
//                                           which only the description knows.
#pragma once

#include "tools/result_json.hpp"

#include "runtime/model.hpp"

#include <string_view>

namespace mechgen::tools {

// "N", "N/m", or nullptr for a free-form row.
const char* reaction_unit(std::string_view constraint_name) noexcept;

// {constraint name: unit or null}, in the model's order.
Json reaction_units_json(const runtime::Model& model);

}  // namespace mechgen::tools
