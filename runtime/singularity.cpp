#include "runtime/singularity.hpp"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mechgen::runtime {

namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

double rcond(const Eigen::MatrixXd& m) {
  if (m.size() == 0) return 1;
  if (!m.allFinite()) return 0;
  const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(m).singularValues();
  return s.maxCoeff() > 0 ? s.minCoeff() / s.maxCoeff() : 0;
}

Singularity singular(const std::string& what, double r) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2g", r);
  return {true, what + " (reciprocal condition number " + buf + ")", r};
}

}  // namespace

double constraint_rcond(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q) {
  const int nq = model.n_coordinates(), ni = model.n_independent(), nc = model.n_constraints();
  if (nc == 0) return 1;
  RowMatrix A(nc, nq);
  model.constraint_jacobian(q.data(), A.data());
  Eigen::MatrixXd dependent(nc, nq - ni);
  int column = 0;
  const auto ind = model.independent_indices();
  for (int k = 0; k < nq; ++k) {
    if (std::find(ind.begin(), ind.end(), k) != ind.end()) continue;
    if (column < dependent.cols()) dependent.col(column) = A.col(k);
    ++column;
  }
  // Each constraint's grip on the dependent coordinates against its whole gradient: when every
  // leg of a Delta is stretched at once, A° (diagonal) is uniformly tiny and its own condition
  // number stays 1; this ratio goes to 0 with each leg.
  double grip = 1;
  for (int i = 0; i < nc; ++i) {
    const double whole = A.row(i).norm();
    if (whole > 0) grip = std::min(grip, dependent.row(i).norm() / whole);
  }
  return std::min(rcond(dependent), grip);
}

Singularity check_posture(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q, bool need_actuation) {
  const int ni = model.n_independent();
  if (const double r = constraint_rcond(model, q); r < kConstraintRcond)
    return singular("the constraints do not fix the dependent coordinates here (a leg stretched or folded)", r);
  RowMatrix Mr(ni, ni);
  model.reduced_mass_matrix(q.data(), Mr.data());
  const double rm = rcond(Mr);
  if (rm < kMassRcond) return singular("the reduced mass matrix M# is singular", rm);
  if (need_actuation && model.n_actuators() == ni) {
    RowMatrix Q(ni, model.n_actuators());
    model.actuation(q.data(), Q.data());
    const double rq = rcond(Q);
    if (rq < kActuationRcond)
      return singular("the actuators cannot move the mechanism in every direction (Q singular; five-bar: distal links aligned)", rq);
  }
  return {};
}

}  // namespace mechgen::runtime
