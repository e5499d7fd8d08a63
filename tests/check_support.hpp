// check_support.hpp — what the runtime tests share: the reference cases and their comparison rule,
// parameters by name, and the five-bar's closed-form inverse kinematics.
#pragma once

#include "runtime/model.hpp"

#include "five_bar_kinematics.hpp"  // five_bar_inverse_kinematics

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <Eigen/Core>

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace mechgen::check {

// tests/data/cases.json (the reference cases, docs/method.md §7); the test defines MECHGEN_TEST_DATA_DIR.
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

// The cases' rule: 1e-12 relative per entry; an exact zero entry gets an absolute floor of 1e-12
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


}  // namespace mechgen::check
