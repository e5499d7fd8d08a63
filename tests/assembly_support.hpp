// assembly_support.hpp — what the assembly-mode tests share: a model's assembly guess as a vector,
// and an angle brought onto the turn of another (to compare solved angles with closed forms).
#pragma once

#include "runtime/model.hpp"

#include <Eigen/Core>

#include <cmath>
#include <numbers>

namespace mechgen::assembly_support {

inline Eigen::VectorXd guess_of(const mechgen::runtime::Model& model) {
  Eigen::VectorXd q(model.n_coordinates());
  for (int k = 0; k < q.size(); ++k) q(k) = model.assembly_guess()[static_cast<std::size_t>(k)];
  return q;
}

// The angle equal to `angle` modulo 2 pi that lies within pi of `near`.
inline double on_turn_of(double angle, double near) {
  return angle - 2 * std::numbers::pi * std::round((angle - near) / (2 * std::numbers::pi));
}

}  // namespace mechgen::assembly_support
