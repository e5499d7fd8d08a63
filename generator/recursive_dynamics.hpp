// recursive_dynamics.hpp — a subsystem's joint-space M, v and g as nested expressions for
// evaluation, by recursions over its frame tree instead of expanded polynomials.
//
// The Gibbs-Appell derivation (gibbs_appell.hpp) gives M = d2S/dq''2, v and g expanded: exact,
// what the checks, the balancing and the reports need, but as code an expanded mass matrix of
// an N-link chain repeats its parameter products and trigonometric terms in O(N^4) terms. The
// same quantities follow from the frame tree in O(N^2) operations:
//   M   composite bodies (Featherstone's composite-rigid-body recursion): each frame's subtree as
//       one rigid body (mass, first moment, moment of inertia about the frame's origin, in the
//       frame's basis), built from the leaves inwards; M_cd = S_c^T I_subtree S_d, the force of
//       the deeper joint's unit motion carried inwards frame by frame.
//   v   Newton-Euler with q'' = 0 and no gravity: frame velocities and accelerations outwards,
//       body forces, the forces between frames inwards, projected on each coordinate's motion.
//   g   the same pass with q' = 0 and the ground accelerating upwards at g.
// Here S_c is a joint's motion per unit rate of coordinate c (d angle/dq_c, d origin/dq_c), so a
// frame's angle and origin may be any expressions of the coordinates, as in the description.
// The results are equal to the expanded M, v, g (the tests check it symbolically and through
// the kernels); they share subexpressions heavily (a DAG), see shared_expressions.hpp.
#pragma once

#include "description.hpp"

#include <ginac/ginac.h>

#include <optional>

namespace mechgen {

struct RecursiveDynamics {
  GiNaC::matrix M, v, g;  // over the subsystem's coordinates
};

// Nothing when the recursion does not apply (a body's mass, centre of mass or inertia, or a
// frame's axis, depends on the coordinates); the expanded forms are then used for evaluation too.
// dimensions 2: the planar recursion (every frame about z: scalar angular velocities and moments
// of inertia); 3: the spatial one (frames about any constant axis, full inertia tensors, omega x
// I omega, composite 3x3 inertias). The two are one recursion over two algebras
// (planar_algebra.hpp, spatial_algebra.hpp); a planar subsystem gives the same M, v, g with either.
std::optional<RecursiveDynamics> recursive_dynamics(const Subsystem& subsystem, const Vec3& gravity, int dimensions);

}  // namespace mechgen
