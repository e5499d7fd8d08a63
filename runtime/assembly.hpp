// assembly.hpp — closing the loops: positions, rates and accelerations that satisfy the
// constraints phi(q) = 0, A q' = 0, A q'' + b = 0 (docs/method.md §1.6; the paper has no position level).
//
// The caller holds some coordinates ("fixed"); the others ("free") are solved for.
//   * exactly n_constraints free: the square case.
//       positions:      continuation from a start posture (the model's assembly_guess, or one the
//                       caller gives: the previous state), in the start's assembly mode. First the
//                       loops are closed at the start's own fixed values (Newton's method,
//                       A_free(q) dq_free = -phi(q)); then the fixed values move along the straight
//                       line to the requested ones, each step predicted along the tangent
//                       (A_free dq_free = -A_fixed dq_fixed) and corrected by Newton; no
//                       coordinate moves by more than 0.25 (rad or m) in a step. A step is
//                       accepted when Newton converges within a few iterations, corrects the
//                       prediction by less than the step moved, and every loop's mode is the
//                       start's; otherwise it is halved. A loop is a block of A_free: the rows
//                       coupled through the free coordinates they share (a connected component;
//                       the five-bar's two legs, the Delta's three rods), and its mode the sign of
//                       that block's determinant (which way the loop closes, a branch invariant
//                       away from singular postures). One sign for the whole of A_free would miss
//                       two loops changing mode in the same step (the product keeps its sign).
//                       Below a minimum step the request is refused: the path meets a singular
//                       posture (named, where, and the loops whose mode changed there), or the
//                       request is out of reach (how far short).
//                       Angles stay on the start's turn: the path is continuous.
//       rates:          A_free q'_free = -A_fixed q'_fixed;
//       accelerations:  A_free q''_free = -(b + A_fixed q''_fixed).
//     Converged when max |phi| <= tolerance and the next Newton step is negligible; a root where
//     Newton only converges linearly (the step stays large) is a singular posture.
//   * more than n_constraints free: the fixed set does not determine them — reported.
//   * fewer free (over-determined): some fixed coordinates are released until the square case is
//     nonsingular, it is solved, the fixed values are put back and the constraints are checked
//     against `consistency` (positions: absolute; rates, accelerations: relative to the largest
//     entry). All fixed (none free) is the plain check.
// A singular A_free (relative LU pivot below 1e-12) is reported, never guessed around.
//
// Every function here is allocation-free on its success path (the workspace holds every buffer);
// only the failure reasons build strings.
#pragma once

#include "runtime/dynamics.hpp"
#include "runtime/model.hpp"

#include <Eigen/Core>
#include <Eigen/LU>

#include <span>
#include <string>
#include <vector>

namespace mechgen::runtime {

struct AssemblyWorkspace {
  explicit AssemblyWorkspace(const Model& model);
  RowMatrix A;             // n_constraints x n_coordinates
  Eigen::VectorXd phi;     // n_constraints: phi, or the rate / acceleration residual
  Eigen::VectorXd bias;    // n_constraints: b(q, q')
  Eigen::MatrixXd A_free;  // n_constraints x n_constraints
  Eigen::VectorXd rhs;     // n_constraints
  Eigen::VectorXd step;    // n_constraints
  Eigen::VectorXd start;   // n_coordinates: the caller's values, kept while trying
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  std::vector<int> free;      // indices of the free coordinates (capacity n_coordinates)
  std::vector<int> held;      // indices of the fixed ones (capacity n_coordinates)
  std::vector<int> released;  // positions in `held` released in the over-determined case
  // Continuation (square case): the path's start, the request, the last posture reached, the
  // trial step's posture, d q_free / d s along the path (s: 0 at the start, 1 at the request).
  Eigen::VectorXd guess;     // n_coordinates: the model's assembly_guess
  Eigen::VectorXd origin, target, reached, trial;  // n_coordinates
  Eigen::VectorXd tangent;   // n_constraints
  // The loops (see the header) of the current free set: loop_rows / loop_columns list the rows
  // and the positions in `free` of each loop in turn, loop_end[L] where loop L's entries end.
  // `pattern` (n_constraints x n_coordinates, row-major) marks the entries of A that are not
  // structurally zero (nonzero at the guess or at two other postures).
  std::vector<char> pattern;
  std::vector<int> row_loop;                 // n_constraints: the loop of each row
  std::vector<int> loop_rows, loop_columns;  // n_constraints each
  std::vector<int> loop_end;                 // one per loop
  std::vector<int> modes, trial_modes;       // one sign per loop: the start's, a trial step's
  std::vector<char> changed;                 // per loop: its mode changed in the last rejected step
  // Each loop's block and its factorisation, by the block's size (1 ... n_constraints): loops of
  // one size share them in turn, so that no factorisation allocates.
  std::vector<Eigen::MatrixXd> loop_block;
  std::vector<Eigen::PartialPivLU<Eigen::MatrixXd>> loop_lu;

 private:
  void find_pattern(const Model& model);
};

enum class AssemblyStatus {
  ok,
  underdetermined,  // more free coordinates than constraints
  inconsistent,     // over-determined and the fixed values violate a constraint
  singular,         // A_free singular at the solution (or at every start tried)
  not_converged,    // Newton's method did not converge
  not_finite,       // the constraints are not finite
  out_of_reach,     // the continuation stops short of the request and Newton finds no posture there
};

struct AssemblyResult {
  bool ok = false;
  AssemblyStatus status = AssemblyStatus::not_converged;
  int iterations = 0;      // Newton iterations (positions only)
  double residual = 0;     // max |phi| (or |A q' |, |A q'' + b|) at the returned values
  int worst_constraint = -1;  // the row of that maximum (-1 without constraints)
  std::string reason;      // why not ok (empty when ok)
};

// Solves phi(q) = 0 for the coordinates whose `fixed` entry is false, their fixed values taken
// from q, in the mode of `from` (a posture where the loops close, or nearly: a guess, the
// previous state), reached from it by continuation; `from` may be q itself. q's free entries are
// ignored on entry. On failure q holds the last posture the path reached (the start's when the
// start does not close). Over-determined: no continuation, Newton from `from`'s free values.
AssemblyResult assemble_from(const Model& model, AssemblyWorkspace& ws, Eigen::Ref<Eigen::VectorXd> q,
                             std::span<const bool> fixed, const Eigen::Ref<const Eigen::VectorXd>& from,
                             double tolerance = 1e-13, int max_iterations = 50, double consistency = 1e-9);

// The same from the model's assembly_guess: the description's mode.
AssemblyResult assemble(const Model& model, AssemblyWorkspace& ws, Eigen::Ref<Eigen::VectorXd> q,
                        std::span<const bool> fixed, double tolerance = 1e-13, int max_iterations = 50,
                        double consistency = 1e-9);

// Completes q' at a consistent q: the free rates from the fixed ones (A q' = 0).
AssemblyResult complete_rates(const Model& model, AssemblyWorkspace& ws,
                              const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::VectorXd> qd,
                              std::span<const bool> fixed, double consistency = 1e-9);

// Completes q'' at a consistent (q, q'): the free accelerations from the fixed ones (A q'' + b = 0).
AssemblyResult complete_accelerations(const Model& model, AssemblyWorkspace& ws,
                                      const Eigen::Ref<const Eigen::VectorXd>& q,
                                      const Eigen::Ref<const Eigen::VectorXd>& qd,
                                      Eigen::Ref<Eigen::VectorXd> qdd, std::span<const bool> fixed,
                                      double consistency = 1e-9);

}  // namespace mechgen::runtime
