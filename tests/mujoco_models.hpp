// mujoco_models.hpp — MJCF of the built-in mechanisms built from a Model's own parameter values,
// and a MuJoCo model/data pair loaded from MJCF text. Shared by the MuJoCo comparison tests and
// the benchmarks, so that both measure the same MuJoCo mechanisms.
//   rr_mjcf:          the planar rr arm (hinges about z).
//   five_bar_mjcf:    the five-bar's two legs, the loop closed by a `connect` equality.
//   spatial_arm_mjcf: the 3D arm (yaw z, pitch y, pitch y) with full inertia tensors (as
//                     fullinertia, or principal moments and axes); the forearm's tensor turned by
//                     MuJoCo itself (a welded child body).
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
#include <mujoco/mujoco.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unistd.h>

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
