// singular_stop.cpp — see singular_stop.hpp.
#include "tools/singular_stop.hpp"

#include "tools/input_error.hpp"

#include "runtime/singularity.hpp"

#include <cstdio>

namespace mechgen::tools {

std::string stop_or_fail(const runtime::Model& plant, const runtime::TrackingSeries& series,
                         const Eigen::VectorXd& last_q, const RunFailure& failure) {
  if (series.t.empty()) throw InputError("simulation failed: " + failure.why);
  const double near = runtime::constraint_rcond(plant, last_q);
  if (!failure.singular_posture && near >= kNearSingularRcond) throw InputError("simulation failed: " + failure.why);
  char t[32], r[32];
  std::snprintf(t, sizeof t, "%.6g", series.t.back());
  std::snprintf(r, sizeof r, "%.2g", near);
  std::string stopped = "singular posture at t=";
  stopped.append(t).append(" (").append(failure.why).append("; constraint Jacobian reciprocal condition number ");
  return stopped.append(r).append(" at the last sample)");
}

}  // namespace mechgen::tools
