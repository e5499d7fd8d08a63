// energy_log.cpp — see energy_log.hpp.
#include "tools/energy_log.hpp"

#include <algorithm>
#include <cmath>

namespace mechgen::tools {

void EnergyLog::add(const runtime::Sample& s) {
  if (!started_) kinetic0_ = s.kinetic_energy;
  started_ = true;
  max_kinetic_ = std::max(max_kinetic_, s.kinetic_energy);
  max_gap_ = std::max(max_gap_, std::abs(s.kinetic_energy + s.gravity_work - kinetic0_));
}

double EnergyLog::drift() const { return max_kinetic_ > 0 ? max_gap_ / max_kinetic_ : max_gap_; }

}  // namespace mechgen::tools
