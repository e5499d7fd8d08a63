#include "runtime/assembly.hpp"

#include <cmath>

namespace mechgen::runtime {

AssemblyWorkspace::AssemblyWorkspace(const Model& model)
    : A(model.n_constraints(), model.n_coordinates()),
      phi(model.n_constraints()),
      A_free(model.n_constraints(), model.n_constraints()),
      step(model.n_constraints()),
      lu(model.n_constraints()) {
  free.reserve(static_cast<std::size_t>(model.n_coordinates()));
}

namespace {

// The free coordinates, or a reason why they cannot be solved for.
bool select_free(const Model& model, AssemblyWorkspace& ws, std::span<const bool> fixed, AssemblyResult& r) {
  ws.free.clear();
  for (int k = 0; k < model.n_coordinates(); ++k)
    if (!fixed[static_cast<std::size_t>(k)]) ws.free.push_back(k);
  const int nf = static_cast<int>(ws.free.size());
  if (nf != 0 && nf != model.n_constraints()) {
    r.reason = "the given coordinates do not determine the posture: " + std::to_string(nf) +
               " left free for " + std::to_string(model.n_constraints()) + " constraints";
    return false;
  }
  return true;
}

void measure(AssemblyWorkspace& ws, AssemblyResult& r) {
  r.residual = 0;
  r.worst_constraint = -1;
  for (int i = 0; i < ws.phi.size(); ++i)
    if (std::abs(ws.phi[i]) >= r.residual) {
      r.residual = std::abs(ws.phi[i]);
      r.worst_constraint = i;
    }
}

// A_free at q, factorised; false when singular (relative pivot below 1e-12).
bool factor_free_block(AssemblyWorkspace& ws) {
  const int n = static_cast<int>(ws.free.size());
  for (int i = 0; i < ws.A.rows(); ++i)
    for (int j = 0; j < n; ++j) ws.A_free(i, j) = ws.A(i, ws.free[static_cast<std::size_t>(j)]);
  ws.lu.compute(ws.A_free);
  const auto& U = ws.lu.matrixLU();
  double largest = 0, smallest = INFINITY;
  for (int i = 0; i < n; ++i) {
    largest = std::max(largest, std::abs(U(i, i)));
    smallest = std::min(smallest, std::abs(U(i, i)));
  }
  return n == 0 || smallest > 1e-12 * largest;
}

}  // namespace

AssemblyResult assemble(const Model& model, AssemblyWorkspace& ws, Eigen::Ref<Eigen::VectorXd> q,
                        std::span<const bool> fixed, double tolerance, int max_iterations) {
  AssemblyResult r;
  if (!select_free(model, ws, fixed, r)) return r;
  for (r.iterations = 0;; ++r.iterations) {
    model.constraints(q.data(), ws.phi.data());
    measure(ws, r);
    if (!std::isfinite(r.residual)) {
      r.reason = "the constraints are not finite at this posture";
      return r;
    }
    if (r.residual <= tolerance) {
      r.ok = true;
      return r;
    }
    if (ws.free.empty()) {
      r.reason = "the given coordinates are inconsistent";
      return r;
    }
    if (r.iterations == max_iterations) {
      r.reason = "Newton's method did not converge in " + std::to_string(max_iterations) + " iterations";
      return r;
    }
    model.constraint_jacobian(q.data(), ws.A.data());
    if (!factor_free_block(ws)) {
      r.reason = "singular posture: the constraints do not fix the free coordinates here";
      return r;
    }
    ws.step = ws.lu.solve(-ws.phi);
    for (std::size_t j = 0; j < ws.free.size(); ++j) q[ws.free[j]] += ws.step[static_cast<Eigen::Index>(j)];
  }
}

AssemblyResult complete_rates(const Model& model, AssemblyWorkspace& ws,
                              const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::VectorXd> qd,
                              std::span<const bool> fixed) {
  AssemblyResult r;
  if (!select_free(model, ws, fixed, r)) return r;
  model.constraint_jacobian(q.data(), ws.A.data());
  if (!ws.free.empty()) {
    if (!factor_free_block(ws)) {
      r.reason = "singular posture: the constraints do not fix the free rates here";
      return r;
    }
    for (std::size_t j = 0; j < ws.free.size(); ++j) qd[ws.free[j]] = 0;
    ws.phi.noalias() = ws.A * qd;  // A_fixed q'_fixed
    ws.step = ws.lu.solve(-ws.phi);
    for (std::size_t j = 0; j < ws.free.size(); ++j) qd[ws.free[j]] = ws.step[static_cast<Eigen::Index>(j)];
  }
  ws.phi.noalias() = ws.A * qd;
  measure(ws, r);
  r.ok = r.residual <= 1e-9 * (1 + qd.cwiseAbs().maxCoeff());
  if (!r.ok) r.reason = "the given rates are inconsistent";
  return r;
}

}  // namespace mechgen::runtime
