// trajectory.hpp — desired motions of the independent coordinates q#: the references the
// controllers of docs/method.md §5 track.
//
// A Trajectory gives q#_d(t), q#_d'(t), q#_d''(t) analytically (no differentiation by finite
// differences). The controllers complete them to every coordinate where they need to
// (control.hpp: q_d by the assembly solve, q_d' = C q#_d', q_d'' = C q#_d'' + D).
//
//   JointSine         q#_d,i = bias_i + amplitude_i sin(2 pi f_i t + phase_i)
//   Quintic           q#_d = q0 + (q1 - q0) s(tau), s = 10 tau^3 - 15 tau^4 + 6 tau^5,
//                     tau = (t - t0)/T clamped to [0, 1] (rest to rest: s' = s'' = 0 at both ends)
//   Circle            the point (q#_ix, q#_iy) = c + r [cos w t'; sin w t'], w = 2 pi f,
//                     t' = t + phase/w; other entries held at `rest`. For the five-bar
//                     q# = (x, y) is the effector point, so this task-space circle is joint space.
//   TimeShifted       another trajectory at t + offset: continuing a run (Simulator::run restarts
//                     at t = 0) from where an earlier one stopped (runtime/study: the payload step).
//   PointPath         a task-space path r_d(t) of one named point of a Model (a circle, or a line
//                     segment A -> B -> A with a quintic time law), turned into q#_d by inverse
//                     kinematics at every evaluate(t): Newton on r(q) - r_d(t) = 0 over q#
//                     (closed chains: the dependent coordinates assembled at every Newton step),
//                     warm-started from the previous solution, converged to 1e-13 m. Rates and
//                     accelerations analytic, with J# = J C the point Jacobian w.r.t. q#:
//                       q#' = J#^-1 r_d',   q#'' = J#^-1 (r_d'' - c - J D),
//                     q' = C q#', D = complement_bias(q, q'), c = point_bias(q, q').
//
// evaluate() never allocates (PointPath: not on its success path); the outputs are sized n (the
// trajectory's size()).
#pragma once

#include "runtime/assembly.hpp"
#include "runtime/dynamics.hpp"
#include "runtime/model.hpp"

#include <Eigen/Core>
#include <Eigen/LU>

#include <memory>
#include <string>
#include <string_view>

namespace mechgen::runtime {

class Trajectory {
 public:
  virtual ~Trajectory() = default;
  virtual int size() const noexcept = 0;
  virtual void evaluate(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd,
                        Eigen::Ref<Eigen::VectorXd> qdd) const noexcept = 0;
};

class JointSine final : public Trajectory {
 public:
  // frequency in Hz, phase in radians; all four of size n.
  JointSine(Eigen::VectorXd bias, Eigen::VectorXd amplitude, Eigen::VectorXd frequency,
            Eigen::VectorXd phase);
  int size() const noexcept override { return static_cast<int>(bias_.size()); }
  void evaluate(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd,
                Eigen::Ref<Eigen::VectorXd> qdd) const noexcept override;

 private:
  Eigen::VectorXd bias_, amplitude_, omega_, phase_;
};

class Quintic final : public Trajectory {
 public:
  Quintic(Eigen::VectorXd q0, Eigen::VectorXd q1, double t0, double duration);
  int size() const noexcept override { return static_cast<int>(q0_.size()); }
  void evaluate(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd,
                Eigen::Ref<Eigen::VectorXd> qdd) const noexcept override;

 private:
  Eigen::VectorXd q0_, q1_;
  double t0_, duration_;
};

class Circle final : public Trajectory {
 public:
  // rest: the value of every entry (ix and iy are overwritten by the circle); frequency in Hz.
  Circle(Eigen::VectorXd rest, int ix, int iy, double cx, double cy, double radius,
         double frequency, double phase = 0.0);
  int size() const noexcept override { return static_cast<int>(rest_.size()); }
  void evaluate(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd,
                Eigen::Ref<Eigen::VectorXd> qdd) const noexcept override;
  int ix() const noexcept { return ix_; }
  int iy() const noexcept { return iy_; }

 private:
  Eigen::VectorXd rest_;
  int ix_, iy_;
  double cx_, cy_, radius_, omega_, phase_;
};

class TimeShifted final : public Trajectory {
 public:
  // `inner` must outlive this wrapper.
  TimeShifted(const Trajectory& inner, double offset) : inner_(inner), offset_(offset) {}
  int size() const noexcept override { return inner_.size(); }
  void evaluate(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd,
                Eigen::Ref<Eigen::VectorXd> qdd) const noexcept override {
    inner_.evaluate(t + offset_, q, qd, qdd);
  }

 private:
  const Trajectory& inner_;
  double offset_;
};

// The desired point path r_d(t), r_d'(t), r_d''(t) (n_dimensions entries each), analytic.
struct PointTarget {
  enum class Kind { circle, line };
  Kind kind = Kind::circle;
  // circle: centre + radius [cos w t; sin w t] (w = 2 pi frequency) in the first two dimensions;
  //         the others (spatial models) held at centre.
  Eigen::VectorXd centre;
  double radius = 0, frequency = 1;
  // line: a + (b - a) s, s the quintic 10 u^3 - 15 u^4 + 6 u^5 of u = t/T over [0, T] (A to B,
  //       rest to rest), then of u = 2 - t/T over [T, 2T] (back), period 2T.
  Eigen::VectorXd a, b;
  double duration = 1;

  static PointTarget circle(Eigen::VectorXd centre, double radius, double frequency);
  static PointTarget line(Eigen::VectorXd a, Eigen::VectorXd b, double duration);
  int size() const noexcept { return static_cast<int>(kind == Kind::circle ? centre.size() : a.size()); }
  void evaluate(double t, Eigen::Ref<Eigen::VectorXd> r, Eigen::Ref<Eigen::VectorXd> rd,
                Eigen::Ref<Eigen::VectorXd> rdd) const noexcept;
};

class PointPath final : public Trajectory {
 public:
  // `model` must outlive the path. Throws std::invalid_argument when `point` is not one of the
  // model's point_names(), when its dimension count differs from n_independent, or when the target
  // is malformed (sizes, a non-positive duration or frequency, a negative radius). The first
  // solve starts from q_start (all coordinates; nullptr: the model's assembly guess), moved by
  // +0.5 rad on every independent coordinate when J# is singular there (rr stretched at q = 0: the
  // elbow is chosen by that start). The constructor solves the path at 64 times over one period
  // and throws as solve() does when the point cannot follow it; the warm start is then reset to
  // the solution at t = 0.
  PointPath(const Model& model, std::string_view point, PointTarget target,
            const Eigen::VectorXd* q_start = nullptr);

  int size() const noexcept override { return model_.n_independent(); }
  // The IK solution; on a failure (which the constructor's check makes unlikely) the outputs are
  // NaN, failure() says why and failure_is_singular() whether solve() threw SingularPosture (the
  // simulator then stops: the state is not finite).
  void evaluate(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd,
                Eigen::Ref<Eigen::VectorXd> qdd) const noexcept override;
  // The same, throwing on a failure: SingularPosture (runtime/singularity.hpp: J# singular, or the
  // loops cannot be closed at a singular posture), else std::runtime_error (no convergence).
  void solve(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd,
             Eigen::Ref<Eigen::VectorXd> qdd) const;

  const PointTarget& target() const noexcept { return target_; }
  int point_index() const noexcept { return point_; }
  // The full coordinates of the last solution (dependent ones assembled).
  const Eigen::VectorXd& last_q() const noexcept { return q_; }
  const std::string& failure() const noexcept { return failure_; }
  bool failure_is_singular() const noexcept { return failure_singular_; }
  int last_iterations() const noexcept { return iterations_; }

 private:
  // q_ from the warm start; false with a reason, and `singular` set when the reason is a singular
  // posture.
  bool newton(double t, std::string& why, bool& singular) const;
  void point_jacobian_independent() const;         // Jp_ (point rows), C_, Jr_ = Jp_ C_ at q_
  double period() const noexcept;

  const Model& model_;
  std::string name_;
  int point_, nd_, ni_, nc_;
  PointTarget target_;
  std::unique_ptr<bool[]> independent_;
  mutable AssemblyWorkspace aws_;
  mutable RowMatrix J_full_, Jp_, C_, Jr_;
  mutable Eigen::VectorXd q_, q_prev_, q_closed_, qd_, qdd_, r_all_, c_all_, D_, r_, rd_, rdd_, e_, step_, rhs_, qi_dd_;
  mutable Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  mutable std::string failure_;
  mutable bool failure_singular_ = false;
  mutable int iterations_ = 0;
};

}  // namespace mechgen::runtime
