#include "runtime/assembly.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mechgen::runtime {

AssemblyWorkspace::AssemblyWorkspace(const Model& model)
    : A(model.n_constraints(), model.n_coordinates()),
      phi(model.n_constraints()),
      bias(model.n_constraints()),
      A_free(model.n_constraints(), model.n_constraints()),
      rhs(model.n_constraints()),
      step(model.n_constraints()),
      start(model.n_coordinates()),
      lu(model.n_constraints()),
      guess(model.n_coordinates()),
      origin(model.n_coordinates()),
      target(model.n_coordinates()),
      reached(model.n_coordinates()),
      trial(model.n_coordinates()),
      tangent(model.n_constraints()) {
  for (Eigen::Index k = 0; k < guess.size(); ++k) guess[k] = model.assembly_guess()[static_cast<std::size_t>(k)];
  const auto n = static_cast<std::size_t>(model.n_coordinates());
  const auto nc = static_cast<std::size_t>(model.n_constraints());
  free.reserve(n);
  held.reserve(n);
  released.reserve(n);
  for (auto* v : {&row_loop, &loop_rows, &loop_columns, &loop_end, &modes, &trial_modes}) v->reserve(nc);
  changed.reserve(nc);
  for (Eigen::Index k = 0; k <= model.n_constraints(); ++k) {
    loop_block.emplace_back(k, k);
    loop_lu.emplace_back(k);
  }
  find_pattern(model);
}

// An entry of A that is zero at three unrelated postures is structurally zero (the kernels write
// an exact 0 there): the guess, and the guess moved by two sets of uneven offsets.
void AssemblyWorkspace::find_pattern(const Model& model) {
  const int nc = model.n_constraints(), nq = model.n_coordinates();
  pattern.assign(static_cast<std::size_t>(nc) * static_cast<std::size_t>(nq), 0);
  for (double scale : {0.0, 0.37, -0.61}) {
    for (int k = 0; k < nq; ++k) trial[k] = guess[k] + scale * (1 + 0.29 * k);
    model.constraint_jacobian(trial.data(), A.data());
    for (int i = 0; i < nc; ++i)
      for (int k = 0; k < nq; ++k)
        if (A(i, k) != 0) pattern[static_cast<std::size_t>(i * nq + k)] = 1;  // (NaN too)
  }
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

// How Newton's method ended; the reasons are only put into words by `explain` (a halved
// continuation step must not build strings).
enum class NewtonEnd { converged, not_finite, singular_block, linear, not_converged };

// Newton's method over ws.free (as many as constraints), the others held. Adds its iterations to
// r.iterations; leaves ws.A and ws.lu at the last iterate before the final step.
// `polish` false: done as soon as the residual is within the tolerance (a posture that is closed
// already costs one evaluation).
NewtonEnd newton_steps(const Model& model, AssemblyWorkspace& ws, Eigen::Ref<Eigen::VectorXd> q,
                       double tolerance, int max_iterations, AssemblyResult& r, bool polish = true) {
  for (int it = 0;; ++it, ++r.iterations) {
    model.constraint_system(q.data(), ws.phi.data(), ws.A.data());
    measure(ws, r);
    if (!std::isfinite(r.residual)) return NewtonEnd::not_finite;
    if (!factor_free_block(ws)) return NewtonEnd::singular_block;
    if (!polish && r.residual <= tolerance) return NewtonEnd::converged;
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
      if (r.residual <= tolerance) return NewtonEnd::converged;
      continue;  // (rounding made it worse than the tolerance: go on from here)
    }
    if (it >= max_iterations) return r.residual <= tolerance ? NewtonEnd::linear : NewtonEnd::not_converged;
    for (std::size_t j = 0; j < ws.free.size(); ++j) q[ws.free[j]] += ws.step[static_cast<Eigen::Index>(j)];
  }
}

void explain(NewtonEnd end, int max_iterations, AssemblyResult& r) {
  switch (end) {
    case NewtonEnd::converged:
      return succeed(r);
    case NewtonEnd::not_finite:
      return fail(r, AssemblyStatus::not_finite, "the constraints are not finite at this posture");
    case NewtonEnd::singular_block:
      return fail(r, AssemblyStatus::singular,
                  "singular posture: the constraints do not fix the free coordinates here");
    case NewtonEnd::linear:
      return fail(r, AssemblyStatus::singular,
                  "singular posture: Newton's method converges only linearly here (the free "
                  "coordinates are not determined to first order)");
    case NewtonEnd::not_converged:
      return fail(r, AssemblyStatus::not_converged,
                  "Newton's method did not converge in " + std::to_string(max_iterations) +
                      " iterations (the given coordinates may be out of reach)");
  }
}

void newton(const Model& model, AssemblyWorkspace& ws, Eigen::Ref<Eigen::VectorXd> q, double tolerance,
            int max_iterations, AssemblyResult& r) {
  r.iterations = 0;
  explain(newton_steps(model, ws, q, tolerance, max_iterations, r), max_iterations, r);
}


// ---- continuation (the square case) --------------------------------------------------------

// Newton iterations a step may take before it is halved (from the tangent's prediction a step
// converges in two to four), and the smallest step, as a fraction of the path.
// kMaxMove: the most any coordinate moves in one step (radians or metres: well below a turn).
constexpr int kStepIterations = 6;
constexpr double kMinStep = 1e-6;
constexpr double kMaxMove = 0.25;

// ---- the loops: blocks of A_free and their modes -------------------------------------------

int root_row(const AssemblyWorkspace& ws, int i) {
  while (ws.row_loop[static_cast<std::size_t>(i)] != i) i = ws.row_loop[static_cast<std::size_t>(i)];
  return i;
}

// Every row and free column in one loop: when the structure does not split into square blocks
// (a structurally singular A_free, which the factorisation then refuses).
void one_loop(AssemblyWorkspace& ws) {
  const int n = static_cast<int>(ws.free.size());
  ws.loop_rows.clear();
  ws.loop_columns.clear();
  for (int i = 0; i < n; ++i) {
    ws.loop_rows.push_back(i);
    ws.loop_columns.push_back(i);
  }
  ws.loop_end.assign(1, n);
}

// The loops of the current free set (square case): rows joined when they share a free
// coordinate (union-find on ws.row_loop), then each loop's rows and columns listed in turn.
void find_loops(const Model& model, AssemblyWorkspace& ws) {
  const int nc = model.n_constraints(), nq = model.n_coordinates();
  const auto entry = [&](int i, int k) { return ws.pattern[static_cast<std::size_t>(i * nq + k)] != 0; };
  ws.row_loop.resize(static_cast<std::size_t>(nc));
  for (int i = 0; i < nc; ++i) ws.row_loop[static_cast<std::size_t>(i)] = i;
  for (int k : ws.free) {
    int first = -1;
    for (int i = 0; i < nc; ++i) {
      if (!entry(i, k)) continue;
      const int root = root_row(ws, i);
      if (first < 0) first = root;
      else ws.row_loop[static_cast<std::size_t>(root)] = first;
    }
  }
  ws.loop_rows.clear();
  ws.loop_columns.clear();
  ws.loop_end.clear();
  for (int r = 0; r < nc; ++r) {  // the loops in the order of their first rows
    if (root_row(ws, r) != r) continue;
    for (int i = 0; i < nc; ++i)
      if (root_row(ws, i) == r) ws.loop_rows.push_back(i);
    for (std::size_t j = 0; j < ws.free.size(); ++j)
      for (int i = 0; i < nc; ++i)
        if (entry(i, ws.free[j]) && root_row(ws, i) == r) {
          ws.loop_columns.push_back(static_cast<int>(j));
          break;
        }
    if (ws.loop_rows.size() != ws.loop_columns.size()) return one_loop(ws);
    ws.loop_end.push_back(static_cast<int>(ws.loop_rows.size()));
  }
  if (ws.loop_columns.size() != ws.free.size()) one_loop(ws);
}

// signs[L] <- the sign of loop L's block of A_free (at ws.A): which way the loop closes.
void loop_modes(AssemblyWorkspace& ws, std::vector<int>& signs) {
  signs.resize(ws.loop_end.size());  // within capacity
  int begin = 0;
  for (std::size_t L = 0; L < ws.loop_end.size(); ++L) {
    const int end = ws.loop_end[L], size = end - begin;
    Eigen::MatrixXd& block = ws.loop_block[static_cast<std::size_t>(size)];
    for (int a = 0; a < size; ++a)
      for (int b = 0; b < size; ++b)
        block(a, b) = ws.A(ws.loop_rows[static_cast<std::size_t>(begin + a)],
                           ws.free[static_cast<std::size_t>(ws.loop_columns[static_cast<std::size_t>(begin + b)])]);
    auto& lu = ws.loop_lu[static_cast<std::size_t>(size)];
    lu.compute(block);
    const double det = lu.determinant();
    signs[L] = det > 0 ? 1 : (det < 0 ? -1 : 0);
    begin = end;
  }
}

// Every loop in the start's mode at the trial step (ws.A); otherwise ws.changed marks the loops
// that changed.
bool same_modes(AssemblyWorkspace& ws) {
  loop_modes(ws, ws.trial_modes);
  bool same = true;
  for (std::size_t L = 0; L < ws.modes.size(); ++L) same = same && ws.trial_modes[L] == ws.modes[L];
  if (!same) {
    ws.changed.resize(ws.modes.size());
    for (std::size_t L = 0; L < ws.modes.size(); ++L) ws.changed[L] = ws.trial_modes[L] != ws.modes[L];
  }
  return same;
}

// ws.tangent <- d q_free / d s at the last factorisation: A_free dq_free = -A_fixed dq_fixed.
void update_tangent(AssemblyWorkspace& ws) {
  for (Eigen::Index i = 0; i < ws.A.rows(); ++i) {
    double sum = 0;
    for (int k : ws.held) sum += ws.A(i, k) * (ws.target[k] - ws.origin[k]);
    ws.rhs[i] = -sum;
  }
  ws.tangent = ws.lu.solve(ws.rhs);
}

// ws.trial <- the posture at s on the path, predicted from ws.reached (at s_reached).
void predict(AssemblyWorkspace& ws, double s_reached, double s) {
  ws.trial = ws.reached;
  for (int k : ws.held) ws.trial[k] = s >= 1 ? ws.target[k] : ws.origin[k] + s * (ws.target[k] - ws.origin[k]);
  for (std::size_t j = 0; j < ws.free.size(); ++j)
    ws.trial[ws.free[j]] += (s - s_reached) * ws.tangent[static_cast<Eigen::Index>(j)];
}

// Newton moved the prediction (ws.start) by no more than the step itself moved (ws.start from
// ws.reached): a step whose correction is larger may have jumped to another branch, or to the
// same one a turn away.
bool corrected_within_step(const AssemblyWorkspace& ws) {
  double moved = 0, corrected = 0;
  for (Eigen::Index k = 0; k < ws.trial.size(); ++k) {
    moved = std::max(moved, std::abs(ws.start[k] - ws.reached[k]));
    corrected = std::max(corrected, std::abs(ws.trial[k] - ws.start[k]));
  }
  return corrected <= moved + 1e-10 * (1 + max_abs(ws.trial));  // (and rounding)
}

std::string number_text(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", x);
  return text;
}

// "th1 = 0.5, th2 = 1": the fixed coordinates of x.
std::string fixed_text(const Model& model, const AssemblyWorkspace& ws, const Eigen::VectorXd& x) {
  std::string text;
  for (int k : ws.held) {
    if (!text.empty()) text += ", ";
    text += std::string(model.coordinate_names()[static_cast<std::size_t>(k)]) + " = " + number_text(x[k]);
  }
  return text;
}

// ", where loop (ph, s) changes mode" / ", where loops (a, b) and (c, d) change mode": the loops
// ws.changed marks, each by its free coordinates; "" when none does.
std::string changed_loops_text(const Model& model, const AssemblyWorkspace& ws) {
  std::string loops;
  int count = 0, begin = 0;
  for (std::size_t L = 0; L < ws.changed.size(); begin = ws.loop_end[L], ++L) {
    if (!ws.changed[L]) continue;
    if (count++ > 0) loops += " and ";
    loops += "(";
    for (int j = begin; j < ws.loop_end[L]; ++j) {
      if (j > begin) loops += ", ";
      const int column = ws.free[static_cast<std::size_t>(ws.loop_columns[static_cast<std::size_t>(j)])];
      loops += model.coordinate_names()[static_cast<std::size_t>(column)];
    }
    loops += ")";
  }
  if (count == 0) return "";
  return (count == 1 ? ", where loop " : ", where loops ") + loops + (count == 1 ? " changes mode" : " change mode");
}

// The path stopped at ws.reached (at s): a singular posture when Newton finds a posture at the
// request, out of reach otherwise. q <- ws.reached.
void refuse(const Model& model, AssemblyWorkspace& ws, Eigen::Ref<Eigen::VectorXd> q, double s,
            double tolerance, int max_iterations, AssemblyResult& r) {
  ws.trial = ws.reached;
  double short_by = 0;
  for (int k : ws.held) {
    ws.trial[k] = ws.target[k];
    short_by = std::max(short_by, std::abs(ws.target[k] - ws.reached[k]));
  }
  // Newton at the request from where the path stopped, then from the start (next to a singular
  // posture the first may not converge although the request has postures).
  AssemblyResult probe;
  bool exists = newton_steps(model, ws, ws.trial, tolerance, max_iterations, probe) == NewtonEnd::converged;
  if (!exists) {
    ws.trial = ws.origin;
    for (int k : ws.held) ws.trial[k] = ws.target[k];
    exists = newton_steps(model, ws, ws.trial, tolerance, max_iterations, probe) == NewtonEnd::converged;
  }
  q = ws.reached;
  const std::string where = fixed_text(model, ws, ws.reached);
  if (exists) {
    std::string reason = "the path from the start meets a singular posture at " + where + " (";
    reason += number_text(100 * s) + "% of the way to " + fixed_text(model, ws, ws.target) + ")";
    reason += changed_loops_text(model, ws);
    fail(r, AssemblyStatus::singular,
         reason + ": the request lies beyond it (in another assembly mode, or across it); refused");
  }
  else
    fail(r, AssemblyStatus::out_of_reach,
         "out of reach: the loops close only up to " + where + " on the way to " + fixed_text(model, ws, ws.target) +
             " (" + number_text(short_by) + " short)");
}

// From ws.origin to the fixed values in q, keeping the start's mode (see the header).
void continuation(const Model& model, AssemblyWorkspace& ws, Eigen::Ref<Eigen::VectorXd> q, double tolerance,
                  int max_iterations, AssemblyResult& r) {
  ws.target = q;
  ws.reached = ws.origin;
  r.iterations = 0;
  const NewtonEnd start = newton_steps(model, ws, ws.reached, tolerance, max_iterations, r, false);
  if (start != NewtonEnd::converged) {
    explain(start, max_iterations, r);
    r.reason = "the start posture does not close: " + r.reason;
    q = ws.reached;
    return;
  }
  ws.origin = ws.reached;  // closed; its fixed values unchanged
  bool moves = false;
  for (int k : ws.held) moves = moves || ws.target[k] != ws.origin[k];
  if (!moves) {  // the request is the start: to rounding level, as a step would leave it
    explain(newton_steps(model, ws, ws.reached, tolerance, max_iterations, r), max_iterations, r);
    q = ws.reached;
    return;
  }
  loop_modes(ws, ws.modes);
  ws.changed.clear();
  update_tangent(ws);
  double path_speed = 0;  // the largest |d q_fixed / d s|
  for (int k : ws.held) path_speed = std::max(path_speed, std::abs(ws.target[k] - ws.origin[k]));
  for (double s = 0, h = 1; s < 1;) {
    // No coordinate moves by more than kMaxMove in one step: a longer step might converge on
    // the same branch a turn away, or beyond a gap in the reach (which det A_free cannot tell).
    h = std::min(h, kMaxMove / std::max(path_speed, max_abs(ws.tangent)));
    const double next = std::min(1.0, s + h);
    predict(ws, s, next);
    ws.start = ws.trial;  // the prediction
    const NewtonEnd end = newton_steps(model, ws, ws.trial, tolerance, kStepIterations, r);
    if (end == NewtonEnd::converged && same_modes(ws) && corrected_within_step(ws)) {
      ws.reached = ws.trial;
      s = next;
      h *= 2;
      ws.changed.clear();
      update_tangent(ws);
    } else if ((h *= 0.5) < kMinStep) {
      return refuse(model, ws, q, s, tolerance, max_iterations, r);
    }
  }
  q = ws.reached;
  succeed(r);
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

AssemblyResult assemble_from(const Model& model, AssemblyWorkspace& ws, Eigen::Ref<Eigen::VectorXd> q,
                             std::span<const bool> fixed, const Eigen::Ref<const Eigen::VectorXd>& from,
                             double tolerance, int max_iterations, double consistency) {
  AssemblyResult r;
  if (!partition(model, ws, fixed, positions, r)) return r;
  const std::size_t base = ws.free.size();
  const int missing = model.n_constraints() - static_cast<int>(base);
  if (missing == 0) {
    if (base == 0) {  // no constraints, nothing free
      succeed(r);
      return r;
    }
    ws.origin = from;  // before q changes: `from` may be q
    find_loops(model, ws);
    continuation(model, ws, q, tolerance, max_iterations, r);
    return r;
  }
  // Over-determined: solve with some held coordinates released, then put them back and check.
  for (int k : ws.free) q[k] = from[k];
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

AssemblyResult assemble(const Model& model, AssemblyWorkspace& ws, Eigen::Ref<Eigen::VectorXd> q,
                        std::span<const bool> fixed, double tolerance, int max_iterations,
                        double consistency) {
  return assemble_from(model, ws, q, fixed, ws.guess, tolerance, max_iterations, consistency);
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
