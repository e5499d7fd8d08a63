// five_bar_kinematics.hpp — the five-bar's closed-form inverse kinematics, for the tests and the
// benchmarks (no test framework here, so that the benchmarks can include it).
#pragma once

#include "runtime/model.hpp"

#include <Eigen/Core>

#include <cmath>

namespace mechgen::check {

// docs/method.md §4.2's inverse kinematics of the five-bar, leg 1 elbow out to the left (q12 < 0), leg 2
// to the right (q22 > 0): the assembly mode of five_bar.yaml's assembly guess.
inline Eigen::VectorXd five_bar_inverse_kinematics(const runtime::Model& m, double x, double y) {
  const double l1 = m.parameter("l1"), l2 = m.parameter("l2"), d = m.parameter("d");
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
