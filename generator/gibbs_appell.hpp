// gibbs_appell.hpp — the model of one subsystem by the paper's steps i-xi (docs/method.md §1.1-§1.5).
//
// p-space: quasi-velocities p = [p#; p°], p# = Psi q#' (the description's speeds, default q#'),
// p° the components of the bodies' absolute velocities w (angular velocities and CoM
// velocities, both in body bases; point masses: inertial velocity) that are not already in p#.
//   p° = Upsilon q#',  A = [Upsilon Psi^-1, -I],  C = [I; Upsilon Psi^-1],  A p' + b = 0
//   S = sum of the bodies' acceleration energies (in p, p'),  M = d2S/dp'2,  v = dS/dp' - M p'
//   q = [q#; q°] with q° the CoM coordinates,  g = Gamma^T dEp/dq
// joint space (§5): M# q#'' + v# + g# = f, with M# = Psi^T C^T M C Psi and so on.
#pragma once

#include "description.hpp"
#include "kinematics.hpp"
#include "model_values.hpp"

#include <ginac/ginac.h>

#include <functional>
#include <string>
#include <vector>

namespace mechgen {

struct QuasiVelocity {
  std::string name;       // a speed's name, or e.g. "wz_link1", "vx_link1", "vy_M1"
  GiNaC::symbol p;        // p_i
  GiNaC::symbol p_rate;   // p_i'
  GiNaC::ex definition;   // in the coordinate rates
};

struct SubsystemModel {
  std::string name;
  bool speeds_given = false;     // false: p# = q#' (Psi = I)
  SubsystemParts parts;          // as described (the report lists them)
  SubsystemKinematics kinematics;  // the frames' positions and velocities
  std::vector<QuasiVelocity> p;  // [p#; p°]
  std::size_t n_independent = 0; // size of p# (= number of coordinates)

  GiNaC::matrix Psi, Psi_inv;    // n x n
  GiNaC::matrix Upsilon;         // n° x n
  GiNaC::matrix A, b, C;         // n° x np, n° x 1, np x n
  std::vector<GiNaC::symbol> q_dependent;  // q°: CoM coordinates, 2 per body or mass (planar)
  GiNaC::matrix Gamma;           // (n + n°_q) x np
  GiNaC::ex S;                   // acceleration energy (acceleration-free terms omitted)
  GiNaC::ex Ep;                  // potential energy in q° (as the paper writes it, eq. 37)
  GiNaC::matrix M, v, g;         // p-space: np x np, np x 1, np x 1

  // Joint space, over the subsystem's coordinates (all independent for a serial subsystem).
  GiNaC::matrix Mr, vr, gr;
  GiNaC::ex Ep_joint;            // potential energy in q# (gravity's and the springs')
  GiNaC::ex Ep_springs;          // the springs' part of it (also in Ep: they depend on q# only)

  // Named points in ground coordinates (3 x 1 each), in the description's order.
  std::vector<GiNaC::matrix> points;
};

// The potential energy of springs (description.hpp): 1/2 k (|a - b| - L0)^2, 1/2 k |a - b|^2 when
// L0 is 0, with a, b given by `position` (a point's name -> its ground coordinates, 3 x 1); and
// 1/2 k (angle - rest)^2 for the torsion springs. `angles`: the coordinates, for linearizing.
GiNaC::ex spring_energy(const Forces& forces,
                        const std::function<GiNaC::matrix(const std::string&)>& position,
                        const std::vector<GiNaC::symbol>& angles);

SubsystemModel derive_subsystem(const Subsystem& subsystem, const Vec3& gravity, bool planar);

}  // namespace mechgen
