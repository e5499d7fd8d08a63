// posture_support.hpp — assembled random postures of a generated kernel set, for the tests that
// evaluate kernels of every built-in mechanism.
#pragma once

#include "runtime/assembly.hpp"
#include "runtime/model.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <memory>
#include <random>
#include <span>
#include <vector>

namespace mechgen::check {

// The independent coordinates within 0.3 of the assembly guess, the others solved for; at most 200
// tries, so a broken assembly fails instead of looping.
template <class K>
std::vector<Eigen::VectorXd> postures(const mechgen::runtime::Model& m, int count, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> offset(-0.3, 0.3);
  mechgen::runtime::AssemblyWorkspace ws(m);
  const auto n = static_cast<std::size_t>(K::n_coordinates);
  const auto held = std::make_unique<bool[]>(n);
  for (int i : K::independent_indices) held[static_cast<std::size_t>(i)] = true;
  std::vector<Eigen::VectorXd> out;
  for (int tries = 0; tries < 200 && static_cast<int>(out.size()) < count; ++tries) {
    Eigen::VectorXd q(K::n_coordinates);
    for (std::size_t k = 0; k < n; ++k) q(static_cast<Eigen::Index>(k)) = K::assembly_guess[k];
    for (int i : K::independent_indices) q(i) += offset(rng);
    if (K::n_constraints == 0 || mechgen::runtime::assemble(m, ws, q, std::span<const bool>(held.get(), n)).ok)
      out.push_back(q);
  }
  EXPECT_EQ(static_cast<int>(out.size()), count) << "could not assemble " << count << " postures in 200 tries";
  return out;
}

}  // namespace mechgen::check
