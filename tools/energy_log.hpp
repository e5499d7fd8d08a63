// energy_log.hpp — the energy balance of free motion, sample by sample.
//
// Without control the only work done is gravity's: T + W stays T(0), W the work of gravity that
// the simulator integrates beside the state (Sample::gravity_work). The drift is the largest gap
// |T + W - T(0)| over the run relative to the largest kinetic energy (absolute when the mechanism
// never moves): what the integrator and the loop projection lose.
#pragma once

#include "runtime/simulation.hpp"

namespace mechgen::tools {

class EnergyLog {
 public:
  void add(const runtime::Sample& s);
  double drift() const;

 private:
  bool started_ = false;
  double kinetic0_ = 0, max_kinetic_ = 0, max_gap_ = 0;
};

}  // namespace mechgen::tools
