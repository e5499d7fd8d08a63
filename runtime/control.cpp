// control.cpp — see control.hpp.
#include "runtime/control.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>

namespace mechgen::runtime {

Controller::Controller(const Model& model, ControlGains gains) : model_(model), gains_(std::move(gains)) {
  if (gains_.torque_limit.size() != 0 && gains_.torque_limit.size() != model.n_actuators())
    throw std::invalid_argument("torque_limit must have one entry per actuator");
}

double Controller::switching(double s) const noexcept {
  if (gains_.boundary_layer > 0) return std::clamp(s / gains_.boundary_layer, -1.0, 1.0);
  return static_cast<double>((s > 0) - (s < 0));  // sign(0) = 0
}

void Controller::clamp(Eigen::Ref<Eigen::VectorXd> u) const noexcept {
  for (Eigen::Index i = 0; i < gains_.torque_limit.size(); ++i)
    u(i) = std::clamp(u(i), -gains_.torque_limit(i), gains_.torque_limit(i));
}

// ---- the paper's law over all coordinates ---------------------------------------------------

PaperSlidingMode::PaperSlidingMode(const Model& model, ControlGains gains)
    : Controller(model, std::move(gains)), aws_(model),
      independent_(std::make_unique<bool[]>(static_cast<std::size_t>(model.n_coordinates()))) {
  const int n = model.n_coordinates(), ni = model.n_independent(), na = model.n_actuators();
  if (na != ni) throw std::invalid_argument("the paper's law needs a square Q (as many actuators as q#)");
  for (int k = 0; k < n; ++k) independent_[static_cast<std::size_t>(k)] = false;
  for (int i : model.independent_indices()) independent_[static_cast<std::size_t>(i)] = true;
  M_.resize(n, n);
  C_.resize(n, ni);
  Cd_.resize(n, ni);
  Q_.resize(ni, na);
  for (Eigen::VectorXd* x : {&v_, &g_, &D_, &q_d_, &q_from_, &qd_d_, &qdd_d_, &e_, &ed_, &s_, &u_prime_, &scratch_})
    x->resize(n);
  rhs_.resize(ni);
  Q_lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>(ni);
}

bool PaperSlidingMode::compute(const Eigen::Ref<const Eigen::VectorXd>& q,
                               const Eigen::Ref<const Eigen::VectorXd>& qd,
                               const Eigen::Ref<const Eigen::VectorXd>& q_ref,
                               const Eigen::Ref<const Eigen::VectorXd>& qd_ref,
                               const Eigen::Ref<const Eigen::VectorXd>& qdd_ref,
                               Eigen::Ref<Eigen::VectorXd> u) {
  const auto idx = model_.independent_indices();
  const std::span<const bool> held(independent_.get(), static_cast<std::size_t>(model_.n_coordinates()));
  // Reference over all coordinates: inverse kinematics from the last q_d (or the plant's q: the
  // same assembly mode), then rates and accelerations through C and D.
  if (!have_q_d_) q_d_ = q;
  q_from_ = q_d_;  // continuation from there keeps its mode
  for (std::size_t i = 0; i < idx.size(); ++i) q_d_(idx[i]) = q_ref(static_cast<Eigen::Index>(i));
  if (model_.n_constraints() > 0) {
    const AssemblyResult r = assemble_from(model_, aws_, q_d_, held, q_from_);
    if (!r.ok) {
      have_q_d_ = false;
      return false;
    }
  }
  have_q_d_ = true;
  model_.complement(q_d_.data(), C_.data());
  qd_d_.noalias() = C_ * qd_ref;
  model_.complement_bias(q_d_.data(), qd_d_.data(), D_.data());
  qdd_d_.noalias() = C_ * qdd_ref;
  qdd_d_ += D_;

  e_ = q_d_ - q;
  ed_ = qd_d_ - qd;
  s_ = -ed_ - gains_.lambda * e_;
  for (Eigen::Index k = 0; k < s_.size(); ++k)
    u_prime_(k) = qdd_d_(k) + gains_.lambda * ed_(k) - gains_.k * switching(s_(k));

  // u = Q^-1 (C^T M u' + C^T (v + g)), the model at the plant's state.
  model_.model(q.data(), qd.data(), M_.data(), v_.data(), g_.data());
  model_.complement(q.data(), Cd_.data());
  model_.actuation(q.data(), Q_.data());
  scratch_.noalias() = M_ * u_prime_;
  scratch_ += v_ + g_;
  rhs_.noalias() = Cd_.transpose() * scratch_;
  Q_lu_.compute(Q_);
  const double pivot = Q_lu_.matrixLU().diagonal().cwiseAbs().minCoeff();
  if (!(pivot > 1e-12 * std::max(1.0, Q_.cwiseAbs().maxCoeff()))) return false;
  u.noalias() = Q_lu_.solve(rhs_);
  clamp(u);
  return u.allFinite();
}

// ---- the model-based law on q# ---------------------------------------------------------------

ModelSlidingMode::ModelSlidingMode(const Model& model, ControlGains gains)
    : Controller(model, std::move(gains)), ws_(model) {
  for (Eigen::VectorXd* x : {&e_, &ed_, &s_, &a_}) x->resize(model.n_independent());
}

bool ModelSlidingMode::compute(const Eigen::Ref<const Eigen::VectorXd>& q,
                               const Eigen::Ref<const Eigen::VectorXd>& qd,
                               const Eigen::Ref<const Eigen::VectorXd>& q_ref,
                               const Eigen::Ref<const Eigen::VectorXd>& qd_ref,
                               const Eigen::Ref<const Eigen::VectorXd>& qdd_ref,
                               Eigen::Ref<Eigen::VectorXd> u) {
  const auto idx = model_.independent_indices();
  for (Eigen::Index i = 0; i < e_.size(); ++i) {
    e_(i) = q_ref(i) - q(idx[static_cast<std::size_t>(i)]);
    ed_(i) = qd_ref(i) - qd(idx[static_cast<std::size_t>(i)]);
    s_(i) = -(ed_(i) + gains_.lambda * e_(i));
    a_(i) = qdd_ref(i) + gains_.lambda * ed_(i) - gains_.k * switching(s_(i));
  }
  if (!inverse_dynamics(model_, ws_, q, qd, a_, u)) return false;
  clamp(u);
  return u.allFinite();
}

// ---- computed torque -------------------------------------------------------------------------

ComputedTorque::ComputedTorque(const Model& model, ControlGains gains)
    : Controller(model, std::move(gains)), ws_(model) {
  a_.resize(model.n_independent());
}

bool ComputedTorque::compute(const Eigen::Ref<const Eigen::VectorXd>& q,
                             const Eigen::Ref<const Eigen::VectorXd>& qd,
                             const Eigen::Ref<const Eigen::VectorXd>& q_ref,
                             const Eigen::Ref<const Eigen::VectorXd>& qd_ref,
                             const Eigen::Ref<const Eigen::VectorXd>& qdd_ref,
                             Eigen::Ref<Eigen::VectorXd> u) {
  const auto idx = model_.independent_indices();
  for (Eigen::Index i = 0; i < a_.size(); ++i) {
    const Eigen::Index k = idx[static_cast<std::size_t>(i)];
    a_(i) = qdd_ref(i) + gains_.kd * (qd_ref(i) - qd(k)) + gains_.kp * (q_ref(i) - q(k));
  }
  if (!inverse_dynamics(model_, ws_, q, qd, a_, u)) return false;
  clamp(u);
  return u.allFinite();
}

}  // namespace mechgen::runtime
