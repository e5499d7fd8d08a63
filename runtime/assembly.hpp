// assembly.hpp — closing the loops: positions and rates that satisfy the constraints.
//
// Position (METHOD.md §6.3, not in the seed): Newton's method on phi(q) = 0 over the free
// coordinates, the caller's fixed ones held:
//   A_free(q) dq_free = -phi(q),   q_free += dq_free,   until max |phi| <= tolerance.
// Rates: A q' = 0 solved for the free rates, A_free q'_free = -A_fixed q'_fixed.
// A fixed set determines the posture when it leaves exactly n_constraints free coordinates and
// A_free is nonsingular there; anything else is reported, never guessed.
#pragma once

#include "runtime/dynamics.hpp"
#include "runtime/model.hpp"

#include <Eigen/Core>
#include <Eigen/LU>

#include <span>
#include <string>

namespace mechgen::runtime {

struct AssemblyWorkspace {
  explicit AssemblyWorkspace(const Model& model);
  RowMatrix A;             // n_constraints x n_coordinates
  Eigen::VectorXd phi;     // n_constraints
  Eigen::MatrixXd A_free;  // n_constraints x n_constraints
  Eigen::VectorXd step;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  std::vector<int> free;   // indices of the free coordinates (capacity n_coordinates)
};

struct AssemblyResult {
  bool ok = false;
  int iterations = 0;
  double residual = 0;     // max |phi| at the returned q
  int worst_constraint = -1;
  std::string reason;      // why not ok (empty when ok)
};

// Solves phi(q) = 0 for the coordinates whose `fixed` entry is false, starting from q.
AssemblyResult assemble(const Model& model, AssemblyWorkspace& ws, Eigen::Ref<Eigen::VectorXd> q,
                        std::span<const bool> fixed, double tolerance = 1e-13, int max_iterations = 50);

// Completes q' at a consistent q: the free rates from the fixed ones (A q' = 0).
AssemblyResult complete_rates(const Model& model, AssemblyWorkspace& ws,
                              const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::VectorXd> qd,
                              std::span<const bool> fixed);

}  // namespace mechgen::runtime
