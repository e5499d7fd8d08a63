// trajectory.hpp — desired motions of the independent coordinates q# (METHOD.md §9, "Reference").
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
//
// evaluate() never allocates; the outputs are sized n (the trajectory's size()).
#pragma once

#include <Eigen/Core>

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

}  // namespace mechgen::runtime
