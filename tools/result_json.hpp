// result_json.hpp — mechsim's results as JSON, and the one check before any is printed.
//
// Keys stay in the order written (ordered_json): names come out in model order. A result is
// printed only when every number in it is finite: nlohmann would print NaN or inf as null, which
// reads as "not computed". require_finite() throws an InputError naming the first such number
// by its path ("v[1]", "tau.tau1") and what its key holds ("the velocity terms v# are").
#pragma once

#include "runtime/dynamics.hpp"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <span>
#include <string_view>

namespace mechgen::tools {

using Json = nlohmann::ordered_json;

// `where` is "at this state" (eval), "in this run" (simulate), "among the defaults" (info).
void require_finite(const Json& result, const char* where);

// stdout: the result, checked; a string that is not UTF-8 (a file name) is printed with U+FFFD in
// place of its bad bytes instead of ending mechsim with an exception.
void print_result(const Json& result, const char* where);

Json names_json(std::span<const std::string_view> names);                                   // [a, b]
Json named_values_json(std::span<const std::string_view> names, const Eigen::VectorXd& values);  // {a: 1}
Json vector_json(const Eigen::VectorXd& v);                                                 // [1, 2]
Json matrix_json(const runtime::RowMatrix& m);                                              // rows

}  // namespace mechgen::tools
