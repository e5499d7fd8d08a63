// reactions.hpp — the constraint forces of a closed chain: the multipliers lambda of
//
//   M(q) q'' + v(q, q') + g(q) = E u + A(q)^T lambda,      A q'' + b = 0       (docs/method.md §1.6)
//
// with M, v, g the stacked joint-space model, E the actuators' selection matrix and A = dphi/dq.
// One multiplier per row of phi, in the order of Model::constraint_names(). A^T lambda is the
// generalized force the constraints exert; for a coupling [a, b] (phi = r_a - r_b) the rows of
// lambda are the ground-frame components of the force that b's subsystem exerts on a's at the
// point (and -lambda on b's); for a distance (phi = |r_a - r_b|^2 - l^2) the force on a is
// 2 lambda (r_a - r_b); for a free-form row, lambda times that row of A is its generalized force.
//
// lambda solves A^T lambda = r, r = M q'' + v + g - E u, by a column-pivoting Householder QR of
// A^T (as well conditioned as A itself, unlike a factorisation of A A^T). When (q'', u) satisfy
// the model, C^T r = 0 and r lies in the range of A^T, so the solution is exact; otherwise it is
// the least-squares one. A singular posture that loses A's row rank (the QR's smallest pivot
// below kConstraintRcond of its largest) has no unique lambda: SingularPosture is thrown.
//
// Like dynamics.hpp, a ReactionWorkspace is built once for a model; the functions never allocate.
#pragma once

#include "runtime/dynamics.hpp"
#include "runtime/model.hpp"

#include <Eigen/Core>
#include <Eigen/QR>

namespace mechgen::runtime {

struct ReactionWorkspace {
  explicit ReactionWorkspace(const Model& model);

  Workspace dynamics;             // the reduced model: forward_reactions and inverse_reactions
  RowMatrix M;                    // M  (n_coordinates x n_coordinates)
  Eigen::VectorXd v;              // v  (n_coordinates)
  Eigen::VectorXd g;              // g  (n_coordinates)
  RowMatrix A;                    // A  (n_constraints x n_coordinates)
  Eigen::VectorXd qdd;            // q'' (n_coordinates): inverse_reactions' C q#'' + D
  Eigen::VectorXd residual;       // r = M q'' + v + g - E u, then Q^T r (n_coordinates)
  Eigen::VectorXd solution;       // R^-1 (Q^T r)(0:n_constraints), before the pivoting
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> At_qr;  // of A^T (n_coordinates x n_constraints)
};

// lambda at (q, q', q'', u), q'' of every coordinate. Throws SingularPosture when A loses its row
// rank at q, std::invalid_argument on a size mismatch. Empty lambda without constraints.
void constraint_multipliers(const Model& model, ReactionWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& qd,
                            const Eigen::Ref<const Eigen::VectorXd>& qdd,
                            const Eigen::Ref<const Eigen::VectorXd>& u, Eigen::Ref<Eigen::VectorXd> lambda);

// Forward dynamics and lambda together: q'' from (q, q', u), then lambda. Returns false (qdd and
// lambda unspecified) where forward_dynamics does; throws as constraint_multipliers.
[[nodiscard]] bool forward_reactions(const Model& model, ReactionWorkspace& ws,
                                     const Eigen::Ref<const Eigen::VectorXd>& q,
                                     const Eigen::Ref<const Eigen::VectorXd>& qd,
                                     const Eigen::Ref<const Eigen::VectorXd>& u, Eigen::Ref<Eigen::VectorXd> qdd,
                                     Eigen::Ref<Eigen::VectorXd> lambda);

// Inverse dynamics and lambda together: u from (q, q', q#''), q'' = C q#'' + D, then lambda.
// Returns false (u and lambda unspecified) where inverse_dynamics does; throws as above. With
// fewer actuators than independent coordinates u is a least-squares one, and so is lambda.
[[nodiscard]] bool inverse_reactions(const Model& model, ReactionWorkspace& ws,
                                     const Eigen::Ref<const Eigen::VectorXd>& q,
                                     const Eigen::Ref<const Eigen::VectorXd>& qd,
                                     const Eigen::Ref<const Eigen::VectorXd>& qdd_independent,
                                     Eigen::Ref<Eigen::VectorXd> u, Eigen::Ref<Eigen::VectorXd> lambda);

}  // namespace mechgen::runtime
