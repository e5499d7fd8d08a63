// singularity.hpp — is a posture singular? Checked before anything divides by a vanishing
// determinant, so that no output ever carries NaN or inf where "singular posture" is the answer.
//
// Three matrices, each by its reciprocal condition number (smallest over largest singular value):
//   A°  the constraints' Jacobian with respect to the dependent coordinates: C and D contain its
//       inverse (a five-bar leg stretched or folded, th12 = 0 or pi);      threshold 1e-9
//       also each row of A° against the same row of A (a Delta's legs all stretched at once
//       leave A° diagonal, uniformly small, with a condition number of 1)
//   M#  the reduced mass matrix (never singular for positive masses off A° singularities);
//                                                                         threshold 1e-12
//   Q   the actuation map, when square: inverse dynamics and control invert it (the five-bar's
//       distal links aligned);                                             threshold 1e-9
// The thresholds sit far below any posture a mechanism works in (the five-bar's A° has rcond
// above 1e-2 over its workspace) and far above rounding (1e-16).
#pragma once

#include "runtime/model.hpp"

#include <Eigen/Core>

#include <stdexcept>
#include <string>

namespace mechgen::runtime {

struct Singularity {
  bool singular = false;
  std::string what;  // "leg stretched or folded: the constraint Jacobian ... (rcond 3e-17)"
  double rcond = 1;
};

// Thrown where a computation meets a singular posture and cannot go on: the constraints no longer
// fix the dependent coordinates (the simulator's projection, runtime/simulation.hpp), or a point's
// Jacobian is singular (runtime/trajectory.hpp PointPath). A posture, not bad input nor a solver
// failure: a caller that stops a run there (mechsim) tells it by its type.
struct SingularPosture : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline constexpr double kConstraintRcond = 1e-9;
inline constexpr double kMassRcond = 1e-12;
inline constexpr double kActuationRcond = 1e-9;

// The reciprocal condition number of A° at q, or less when a row of A° is small against its row of
// A (1 without constraints): how near the posture is to a leg stretched or folded.
double constraint_rcond(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q);

// At q (every coordinate). `need_actuation`: also check Q (inverse dynamics, control).
Singularity check_posture(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q, bool need_actuation);

}  // namespace mechgen::runtime
