// detail/linear_algebra.hpp — pieces the runtime's solvers share (dynamics.cpp, reactions.cpp).
// Internal: not installed (only runtime/*.hpp is).
#pragma once

#include <Eigen/Dense>

#include <stdexcept>
#include <string>

namespace mechgen::runtime::detail {

// An argument of `function` with the wrong number of entries, named in the message.
inline void check_size(const char* function, const char* what, Eigen::Index actual, int expected) {
  if (actual != expected)
    throw std::invalid_argument(std::string(function) + ": " + what + " has " + std::to_string(actual) +
                                " entries, the model needs " + std::to_string(expected));
}

// x <- (I - tau [1; e] [1; e]^T) x, a Householder reflection of a vector. Eigen's
// applyHouseholderOnTheLeft evaluates tau * e into a heap temporary for dynamic sizes.
template <class Essential>
void reflect(Eigen::Ref<Eigen::VectorXd> x, const Essential& e, double tau) {
  const Eigen::Index n = x.size();
  if (n == 1) {
    x(0) *= 1 - tau;
    return;
  }
  const double w = tau * (x(0) + e.dot(x.tail(n - 1)));
  x(0) -= w;
  x.tail(n - 1) -= w * e;
}

}  // namespace mechgen::runtime::detail
