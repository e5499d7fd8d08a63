#include "runtime/reactions.hpp"
#include "runtime/detail/linear_algebra.hpp"

#include "runtime/singularity.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>

namespace mechgen::runtime {
namespace {

using detail::check_size;
using detail::reflect;

void check_workspace(const char* function, const Model& model, const ReactionWorkspace& ws) {
  if (ws.M.rows() != model.n_coordinates() || ws.A.rows() != model.n_constraints() ||
      ws.dynamics.Q.cols() != model.n_actuators())
    throw std::invalid_argument(std::string(function) + ": workspace was built for another model");
}

// Smallest over largest |R(k,k)| of the column-pivoting QR: the usual rank-revealing estimate of
// A's reciprocal condition number (pivoting makes R's diagonal decrease).
double pivot_ratio(const Eigen::ColPivHouseholderQR<Eigen::MatrixXd>& qr) {
  const auto diagonal = qr.matrixQR().diagonal().cwiseAbs();
  const double largest = diagonal.maxCoeff();
  return largest > 0 ? diagonal.minCoeff() / largest : 0;
}

[[noreturn]] void rank_lost(double ratio) {
  char text[160];
  std::snprintf(text, sizeof text,
                "constraint Jacobian A lost its row rank (QR pivot ratio %.3g): the constraint forces are "
                "not unique",
                ratio);
  throw SingularPosture(text);
}

}  // namespace

ReactionWorkspace::ReactionWorkspace(const Model& model)
    : dynamics(model),
      M(model.n_coordinates(), model.n_coordinates()),
      v(model.n_coordinates()),
      g(model.n_coordinates()),
      A(model.n_constraints(), model.n_coordinates()),
      qdd(model.n_coordinates()),
      residual(model.n_coordinates()),
      solution(model.n_constraints()),
      At_qr(model.n_coordinates(), model.n_constraints()) {}

void constraint_multipliers(const Model& model, ReactionWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& qd,
                            const Eigen::Ref<const Eigen::VectorXd>& qdd,
                            const Eigen::Ref<const Eigen::VectorXd>& u, Eigen::Ref<Eigen::VectorXd> lambda) {
  constexpr const char* function = "constraint_multipliers";
  check_workspace(function, model, ws);
  check_size(function, "q", q.size(), model.n_coordinates());
  check_size(function, "qd", qd.size(), model.n_coordinates());
  check_size(function, "qdd", qdd.size(), model.n_coordinates());
  check_size(function, "u", u.size(), model.n_actuators());
  check_size(function, "lambda", lambda.size(), model.n_constraints());
  const Eigen::Index nc = model.n_constraints();
  if (nc == 0) return;

  model.model(q.data(), qd.data(), ws.M.data(), ws.v.data(), ws.g.data());
  model.constraint_jacobian(q.data(), ws.A.data());
  Eigen::VectorXd& r = ws.residual;  // r = M q'' + v + g - E u
  r.noalias() = ws.M.lazyProduct(qdd);
  r += ws.v;
  r += ws.g;
  const auto driven = model.actuator_coordinates();
  for (int a = 0; a < model.n_actuators(); ++a) r(driven[static_cast<std::size_t>(a)]) -= u(a);

  ws.At_qr.compute(ws.A.transpose());
  const double ratio = pivot_ratio(ws.At_qr);
  if (!(ratio >= kConstraintRcond)) rank_lost(ratio);

  // A^T P = Q [R; 0]: lambda = P R^-1 (Q^T r)(0:nc), Q^T = H_(nc-1) ... H_0.
  const auto& QR = ws.At_qr.matrixQR();
  const Eigen::Index rows = QR.rows();
  for (Eigen::Index k = 0; k < nc; ++k)
    reflect(r.tail(rows - k), QR.col(k).tail(rows - k - 1), ws.At_qr.hCoeffs()(k));
  ws.solution = r.head(nc);
  QR.topLeftCorner(nc, nc).triangularView<Eigen::Upper>().solveInPlace(ws.solution);
  lambda = ws.At_qr.colsPermutation() * ws.solution;  // into lambda: in place allocates a mask
}

bool forward_reactions(const Model& model, ReactionWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& qd, const Eigen::Ref<const Eigen::VectorXd>& u,
                       Eigen::Ref<Eigen::VectorXd> qdd, Eigen::Ref<Eigen::VectorXd> lambda) {
  if (!forward_dynamics(model, ws.dynamics, q, qd, u, qdd)) return false;
  constraint_multipliers(model, ws, q, qd, qdd, u, lambda);
  return true;
}

bool inverse_reactions(const Model& model, ReactionWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& qd,
                       const Eigen::Ref<const Eigen::VectorXd>& qdd_independent, Eigen::Ref<Eigen::VectorXd> u,
                       Eigen::Ref<Eigen::VectorXd> lambda) {
  if (!inverse_dynamics(model, ws.dynamics, q, qd, qdd_independent, u)) return false;
  ws.qdd.noalias() = ws.dynamics.C * qdd_independent;  // C and D: filled by inverse_dynamics
  ws.qdd += ws.dynamics.D;
  constraint_multipliers(model, ws, q, qd, ws.qdd, u, lambda);
  return true;
}

}  // namespace mechgen::runtime
