// trajectory.cpp — see trajectory.hpp.
#include "runtime/trajectory.hpp"

#include "runtime/singularity.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <span>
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

// ---- PointPath ---------------------------------------------------------------------------------

namespace mechgen::runtime {

namespace {

constexpr double kPointTolerance = 1e-13;  // max |r(q) - r_d| at a solution (m)
constexpr int kMaxNewton = 50;
constexpr double kSingularRcond = 1e-9;    // reciprocal condition of J# below which it is singular
constexpr double kMaxStep = 0.5;           // Newton step clamp (max |dq#|, rad or m)

std::string vec_text(const Eigen::Ref<const Eigen::VectorXd>& v) {
  std::string s = "(";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%s%.6g", i ? ", " : "", v(i));
    s += buf;
  }
  return s + ")";
}

std::string num_text(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

}  // namespace

PointTarget PointTarget::circle(Eigen::VectorXd centre, double radius, double frequency) {
  if (centre.size() < 2) throw std::invalid_argument("PointPath circle: the centre needs at least two entries");
  if (!(radius >= 0) || !std::isfinite(radius)) throw std::invalid_argument("PointPath circle: r must be finite and >= 0");
  if (!(frequency > 0) || !std::isfinite(frequency))
    throw std::invalid_argument("PointPath circle: f must be positive and finite");
  PointTarget t;
  t.kind = Kind::circle;
  t.centre = std::move(centre);
  t.radius = radius;
  t.frequency = frequency;
  return t;
}

PointTarget PointTarget::line(Eigen::VectorXd a, Eigen::VectorXd b, double duration) {
  if (a.size() != b.size() || a.size() < 1) throw std::invalid_argument("PointPath line: A and B differ in size");
  if (!(duration > 0) || !std::isfinite(duration))
    throw std::invalid_argument("PointPath line: T must be positive and finite");
  PointTarget t;
  t.kind = Kind::line;
  t.a = std::move(a);
  t.b = std::move(b);
  t.duration = duration;
  return t;
}

void PointTarget::evaluate(double t, Eigen::Ref<Eigen::VectorXd> r, Eigen::Ref<Eigen::VectorXd> rd,
                           Eigen::Ref<Eigen::VectorXd> rdd) const noexcept {
  if (kind == Kind::circle) {
    const double w = 2 * std::numbers::pi * frequency, c = std::cos(w * t), s = std::sin(w * t);
    r = centre;
    rd.setZero();
    rdd.setZero();
    r(0) += radius * c;
    r(1) += radius * s;
    rd(0) = -radius * w * s;
    rd(1) = radius * w * c;
    rdd(0) = -radius * w * w * c;
    rdd(1) = -radius * w * w * s;
    return;
  }
  // Back and forth: u in [0, 2) over the period 2T; forward on [0, 1), backward on [1, 2).
  const double T = duration, period = 2 * T;
  double phase = std::fmod(t, period);
  if (phase < 0) phase += period;
  double u = phase / T, du = 1 / T;
  if (u > 1) {
    u = 2 - u;
    du = -du;
  }
  const double u2 = u * u, u3 = u2 * u;
  const double s = u3 * (10 - 15 * u + 6 * u2);
  const double ds = 30 * u2 * (1 - 2 * u + u2) * du;
  const double dds = 60 * u * (1 - 3 * u + 2 * u2) * du * du;
  r = a + (b - a) * s;
  rd = (b - a) * ds;
  rdd = (b - a) * dds;
}

PointPath::PointPath(const Model& model, std::string_view point, PointTarget target,
                     const Eigen::VectorXd* q_start)
    : model_(model), name_(point), point_(index_of(model.point_names(), point)),
      nd_(model.n_dimensions()), ni_(model.n_independent()), nc_(model.n_coordinates()),
      target_(std::move(target)), independent_(new bool[static_cast<std::size_t>(model.n_coordinates())]()),
      aws_(model) {
  if (point_ < 0) {
    std::string known;
    for (std::string_view p : model.point_names()) known += (known.empty() ? "" : ", ") + std::string(p);
    throw std::invalid_argument("PointPath: " + std::string(model.name()) + " has no point '" + name_ +
                                "' (points: " + (known.empty() ? "none" : known) + ")");
  }
  if (nd_ != ni_)
    throw std::invalid_argument("PointPath: point '" + name_ + "' has " + std::to_string(nd_) +
                                " dimensions but " + std::string(model.name()) + " has " +
                                std::to_string(ni_) +
                                " independent coordinates; inverse kinematics of a point needs as many "
                                "dimensions as independent coordinates (a square J#)");
  if (target_.size() != nd_)
    throw std::invalid_argument("PointPath: the target has " + std::to_string(target_.size()) +
                                " entries, the point " + std::to_string(nd_) + " dimensions");
  for (int i : model.independent_indices()) independent_[static_cast<std::size_t>(i)] = true;
  const int rows = model.n_points() * nd_;
  J_full_.resize(rows, nc_);
  Jp_.resize(nd_, nc_);
  C_.resize(nc_, ni_);
  Jr_.resize(nd_, ni_);
  q_.resize(nc_);
  q_closed_.resize(nc_);
  qd_.resize(nc_);
  qdd_.resize(nc_);
  r_all_.resize(rows);
  c_all_.resize(rows);
  D_.resize(nc_);
  r_.resize(nd_);
  rd_.resize(nd_);
  rdd_.resize(nd_);
  e_.resize(nd_);
  step_.resize(ni_);
  rhs_.resize(nd_);
  qi_dd_.resize(ni_);
  lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>(ni_);

  if (q_start) {
    if (q_start->size() != nc_) throw std::invalid_argument("PointPath: q_start must hold every coordinate");
    q_ = *q_start;
  } else {
    for (int i = 0; i < nc_; ++i) q_(i) = model.assembly_guess()[static_cast<std::size_t>(i)];
  }
  // A singular start (rr stretched at q = 0) would never leave the singular set: move off it.
  auto start_singular = [&] {
    if (model_.n_constraints() > 0 &&
        !assemble_from(model_, aws_, q_, std::span<const bool>(independent_.get(), static_cast<std::size_t>(nc_)), q_)
             .ok)
      return false;
    point_jacobian_independent();
    lu_.compute(Jr_);
    return !(lu_.rcond() > kSingularRcond);
  };
  if (start_singular())
    for (int i : model.independent_indices()) q_(i) += 0.5;

  // Follow one period: the path's errors surface here, not in the middle of a simulation.
  Eigen::VectorXd q(ni_), qd(ni_), qdd(ni_), q_at_0;
  const int samples = 64;
  for (int k = 0; k <= samples; ++k) {
    solve(period() * k / samples, q, qd, qdd);
    if (k == 0) q_at_0 = q_;
  }
  q_ = q_at_0;
  failure_.clear();
  failure_singular_ = false;
}

double PointPath::period() const noexcept {
  return target_.kind == PointTarget::Kind::circle ? 1 / target_.frequency : 2 * target_.duration;
}

void PointPath::point_jacobian_independent() const {
  model_.point_jacobian(q_.data(), J_full_.data());
  Jp_ = J_full_.middleRows(static_cast<Eigen::Index>(point_) * nd_, nd_);
  model_.complement(q_.data(), C_.data());
  Jr_.noalias() = Jp_ * C_;
}

bool PointPath::newton(double t, std::string& why, bool& singular) const {
  singular = false;
  const std::span<const bool> fixed(independent_.get(), static_cast<std::size_t>(nc_));
  const auto ind = model_.independent_indices();
  double residual = 0;
  bool polished = false;  // one Newton step after the tolerance is met: to rounding (quadratic)
  for (int it = 0; it <= kMaxNewton; ++it) {
    iterations_ = it;
    if (model_.n_constraints() > 0) {
      // From the last closed posture (q_ itself at first): its mode is kept.
      const AssemblyResult a = assemble_from(model_, aws_, q_, fixed, it == 0 ? q_ : q_closed_);
      if (!a.ok) {
        why = "point '" + name_ + "': the loops cannot be closed during inverse kinematics at t = " +
              num_text(t) + " (r_d = " + vec_text(r_) + "): " + a.reason;
        singular = a.status == AssemblyStatus::singular;
        return false;
      }
    }
    model_.point_positions(q_.data(), r_all_.data());
    e_ = r_ - r_all_.segment(static_cast<Eigen::Index>(point_) * nd_, nd_);
    residual = e_.cwiseAbs().maxCoeff();
    if (!std::isfinite(residual)) {
      why = "point '" + name_ + "': inverse kinematics is not finite at t = " + num_text(t);
      return false;
    }
    point_jacobian_independent();
    lu_.compute(Jr_);
    // An exactly singular J# (a zero pivot) gives Eigen's estimate as NaN: it is rcond 0.
    const double estimate = lu_.rcond();
    const double rcond = std::isnan(estimate) ? 0.0 : estimate;
    if (!(rcond > kSingularRcond)) {
      why = "singular posture: the Jacobian of point '" + name_ + "' with respect to q# is singular (rcond " +
            num_text(rcond) + ") at t = " + num_text(t) + ", r_d = " + vec_text(r_) +
            " (residual " + num_text(residual) +
            " m): the path reaches a stretched or folded posture, or leaves the workspace";
      singular = true;
      return false;
    }
    if (residual <= kPointTolerance) {
      if (polished || residual == 0) return true;
      polished = true;
    }
    step_.noalias() = lu_.solve(e_);
    const double big = step_.cwiseAbs().maxCoeff();
    if (big > kMaxStep) step_ *= kMaxStep / big;
    q_closed_ = q_;
    for (int i = 0; i < ni_; ++i) q_(ind[static_cast<std::size_t>(i)]) += step_(i);
  }
  why = "point '" + name_ + "' cannot reach r_d = " + vec_text(r_) + " at t = " + num_text(t) +
        ": Newton did not converge in " + std::to_string(kMaxNewton) + " iterations (residual " +
        num_text(residual) + " m); the path leaves the workspace";
  return false;
}

void PointPath::solve(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd,
                      Eigen::Ref<Eigen::VectorXd> qdd) const {
  target_.evaluate(t, r_, rd_, rdd_);
  q_prev_ = q_;
  std::string why;
  bool singular = false;
  if (!newton(t, why, singular)) {
    q_ = q_prev_;  // keep the last good warm start
    if (singular) throw SingularPosture(why);
    throw std::runtime_error(why);
  }
  // lu_ holds J# at the solution. Rates: J# q#' = r_d'.
  const auto ind = model_.independent_indices();
  step_.noalias() = lu_.solve(rd_);
  qd_.noalias() = C_ * step_;
  model_.complement_bias(q_.data(), qd_.data(), D_.data());
  model_.point_bias(q_.data(), qd_.data(), c_all_.data());
  // r'' = Jp q'' + c,  q'' = C q#'' + D:  J# q#'' = r_d'' - c - Jp D.
  rhs_ = rdd_ - c_all_.segment(static_cast<Eigen::Index>(point_) * nd_, nd_);
  rhs_.noalias() -= Jp_ * D_;
  qi_dd_.noalias() = lu_.solve(rhs_);
  for (int i = 0; i < ni_; ++i) q(i) = q_(ind[static_cast<std::size_t>(i)]);
  qd = step_;
  qdd = qi_dd_;
}

void PointPath::evaluate(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd,
                         Eigen::Ref<Eigen::VectorXd> qdd) const noexcept {
  try {
    solve(t, q, qd, qdd);
  } catch (const std::exception& e) {
    failure_singular_ = dynamic_cast<const SingularPosture*>(&e) != nullptr;
    try {
      failure_ = e.what();
    } catch (...) {
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    q.setConstant(nan);
    qd.setConstant(nan);
    qdd.setConstant(nan);
  }
}

}  // namespace mechgen::runtime
