// singular_stop.hpp — how `mechsim simulate` ends a run that threw: stopped at a singular posture
// (a summary of the samples before it, exit 1), or failed (one line, no summary).
//
// A stop is a run that recorded at least one sample and either threw runtime::SingularPosture (the
// constraints no longer fix the dependent coordinates, a point's Jacobian is singular) or failed
// near one: the constraint Jacobian A° with a reciprocal condition number below 1e-2 at the last
// sample, where Newton's method fails before the posture is exactly singular (the five-bar's rcond
// is about |sin th_i2| / 2: a leg within a degree of stretched or folded; its working postures are
// above 0.1). Anything else is a failure of the run.
#pragma once

#include "runtime/model.hpp"
#include "runtime/tracking.hpp"

#include <Eigen/Core>

#include <string>

namespace mechgen::tools {

// What ended a run early.
struct RunFailure {
  std::string why;
  bool singular_posture = false;  // the runtime said so by type (runtime::SingularPosture)
};

inline constexpr double kNearSingularRcond = 1e-2;

// The summary's "stopped" text ("singular posture at t=0.26 (...; constraint Jacobian reciprocal
// condition number 3e-05 at the last sample)"); InputError "simulation failed: <why>" when the
// run is not stopped but failed. `last_q`: every coordinate at the last sample.
std::string stop_or_fail(const runtime::Model& plant, const runtime::TrackingSeries& series,
                         const Eigen::VectorXd& last_q, const RunFailure& failure);

}  // namespace mechgen::tools
