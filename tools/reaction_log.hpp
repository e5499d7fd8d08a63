// reaction_log.hpp — the constraint forces of a closed chain at every sample of a run (mechsim
// simulate): lambda from the plant's state and the effort it holds (runtime/reactions.hpp,
// forward_reactions at (q, q', u)), and the peak |lambda| of each row so far (the summary's
// peak_reaction). Built once for a plant; add() never allocates.
#pragma once

#include "runtime/model.hpp"
#include "runtime/reactions.hpp"
#include "runtime/simulation.hpp"

#include <Eigen/Core>

namespace mechgen::tools {

class ReactionLog {
 public:
  explicit ReactionLog(const runtime::Model& plant);  // `plant` must outlive the log

  // lambda at the sample. Throws runtime::SingularPosture where A loses its row rank (the run
  // stops there), std::runtime_error where M# is not positive definite.
  void add(const runtime::Sample& s);

  const Eigen::VectorXd& lambda() const noexcept { return lambda_; }  // of the last sample
  const Eigen::VectorXd& peak() const noexcept { return peak_; }      // max |lambda| per row

 private:
  const runtime::Model& plant_;
  runtime::ReactionWorkspace ws_;
  Eigen::VectorXd qdd_, lambda_, peak_;
};

}  // namespace mechgen::tools
