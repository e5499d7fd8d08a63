// mechanism_model.hpp — the whole mechanism in joint space (METHOD.md §6.3): the subsystems'
// joint-space models stacked, the constraints between them, the orthogonal complement and
// the reduced model over the independent coordinates. Everything the kernels compute.
#pragma once

#include "description.hpp"
#include "gibbs_appell.hpp"

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace mechgen {

struct MechanismModel {
  const Description* description = nullptr;
  std::vector<SubsystemModel> subsystems;

  std::vector<const Coordinate*> coordinates;  // q: every subsystem's, in order
  std::vector<int> independent;                // indices into q of q#
  std::vector<int> actuator_coordinate;        // index into q per actuator
  std::vector<std::string> point_names;        // "tip", or "leg1.tip" when subsystems share names
  std::vector<std::string> constraint_names;   // "leg1.tip = effector.P (x)", "constraint 1 (line 30)"

  // M q'' + v + g = E u;  phi = 0, A q'' + b = 0;  q' = C q#', q'' = C q#'' + D
  GiNaC::matrix M, v, g;
  GiNaC::matrix phi, A, b;
  GiNaC::matrix C, D;
  GiNaC::matrix Q;                // C^T E
  GiNaC::matrix Mr, vr, gr;       // reduced model
  GiNaC::matrix points;           // n_points x n_dimensions
  // Point velocities and accelerations: r' = J q', r'' = J q'' + c (rows: point-major, then x, y).
  GiNaC::matrix point_jacobian;   // (n_points n_dimensions) x n_coordinates
  GiNaC::matrix point_bias;       // (n_points n_dimensions) x 1, c = J' q' 
  unsigned dimensions = 2;

  // The same M, v, g and reduced model as nested expressions, for the emitted kernels: a serial
  // subsystem's by recursion over its frames (recursive_dynamics.hpp), far fewer operations than
  // the expanded entries above for chains; equal to them (the tests check it).
  struct Evaluation {
    GiNaC::matrix M, v, g, Mr, vr, gr;
  } evaluation;
};

MechanismModel derive_mechanism(const Description& description);

}  // namespace mechgen
