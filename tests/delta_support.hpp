// delta_support.hpp — the Delta's geometry (mechanisms/delta.yaml, parts/delta_leg.yaml) worked
// out independently of mechgen, for the tests that check the kernels and the assembly against it:
// the parameters by name, each leg's pose, the platform joints and the closed-form inverse
// kinematics of a leg (the elbow-out root).
#pragma once

#include "runtime/model.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mechgen::delta_support {

using mechgen::runtime::Model;
using Eigen::AngleAxisd;
using Eigen::Matrix3d;
using Eigen::Vector3d;

// ---- the description's geometry (delta.yaml, parts/delta_leg.yaml), independently -------------

// Parameters read by name; delta_balanced adds a counter-mass mc at Lc_i on link i's axis.
struct Delta {
  double R, r, la, lb, ma, lga, Jax, Ja, mb, mp, g;
  double mc = 0;
  std::array<double, 3> Lc{0, 0, 0};

  explicit Delta(const Model& m)
      : R(m.parameter("R")), r(m.parameter("r")), la(m.parameter("la")), lb(m.parameter("lb")),
        ma(m.parameter("ma")), lga(m.parameter("lga")), Jax(m.parameter("Jax")), Ja(m.parameter("Ja")),
        mb(m.parameter("mb")), mp(m.parameter("mp")), g(m.parameter("g")) {
    if (mechgen::runtime::index_of(m.parameter_names(), "mc") >= 0) {
      mc = m.parameter("mc");
      Lc = {m.parameter("Lc1"), m.parameter("Lc2"), m.parameter("Lc3")};
    }
  }
  // What translates with the platform: its body and the three rod halves at its joints.
  double platform_mass() const { return mp + 1.5 * mb; }
  Vector3d gravity() const { return Vector3d(0, 0, -g); }
};

// Leg i's base frame is turned by i 2 pi / 3 about z.
inline double leg_angle_on_base(int i) { return i * 2 * M_PI / 3; }

// Leg i (0, 1, 2) at angle th, in ground coordinates.
struct LegPose {
  Matrix3d Ra;       // arm frame: the base turned by alpha_i about z, then by th about its y
  Vector3d H;        // hinge: the arm frame's origin, R along the base's x
  Vector3d axis;     // the hinge axis: the base's y (= the arm's y)
  Vector3d elbow;    // la along the arm's x
  Vector3d com;      // the link's centre of mass, lga along the arm's x
  Vector3d counter;  // the counter-mass (delta_balanced), Lc_i along the arm's x
};

inline LegPose leg_pose(const Delta& d, int i, double th) {
  const Matrix3d Rb = AngleAxisd(leg_angle_on_base(i), Vector3d::UnitZ()).toRotationMatrix();
  LegPose p;
  p.Ra = Rb * AngleAxisd(th, Vector3d::UnitY()).toRotationMatrix();
  p.H = Rb * Vector3d(d.R, 0, 0);
  p.axis = Rb.col(1);
  p.elbow = p.H + p.Ra * Vector3d(d.la, 0, 0);
  p.com = p.H + p.Ra * Vector3d(d.lga, 0, 0);
  p.counter = p.H + p.Ra * Vector3d(d.Lc[static_cast<std::size_t>(i)], 0, 0);
  return p;
}

// A_i = P + r [cos a_i, sin a_i, 0].
inline Vector3d platform_joint(const Delta& d, int i, const Vector3d& P) {
  const double a = leg_angle_on_base(i);
  return P + d.r * Vector3d(std::cos(a), std::sin(a), 0);
}

// Closed-form inverse kinematics of leg i. In the leg's base frame the platform centre is
// (px, py, pz), the elbow (R + la cos th, 0, -la sin th) and A_i = (px + r, py, pz), so
// |E - A|^2 = lb^2 reads a cos th + b sin th = c with u = R - r - px:
//   a = 2 la u,  b = 2 la pz,  c = lb^2 - la^2 - u^2 - py^2 - pz^2,
//   th = atan2(b, a) +- acos(c / hypot(a, b)).
// The + root is the elbow-out branch of the description's assembly guess (th = 0.503 at
// (0, 0, -0.83); the - root there is -3.29, the elbow folded up and in).
inline double leg_inverse_kinematics(const Delta& d, int i, const Vector3d& P) {
  const Vector3d p = AngleAxisd(-leg_angle_on_base(i), Vector3d::UnitZ()) * P;
  const double u = d.R - d.r - p.x();
  const double a = 2 * d.la * u, b = 2 * d.la * p.z();
  const double c = d.lb * d.lb - d.la * d.la - u * u - p.y() * p.y() - p.z() * p.z();
  const double rho = std::hypot(a, b);
  if (!(std::abs(c) < rho)) throw std::domain_error("platform out of leg " + std::to_string(i + 1) + "'s reach");
  return std::atan2(b, a) + std::acos(c / rho);
}

}  // namespace mechgen::delta_support
