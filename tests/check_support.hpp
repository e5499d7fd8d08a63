// check_support.hpp — what the runtime tests share: CASES.md's numbers and its comparison rule,
// parameters by name, and the five-bar's closed-form inverse kinematics.
#pragma once

#include "runtime/model.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <Eigen/Core>

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace mechgen::check {

// tests/data/cases.json (CASES.md as data); the test defines MECHGEN_TEST_DATA_DIR.
inline const nlohmann::json& cases(const std::string& data_dir) {
  static const nlohmann::json data = [&] {
    std::ifstream in(data_dir + "/cases.json");
    if (!in) throw std::runtime_error("cannot open " + data_dir + "/cases.json");
    return nlohmann::json::parse(in);
  }();
  return data;
}

inline Eigen::VectorXd to_vector(const nlohmann::json& values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i) v(static_cast<Eigen::Index>(i)) = values[i].get<double>();
  return v;
}

// CASES.md's rule: 1e-12 relative per entry; an exact zero entry gets an absolute floor of 1e-12
// times the largest entry of the same quantity.
inline void expect_matches_case(const Eigen::Ref<const Eigen::VectorXd>& actual, const Eigen::VectorXd& expected,
                                const std::string& what) {
  ASSERT_EQ(actual.size(), expected.size()) << what;
  constexpr double rel = 1e-12;
  const double floor = rel * expected.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < expected.size(); ++i) {
    const double tol = expected(i) == 0 ? floor : rel * std::abs(expected(i));
    EXPECT_NEAR(actual(i), expected(i), tol) << what << "[" << i << "]";
  }
}

inline double parameter(const runtime::Model& model, std::string_view name) {
  const int i = runtime::index_of(model.parameter_names(), name);
  if (i < 0) throw std::runtime_error(std::string(model.name()) + " has no parameter " + std::string(name));
  return model.parameter(i);
}

// METHOD.md §8's inverse kinematics of the five-bar, leg 1 elbow out to the left (q12 < 0), leg 2
// to the right (q22 > 0): the assembly mode of five_bar.yaml's assembly guess.
inline Eigen::VectorXd five_bar_inverse_kinematics(const runtime::Model& m, double x, double y) {
  const double l1 = parameter(m, "l1"), l2 = parameter(m, "l2"), d = parameter(m, "d");
  Eigen::VectorXd q(6);
  q << x, y, 0, 0, 0, 0;
  const double base_x[2] = {-d / 2, d / 2}, sigma[2] = {-1, 1};
  for (int i = 0; i < 2; ++i) {
    const double dx = x - base_x[i], dy = y;
    const double q2 = sigma[i] * std::acos((dx * dx + dy * dy - l1 * l1 - l2 * l2) / (2 * l1 * l2));
    q(2 + 2 * i) = std::atan2(dy, dx) - std::atan2(l2 * std::sin(q2), l1 + l2 * std::cos(q2));
    q(3 + 2 * i) = q2;
  }
  return q;
}

}  // namespace mechgen::check
