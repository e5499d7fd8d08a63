// trajectory.cpp — see trajectory.hpp.
#include "runtime/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace mechgen::runtime {

JointSine::JointSine(Eigen::VectorXd bias, Eigen::VectorXd amplitude, Eigen::VectorXd frequency,
                     Eigen::VectorXd phase)
    : bias_(std::move(bias)), amplitude_(std::move(amplitude)),
      omega_(2 * std::numbers::pi * frequency), phase_(std::move(phase)) {
  if (amplitude_.size() != bias_.size() || omega_.size() != bias_.size() || phase_.size() != bias_.size())
    throw std::invalid_argument("JointSine: bias, amplitude, frequency and phase differ in size");
}

void JointSine::evaluate(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd,
                         Eigen::Ref<Eigen::VectorXd> qdd) const noexcept {
  for (Eigen::Index i = 0; i < bias_.size(); ++i) {
    const double w = omega_(i), a = amplitude_(i), angle = w * t + phase_(i);
    const double s = std::sin(angle), c = std::cos(angle);
    q(i) = bias_(i) + a * s;
    qd(i) = a * w * c;
    qdd(i) = -a * w * w * s;
  }
}

Quintic::Quintic(Eigen::VectorXd q0, Eigen::VectorXd q1, double t0, double duration)
    : q0_(std::move(q0)), q1_(std::move(q1)), t0_(t0), duration_(duration) {
  if (q1_.size() != q0_.size()) throw std::invalid_argument("Quintic: q0 and q1 differ in size");
  if (!(duration_ > 0)) throw std::invalid_argument("Quintic: duration must be positive");
}

void Quintic::evaluate(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd,
                       Eigen::Ref<Eigen::VectorXd> qdd) const noexcept {
  const double tau = std::clamp((t - t0_) / duration_, 0.0, 1.0);
  const double t2 = tau * tau, t3 = t2 * tau;
  const bool moving = tau > 0 && tau < 1;
  const double s = t3 * (10 - 15 * tau + 6 * t2);
  const double ds = moving ? 30 * t2 * (1 - 2 * tau + t2) / duration_ : 0.0;
  const double dds = moving ? 60 * tau * (1 - 3 * tau + 2 * t2) / (duration_ * duration_) : 0.0;
  q = q0_ + (q1_ - q0_) * s;
  qd = (q1_ - q0_) * ds;
  qdd = (q1_ - q0_) * dds;
}

Circle::Circle(Eigen::VectorXd rest, int ix, int iy, double cx, double cy, double radius,
               double frequency, double phase)
    : rest_(std::move(rest)), ix_(ix), iy_(iy), cx_(cx), cy_(cy), radius_(radius),
      omega_(2 * std::numbers::pi * frequency), phase_(phase) {
  if (ix_ < 0 || iy_ < 0 || ix_ >= rest_.size() || iy_ >= rest_.size() || ix_ == iy_)
    throw std::invalid_argument("Circle: ix and iy must be two different entries");
}

void Circle::evaluate(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd,
                      Eigen::Ref<Eigen::VectorXd> qdd) const noexcept {
  q = rest_;
  qd.setZero();
  qdd.setZero();
  const double w = omega_, angle = w * t + phase_;
  const double c = std::cos(angle), s = std::sin(angle);
  q(ix_) = cx_ + radius_ * c;
  q(iy_) = cy_ + radius_ * s;
  qd(ix_) = -radius_ * w * s;
  qd(iy_) = radius_ * w * c;
  qdd(ix_) = -radius_ * w * w * c;
  qdd(iy_) = -radius_ * w * w * s;
}

}  // namespace mechgen::runtime
