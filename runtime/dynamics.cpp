#include "runtime/dynamics.hpp"
#include "runtime/detail/linear_algebra.hpp"

#include <utility>
#include <limits>
#include <stdexcept>
#include <string>

namespace mechgen::runtime {
namespace {

using detail::check_size;
using detail::reflect;

void check_workspace(const char* function, const Model& model, const Workspace& ws) {
  if (ws.Mr.rows() != model.n_independent() || ws.Q.cols() != model.n_actuators() ||
      ws.C.rows() != model.n_coordinates())
    throw std::invalid_argument(std::string(function) + ": workspace was built for another model");
}

// Fills ws.Mr, ws.vr, ws.gr and ws.Q at (q, q').
// M#, v#, g#, Q (and C, D) in one kernel call: one evaluation of the sines and cosines.
void evaluate_reduced_model(const Model& model, Workspace& ws, const double* q, const double* qd) {
  model.reduced_dynamics(q, qd, ws.Mr.data(), ws.vr.data(), ws.gr.data(), ws.Q.data(), ws.C.data(), ws.D.data());
}

// Exact singularity test on the LU pivots (U's diagonal), relative to the largest one.
bool lu_is_invertible(const Eigen::PartialPivLU<Eigen::MatrixXd>& lu) {
  const auto pivots = lu.matrixLU().diagonal().cwiseAbs();
  const double threshold =
      pivots.maxCoeff() * std::numeric_limits<double>::epsilon() * static_cast<double>(pivots.size());
  return pivots.minCoeff() > threshold;
}

// x = argmin |A x - b| of minimum norm, from ws.Q_cod: A P = Q [T 0; 0 0] Z. The steps of
// Eigen's CompleteOrthogonalDecomposition::solve, which allocates on every call (a copy of b,
// scratch vectors, temporaries of its Householder products); here every buffer is ws's.
void least_squares_solve(Workspace& ws, const Eigen::VectorXd& b, Eigen::Ref<Eigen::VectorXd> x) {
  const auto& cod = ws.Q_cod;
  const auto& QTZ = cod.matrixQTZ();
  const Eigen::Index rank = cod.rank();
  const Eigen::Index rows = cod.rows();
  const Eigen::Index cols = cod.cols();
  if (rank == 0) {
    x.setZero();
    return;
  }
  Eigen::VectorXd& c = ws.cod_rhs;  // c = Q^T b = H_(rank-1) ... H_0 b
  c = b;
  for (Eigen::Index k = 0; k < rank; ++k)
    reflect(c.tail(rows - k), QTZ.col(k).tail(rows - k - 1), cod.hCoeffs()(k));

  Eigen::VectorXd& y = ws.cod_solution;  // y = Z^T [T^-1 c(0:rank); 0]
  y.head(rank) = c.head(rank);
  QTZ.topLeftCorner(rank, rank).triangularView<Eigen::Upper>().solveInPlace(y.head(rank));
  if (rank < cols) {
    y.tail(cols - rank).setZero();
    for (Eigen::Index k = 0; k < rank; ++k) {
      if (k != rank - 1) std::swap(y(k), y(rank - 1));
      reflect(y.segment(rank - 1, cols - rank + 1), QTZ.row(k).tail(cols - rank).transpose(),
              cod.zCoeffs()(k));
      if (k != rank - 1) std::swap(y(k), y(rank - 1));
    }
  }
  x = cod.colsPermutation() * y;  // into x, not in place: in place allocates a mask
}

}  // namespace

Workspace::Workspace(const Model& model)
    : Mr(model.n_independent(), model.n_independent()),
      vr(model.n_independent()),
      gr(model.n_independent()),
      Q(model.n_independent(), model.n_actuators()),
      C(model.n_coordinates(), model.n_independent()),
      D(model.n_coordinates()),
      qdd_independent(model.n_independent()),
      effort(model.n_independent()),
      Mr_cholesky(model.n_independent()),
      Q_is_square(model.n_independent() == model.n_actuators()),
      Q_lu(Q_is_square ? model.n_independent() : 0),
      Q_cod(Q_is_square ? 0 : model.n_independent(), Q_is_square ? 0 : model.n_actuators()),
      cod_rhs(model.n_independent()),
      cod_solution(model.n_actuators()) {}

bool forward_dynamics(const Model& model, Workspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& qd,
                      const Eigen::Ref<const Eigen::VectorXd>& u, Eigen::Ref<Eigen::VectorXd> qdd) {
  constexpr const char* function = "forward_dynamics";
  check_workspace(function, model, ws);
  check_size(function, "q", q.size(), model.n_coordinates());
  check_size(function, "qd", qd.size(), model.n_coordinates());
  check_size(function, "u", u.size(), model.n_actuators());
  check_size(function, "qdd", qdd.size(), model.n_coordinates());

  evaluate_reduced_model(model, ws, q.data(), qd.data());

  ws.effort.noalias() = ws.Q * u;
  ws.effort -= ws.vr;
  ws.effort -= ws.gr;

  ws.Mr_cholesky.compute(ws.Mr);
  if (ws.Mr_cholesky.info() != Eigen::Success) return false;
  ws.qdd_independent = ws.effort;
  ws.Mr_cholesky.solveInPlace(ws.qdd_independent);

  qdd.noalias() = ws.C * ws.qdd_independent;
  qdd += ws.D;
  return true;
}

bool inverse_dynamics(const Model& model, Workspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& qd,
                      const Eigen::Ref<const Eigen::VectorXd>& qdd_independent,
                      Eigen::Ref<Eigen::VectorXd> u) {
  constexpr const char* function = "inverse_dynamics";
  check_workspace(function, model, ws);
  check_size(function, "q", q.size(), model.n_coordinates());
  check_size(function, "qd", qd.size(), model.n_coordinates());
  check_size(function, "qdd_independent", qdd_independent.size(), model.n_independent());
  check_size(function, "u", u.size(), model.n_actuators());

  evaluate_reduced_model(model, ws, q.data(), qd.data());
  ws.effort.noalias() = ws.Mr * qdd_independent;
  ws.effort += ws.vr;
  ws.effort += ws.gr;

  if (ws.Q_is_square) {
    ws.Q_lu.compute(ws.Q);
    if (!lu_is_invertible(ws.Q_lu)) return false;
    u = ws.Q_lu.solve(ws.effort);
    return true;
  }
  ws.Q_cod.compute(ws.Q);
  least_squares_solve(ws, ws.effort, u);
  return true;
}

}  // namespace mechgen::runtime

namespace mechgen::runtime {

StackedWorkspace::StackedWorkspace(const Model& model)
    : M(model.n_coordinates(), model.n_coordinates()),
      v(model.n_coordinates()),
      g(model.n_coordinates()),
      A(model.n_constraints(), model.n_coordinates()),
      b(model.n_constraints()),
      C(model.n_coordinates(), model.n_independent()),
      Q(model.n_independent(), model.n_actuators()),
      K(model.n_coordinates(), model.n_coordinates()),
      rhs(model.n_coordinates()),
      K_lu(model.n_coordinates()) {
  if (model.n_independent() + model.n_constraints() != model.n_coordinates())
    throw std::invalid_argument("StackedWorkspace: " + std::string(model.name()) + " has " +
                                std::to_string(model.n_independent()) + " independent coordinates and " +
                                std::to_string(model.n_constraints()) + " constraints for " +
                                std::to_string(model.n_coordinates()) +
                                " coordinates: [C^T M; A] is not square");
}

bool forward_dynamics_stacked(const Model& model, StackedWorkspace& ws,
                              const Eigen::Ref<const Eigen::VectorXd>& q,
                              const Eigen::Ref<const Eigen::VectorXd>& qd,
                              const Eigen::Ref<const Eigen::VectorXd>& u, Eigen::Ref<Eigen::VectorXd> qdd) {
  constexpr const char* function = "forward_dynamics_stacked";
  if (ws.M.rows() != model.n_coordinates() || ws.A.rows() != model.n_constraints() ||
      ws.Q.cols() != model.n_actuators())
    throw std::invalid_argument(std::string(function) + ": workspace was built for another model");
  check_size(function, "q", q.size(), model.n_coordinates());
  check_size(function, "qd", qd.size(), model.n_coordinates());
  check_size(function, "u", u.size(), model.n_actuators());
  check_size(function, "qdd", qdd.size(), model.n_coordinates());

  const Eigen::Index ni = model.n_independent();
  const Eigen::Index nc = model.n_constraints();
  model.model(q.data(), qd.data(), ws.M.data(), ws.v.data(), ws.g.data());
  model.complement(q.data(), ws.C.data());
  model.actuation(q.data(), ws.Q.data());
  model.constraint_jacobian(q.data(), ws.A.data());
  model.constraint_bias(q.data(), qd.data(), ws.b.data());

  // lazyProduct: coefficient-wise, never a GEMM with heap-allocated blocking.
  ws.K.topRows(ni) = ws.C.transpose().lazyProduct(ws.M);
  ws.K.bottomRows(nc) = ws.A;
  ws.rhs.head(ni).noalias() = ws.Q * u;
  ws.rhs.head(ni).noalias() -= ws.C.transpose() * ws.v;
  ws.rhs.head(ni).noalias() -= ws.C.transpose() * ws.g;
  ws.rhs.tail(nc) = -ws.b;

  ws.K_lu.compute(ws.K);
  if (!lu_is_invertible(ws.K_lu)) return false;
  qdd = ws.K_lu.solve(ws.rhs);
  return true;
}

}  // namespace mechgen::runtime
