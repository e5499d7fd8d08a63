// twin_support.hpp — the opposed twin slider-crank of tests/data/assembly/boxer_twin.yaml (rods as
// long as the crank's arms, r = l) by hand, for the tests of per-loop assembly modes.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <numbers>

namespace mechgen::twin_support {

// q = [th1, pha, phb, sa, sb] on the guess's branches: pha = -th1, sa = 2 r cos th1 (slider a
// ahead of the pivot) and phb = pi - th1, sb = -2 r cos th1 (slider b behind it). Each loop's
// block of A_free (its coupling's rows; its rod angle and slider) has determinant +-l cos th1:
// both vanish at th1 = pi/2, where each branch crosses the other of its loop (the rod folded back
// onto the crank, its slider at the pivot).
inline Eigen::VectorXd on_guess_branches(double th1, double r) {
  Eigen::VectorXd q(5);
  q << th1, -th1, std::numbers::pi - th1, 2 * r * std::cos(th1), -2 * r * std::cos(th1);
  return q;
}

// The reduced inertia about th1 on those branches, every body of mass m and (rods, crank) central
// inertia J: each rod's centre moves at r th1' (1.5 sin th1, 0.5 cos th1) up to sign and turns at
// -th1', each slider at 2 r sin th1 th1', the crank (centre at the pivot) turns at th1'.
inline double reduced_inertia(double th1, double r, double m, double J) {
  const double s = std::sin(th1), c = std::cos(th1);
  return 3 * J + 2 * m * r * r * (2.25 * s * s + 0.25 * c * c) + 8 * m * r * r * s * s;
}

}  // namespace mechgen::twin_support
