// regressor.hpp — the inverse dynamics as a product Y(q, q', q#'') theta_b, linear in the base
// inertial parameters theta_b (docs/method.md §9).
//
// Each rigid body carries the standard parameters of its frame: mass m, first moments h = m c and
// the inertia about the frame's origin in the frame's basis, I_O = R_b I_G R_b^T + m (|c|^2 1 - c c^T)
// (planar: m, hx, hy, Izz). A point mass carries its mass. The columns of Y in these parameters come
// from the Newton-Euler equations of each body in its frame, which are linear in them; columns that
// vanish identically are dropped, and a column that is a combination of earlier ones for every
// posture is merged into them, with exact coefficients in the geometry. Closed chains: the reduced
// regressor C^T Y(q, q', C q#'' + D) over the independent coordinates.
#pragma once

#include "description.hpp"
#include "mechanism_model.hpp"

namespace mechgen {

// Fills m.regressor, m.base_parameters and m.base_parameter_names and sets m.has_regressor; needs
// m's complement (C, D). Costly (the regrouping): generate() calls it only for --regressor.
void derive_regressor(MechanismModel& m, const Description& d);

}  // namespace mechgen
