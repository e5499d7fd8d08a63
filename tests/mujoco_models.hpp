// mujoco_models.hpp — MJCF of the built-in mechanisms built from a Model's own parameter values,
// and a MuJoCo model/data pair loaded from MJCF text. Shared by the MuJoCo comparison tests and
// the benchmarks, so that both measure the same MuJoCo mechanisms.
//   rr_mjcf:          the planar rr arm (hinges about z).
//   five_bar_mjcf:    the five-bar's two legs, the loop closed by a `connect` equality.
//   spatial_arm_mjcf: the 3D arm (yaw z, pitch y, pitch y) with full inertia tensors (as
//                     fullinertia, or principal moments and axes); the forearm's tensor turned by
//                     MuJoCo itself (a welded child body).
//   delta_mjcf:       the Delta: platform on three slides, proximal hinges, each distal rod a
//                     dumbbell on a universal joint at the elbow, its loop closed by a `connect`;
//                     with delta_mujoco_state (our state in MuJoCo's joints) and
//                     hard_constrained_accelerations (a KKT solve on MuJoCo's own M, bias, J).
//
// Planar inertia (rr, five-bar): each link's diaginertia = (1e-6, Jz, Jz) in its body frame, x
// along the link and z the hinge axis, so Izz = Jz exactly. With every hinge about z, each body's
// angular velocity is w z, along a principal axis: its rotational energy is Izz w^2 / 2 and its
// gyroscopic torque w x (I w) = 0. Ixx and Iyy never enter M, the bias forces or the
// accelerations; they only have to be valid for MuJoCo (positive, Ixx + Iyy >= Izz): Ixx = 1e-6
// (a slender link), Iyy = Jz.
#pragma once

#include "runtime/model.hpp"
#include "runtime/registry.hpp"

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unistd.h>
#include <vector>

namespace mechgen::mujoco {

// The rr arm: hinges about z at the base and at l1 along link 1, each link's CoM at lg along its x
// axis, gravity -g along y, no contacts, damping or armature.
inline std::string rr_mjcf(const runtime::Model& rr) {
  std::ostringstream xml;
  xml.precision(17);
  const auto link = [&](const char* joint, double lg, double m, double Jz) {
    xml << "<joint name=\"" << joint << "\" type=\"hinge\" axis=\"0 0 1\" pos=\"0 0 0\" damping=\"0\" "
        << "armature=\"0\"/>\n"
        << "<inertial pos=\"" << lg << " 0 0\" mass=\"" << m << "\" diaginertia=\"1e-6 " << Jz << " "
        << Jz << "\"/>\n";
  };
  xml << "<mujoco model=\"rr\">\n"
      << "<compiler angle=\"radian\"/>\n"
      << "<option gravity=\"0 " << -rr.parameter("g") << " 0\">\n"
      << "<flag contact=\"disable\"/>\n"
      << "</option>\n"
      << "<worldbody>\n"
      << "<body name=\"link1\" pos=\"0 0 0\">\n";
  link("th1", rr.parameter("lg1"), rr.parameter("m1"), rr.parameter("Jz1"));
  xml << "<body name=\"link2\" pos=\"" << rr.parameter("l1") << " 0 0\">\n";
  link("th2", rr.parameter("lg2"), rr.parameter("m2"), rr.parameter("Jz2"));
  xml << "</body>\n</body>\n</worldbody>\n</mujoco>\n";
  return xml.str();
}

// The five-bar's two legs in the pose q (coordinates x, y, th11, th12, th21, th22): hinge chains
// (z axes) from the bases (-d/2, 0) and (d/2, 0), the loop closed by a `connect` equality between
// the ends of the two distal links, a soft constraint with time constant 2 timesteps. The bodies
// are written in the pose q and each joint's `ref` is that pose's angle, so qpos0 is q (MuJoCo
// takes the connect's second anchor from qpos0). MJCF joint order: th11, th12, th21, th22.
inline std::string five_bar_mjcf(const runtime::Model& m, const Eigen::VectorXd& q, double timestep) {
  std::ostringstream xml;
  xml.precision(17);
  const auto hinge = [&](const std::string& name, double ref) {
    xml << "<joint name=\"" << name << "\" type=\"hinge\" axis=\"0 0 1\" pos=\"0 0 0\" ref=\"" << ref
        << "\" damping=\"0\" armature=\"0\" limited=\"false\"/>\n";
  };
  const auto inertial = [&](double lg, double mass, double Jz) {
    xml << "<inertial pos=\"" << lg << " 0 0\" mass=\"" << mass << "\" diaginertia=\"1e-6 " << Jz << " " << Jz
        << "\"/>\n";
  };
  xml << "<mujoco model=\"five_bar\">\n"
      << "<compiler angle=\"radian\"/>\n"
      << "<option gravity=\"0 " << -m.parameter("g") << " 0\" timestep=\"" << timestep
      << "\" integrator=\"RK4\">\n"
      << "<flag contact=\"disable\"/>\n"
      << "</option>\n"
      << "<worldbody>\n";
  const double base_x[2] = {-m.parameter("d") / 2, m.parameter("d") / 2};
  for (int i = 0; i < 2; ++i) {
    const std::string leg = "leg" + std::to_string(i + 1);
    const double th1 = q(2 + 2 * i), th2 = q(3 + 2 * i);
    xml << "<body name=\"" << leg << "_link1\" pos=\"" << base_x[i] << " 0 0\" axisangle=\"0 0 1 " << th1 << "\">\n";
    hinge(leg + "_th1", th1);
    inertial(m.parameter("lg1"), m.parameter("m1"), m.parameter("Jz1"));
    xml << "<body name=\"" << leg << "_link2\" pos=\"" << m.parameter("l1") << " 0 0\" axisangle=\"0 0 1 "
        << th2 << "\">\n";
    hinge(leg + "_th2", th2);
    inertial(m.parameter("lg2"), m.parameter("m2"), m.parameter("Jz2"));
    xml << "</body>\n</body>\n";
  }
  xml << "</worldbody>\n"
      << "<equality>\n"
      << "<connect body1=\"leg1_link2\" body2=\"leg2_link2\" anchor=\"" << m.parameter("l2")
      << " 0 0\" solref=\"" << 2 * timestep << " 1\"/>\n"
      << "</equality>\n"
      << "</mujoco>\n";
  return xml.str();
}

// How spatial_arm_mjcf hands MuJoCo each body's central tensor {xx yy zz xy xz yz} (the
// tensor's own entries, in the frame's coordinates):
//   full:      <inertial fullinertia="xx yy zz xy xz yz">, MuJoCo diagonalises it. MuJoCo 2.2.2's
//              decomposition is loose: the tensor rebuilt from its body_inertia and body_iquat
//              differs from the given one by up to 2.5e-9 kg m^2 (3e-7 of the forearm's largest
//              moment; measured on these tensors), so M differs from ours by about 2e-8 relative.
//   principal: <inertial diaginertia="l1 l2 l3" quat="...">, the tensor's eigenvalues and
//              principal axes from Eigen's SelfAdjointEigenSolver (exact to rounding); MuJoCo
//              turns the principal moments back into the frame itself.
enum class InertiaForm { full, principal };

// spatial_arm (mechanisms/spatial_arm.yaml): the column turns about z at the origin, the upper arm
// pitches about y at h above it, the forearm about y at l2 along the upper arm's x; gravity -g
// along z, no contacts, damping or armature. Each body's central tensor at its com, in the
// frame's coordinates, in the given form.
// The forearm's tensor is given in axes turned by a3 about x. MuJoCo 2.2.2 rejects fullinertia
// together with an inertial quat or axisangle ("multiple orientation specifiers"), so the turn is
// MuJoCo's own in another way, the same for both forms: the forearm body (the joint, the tip site)
// carries no inertial, and a welded child body "forearm_axes" at the com (c3, forearm
// coordinates), turned by axisangle="1 0 0 a3", carries mass m3 and the unturned tensor. MuJoCo
// composes the tensor's principal axes with the child's orientation; we never rotate it ourselves.
// MJCF joint order: th1, th2, th3 (= ours); the site "tip" is the description's point tip.
inline std::string spatial_arm_mjcf(const runtime::Model& m, InertiaForm form = InertiaForm::principal) {
  std::ostringstream xml;
  xml.precision(17);
  const auto p = [&](std::string_view name) { return m.parameter(name); };
  const auto hinge = [&](const char* name, const char* axis) {
    xml << "<joint name=\"" << name << "\" type=\"hinge\" axis=\"" << axis << "\" pos=\"0 0 0\" damping=\"0\" "
        << "armature=\"0\" limited=\"false\"/>\n";
  };
  // <inertial> at pos with the mass and the tensor {xx yy zz xy xz yz} of body k (1, 2, 3).
  const auto inertial = [&](const std::string& pos, int k) {
    const char digit = static_cast<char>('0' + k);
    const auto I = [&](char a, char b) { return p(std::string{'I', digit, a, b}); };
    xml << "<inertial pos=\"" << pos << "\" mass=\"" << p(std::string{'m', digit}) << "\" ";
    if (form == InertiaForm::full) {
      xml << "fullinertia=\"" << I('x', 'x') << " " << I('y', 'y') << " " << I('z', 'z') << " " << I('x', 'y') << " "
          << I('x', 'z') << " " << I('y', 'z') << "\"/>\n";
      return;
    }
    Eigen::Matrix3d tensor;
    tensor << I('x', 'x'), I('x', 'y'), I('x', 'z'), I('x', 'y'), I('y', 'y'), I('y', 'z'), I('x', 'z'), I('y', 'z'),
        I('z', 'z');
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(tensor);
    Eigen::Matrix3d axes = eig.eigenvectors();      // tensor = axes diag(moments) axes^T
    if (axes.determinant() < 0) axes.col(2) *= -1;  // a rotation
    const Eigen::Quaterniond turn(axes);
    xml << "diaginertia=\"" << eig.eigenvalues()(0) << " " << eig.eigenvalues()(1) << " " << eig.eigenvalues()(2)
        << "\" quat=\"" << turn.w() << " " << turn.x() << " " << turn.y() << " " << turn.z() << "\"/>\n";
  };
  const auto vec = [&](double a, double b, double c) {
    std::ostringstream v;
    v.precision(17);
    v << a << " " << b << " " << c;
    return v.str();
  };
  xml << "<mujoco model=\"spatial_arm\">\n"
      << "<compiler angle=\"radian\"/>\n"
      << "<option gravity=\"0 0 " << -p("g") << "\">\n"
      << "<flag contact=\"disable\"/>\n"
      << "</option>\n"
      << "<worldbody>\n"
      << "<body name=\"column\" pos=\"0 0 0\">\n";
  hinge("th1", "0 0 1");
  inertial(vec(0, 0, p("c1z")), 1);
  xml << "<body name=\"upper_arm\" pos=\"" << vec(0, 0, p("h")) << "\">\n";
  hinge("th2", "0 1 0");
  inertial(vec(p("c2x"), p("c2y"), p("c2z")), 2);
  xml << "<body name=\"forearm\" pos=\"" << vec(p("l2"), 0, 0) << "\">\n";
  hinge("th3", "0 1 0");
  xml << "<site name=\"tip\" pos=\"" << vec(p("l3"), 0, 0) << "\"/>\n"
      << "<body name=\"forearm_axes\" pos=\"" << vec(p("c3x"), p("c3y"), p("c3z")) << "\" axisangle=\"1 0 0 "
      << p("a3") << "\">\n";
  inertial("0 0 0", 3);
  xml << "</body>\n</body>\n</body>\n</body>\n</worldbody>\n</mujoco>\n";
  return xml.str();
}

// "prefix" i "suffix" for i in 0..9 (names of legs, joints and sites; gcc 12 warns falsely on
// "literal" + std::to_string(i) under -Werror=restrict).
inline std::string numbered(const char* prefix, int i, const char* suffix = "") {
  std::string s(prefix);
  s += static_cast<char>('0' + i);
  s += suffix;
  return s;
}

// The Delta (mechanisms/delta.yaml) written in the assembled pose q = (x, y, z, th1, th2, th3).
// MuJoCo 2.2.2 has no distance equality (mjEQ_DISTANCE is "unsupported, will cause an error if
// used"), so each distal rod is a body:
//   * platform: three slide joints x, y, z (ref = the pose's values, so qpos is our x, y, z), mass
//     mp; it only translates, so its rotational inertia (any valid one) never enters.
//   * leg i (base turned by (i - 1) 2 pi / 3 about z): the proximal link, a hinge th_i about its y
//     axis at R from the centre, x along the link; com lga along x, diaginertia (Jax, Ja, Ja).
//   * rod i: a body at the elbow (la along the link) with its x axis along the rod in the pose
//     (y the link's hinge axis made orthogonal to it), two hinges about its z then its (turned)
//     y axis: a universal joint, which leaves the rod no spin of its own. Its inertial (delta.yaml;
//     delta_rods_mjcf gives delta_rods.yaml's cylinder instead) is the
//     dumbbell of two point masses mb/2 at its ends: mass mb at lb/2, inertia mb lb^2/4 across
//     the rod and rod_spin_inertia along it. Two point masses at the ends have exactly the kinetic
//     and potential energy of the description's lumped model (mb/2 at the elbow, mb/2 at the
//     platform joint); their inertia along the rod is 0, which MuJoCo rejects (every principal
//     moment must be positive), hence a tiny rod_spin_inertia. The universal joint drives the
//     rod's spin with the mechanism's motion, so that spin inertia adds rod_spin_inertia w_axial^2
//     / 2 of kinetic energy: the only difference from our model, proportional to it.
//   * the loop: a `connect` between the rod's far end (anchor lb 0 0, site legi_end) and the
//     platform (MuJoCo takes the platform's anchor, site Ai, from this pose), a soft constraint
//     with time constant 2 timesteps.
// MJCF joint order: x, y, z, th1, leg1_u1, leg1_u2, th2, leg2_u1, leg2_u2, th3, leg3_u1, leg3_u2.
// Each rod's central inertia as delta_mjcf gives it to MuJoCo: across the rod and along it.
struct RodInertia {
  double across, along;
};
inline std::string delta_mjcf(const runtime::Model& m, const Eigen::VectorXd& q, double timestep, RodInertia rod) {
  std::ostringstream xml;
  xml.precision(17);
  const auto p = [&](const char* name) { return m.parameter(name); };
  const double R = p("R"), r = p("r"), la = p("la"), lb = p("lb"), mb = p("mb");
  const auto vec = [](const Eigen::Vector3d& v) {
    std::ostringstream s;
    s.precision(17);
    s << v(0) << " " << v(1) << " " << v(2);
    return s.str();
  };
  const auto quat = [](const Eigen::Matrix3d& rotation) {  // MJCF order: w x y z
    const Eigen::Quaterniond q(rotation);
    std::ostringstream s;
    s.precision(17);
    s << q.w() << " " << q.x() << " " << q.y() << " " << q.z();
    return s.str();
  };
  const Eigen::Vector3d P(q(0), q(1), q(2));
  xml << "<mujoco model=\"delta\">\n"
      << "<compiler angle=\"radian\"/>\n"
      << "<option gravity=\"0 0 " << -p("g") << "\" timestep=\"" << timestep << "\" jacobian=\"dense\">\n"
      << "<flag contact=\"disable\"/>\n"
      << "</option>\n"
      << "<worldbody>\n"
      << "<body name=\"platform\" pos=\"" << vec(P) << "\">\n";
  const char* slide_axes[3] = {"1 0 0", "0 1 0", "0 0 1"};
  const char* slide_names[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k)
    xml << "<joint name=\"" << slide_names[k] << "\" type=\"slide\" axis=\"" << slide_axes[k] << "\" ref=\"" << q(k)
        << "\" damping=\"0\" armature=\"0\" limited=\"false\"/>\n";
  xml << "<inertial pos=\"0 0 0\" mass=\"" << p("mp") << "\" diaginertia=\"1e-3 1e-3 1e-3\"/>\n";
  for (int i = 0; i < 3; ++i) {
    const double alpha = 2 * M_PI * i / 3;
    xml << "<site name=\"A" << i + 1 << "\" pos=\"" << vec(Eigen::Vector3d(r * std::cos(alpha), r * std::sin(alpha), 0))
        << "\"/>\n";
  }
  xml << "</body>\n";
  for (int i = 0; i < 3; ++i) {
    const std::string leg = numbered("leg", i + 1);
    const double alpha = 2 * M_PI * i / 3, th = q(3 + i);
    const Eigen::Matrix3d Rbase = Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Matrix3d Rlink = Rbase * Eigen::AngleAxisd(th, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const Eigen::Vector3d joint = Rbase * Eigen::Vector3d(R, 0, 0), elbow = joint + Rlink * Eigen::Vector3d(la, 0, 0);
    const Eigen::Vector3d A = P + Rbase * Eigen::Vector3d(r, 0, 0);
    // The rod's frame in the pose: x along the rod, y the link's hinge axis made orthogonal to x.
    Eigen::Matrix3d Rrod;
    Rrod.col(0) = (A - elbow).normalized();
    const Eigen::Vector3d hinge_axis = Rlink.col(1);
    Rrod.col(1) = (hinge_axis - Rrod.col(0).dot(hinge_axis) * Rrod.col(0)).normalized();
    Rrod.col(2) = Rrod.col(0).cross(Rrod.col(1));
    xml << "<body name=\"" << leg << "_link\" pos=\"" << vec(joint) << "\" quat=\"" << quat(Rlink) << "\">\n"
        << "<joint name=\"th" << i + 1 << "\" type=\"hinge\" axis=\"0 1 0\" pos=\"0 0 0\" ref=\"" << th
        << "\" damping=\"0\" armature=\"0\" limited=\"false\"/>\n"
        << "<inertial pos=\"" << p("lga") << " 0 0\" mass=\"" << p("ma") << "\" diaginertia=\"" << p("Jax") << " "
        << p("Ja") << " " << p("Ja") << "\"/>\n"
        << "<body name=\"" << leg << "_rod\" pos=\"" << la << " 0 0\" quat=\"" << quat(Rlink.transpose() * Rrod)
        << "\">\n";
    for (const char* u : {"u1\" axis=\"0 0 1", "u2\" axis=\"0 1 0"})
      xml << "<joint name=\"" << leg << "_" << u << "\" type=\"hinge\" pos=\"0 0 0\" damping=\"0\" armature=\"0\" "
          << "limited=\"false\"/>\n";
    xml << "<inertial pos=\"" << lb / 2 << " 0 0\" mass=\"" << mb << "\" diaginertia=\"" << rod.along << " "
        << rod.across << " " << rod.across << "\"/>\n"
        << "<site name=\"" << leg << "_end\" pos=\"" << lb << " 0 0\"/>\n"
        << "</body>\n</body>\n";
  }
  xml << "</worldbody>\n<equality>\n";
  for (int i = 0; i < 3; ++i)
    xml << "<connect body1=\"leg" << i + 1 << "_rod\" body2=\"platform\" anchor=\"" << lb << " 0 0\" solref=\""
        << 2 * timestep << " 1\"/>\n";
  xml << "</equality>\n</mujoco>\n";
  return xml.str();
}

// delta.yaml's lumped rods: the dumbbell, mb lb^2 / 4 across and a tiny spin inertia along.
inline std::string delta_mjcf(const runtime::Model& m, const Eigen::VectorXd& q, double timestep,
                              double rod_spin_inertia) {
  const double mb = m.parameter("mb"), lb = m.parameter("lb");
  return delta_mjcf(m, q, timestep, RodInertia{mb * lb * lb / 4, rod_spin_inertia});
}

// delta_rods.yaml's rods: the solid cylinder of radius rb, mb (lb^2 / 12 + rb^2 / 4) across and
// mb rb^2 / 2 along. (Its universal joint's axes differ from ours, so the rods' spin differs;
// the difference is proportional to the spin inertia, which a comparison makes tiny through rb.)
inline std::string delta_rods_mjcf(const runtime::Model& m, const Eigen::VectorXd& q, double timestep) {
  const double mb = m.parameter("mb"), lb = m.parameter("lb"), rb = m.parameter("rb");
  return delta_mjcf(m, q, timestep, RodInertia{mb * (lb * lb / 12 + rb * rb / 4), mb * rb * rb / 2});
}

// Our Delta state (q, q' over x, y, z, th1, th2, th3, consistent with the constraints) in
// delta_mjcf's joints, written into d->qpos and d->qvel (d's other inputs untouched). The slides
// and the proximal hinges are ours; each universal joint's angles point its rod from the elbow at
// the platform joint (MuJoCo's own kinematics with those angles at 0 give the elbow, the rod's
// unturned frame and the platform joint), their rates follow from the elbow's and the platform
// joint's velocities. Throws std::runtime_error when the MJCF lacks a joint, body or site.
inline void delta_mujoco_state(const mjModel* m, mjData* d, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  const auto id = [&](mjtObj type, const std::string& name) {
    const int i = mj_name2id(m, type, name.c_str());
    if (i < 0) throw std::runtime_error("the MuJoCo Delta has no " + name);
    return i;
  };
  const auto set = [&](const std::string& joint, double value, double rate) {
    const int j = id(mjOBJ_JOINT, joint);
    d->qpos[m->jnt_qposadr[j]] = value;
    d->qvel[m->jnt_dofadr[j]] = rate;
  };
  set("x", q(0), qd(0));
  set("y", q(1), qd(1));
  set("z", q(2), qd(2));
  for (int i = 0; i < 3; ++i) {
    const std::string leg = numbered("leg", i + 1);
    set(numbered("th", i + 1), q(3 + i), qd(3 + i));
    set(leg + "_u1", 0, 0);
    set(leg + "_u2", 0, 0);
  }
  mj_kinematics(m, d);
  using Vec = Eigen::Map<const Eigen::Vector3d>;
  using Mat = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>;
  const Eigen::Vector3d platform_velocity(qd(0), qd(1), qd(2));
  for (int i = 0; i < 3; ++i) {
    const std::string leg = numbered("leg", i + 1);
    const int rod = id(mjOBJ_BODY, leg + "_rod"), A = id(mjOBJ_SITE, numbered("A", i + 1));
    const int hinge = id(mjOBJ_JOINT, numbered("th", i + 1));
    const Vec elbow(d->xpos + 3 * rod), joint(d->site_xpos + 3 * A);
    const Mat Rrod(d->xmat + 9 * rod);  // the rod's frame with its universal joint at 0
    const Eigen::Vector3d w = joint - elbow;
    const double length = w.norm();
    const Eigen::Vector3d u = w / length, v = Rrod.transpose() * u;
    // Rz(u1) Ry(u2) e_x = (cos u1 cos u2, sin u1 cos u2, -sin u2) = v.
    const double u2 = -std::asin(std::clamp(v(2), -1.0, 1.0)), u1 = std::atan2(v(1), v(0));
    // Rates: the link turns at th_i' about its hinge; the rod's unturned frame turns with it.
    const Eigen::Vector3d omega = qd(3 + i) * Vec(d->xaxis + 3 * hinge);
    const Eigen::Vector3d elbow_velocity = omega.cross(elbow - Vec(d->xanchor + 3 * hinge));
    const Eigen::Vector3d w_rate = platform_velocity - elbow_velocity;
    const Eigen::Vector3d u_rate = (w_rate - u * u.dot(w_rate)) / length;
    const Eigen::Vector3d v_rate = Rrod.transpose() * u_rate - (Rrod.transpose() * omega).cross(v);
    const double u2_rate = -v_rate(2) / std::cos(u2);
    const double u1_rate = (v(0) * v_rate(1) - v(1) * v_rate(0)) / (v(0) * v(0) + v(1) * v(1));
    set(leg + "_u1", u1, u1_rate);
    set(leg + "_u2", u2, u2_rate);
  }
}

// The accelerations of a MuJoCo mechanism whose constraints are `connect` equalities only, held
// exactly (not MuJoCo's soft constraints), from MuJoCo's own quantities at the state of the last
// mj_forward: M (mj_fullM), qfrc_bias, qfrc_applied, the constraint Jacobian J (efc_J, dense)
// and J' qvel (each connect's anchor accelerations at qacc = 0: mj_rnePostConstraint, then
// mj_objectAcceleration of the two anchors' sites, anchor_sites[2 k] on body1 and [2 k + 1] on
// body2 for connect k). Solves [M J^T; J 0] [qacc; -f] = [qfrc_applied - qfrc_bias; -J' qvel].
// Overwrites d->qacc (and MuJoCo's post-constraint quantities). Returns the largest
// |J qacc + J' qvel| (the solve's residual) or throws std::runtime_error when the constraints are
// not what this expects.
inline double hard_constrained_accelerations(const mjModel* m, mjData* d, const std::vector<std::string>& anchor_sites,
                                             Eigen::VectorXd& qacc) {
  const int nv = m->nv, nc = d->nefc;
  if (mj_isSparse(m)) throw std::runtime_error("efc_J is sparse: set jacobian=\"dense\"");
  if (nc != 3 * m->neq || static_cast<int>(anchor_sites.size()) != 2 * m->neq)
    throw std::runtime_error("expected 3 constraint rows per connect and two anchor sites each");
  for (int k = 0; k < nc; ++k)
    if (d->efc_type[k] != mjCNSTR_EQUALITY) throw std::runtime_error("a constraint row is not an equality");
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(nv + nc, nv + nc);
  Eigen::VectorXd rhs(nv + nc);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> M(nv, nv);
  mj_fullM(m, M.data(), d->qM);
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> J(d->efc_J, nc, nv);
  K.topLeftCorner(nv, nv) = M;
  K.topRightCorner(nv, nc) = J.transpose();
  K.bottomLeftCorner(nc, nv) = J;
  for (int i = 0; i < nv; ++i) rhs(i) = d->qfrc_applied[i] - d->qfrc_bias[i];
  // J' qvel: the anchors' relative acceleration with qacc = 0 (gravity's offset in cacc cancels).
  const auto anchor_accelerations = [&](Eigen::VectorXd& out) {
    mj_rnePostConstraint(m, d);
    for (int k = 0; k < m->neq; ++k) {
      double a1[6], a2[6];
      const int s1 = mj_name2id(m, mjOBJ_SITE, anchor_sites[static_cast<std::size_t>(2 * k)].c_str());
      const int s2 = mj_name2id(m, mjOBJ_SITE, anchor_sites[static_cast<std::size_t>(2 * k + 1)].c_str());
      if (s1 < 0 || s2 < 0) throw std::runtime_error("no such anchor site");
      mj_objectAcceleration(m, d, mjOBJ_SITE, s1, a1, 0);
      mj_objectAcceleration(m, d, mjOBJ_SITE, s2, a2, 0);
      for (int c = 0; c < 3; ++c) out(3 * k + c) = a1[3 + c] - a2[3 + c];
    }
  };
  Eigen::VectorXd bias(nc);
  for (int i = 0; i < nv; ++i) d->qacc[i] = 0;
  anchor_accelerations(bias);
  rhs.tail(nc) = -bias;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(K);
  if (lu.rank() != nv + nc) throw std::runtime_error("the KKT matrix is singular (dependent constraints)");
  const Eigen::VectorXd x = lu.solve(rhs);
  qacc = x.head(nv);
  // The residual, by MuJoCo's own accelerations at this qacc: the anchors move together.
  for (int i = 0; i < nv; ++i) d->qacc[i] = qacc(i);
  Eigen::VectorXd relative(nc);
  anchor_accelerations(relative);
  return relative.cwiseAbs().maxCoeff();
}

// MuJoCo's Delta (delta_mjcf) against ours at one state: our q, q' (x, y, z, th1, th2, th3 first,
// then any further coordinates of ours, such as delta_rods' rods; consistent with the constraints) and torques u put into MuJoCo's joints (delta_mujoco_state),
// then from MuJoCo's own M, qfrc_bias and efc_J:
//   loop_gap, loop_drift  its loops' opening (efc_pos, m) and J qvel (m/s) at our state;
//   mass_error            its reduced mass matrix C^T M C (C the null space of efc_J over the
//                         platform's velocities) against our M#, relative to M#'s largest entry;
//   acceleration_error    its hard-constrained accelerations (hard_constrained_accelerations) at
//                         the slides and proximal hinges against `ours`, relative to the largest;
//   kkt_residual          that solve's |J qacc + J' qvel|; acceleration_scale its largest entry.
// Leaves d's qpos, qvel and qfrc_applied at the state (the benchmark times mj_forward there).
struct DeltaComparison {
  double loop_gap = 0, loop_drift = 0, mass_error = 0, acceleration_error = 0, kkt_residual = 0,
         acceleration_scale = 0;
};
inline DeltaComparison compare_delta(const runtime::Model& model, const mjModel* m, mjData* d, const Eigen::VectorXd& q,
                                     const Eigen::VectorXd& qd, const Eigen::VectorXd& u, const Eigen::VectorXd& ours) {
  using Rows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const int nv = m->nv;
  if (m->nq != nv || nv != 12 || m->neq != 3) throw std::runtime_error("unexpected MuJoCo Delta dimensions");
  int platform_dof[3], leg_dof[3];
  for (int k = 0; k < 3; ++k) {
    platform_dof[k] = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, k == 0 ? "x" : k == 1 ? "y" : "z")];
    leg_dof[k] = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, numbered("th", k + 1).c_str())];
  }
  delta_mujoco_state(m, d, q, qd);
  Eigen::VectorXd qvel(nv);
  for (int i = 0; i < nv; ++i) {
    d->qfrc_applied[i] = 0;
    qvel(i) = d->qvel[i];
  }
  for (int k = 0; k < 3; ++k) d->qfrc_applied[leg_dof[k]] = u(k);
  mj_forward(m, d);
  if (d->nefc != 9) throw std::runtime_error("expected 9 constraint rows (three connects)");
  DeltaComparison out;
  const Eigen::Map<const Rows> J(d->efc_J, d->nefc, nv);
  out.loop_gap = Eigen::Map<const Eigen::VectorXd>(d->efc_pos, d->nefc).cwiseAbs().maxCoeff();
  out.loop_drift = (J * qvel).cwiseAbs().maxCoeff();

  Rows M(nv, nv);
  mj_fullM(m, M.data(), d->qM);
  std::vector<int> other;
  for (int i = 0; i < nv; ++i)
    if (std::find(platform_dof, platform_dof + 3, i) == platform_dof + 3) other.push_back(i);
  Eigen::MatrixXd J_platform(9, 3), J_other(9, 9), C = Eigen::MatrixXd::Zero(nv, 3);
  for (int k = 0; k < 3; ++k) J_platform.col(k) = J.col(platform_dof[k]);
  for (int k = 0; k < 9; ++k) J_other.col(k) = J.col(other[static_cast<std::size_t>(k)]);
  const Eigen::MatrixXd C_other = J_other.fullPivLu().solve(-J_platform);
  for (int k = 0; k < 3; ++k) C(platform_dof[k], k) = 1;
  for (int k = 0; k < 9; ++k) C.row(other[static_cast<std::size_t>(k)]) = C_other.row(k);
  Rows Mr(3, 3);
  Eigen::VectorXd vr(3), gr(3);
  model.reduced_model(q.data(), qd.data(), Mr.data(), vr.data(), gr.data());
  out.mass_error = (C.transpose() * M * C - Mr).cwiseAbs().maxCoeff() / Mr.cwiseAbs().maxCoeff();

  Eigen::VectorXd qacc(nv);
  out.kkt_residual = hard_constrained_accelerations(m, d, {"leg1_end", "A1", "leg2_end", "A2", "leg3_end", "A3"}, qacc);
  Eigen::Matrix<double, 6, 1> theirs;
  for (int k = 0; k < 3; ++k) theirs(k) = qacc(platform_dof[k]), theirs(3 + k) = qacc(leg_dof[k]);
  out.acceleration_scale = theirs.cwiseAbs().maxCoeff();
  out.acceleration_error = (ours - theirs).cwiseAbs().maxCoeff() / out.acceleration_scale;
  return out;
}

// A MuJoCo model and its data, loaded from MJCF text (mj_loadXML reads files only: through a
// temporary file, removed at once).
class Instance {
 public:
  explicit Instance(const std::string& mjcf) {
    char path[] = "/tmp/mechgen_mjcf_XXXXXX.xml";
    const int fd = mkstemps(path, 4);
    if (fd < 0) throw std::runtime_error("cannot create a temporary MJCF file");
    close(fd);
    std::ofstream(path) << mjcf;
    std::array<char, 1000> error{};
    model_ = mj_loadXML(path, nullptr, error.data(), static_cast<int>(error.size()));
    std::remove(path);
    if (!model_) throw std::runtime_error("MuJoCo rejected the MJCF: " + std::string(error.data()));
    data_ = mj_makeData(model_);
  }
  ~Instance() {
    mj_deleteData(data_);
    mj_deleteModel(model_);
  }
  Instance(const Instance&) = delete;
  Instance& operator=(const Instance&) = delete;

  mjModel* model() const { return model_; }
  mjData* data() const { return data_; }

 private:
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
};

}  // namespace mechgen::mujoco
