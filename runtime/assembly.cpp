#include "runtime/assembly.hpp"

#include <algorithm>
#include <cmath>

namespace mechgen::runtime {

AssemblyWorkspace::AssemblyWorkspace(const Model& model)
    : A(model.n_constraints(), model.n_coordinates()),
      phi(model.n_constraints()),
      bias(model.n_constraints()),
      A_free(model.n_constraints(), model.n_constraints()),
      rhs(model.n_constraints()),
      step(model.n_constraints()),
      start(model.n_coordinates()),
      lu(model.n_constraints()) {
  const auto n = static_cast<std::size_t>(model.n_coordinates());
  free.reserve(n);
  held.reserve(n);
  released.reserve(n);
}

namespace {

// What a solve is about, for the reasons it gives.
struct Level {
  const char* values;  // "coordinates", "rates", "accelerations"
  const char* whole;   // "posture", "motion", "accelerations"
};
constexpr Level positions{"coordinates", "posture"};
constexpr Level rates{"rates", "motion"};
constexpr Level accelerations{"accelerations", "acceleration"};

double max_abs(const Eigen::Ref<const Eigen::VectorXd>& v) {
  return v.size() == 0 ? 0.0 : v.cwiseAbs().maxCoeff();
}

// ws.free <- the unfixed coordinates, ws.held <- the fixed ones. false (with r filled) when the
// fixed ones leave more unknowns than constraints.
bool partition(const Model& model, AssemblyWorkspace& ws, std::span<const bool> fixed, const Level& level,
               AssemblyResult& r) {
  ws.free.clear();
  ws.held.clear();
  for (int k = 0; k < model.n_coordinates(); ++k)
    (fixed[static_cast<std::size_t>(k)] ? ws.held : ws.free).push_back(k);
  const int nf = static_cast<int>(ws.free.size());
  if (nf > model.n_constraints()) {
    r.status = AssemblyStatus::underdetermined;
    r.reason = std::string("the given ") + level.values + " do not determine the " + level.whole + ": " +
               std::to_string(nf) + " left free for " + std::to_string(model.n_constraints()) +
               " constraint" + (model.n_constraints() == 1 ? "" : "s");
    return false;
  }
  return true;
}

// Combinations of ws.released.size() positions out of `n` (in lexicographic order).
void first_combination(AssemblyWorkspace& ws, int count) {
  ws.released.resize(static_cast<std::size_t>(count));  // within capacity: no allocation
  for (int i = 0; i < count; ++i) ws.released[static_cast<std::size_t>(i)] = i;
}
bool next_combination(AssemblyWorkspace& ws, int n) {
  const int k = static_cast<int>(ws.released.size());
  int i = k - 1;
  while (i >= 0 && ws.released[static_cast<std::size_t>(i)] == n - k + i) --i;
  if (i < 0) return false;
  ++ws.released[static_cast<std::size_t>(i)];
  for (int j = i + 1; j < k; ++j)
    ws.released[static_cast<std::size_t>(j)] = ws.released[static_cast<std::size_t>(j - 1)] + 1;
  return true;
}
// ws.free <- the first `base` entries (the unfixed ones) and the released held ones.
void add_released(AssemblyWorkspace& ws, std::size_t base) {
  ws.free.resize(base);
  for (int p : ws.released) ws.free.push_back(ws.held[static_cast<std::size_t>(p)]);
}
void restore_released(AssemblyWorkspace& ws, Eigen::Ref<Eigen::VectorXd> x) {
  for (int p : ws.released) {
    const int k = ws.held[static_cast<std::size_t>(p)];
    x[k] = ws.start[k];
  }
}

void measure(AssemblyWorkspace& ws, AssemblyResult& r) {
  r.residual = 0;
  r.worst_constraint = ws.phi.size() > 0 ? 0 : -1;
  for (int i = 0; i < ws.phi.size(); ++i)
    if (!(std::abs(ws.phi[i]) <= r.residual)) {  // also catches NaN
      r.residual = std::abs(ws.phi[i]);
      r.worst_constraint = i;
    }
}

// A_free from ws.A, factorised; false when singular (relative pivot below 1e-12).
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

void fail(AssemblyResult& r, AssemblyStatus status, std::string reason) {
  r.ok = false;
  r.status = status;
  r.reason = std::move(reason);
}
void succeed(AssemblyResult& r) {
  r.ok = true;
  r.status = AssemblyStatus::ok;
  r.reason.clear();
}

// Newton's method over ws.free (as many as constraints), the others held.
void newton(const Model& model, AssemblyWorkspace& ws, Eigen::Ref<Eigen::VectorXd> q, double tolerance,
            int max_iterations, AssemblyResult& r) {
  for (r.iterations = 0;; ++r.iterations) {
    model.constraint_system(q.data(), ws.phi.data(), ws.A.data());
    measure(ws, r);
    if (!std::isfinite(r.residual))
      return fail(r, AssemblyStatus::not_finite, "the constraints are not finite at this posture");
    if (!factor_free_block(ws))
      return fail(r, AssemblyStatus::singular,
                  "singular posture: the constraints do not fix the free coordinates here");
    ws.rhs = -ws.phi;
    ws.step = ws.lu.solve(ws.rhs);
    const double step = max_abs(ws.step);
    // Converged: the constraints hold and the next correction is negligible. Near a singular
    // root the residual gets small while the steps stay large (linear convergence).
    if (r.residual <= tolerance && step <= 1e-10 * (1 + max_abs(q))) {
      // One more step costs nothing and, converging quadratically, leaves q at rounding level
      // (the tolerance alone would admit errors of |A_free^-1| tolerance).
      for (std::size_t j = 0; j < ws.free.size(); ++j) q[ws.free[j]] += ws.step[static_cast<Eigen::Index>(j)];
      model.constraints(q.data(), ws.phi.data());
      measure(ws, r);
      ++r.iterations;
      if (r.residual <= tolerance) return succeed(r);
      continue;  // (rounding made it worse than the tolerance: go on from here)
    }
    if (r.iterations >= max_iterations) {
      if (r.residual <= tolerance)
        return fail(r, AssemblyStatus::singular,
                    "singular posture: Newton's method converges only linearly here (the free "
                    "coordinates are not determined to first order)");
      return fail(r, AssemblyStatus::not_converged,
                  "Newton's method did not converge in " + std::to_string(max_iterations) +
                      " iterations (the given coordinates may be out of reach)");
    }
    for (std::size_t j = 0; j < ws.free.size(); ++j) q[ws.free[j]] += ws.step[static_cast<Eigen::Index>(j)];
  }
}

void inconsistent(AssemblyResult& r, const Level& level) {
  fail(r, AssemblyStatus::inconsistent, std::string("the given ") + level.values + " are inconsistent");
}

// The linear levels: A x + bias = 0 for the free entries of x, at ws.A and ws.bias.
AssemblyResult solve_linear(const Model& model, AssemblyWorkspace& ws, Eigen::Ref<Eigen::VectorXd> x,
                            std::span<const bool> fixed, double consistency, const Level& level) {
  AssemblyResult r;
  if (!partition(model, ws, fixed, level, r)) return r;
  const std::size_t base = ws.free.size();
  const int missing = model.n_constraints() - static_cast<int>(base);
  ws.start = x;
  ws.released.clear();
  bool factored = missing == 0 ? factor_free_block(ws) : false;
  if (missing > 0 && base > 0) {  // over-determined: release held entries until square
    first_combination(ws, missing);
    do {
      add_released(ws, base);
      factored = factor_free_block(ws);
    } while (!factored && next_combination(ws, static_cast<int>(ws.held.size())));
  } else if (missing > 0) {
    factored = true;  // nothing free: only the check
    ws.free.clear();
  }
  if (!factored) {
    fail(r, AssemblyStatus::singular,
         std::string("singular posture: the constraints do not fix the free ") + level.values + " here");
    return r;
  }
  if (!ws.free.empty()) {
    for (int k : ws.free) x[k] = 0;
    ws.rhs.noalias() = ws.A * x;
    ws.rhs += ws.bias;
    ws.rhs = -ws.rhs;
    ws.step = ws.lu.solve(ws.rhs);
    for (std::size_t j = 0; j < ws.free.size(); ++j) x[ws.free[j]] = ws.step[static_cast<Eigen::Index>(j)];
    restore_released(ws, x);
  }
  ws.phi.noalias() = ws.A * x;
  ws.phi += ws.bias;
  measure(ws, r);
  if (missing > 0 && !(r.residual <= consistency * (1 + max_abs(x) + max_abs(ws.bias)))) {
    inconsistent(r, level);
    return r;
  }
  succeed(r);
  return r;
}

}  // namespace

AssemblyResult assemble(const Model& model, AssemblyWorkspace& ws, Eigen::Ref<Eigen::VectorXd> q,
                        std::span<const bool> fixed, double tolerance, int max_iterations,
                        double consistency) {
  AssemblyResult r;
  if (!partition(model, ws, fixed, positions, r)) return r;
  const std::size_t base = ws.free.size();
  const int missing = model.n_constraints() - static_cast<int>(base);
  if (missing == 0) {
    if (base == 0) {  // no constraints, nothing free
      succeed(r);
      return r;
    }
    newton(model, ws, q, tolerance, max_iterations, r);
    return r;
  }
  // Over-determined: solve with some held coordinates released, then put them back and check.
  ws.start = q;
  ws.released.clear();
  if (base > 0) {
    AssemblyResult first_failure;
    bool solved = false;
    first_combination(ws, missing);
    do {
      q = ws.start;
      add_released(ws, base);
      newton(model, ws, q, tolerance, max_iterations, r);
      if (r.ok) {
        solved = true;
        break;
      }
      if (first_failure.reason.empty()) first_failure = r;
    } while (next_combination(ws, static_cast<int>(ws.held.size())));
    if (!solved) {
      q = ws.start;
      return first_failure;
    }
    restore_released(ws, q);
  }
  model.constraints(q.data(), ws.phi.data());
  measure(ws, r);
  if (!std::isfinite(r.residual))
    fail(r, AssemblyStatus::not_finite, "the constraints are not finite at this posture");
  else if (r.residual > consistency)
    inconsistent(r, positions);
  else
    succeed(r);
  return r;
}

AssemblyResult complete_rates(const Model& model, AssemblyWorkspace& ws,
                              const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::VectorXd> qd,
                              std::span<const bool> fixed, double consistency) {
  model.constraint_jacobian(q.data(), ws.A.data());
  ws.bias.setZero();
  return solve_linear(model, ws, qd, fixed, consistency, rates);
}

AssemblyResult complete_accelerations(const Model& model, AssemblyWorkspace& ws,
                                      const Eigen::Ref<const Eigen::VectorXd>& q,
                                      const Eigen::Ref<const Eigen::VectorXd>& qd,
                                      Eigen::Ref<Eigen::VectorXd> qdd, std::span<const bool> fixed,
                                      double consistency) {
  model.constraint_jacobian(q.data(), ws.A.data());
  model.constraint_bias(q.data(), qd.data(), ws.bias.data());
  return solve_linear(model, ws, qdd, fixed, consistency, accelerations);
}

}  // namespace mechgen::runtime
