// delta_dynamics_test — the generated Delta robot (delta, delta_balanced) against routes computed
// here from mechanisms/delta.yaml's geometry with Eigen alone (no kernel enters them):
//   * inverse kinematics in closed form (a cos th + b sin th = c per leg, the elbow-out root) gives
//     the runtime's assembled angles; th' and th'' by differentiating |E_i - A_i|^2 = lb^2 give
//     C q#' and C q#'' + D;
//   * inverse dynamics by Newton-Euler: each leg's moment about its hinge axis (the link's central
//     tensor moved to the hinge by parallel axes, the rod half at the elbow, a counter-mass,
//     gravity), the platform's F = m (a - g) carried by the three rods (two-force members: their
//     mass is lumped at their ends), and each actuator's torque from its leg's moment balance with
//     its rod's force; against the runtime's inverse_dynamics, 1e-13 relative;
//   * free motion (u = 0, RK4 at 1e-4 s): T + V conserved, V from every mass's height, T from the
//     stacked mass matrix and from the hinge inertias; the drift falls as dt^4; loops closed;
//   * delta_balanced: g# is the platform's weight alone and every leg's gravity torque vanishes, in
//     any posture and after a parameter change; the balanced Lc against its closed form.
// What these routes cannot see: each leg turns about a fixed hinge axis a (w = th' a) and the
// platform only translates, so the gyroscopic a.(w x J w) and the centripetal a.(s x (w x (w x s)))
// vanish identically, here and in the kernels alike: a wrong sign of either in the generator's
// recursion changes neither the torques nor the energy. work_free_terms_test checks those terms
// by hand (a gimbal, a turning slider), mujoco_spatial_arm_test against MuJoCo's bias forces.
// The energy test, besides, cannot see any force that does no work (any term of v perpendicular
// to q'); its T from the hinge inertias is independent of the kernels' M.
#include "runtime/assembly.hpp"
#include "runtime/dynamics.hpp"
#include "runtime/model.hpp"
#include "runtime/registry.hpp"
#include "runtime/simulation.hpp"

#include "delta_support.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using mechgen::runtime::Model;
using mechgen::runtime::RowMatrix;
using Eigen::AngleAxisd;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::VectorXd;

using namespace mechgen::delta_support;

// Leg i's angle, rate and acceleration for a platform motion (P, P', P''), from the constraint
// (E - A).(E - A) = lb^2 differentiated once and twice, with d = E - A, E' = E_th th' (E_th =
// axis x (E - H)), E'' = E_th th'' + E_thth th'^2 (E_thth = axis x E_th), A' = P', A'' = P'':
//   d.(E_th th' - P') = 0                                 =>  th'  = d.P' / d.E_th
//   |d'|^2 + d.(E_th th'' + E_thth th'^2 - P'') = 0        =>  th'' = (d.P'' - |d'|^2 - th'^2 d.E_thth) / d.E_th
struct LegMotion {
  double th, thd, thdd;
  LegPose pose;
  Vector3d rod;  // unit vector along the rod, from the platform joint to the elbow
};

LegMotion leg_motion(const Delta& d, int i, const Vector3d& P, const Vector3d& Pd, const Vector3d& Pdd) {
  LegMotion m;
  m.th = leg_inverse_kinematics(d, i, P);
  m.pose = leg_pose(d, i, m.th);
  const Vector3d dv = m.pose.elbow - platform_joint(d, i, P);
  const Vector3d E_th = m.pose.axis.cross(m.pose.elbow - m.pose.H);
  const Vector3d E_thth = m.pose.axis.cross(E_th);
  m.thd = dv.dot(Pd) / dv.dot(E_th);
  const Vector3d dd = E_th * m.thd - Pd;
  m.thdd = (dv.dot(Pdd) - dd.squaredNorm() - m.thd * m.thd * dv.dot(E_thth)) / dv.dot(E_th);
  m.rod = dv / d.lb;
  return m;
}

// Newton-Euler for leg i's moving parts (link, rod half at the elbow, counter-mass), about its
// hinge H, projected on the hinge axis: the moment the actuator and the rod must supply.
//   link:         J_H w' + w x (J_H w) - c x (ma g),  J_H = Ra diag(Jax, Ja, Ja) Ra^T + ma (|c|^2 I - c c^T)
//   point mass m at s (from H):  s x m (w' x s + w x (w x s) - g)
// with w = th' axis, w' = th'' axis (a fixed axis).
double leg_required_moment(const Delta& d, const LegMotion& m) {
  const LegPose& p = m.pose;
  const Vector3d w = m.thd * p.axis, wd = m.thdd * p.axis, gv = d.gravity();
  const Matrix3d Jc = p.Ra * Vector3d(d.Jax, d.Ja, d.Ja).asDiagonal() * p.Ra.transpose();
  const Vector3d c = p.com - p.H;
  const Matrix3d JH = Jc + d.ma * (c.squaredNorm() * Matrix3d::Identity() - c * c.transpose());
  Vector3d moment = JH * wd + w.cross(JH * w) - c.cross(d.ma * gv);
  auto point_mass = [&](double mass, const Vector3d& s) {
    moment += s.cross(mass * (wd.cross(s) + w.cross(w.cross(s)) - gv));
  };
  point_mass(d.mb / 2, p.elbow - p.H);
  if (d.mc != 0) point_mass(d.mc, p.counter - p.H);
  return p.axis.dot(moment);
}

// How far a posture is from singular, from the geometry: the smallest sine, over the legs, of the
// angle between the rod and its elbow's path (0: a leg stretched or folded, d.E_th = 0, the
// constraint Jacobian singular in th_i); and the reciprocal condition number of the rods'
// directions (0: the rods cannot hold the platform, the actuation singular).
struct Conditioning {
  double transmission = 1, rods_rcond = 1;
};

Conditioning conditioning(const Delta& d, const VectorXd& q) {
  Conditioning c;
  Matrix3d N;
  for (int i = 0; i < 3; ++i) {
    const LegPose p = leg_pose(d, i, q(3 + i));
    const Vector3d dv = p.elbow - platform_joint(d, i, q.head<3>());
    const Vector3d E_th = p.axis.cross(p.elbow - p.H);
    c.transmission = std::min(c.transmission, std::abs(dv.dot(E_th)) / (dv.norm() * E_th.norm()));
    N.col(i) = dv.normalized();
  }
  const Vector3d sv = Eigen::JacobiSVD<Matrix3d>(N).singularValues();
  c.rods_rcond = sv(2) / sv(0);
  return c;
}

// The legs' inertia about their hinge axes (for an independent kinetic energy).
double leg_hinge_inertia(const Delta& d, const LegPose& p) {
  const Matrix3d Jc = p.Ra * Vector3d(d.Jax, d.Ja, d.Ja).asDiagonal() * p.Ra.transpose();
  const Vector3d c = p.com - p.H;
  double I = p.axis.dot((Jc + d.ma * (c.squaredNorm() * Matrix3d::Identity() - c * c.transpose())) * p.axis);
  I += d.mb / 2 * p.axis.cross(p.elbow - p.H).squaredNorm();
  if (d.mc != 0) I += d.mc * p.axis.cross(p.counter - p.H).squaredNorm();
  return I;
}

struct IndependentSolution {
  std::array<LegMotion, 3> legs;
  Vector3d rod_force;  // s_i: tension of rod i (its force on the platform is s_i rod_i)
  Vector3d u;          // actuator torques
};

// The platform translates: m P'' = m g + sum_i s_i rod_i gives the rod forces s; the rod pulls
// the elbow with -s_i rod_i, so leg i's moment balance about its axis is
//   u_i + axis.((E_i - H_i) x (-s_i rod_i)) = leg_required_moment_i.
// (With phi_i = |E_i - A_i|^2 - lb^2 this is u_i = tau_leg_i + lambda_i dphi_i/dth_i, lambda_i =
// s_i / (2 lb): axis.((E - H) x rod) = rod.E_th = dphi_i/dth_i / (2 lb).)
IndependentSolution independent_inverse_dynamics(const Delta& d, const Vector3d& P, const Vector3d& Pd,
                                                 const Vector3d& Pdd) {
  IndependentSolution out;
  Matrix3d N;
  for (int i = 0; i < 3; ++i) {
    out.legs[static_cast<std::size_t>(i)] = leg_motion(d, i, P, Pd, Pdd);
    N.col(i) = out.legs[static_cast<std::size_t>(i)].rod;
  }
  out.rod_force = N.fullPivLu().solve(d.platform_mass() * (Pdd - d.gravity()));
  for (int i = 0; i < 3; ++i) {
    const LegMotion& m = out.legs[static_cast<std::size_t>(i)];
    out.u(i) = leg_required_moment(d, m) + out.rod_force(i) * m.pose.axis.dot((m.pose.elbow - m.pose.H).cross(m.rod));
  }
  return out;
}

// Potential energy of every mass from its height (datum z = 0).
double potential_energy(const Delta& d, const VectorXd& q) {
  double V = d.platform_mass() * d.g * q(2);
  for (int i = 0; i < 3; ++i) {
    const LegPose p = leg_pose(d, i, q(3 + i));
    V += d.g * (d.ma * p.com.z() + d.mb / 2 * p.elbow.z() + d.mc * p.counter.z());
  }
  return V;
}

// Kinetic energy from the hinge inertias and the platform's mass.
double kinetic_energy(const Delta& d, const VectorXd& q, const VectorXd& qd) {
  double T = 0.5 * d.platform_mass() * qd.head(3).squaredNorm();
  for (int i = 0; i < 3; ++i) T += 0.5 * leg_hinge_inertia(d, leg_pose(d, i, q(3 + i))) * qd(3 + i) * qd(3 + i);
  return T;
}

// ---- the runtime's side -----------------------------------------------------------------------

// q from the platform's position: the runtime's assembly (Newton from the description's guess
// with x, y, z held).
VectorXd assembled(const Model& model, const Vector3d& P) {
  VectorXd q(model.n_coordinates());
  for (int k = 0; k < model.n_coordinates(); ++k) q(k) = model.assembly_guess()[static_cast<std::size_t>(k)];
  q.head(3) = P;
  const std::array<bool, 6> fixed{true, true, true, false, false, false};
  mechgen::runtime::AssemblyWorkspace aws(model);
  const auto r = mechgen::runtime::assemble(model, aws, q, fixed);
  if (!r.ok) throw std::runtime_error("delta assembly failed: " + r.reason);
  return q;
}

struct PlatformState {
  Vector3d P, Pd, Pdd;
};

// Near the centre of the workspace (the assembly guess) and farther out, every one moving.
std::vector<PlatformState> platform_states(std::uint32_t seed) {
  std::vector<PlatformState> s = {
      {{0, 0, -0.83}, {0.4, -0.3, 0.5}, {2.0, 1.5, -3.0}},
      {{0.01, -0.02, -0.84}, {-0.2, 0.1, -0.6}, {-4.0, 0.5, 6.0}},
      {{0.15, -0.10, -0.75}, {0.8, 0.6, -0.4}, {-5.0, 3.0, 8.0}},
      {{-0.18, 0.12, -0.95}, {-0.5, -0.9, 0.7}, {6.0, -2.0, -4.0}},
      {{0.05, 0.22, -0.70}, {0.3, -0.7, -1.0}, {1.0, 7.0, 2.5}},
      {{-0.10, -0.20, -1.00}, {1.2, 0.2, 0.3}, {-3.0, -6.0, 9.0}},
  };
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> xy(-0.2, 0.2), z(-1.0, -0.7), rate(-1, 1), acc(-8, 8);
  for (int k = 0; k < 10; ++k)
    s.push_back({{xy(rng), xy(rng), z(rng)}, {rate(rng), rate(rng), rate(rng)}, {acc(rng), acc(rng), acc(rng)}});
  return s;
}

// Newton-Euler against the runtime's torques, relative to max |u| (why this much: see section 1).
constexpr double kNewtonEulerBound = 1e-13;

// The independent route against the runtime for one model, over platform_states(); returns the
// largest deviation of u relative to max |u| of its state.
double check_against_independent_route(const Model& model, std::uint32_t seed) {
  const Delta d(model);
  mechgen::runtime::Workspace ws(model);
  RowMatrix C(6, 3);
  VectorXd D(6), u(3);
  double worst = 0, min_transmission = 1, min_rods = 1;
  double worst_th = 0, worst_thd = 0, worst_thdd = 0, worst_point = 0;  // printed: the bounds' measure
  for (const auto& s : platform_states(seed)) {
    const std::string at = std::string(model.name()) + " at P = (" + std::to_string(s.P.x()) + ", " +
                           std::to_string(s.P.y()) + ", " + std::to_string(s.P.z()) + ")";
    const IndependentSolution ref = independent_inverse_dynamics(d, s.P, s.Pd, s.Pdd);
    const VectorXd q = assembled(model, s.P);
    // Away from singular postures: both routes divide by d.E_th and by the rods' directions.
    const Conditioning cond = conditioning(d, q);
    EXPECT_GT(cond.transmission, 0.2) << at;
    EXPECT_GT(cond.rods_rcond, 0.05) << at;
    min_transmission = std::min(min_transmission, cond.transmission);
    min_rods = std::min(min_rods, cond.rods_rcond);

    // Positions, rates and accelerations of the legs: the runtime's assembly and C, D against the
    // closed form and its derivatives. Bounds about 100 times the worst measured (printed): th
    // 6.7e-16, th' 8.6e-16, th'' 1.2e-14 (relative to 1 + |value|), the elbows 3.0e-16 m.
    model.complement(q.data(), C.data());
    const VectorXd qd = C * s.Pd;
    model.complement_bias(q.data(), qd.data(), D.data());
    const VectorXd qdd = C * s.Pdd + D;
    for (int i = 0; i < 3; ++i) {
      const LegMotion& m = ref.legs[static_cast<std::size_t>(i)];
      EXPECT_NEAR(q(3 + i), m.th, 1e-13) << at << ": th" << i + 1;
      EXPECT_NEAR(qd(3 + i), m.thd, 1e-13 * (1 + std::abs(m.thd))) << at << ": th" << i + 1 << "'";
      EXPECT_NEAR(qdd(3 + i), m.thdd, 1e-12 * (1 + std::abs(m.thdd))) << at << ": th" << i + 1 << "''";
      worst_th = std::max(worst_th, std::abs(q(3 + i) - m.th));
      worst_thd = std::max(worst_thd, std::abs(qd(3 + i) - m.thd) / (1 + std::abs(m.thd)));
      worst_thdd = std::max(worst_thdd, std::abs(qdd(3 + i) - m.thdd) / (1 + std::abs(m.thdd)));
    }
    // The elbows the kernels place (point_positions) are where the closed form puts them, at rod
    // length from the platform joints.
    VectorXd r(18);
    model.point_positions(q.data(), r.data());
    for (int i = 0; i < 3; ++i) {
      const Vector3d elbow = r.segment<3>(3 * (3 + i)), A = r.segment<3>(3 * i);
      EXPECT_LE((elbow - ref.legs[static_cast<std::size_t>(i)].pose.elbow).norm(), 3e-14) << at;
      EXPECT_LE((A - platform_joint(d, i, s.P)).norm(), 1e-15) << at;
      EXPECT_NEAR((elbow - A).norm(), d.lb, 3e-14) << at;
      worst_point = std::max({worst_point, (elbow - ref.legs[static_cast<std::size_t>(i)].pose.elbow).norm(),
                              std::abs((elbow - A).norm() - d.lb)});
    }

    EXPECT_TRUE(mechgen::runtime::inverse_dynamics(model, ws, q, qd, s.Pdd, u)) << at;
    const double scale = ref.u.cwiseAbs().maxCoeff();
    const double dev = (u - ref.u).cwiseAbs().maxCoeff() / scale;
    worst = std::max(worst, dev);
    EXPECT_LE(dev, kNewtonEulerBound) << at << "\n  runtime      " << u.transpose() << "\n  Newton-Euler "
                          << ref.u.transpose();
  }
  std::printf("%s: %zu states, min transmission %.3f, min rods' rcond %.3f; closed form vs runtime: th %.3g, "
              "th' %.3g, th'' %.3g, elbows %.3g\n", std::string(model.name()).c_str(), platform_states(seed).size(),
              min_transmission, min_rods, worst_th, worst_thd, worst_thdd, worst_point);
  return worst;
}

// ---- 1. inverse dynamics ------------------------------------------------------------------------

// The inverse kinematics' branch is the description's: th = 0.503 at its assembly guess.
TEST(DeltaKinematics, ClosedFormInverseKinematicsIsTheAssemblyGuessBranch) {
  auto model = mechgen::runtime::make_model("delta");
  ASSERT_TRUE(model);
  const Delta d(*model);
  const Vector3d home(model->assembly_guess()[0], model->assembly_guess()[1], model->assembly_guess()[2]);
  for (int i = 0; i < 3; ++i) {
    const double th = leg_inverse_kinematics(d, i, home);
    EXPECT_NEAR(th, model->assembly_guess()[static_cast<std::size_t>(3 + i)], 0.01);
    // The elbow is out: farther from the z axis than the hinge, and below it.
    const LegPose p = leg_pose(d, i, th);
    EXPECT_GT(p.elbow.head<2>().norm(), d.R);
    EXPECT_LT(p.elbow.z(), 0);
    EXPECT_NEAR((p.elbow - platform_joint(d, i, home)).norm(), d.lb, 1e-14);
  }
}

// kNewtonEulerBound (above), 1e-13 relative: both routes are a few hundred double operations on
// the same state; rounding (1e-16) amplified by the divisions by d.E_th and the rod-direction
// solve (their conditioning is asserted above 0.2 and 0.05) measures 8.5e-16 (delta) and 1.1e-15
// (delta_balanced), printed: the bound is about 100 times that. A modelling slip is far above it
// (tried on this route): Jax for Ja about the hinge moves u by 9e-2 of max |u|, the velocity term
// |d'|^2 left out of th'' by 0.16, the rod's moment with the wrong sign by 6.
TEST(DeltaDynamics, InverseDynamicsMatchesNewtonEuler) {
  auto model = mechgen::runtime::make_model("delta");
  ASSERT_TRUE(model);
  const double worst = check_against_independent_route(*model, 11);
  std::printf("delta: inverse dynamics, max deviation from Newton-Euler %.3g (relative to max |u|)\n", worst);
}

// The same with counter-masses on the links (their inertia and weight on the legs).
TEST(DeltaDynamics, BalancedInverseDynamicsMatchesNewtonEuler) {
  auto model = mechgen::runtime::make_model("delta_balanced");
  ASSERT_TRUE(model);
  ASSERT_LT(model->parameter("Lc1"), 0);  // balanced: behind the hinge
  const double worst = check_against_independent_route(*model, 12);
  std::printf("delta_balanced: inverse dynamics, max deviation from Newton-Euler %.3g\n", worst);
}

// The parameters reach the kernels: a heavier platform changes u by its weight through the rods,
// and both routes follow.
TEST(DeltaDynamics, InverseDynamicsFollowsParameters) {
  auto model = mechgen::runtime::make_model("delta");
  const PlatformState s{{0.05, -0.08, -0.9}, {0.3, 0.2, -0.4}, {1.0, -2.0, 3.0}};
  mechgen::runtime::Workspace ws(*model);
  RowMatrix C(6, 3);
  VectorXd u0(3), u1(3);
  VectorXd q = assembled(*model, s.P);
  model->complement(q.data(), C.data());
  ASSERT_TRUE(mechgen::runtime::inverse_dynamics(*model, ws, q, C * s.Pd, s.Pdd, u0));
  model->set_parameter("mp", 2.0);
  model->set_parameter("Ja", 0.01);
  ASSERT_TRUE(mechgen::runtime::inverse_dynamics(*model, ws, q, C * s.Pd, s.Pdd, u1));
  EXPECT_GT((u1 - u0).cwiseAbs().maxCoeff(), 0.5 * u0.cwiseAbs().maxCoeff());
  const IndependentSolution ref = independent_inverse_dynamics(Delta(*model), s.P, s.Pd, s.Pdd);
  EXPECT_LE((u1 - ref.u).cwiseAbs().maxCoeff(), kNewtonEulerBound * ref.u.cwiseAbs().maxCoeff());
}

// ---- 2. energy in free motion ---------------------------------------------------------------------

struct FreeMotion {
  double max_drift = 0;            // max |E(t) - E(0)|, E = T + V (T from the stacked M, V from heights)
  double max_work_gap = 0;         // max |W(t) - (V(t) - V(0))|, W the simulator's integral of g#^T q#'
  double max_kinetic = 0;          // max T
  double max_T_mismatch = 0;       // max |T - T_hinges|, |T - T#| relative to T
  double max_platform_travel = 0;  // max |P(t) - P(0)|
  double min_transmission = 1;     // min of conditioning().transmission over the samples
  mechgen::runtime::SimulationStats stats;
};

FreeMotion free_motion(const Model& model, const Vector3d& P0, const Vector3d& Pd0, double duration, double dt) {
  const Delta d(model);
  mechgen::runtime::SimulationOptions opt;
  opt.integrator = mechgen::runtime::Integrator::rk4;
  opt.duration = duration;
  opt.dt = dt;
  mechgen::runtime::Simulator sim(model, opt);
  sim.set_initial_state(P0, Pd0);
  RowMatrix M(6, 6);
  FreeMotion out;
  double e0 = 0, v0 = 0;
  bool first = true;
  out.stats = sim.run(nullptr, nullptr, [&](const mechgen::runtime::Sample& s) {
    model.mass_matrix(s.q.data(), M.data());
    const double T = 0.5 * s.qd.dot(M * s.qd), V = potential_energy(d, s.q);
    if (first) e0 = T + V, v0 = V, first = false;
    out.max_drift = std::max(out.max_drift, std::abs(T + V - e0));
    out.max_work_gap = std::max(out.max_work_gap, std::abs(s.gravity_work - (V - v0)));
    out.max_kinetic = std::max(out.max_kinetic, T);
    if (T > 0)
      out.max_T_mismatch = std::max({out.max_T_mismatch, std::abs(T - kinetic_energy(d, s.q, s.qd)) / T,
                                     std::abs(T - s.kinetic_energy) / T});
    out.max_platform_travel = std::max(out.max_platform_travel, (s.q.head<3>() - P0).norm());
    out.min_transmission = std::min(out.min_transmission, conditioning(d, s.q).transmission);
  });
  return out;
}

// Thrown upwards and sideways from low in the workspace, without torques: in 0.45 s the platform
// rises 0.39 m (z from -1.0 to -0.615) and falls most of the way back, drifting sideways, the legs
// swinging up and down with it (all three differently); the rods stay more than 40 degrees from a
// singular alignment with their links' motion (asserted: 17). Falling on, it would reach the
// stretched legs at the bottom of the workspace at 0.53 s: hence the duration. (From rest it
// would fall straight there, in 0.26 s.)
//
// Bound: RK4's energy error grows as dt^4; the coarse runs below measure the constant (drift
// 6.4e-9 of max T at dt = 2e-3, 3.8e-10 at 1e-3: ratio 16.6, order 4), which predicts 4e-14 at
// dt = 1e-4 (measured 3.65e-14, |W - dV| 1.85e-14: printed). 4e-12 and 2e-12 are about 100 times
// those, while any inconsistency between the kernels' model and the description's masses (a
// weight missed, an inertia about the wrong axis) drifts by 1e-3 of max T or more, whatever the
// step. T three ways agree to rounding (measured 6.6e-16; bound 1e-13). The loops: the
// simulator's projection closes them to its assembly tolerance, 1e-13 (measured 3.9e-16).
TEST(DeltaFreeMotion, ConservesEnergyAndKeepsItsLoopsClosed) {
  auto model = mechgen::runtime::make_model("delta");
  const Vector3d P0(0.05, -0.04, -1.0), Pd0(0.6, -0.3, 2.5);
  const double duration = 0.45;
  const FreeMotion f = free_motion(*model, P0, Pd0, duration, 1e-4);
  EXPECT_EQ(f.stats.steps, 4500);
  // It really moves, far from singular postures.
  EXPECT_GT(f.max_platform_travel, 0.2);
  EXPECT_GT(f.max_kinetic, 1.0);
  EXPECT_GT(f.min_transmission, 0.3);
  EXPECT_LE(f.max_drift / f.max_kinetic, 4e-12);
  EXPECT_LE(f.max_work_gap / f.max_kinetic, 2e-12);
  // T three ways agree: the stacked M, M# with the independent rates, the hinge inertias.
  EXPECT_LE(f.max_T_mismatch, 1e-13);
  EXPECT_LE(f.stats.max_constraint_residual, 1e-13);
  std::printf("delta free motion %.2f s: travel %.3f m, T max %.3g J, min transmission %.3f, energy drift %.3g "
              "(of max T), |W - dV| %.3g, T mismatch %.3g, max |phi| %.3g\n",
              duration, f.max_platform_travel, f.max_kinetic, f.min_transmission, f.max_drift / f.max_kinetic,
              f.max_work_gap / f.max_kinetic, f.max_T_mismatch, f.stats.max_constraint_residual);

  // The drift is the integrator's: it falls as dt^4 (16 per halving) at coarse steps.
  const FreeMotion f1 = free_motion(*model, P0, Pd0, duration, 1e-3);
  const FreeMotion f2 = free_motion(*model, P0, Pd0, duration, 2e-3);
  const double ratio = f2.max_drift / f1.max_drift;
  EXPECT_GT(ratio, 10);
  EXPECT_LT(ratio, 24);
  std::printf("  drift at dt = 2e-3: %.3g, at 1e-3: %.3g, ratio %.1f\n", f2.max_drift / f2.max_kinetic,
              f1.max_drift / f1.max_kinetic, ratio);
}

// The balanced Delta, thrown more gently (its legs' weight no longer pulls the platform down: the
// first throw reaches the top of the workspace): heavier legs (the counter-masses' inertia), the
// legs' Ep constant, the platform's weight only.
TEST(DeltaFreeMotion, BalancedConservesEnergy) {
  auto model = mechgen::runtime::make_model("delta_balanced");
  const Vector3d P0(0.05, -0.04, -0.9), Pd0(0.6, -0.3, 1.0);
  const FreeMotion f = free_motion(*model, P0, Pd0, 0.4, 1e-4);
  EXPECT_GT(f.max_platform_travel, 0.1);
  EXPECT_GT(f.min_transmission, 0.3);
  EXPECT_LE(f.max_drift / f.max_kinetic, 4e-12);  // measured 3.58e-14; bounds as above
  EXPECT_LE(f.max_T_mismatch, 1e-13);
  EXPECT_LE(f.stats.max_constraint_residual, 1e-13);
  std::printf("delta_balanced free motion: travel %.3f m, min transmission %.3f, energy drift %.3g, max |phi| %.3g\n",
              f.max_platform_travel, f.min_transmission, f.max_drift / f.max_kinetic, f.stats.max_constraint_residual);
}

// ---- 3. static balancing of the legs ----------------------------------------------------------------

// The closed form (delta_balanced.yaml): each leg's own weight, link and rod half at the elbow,
// cancelled by mc at Lc on the link's axis: ma lga + mb la / 2 + mc Lc = 0.
double balanced_Lc(const Model& m) {
  return -(m.parameter("ma") * m.parameter("lga") + m.parameter("mb") * m.parameter("la") / 2) / m.parameter("mc");
}

Vector3d reduced_gravity(const Model& m, const VectorXd& q) {
  Vector3d g;
  m.reduced_gravity(q.data(), g.data());
  return g;
}

// g# = C^T g from the stacked gravity and the complement (not the reduced kernel).
Vector3d projected_gravity(const Model& m, const VectorXd& q, VectorXd& g_stacked) {
  RowMatrix C(6, 3);
  g_stacked.resize(6);
  m.gravity(q.data(), g_stacked.data());
  m.complement(q.data(), C.data());
  return C.transpose() * g_stacked;
}

void expect_balanced(const Model& balanced, const Model& plain, const std::string& what) {
  const Delta d(balanced);
  const Vector3d weight(0, 0, d.platform_mass() * d.g);
  const double leg_scale = (d.ma * d.lga + d.mb * d.la / 2) * d.g;  // an unbalanced leg's torque
  for (int k = 1; k <= 3; ++k)
    EXPECT_NEAR(balanced.parameter("Lc" + std::to_string(k)), balanced_Lc(balanced), 1e-15 * std::abs(balanced_Lc(balanced)))
        << what;
  for (const auto& s : platform_states(21)) {
    const std::string at = what + " at P = (" + std::to_string(s.P.x()) + ", " + std::to_string(s.P.y()) + ", " +
                           std::to_string(s.P.z()) + ")";
    const VectorXd q = assembled(balanced, s.P);
    VectorXd g_stacked;
    const Vector3d g_projected = projected_gravity(balanced, q, g_stacked);
    // g# is the platform's weight alone, through either route.
    EXPECT_LE((reduced_gravity(balanced, q) - weight).cwiseAbs().maxCoeff(), 1e-12 * weight.z()) << at;
    EXPECT_LE((g_projected - weight).cwiseAbs().maxCoeff(), 1e-12 * weight.z()) << at;
    // Each leg's own gravity torque vanishes (the stacked g for th_i).
    EXPECT_LE(g_stacked.tail(3).cwiseAbs().maxCoeff(), 1e-12 * leg_scale) << at;
    // And the legs' potential is constant: every leg's mass centre stays at its hinge's height.
    EXPECT_NEAR(potential_energy(d, q), d.platform_mass() * d.g * s.P.z(), 1e-12 * weight.z()) << at;
    // Unbalanced, the legs' weight is carried too: g# is not the platform's weight.
    const Vector3d g_plain = reduced_gravity(plain, assembled(plain, s.P));
    EXPECT_GT((g_plain - weight).norm(), 0.2 * weight.z()) << at;
  }
}

TEST(DeltaBalancing, LegsCarryNoWeightOfTheirOwn) {
  auto balanced = mechgen::runtime::make_model("delta_balanced");
  auto plain = mechgen::runtime::make_model("delta");
  ASSERT_TRUE(balanced && plain);
  ASSERT_EQ(balanced->balance_unknowns().size(), 3u);
  EXPECT_EQ(balanced->balance_unknowns()[0], "Lc1");
  EXPECT_NEAR(balanced_Lc(*balanced), -0.15, 1e-15);  // -(0.8 0.15 + 0.2 0.3 / 2) / 1.0
  expect_balanced(*balanced, *plain, "defaults");

  // Other masses: re-balanced, the counter-masses move and the legs are balanced again (the
  // kernels hold Lc symbolically).
  for (auto* m : {balanced.get(), plain.get()}) {
    m->set_parameter("ma", 1.1);
    m->set_parameter("mb", 0.35);
    m->set_parameter("mp", 1.2);
  }
  balanced->set_parameter("mc", 0.7);
  balanced->balance();
  EXPECT_NEAR(balanced->parameter("Lc2"), -(1.1 * 0.15 + 0.35 * 0.3 / 2) / 0.7, 1e-15);
  expect_balanced(*balanced, *plain, "heavier");
}

}  // namespace
