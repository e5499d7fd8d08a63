// dynamics.hpp — forward and inverse dynamics of a generated model, in reduced form.
//
// Equations (docs/method.md §1.6 and §1.7), with q all coordinates and q# = q[independent_indices]:
//
//   M#(q) q#'' + v#(q, q') + g#(q) = Q(q) u          reduced model (M# symmetric positive definite)
//   q'' = C(q) q#'' + D(q, q')                        all accelerations from the independent ones
//
// forward_dynamics:  given (q, q', u):   M# q#'' = Q u - v# - g#, solved by Cholesky (LLT);
//                                        then q'' = C q#'' + D.
// inverse_dynamics:  given (q, q', q#''): Q u = M# q#'' + v# + g#, solved for u by LU when Q is
//                                        square (as many actuators as independent coordinates);
//                                        otherwise in the least-squares sense, minimum-norm when
//                                        actuation is redundant (complete orthogonal decomposition).
//
// forward_dynamics_stacked: the same q'' from the joint-space stacked system (docs/method.md §1.7)
//                                        [C^T M; A] q'' = [Q u - C^T (v + g); -b],  Q = C^T E,
//                                        one n_coordinates-square LU solve (needs
//                                        n_independent + n_constraints = n_coordinates). The
//                                        paper's form; equal to the reduced one on the motion.
//
// For a serial mechanism C = I, D = 0 and Q = I; nothing here assumes it. q and q' always hold
// every coordinate (for closed chains they must satisfy the constraints: see assembly).
//
// Model and workspace apart (as in Pinocchio): a Workspace is built once for a model and holds
// every buffer and factorisation, so that the functions below never allocate.
#pragma once

#include "runtime/model.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/QR>

namespace mechgen::runtime {

// Row-major, like the kernels' outputs, so that a kernel writes straight into .data().
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct Workspace {
  explicit Workspace(const Model& model);

  // Filled by forward_dynamics and inverse_dynamics: the model at the last state they saw.
  RowMatrix Mr;                   // M#  (n_independent x n_independent)
  Eigen::VectorXd vr;             // v#  (n_independent)
  Eigen::VectorXd gr;             // g#  (n_independent)
  RowMatrix Q;                    // Q   (n_independent x n_actuators)
  RowMatrix C;                    // C   (n_coordinates x n_independent)
  Eigen::VectorXd D;              // D   (n_coordinates)
  Eigen::VectorXd qdd_independent;  // q#'' (n_independent); forward only
  Eigen::VectorXd effort;         // right-hand side: Q u - v# - g# (forward), M# q#'' + v# + g# (inverse)

  // Factorisations, sized once.
  Eigen::LLT<Eigen::MatrixXd> Mr_cholesky;
  bool Q_is_square;
  Eigen::PartialPivLU<Eigen::MatrixXd> Q_lu;                    // when Q_is_square
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> Q_cod;  // otherwise
  Eigen::VectorXd cod_rhs;        // scratch of the least-squares solve (n_independent)
  Eigen::VectorXd cod_solution;   // scratch of the least-squares solve (n_actuators)
};

// q'' (every coordinate) from (q, q', u). Returns false, leaving qdd unspecified, when M# is not
// positive definite at q. Throws std::invalid_argument when a size does not match the model.
[[nodiscard]] bool forward_dynamics(const Model& model, Workspace& ws,
                                    const Eigen::Ref<const Eigen::VectorXd>& q,
                                    const Eigen::Ref<const Eigen::VectorXd>& qd,
                                    const Eigen::Ref<const Eigen::VectorXd>& u,
                                    Eigen::Ref<Eigen::VectorXd> qdd);

// Buffers of forward_dynamics_stacked, sized once for a model. Throws std::invalid_argument when
// the model's stacked matrix cannot be square (n_independent + n_constraints != n_coordinates).
struct StackedWorkspace {
  explicit StackedWorkspace(const Model& model);

  // Filled by forward_dynamics_stacked: the joint-space model at the last state it saw.
  RowMatrix M;                    // M  (n_coordinates x n_coordinates)
  Eigen::VectorXd v;              // v  (n_coordinates)
  Eigen::VectorXd g;              // g  (n_coordinates)
  RowMatrix A;                    // A  (n_constraints x n_coordinates)
  Eigen::VectorXd b;              // b  (n_constraints)
  RowMatrix C;                    // C  (n_coordinates x n_independent)
  RowMatrix Q;                    // Q = C^T E (n_independent x n_actuators)
  Eigen::MatrixXd K;              // [C^T M; A]  (n_coordinates x n_coordinates)
  Eigen::VectorXd rhs;            // [Q u - C^T (v + g); -b]  (n_coordinates)
  Eigen::PartialPivLU<Eigen::MatrixXd> K_lu;
};

// q'' (every coordinate) from (q, q', u) through the stacked system. Returns false, leaving qdd
// unspecified, when [C^T M; A] is singular at q (M# not invertible, or A rank-deficient).
// Throws std::invalid_argument when a size does not match the model.
[[nodiscard]] bool forward_dynamics_stacked(const Model& model, StackedWorkspace& ws,
                                            const Eigen::Ref<const Eigen::VectorXd>& q,
                                            const Eigen::Ref<const Eigen::VectorXd>& qd,
                                            const Eigen::Ref<const Eigen::VectorXd>& u,
                                            Eigen::Ref<Eigen::VectorXd> qdd);

// u (actuator efforts) from (q, q', q#''). Returns false, leaving u unspecified, when Q is square
// and singular at q (an actuation singularity). Throws std::invalid_argument on a size mismatch.
[[nodiscard]] bool inverse_dynamics(const Model& model, Workspace& ws,
                                    const Eigen::Ref<const Eigen::VectorXd>& q,
                                    const Eigen::Ref<const Eigen::VectorXd>& qd,
                                    const Eigen::Ref<const Eigen::VectorXd>& qdd_independent,
                                    Eigen::Ref<Eigen::VectorXd> u);

}  // namespace mechgen::runtime
