// kinematics.hpp — positions and body-frame velocities of a subsystem's frames (docs/method.md §1.1).
//
// Frames are propagated from the ground outwards. Positions go through the homogeneous
// transforms H_0i = H_0p H_pi (the paper's steps iv-vi); velocities are propagated in body bases,
//   omega_i = R_pi^T (omega_p + axis theta')
//   v_i     = R_pi^T (v_p + omega_p x o_pi + o_pi')
// which keeps them in the relative angles (the paper's l1 s2 th1', eq. 20) instead of the
// absolute ones. The core is 3D; a planar frame rotates about z and its absolute angle is kept
// as a sum of angles, so R_0i = Rz(th1 + th2) rather than a product of two matrices. A spatial
// frame's R_0i = R_0p R_pi is a product, its entries linearized (products of sines as sums).
#pragma once

#include "description.hpp"

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <vector>

namespace mechgen {

// d/dt of an expression in coordinates and rates, by the chain rule.
GiNaC::ex time_derivative(const GiNaC::ex& e, const std::vector<Coordinate>& coordinates);

GiNaC::matrix cross(const GiNaC::matrix& a, const GiNaC::matrix& b);
GiNaC::matrix column(const Vec3& v);
GiNaC::matrix rotation_z(const GiNaC::ex& angle);
// Rotation by angle about a unit axis (Rodrigues): R = c I + s [a]x + (1 - c) a a^T.
GiNaC::matrix rotation(const GiNaC::matrix& axis, const GiNaC::ex& angle);
// R_b: a body's inertia basis -> its frame's basis (the body's orientation; identity by default).
GiNaC::matrix inertia_basis(const RigidBody& b);

struct FrameState {
  GiNaC::ex angle;       // planar: absolute angle about z (R = Rz(angle)); spatial: unused
  GiNaC::matrix R;       // 3x3, frame basis -> ground basis
  GiNaC::matrix r;       // 3x1, origin in ground coordinates
  GiNaC::matrix omega;   // 3x1, absolute angular velocity, frame basis (linear in rates)
  GiNaC::matrix v;       // 3x1, absolute velocity of the origin, frame basis
};

struct SubsystemKinematics {
  std::map<std::string, FrameState> frames;  // includes "ground"

  // Position (ground coordinates) and velocity (frame basis) of a point fixed in a frame.
  GiNaC::matrix position(const std::string& frame, const GiNaC::matrix& at) const;
  GiNaC::matrix velocity_in_frame(const std::string& frame, const GiNaC::matrix& at,
                                  const std::vector<Coordinate>& coordinates) const;
};

// planar: every frame rotates about z (absolute angles as sums); else R_0i = R_0p R_pi.
SubsystemKinematics compute_kinematics(const Subsystem& subsystem, bool planar);

}  // namespace mechgen
