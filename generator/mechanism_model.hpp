// mechanism_model.hpp — the whole mechanism in joint space (docs/method.md §1.6-§1.7): the subsystems'
// joint-space models stacked, the constraints between them, the orthogonal complement and
// the reduced model over the independent coordinates. Everything the kernels compute.
#pragma once

#include "description.hpp"
#include "gibbs_appell.hpp"
#include "model_values.hpp"

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <vector>

namespace mechgen {

// One row of phi(q) = 0: the equation, its name, where it was written and what made it, so that
// balancing finds a coupling's multipliers by origin rather than by counting rows.
struct ConstraintRow {
  enum class Origin { coupling, distance, expression };
  GiNaC::ex equation;
  std::string name;  // "leg1.tip = effector.P (x)", "|a - b| = length", "constraint 1 (line 30)"
  Mark mark;
  Origin origin = Origin::expression;
  std::size_t source = 0;  // index into the description's couplings, distances or constraints
  unsigned axis = 0;       // a coupling's component: 0 x, 1 y, 2 z
  std::string point_a, point_b;  // a coupling's or a distance's two points
};

// A value: it keeps what it needs of the description (model_values.hpp), which may be destroyed
// once the model is derived.
struct MechanismModel {
  std::string name;     // C identifier; the kernels' namespace
  std::string summary;  // may be empty
  GiNaC::matrix gravity;  // 3 x 1, ground coordinates
  std::vector<ModelParameter> parameters;
  std::vector<SubsystemModel> subsystems;

  std::vector<ModelCoordinate> coordinates;    // q: every subsystem's, in order
  std::vector<int> independent;                // indices into q of q#
  std::vector<ModelActuator> actuators;
  std::vector<std::string> point_names;        // "tip", or "leg1.tip" when subsystems share names
  std::vector<ConstraintRow> constraints;       // the rows of phi, in order
  std::optional<Balance> balance;               // the description's balance: section, as written
  // The potential energy of each force between subsystems (the description's own forces:, in
  // its order, springs then torsion springs), in q; a subsystem's own springs are in its Ep.
  std::vector<GiNaC::ex> Ep_between;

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
  // The inverse dynamics linear in the base inertial parameters (regressor.hpp):
  // M# q#'' + v# + g# = Y(q, q', q#'') theta_b, Y n_independent x n_base, theta_b n_base x 1 in
  // the parameters, each base parameter named after the standard one it leads ("leg1.link2.Izz").
  // Derived only when asked (mechgen --regressor: derive_regressor): has_regressor says so.
  GiNaC::matrix regressor, base_parameters;
  std::vector<std::string> base_parameter_names;
  bool has_regressor = false;
  unsigned dimensions = 2;
  bool planar() const { return dimensions == 2; }

  // The same M, v, g and reduced model as nested expressions, for the emitted kernels: a serial
  // subsystem's by recursion over its frames (recursive_dynamics.hpp), far fewer operations than
  // the expanded entries above for chains; equal to them (the tests check it).
  struct Evaluation {
    GiNaC::matrix M, v, g, Mr, vr, gr;
  } evaluation;
};

MechanismModel derive_mechanism(const Description& description);

}  // namespace mechgen
