// result_json.cpp — see result_json.hpp.
#include "tools/result_json.hpp"

#include "tools/input_error.hpp"

#include <cmath>
#include <iostream>
#include <string>
#include <utility>

namespace mechgen::tools {

namespace {

// The first number in `value` (in printing order) that is not finite, as its path from `path`
// with the number in `bad`; "" when every number is finite.
std::string non_finite_at(const Json& value, const std::string& path, double& bad) {
  if (value.is_number_float()) {
    bad = value.get<double>();
    return std::isfinite(bad) ? std::string() : path;
  }
  std::string found;
  if (value.is_array())
    for (std::size_t i = 0; i < value.size() && found.empty(); ++i)
      found = non_finite_at(value[i], path + "[" + std::to_string(i) + "]", bad);
  if (value.is_object())
    for (auto it = value.begin(); it != value.end() && found.empty(); ++it)
      found = non_finite_at(it.value(), path + "." + it.key(), bad);
  return found;
}

// What a result's key holds, for a message (falls back to the key).
std::string quantity(const std::string& key) {
  static const std::pair<const char*, const char*> names[] = {
      {"params", "the parameters are"}, {"balance", "the balancing unknowns are"},
      {"constraint_residual", "the constraint residual is"}, {"q", "the coordinates q are"},
      {"qd", "the rates qd are"}, {"qdd", "the accelerations qdd are"},
      {"M", "the reduced mass matrix M# is"}, {"v", "the velocity terms v# are"},
      {"g", "the gravity terms g# are"}, {"tau", "the actuator efforts tau are"},
      {"rms_error", "the RMS tracking error is"}, {"max_error", "the largest tracking error is"},
      {"final_error", "the final tracking error is"}, {"peak_torque", "the peak torques are"},
      {"rms_torque", "the RMS torques are"}, {"peak_reaction", "the peak constraint forces are"},
      {"reactions", "the constraint forces are"}, {"max_constraint_residual", "the constraint residual is"},
      {"energy_drift", "the energy drift is"}, {"realtime_factor", "the realtime factor is"}};
  for (const auto& [k, name] : names)
    if (key == k) return name;
  return "'" + key + "' is";
}

}  // namespace

void require_finite(const Json& result, const char* where) {
  for (auto it = result.begin(); it != result.end(); ++it) {
    double bad = 0;
    const std::string path = non_finite_at(it.value(), it.key(), bad);
    if (path.empty()) continue;
    throw InputError(quantity(it.key()) + " not finite (" + (std::isnan(bad) ? "not a number" : "overflow") +
                     ") " + where + ": " + path + " = " + (std::isnan(bad) ? "nan" : bad > 0 ? "inf" : "-inf"));
  }
}

void print_result(const Json& result, const char* where) {
  require_finite(result, where);
  std::cout << result.dump(2, ' ', false, Json::error_handler_t::replace) << '\n';
}

Json names_json(std::span<const std::string_view> names) {
  Json out = Json::array();
  for (std::string_view n : names) out.push_back(std::string(n));
  return out;
}

Json named_values_json(std::span<const std::string_view> names, const Eigen::VectorXd& values) {
  Json out = Json::object();
  for (std::size_t i = 0; i < names.size(); ++i) out[std::string(names[i])] = values(static_cast<Eigen::Index>(i));
  return out;
}

Json vector_json(const Eigen::VectorXd& v) {
  Json out = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v(i));
  return out;
}

Json matrix_json(const runtime::RowMatrix& m) {
  Json out = Json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    Json row = Json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    out.push_back(std::move(row));
  }
  return out;
}

}  // namespace mechgen::tools
