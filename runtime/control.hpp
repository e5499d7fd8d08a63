// control.hpp — tracking controllers over a (controller's own) Model (docs/method.md §5; the
// paper's misprints in its control law: docs/method.md §6, "Control").
//
// Every controller sees the plant's state (q, q') over all coordinates, consistent with the
// constraints, and a reference q#_d, q#_d', q#_d'' of the independent coordinates; it writes the
// actuator efforts u. Its Model may have other parameters than the plant's (model errors): it is
// a separate instance, and the controller never touches the plant.
//
//   PaperSlidingMode       the paper's law over ALL coordinates, as corrected (docs/method.md §5):
//                            q_d: assembly solve with q#_d held (inverse kinematics, warm-started),
//                            q_d' = C(q_d) q#_d',  q_d'' = C(q_d) q#_d'' + D(q_d, q_d'),
//                            e = q_d - q,  s = -e' - lambda e,
//                            u' = q_d'' + lambda e' - k sgn(s),
//                            u  = Q^-1 (C^T M u' + C^T (v + g))      (M, v, g, C, Q at the plant q)
//                          (the paper prints u = Q^-1 C^T M u': the same where C^T (v + g) = 0, as
//                          for the balanced five-bar with a massless effector, docs/method.md §6).
//   ModelSlidingMode       on the independent coordinates (docs/method.md §5):
//                            s# = -(e#' + lambda e#),
//                            u  = Q^-1 (M# (q#_d'' + lambda e#' - k sgn(s#)) + v# + g#)
//                          giving s#' = -k sgn(s#) with an exact model.
//   ComputedTorque         u = Q^-1 (M# (q#_d'' + Kd e#' + Kp e#) + v# + g#)
//
// sgn is sign(s) (sign(0) = 0) or, with a boundary layer Phi > 0, sat(s / Phi). Efforts are
// clamped to +-torque_limit (per actuator; infinity: no limit) after the law. Q^-1 is the LU solve
// of a square Q and the least-squares one otherwise (runtime/dynamics inverse_dynamics).
//
// compute() is allocation-free (the workspaces are sized at construction); it returns false when
// the law is undefined at the state (Q singular, the reference cannot be assembled).
#pragma once

#include "runtime/assembly.hpp"
#include "runtime/dynamics.hpp"
#include "runtime/model.hpp"

#include <Eigen/Core>
#include <Eigen/LU>

#include <memory>

namespace mechgen::runtime {

struct ControlGains {
  double lambda = 10.0;         // sliding surface slope (1/s)
  double k = 2.0;               // switching gain (m/s^2 or rad/s^2)
  double boundary_layer = 0.0;  // Phi; 0: sign(s)
  double kp = 100.0;            // computed torque (1/s^2)
  double kd = 20.0;             // computed torque (1/s)
  Eigen::VectorXd torque_limit; // per actuator; empty: no limit
};

class Controller {
 public:
  virtual ~Controller() = default;
  [[nodiscard]] virtual bool compute(const Eigen::Ref<const Eigen::VectorXd>& q,
                                     const Eigen::Ref<const Eigen::VectorXd>& qd,
                                     const Eigen::Ref<const Eigen::VectorXd>& q_ref,
                                     const Eigen::Ref<const Eigen::VectorXd>& qd_ref,
                                     const Eigen::Ref<const Eigen::VectorXd>& qdd_ref,
                                     Eigen::Ref<Eigen::VectorXd> u) = 0;
  const Model& model() const noexcept { return model_; }

 protected:
  Controller(const Model& model, ControlGains gains);
  double switching(double s) const noexcept;  // sign(s) or sat(s / Phi)
  void clamp(Eigen::Ref<Eigen::VectorXd> u) const noexcept;
  const Model& model_;
  ControlGains gains_;
};

class PaperSlidingMode final : public Controller {
 public:
  PaperSlidingMode(const Model& model, ControlGains gains = {});
  bool compute(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qd,
               const Eigen::Ref<const Eigen::VectorXd>& q_ref,
               const Eigen::Ref<const Eigen::VectorXd>& qd_ref,
               const Eigen::Ref<const Eigen::VectorXd>& qdd_ref, Eigen::Ref<Eigen::VectorXd> u) override;

  // The last call's intermediate quantities (tests/control_test.cpp checks them at one state),
  // all coordinates.
  const Eigen::VectorXd& q_d() const noexcept { return q_d_; }
  const Eigen::VectorXd& qd_d() const noexcept { return qd_d_; }
  const Eigen::VectorXd& qdd_d() const noexcept { return qdd_d_; }
  const Eigen::VectorXd& e() const noexcept { return e_; }
  const Eigen::VectorXd& ed() const noexcept { return ed_; }
  const Eigen::VectorXd& s() const noexcept { return s_; }
  const Eigen::VectorXd& u_prime() const noexcept { return u_prime_; }

 private:
  AssemblyWorkspace aws_;
  std::unique_ptr<bool[]> independent_;  // assembly mask: q# held
  bool have_q_d_ = false;                // warm start from the last q_d
  RowMatrix M_, C_, Cd_, Q_;
  Eigen::VectorXd v_, g_, D_, q_d_, q_from_, qd_d_, qdd_d_, e_, ed_, s_, u_prime_, rhs_, scratch_;
  Eigen::PartialPivLU<Eigen::MatrixXd> Q_lu_;
};

class ModelSlidingMode final : public Controller {
 public:
  ModelSlidingMode(const Model& model, ControlGains gains = {});
  bool compute(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qd,
               const Eigen::Ref<const Eigen::VectorXd>& q_ref,
               const Eigen::Ref<const Eigen::VectorXd>& qd_ref,
               const Eigen::Ref<const Eigen::VectorXd>& qdd_ref, Eigen::Ref<Eigen::VectorXd> u) override;
  const Eigen::VectorXd& s() const noexcept { return s_; }  // s# of the last call

 private:
  Workspace ws_;
  Eigen::VectorXd e_, ed_, s_, a_;
};

class ComputedTorque final : public Controller {
 public:
  ComputedTorque(const Model& model, ControlGains gains = {});
  bool compute(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qd,
               const Eigen::Ref<const Eigen::VectorXd>& q_ref,
               const Eigen::Ref<const Eigen::VectorXd>& qd_ref,
               const Eigen::Ref<const Eigen::VectorXd>& qdd_ref, Eigen::Ref<Eigen::VectorXd> u) override;

 private:
  Workspace ws_;
  Eigen::VectorXd a_;
};

}  // namespace mechgen::runtime
