// sample_csv.hpp — every sample of a run as CSV (mechsim simulate --csv), whole or not at all.
//
// Columns: t, every coordinate, d_<coordinate> (its rate), every actuator's effort,
// ref_<independent coordinate> (q#_d), the tracking error, and on a closed chain
// reaction_<constraint name> (its multiplier, tools/reaction_log.hpp); 17 significant digits
// (a double read back is the one written). Names hold no comma (they are made of identifiers).
// The rows go to an AtomicFile (tools/atomic_file.hpp: an exclusive temporary beside the
// target) in chunks of 64 KiB as the run goes, so that a long run's rows never pile up in memory
// and a failed write (a full disk) throws at once. commit() renames the temporary over the
// target; without it (a run that failed) the target is left as it was and the temporary removed.
// A number that is not finite throws instead of being written: no output carries NaN or inf.
#pragma once

#include "tools/atomic_file.hpp"
#include "runtime/model.hpp"
#include "runtime/simulation.hpp"

#include <Eigen/Core>

#include <string>

namespace mechgen::tools {

class SampleCsv {
 public:
  // Throws std::runtime_error naming the file when it cannot be written (a directory, a device).
  SampleCsv(const std::string& path, const runtime::Model& plant);

  // One row; `reactions` one per constraint (empty without). Throws std::runtime_error on a
  // failed write or a number that is not finite.
  void add(const runtime::Sample& s, double error, const Eigen::VectorXd& reactions);
  void commit();

 private:
  void number(double v);
  void flush_if_full();

  AtomicFile file_;
  std::string buffer_;
  bool finite_ = true;  // of the row being added
};

}  // namespace mechgen::tools
