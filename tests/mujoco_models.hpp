// mujoco_models.hpp — MJCF of the rr arm and the five-bar built from a Model's own parameter
// values, and a MuJoCo model/data pair loaded from MJCF text. Shared by the MuJoCo comparison
// tests and the benchmarks, so that both measure the same MuJoCo mechanisms.
//
// Inertia: each link's diaginertia = (1e-6, Jz, Jz) in its body frame, x along the link and z the
// hinge axis, so Izz = Jz exactly. With every hinge about z, each body's angular velocity is
// w z, along a principal axis: its rotational energy is Izz w^2 / 2 and its gyroscopic torque
// w x (I w) = 0. Ixx and Iyy never enter M, the bias forces or the accelerations; they only have
// to be valid for MuJoCo (positive, Ixx + Iyy >= Izz): Ixx = 1e-6 (a slender link), Iyy = Jz.
#pragma once

#include "runtime/model.hpp"
#include "runtime/registry.hpp"

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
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
