// reaction_log.cpp — see reaction_log.hpp.
#include "tools/reaction_log.hpp"

#include <cstdio>
#include <stdexcept>

namespace mechgen::tools {

ReactionLog::ReactionLog(const runtime::Model& plant)
    : plant_(plant), ws_(plant), qdd_(plant.n_coordinates()), lambda_(plant.n_constraints()),
      peak_(Eigen::VectorXd::Zero(plant.n_constraints())) {}

void ReactionLog::add(const runtime::Sample& s) {
  if (!runtime::forward_reactions(plant_, ws_, s.q, s.qd, s.u, qdd_, lambda_)) {
    char text[112];
    std::snprintf(text, sizeof text, "the reduced mass matrix M# is not positive definite at t = %.6g", s.t);
    throw std::runtime_error(text);
  }
  peak_ = peak_.cwiseMax(lambda_.cwiseAbs());
}

}  // namespace mechgen::tools
