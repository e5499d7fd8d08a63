// run_recording.hpp — what `mechsim simulate` records at every sample of a run: the tracking
// series (the summary's statistics, --plot), the energy balance of free motion, a closed chain's
// constraint forces (tools/reaction_log.hpp: the summary's peak_reaction, the CSV's reaction_
// columns), where the run last was (for a run that stops early), and the --csv rows.
//
// On a point path (--trajectory point:...) the series' error is the point's position error
// |r(q) - r_d(t)| (m) instead of |e#|. Every sample's place in the series is taken at once (at most
// the work bound, runtime/work_bound.hpp, checked before the run). A sample where the constraint
// forces cannot be computed (A loses its row rank: runtime::SingularPosture) throws before any of
// it is recorded, except last_q.
#pragma once

#include "tools/energy_log.hpp"
#include "tools/reaction_log.hpp"
#include "tools/sample_csv.hpp"
#include "tools/trajectory_spec.hpp"

#include "runtime/model.hpp"
#include "runtime/simulation.hpp"
#include "runtime/tracking.hpp"

#include <Eigen/Core>

#include <optional>
#include <string>

namespace mechgen::tools {

class RunRecording {
 public:
  // `label` names the series (the plot's legend); `csv_path` empty: no CSV. InputError ("--csv:
  // ...") when the CSV cannot be opened. `plant` and `ref` must outlive the recording.
  RunRecording(const runtime::Model& plant, const TrajectoryChoice& ref, std::string label, double duration,
               double dt, const std::string& csv_path);

  // InputError ("--csv: ...") when a row cannot be written (a full disk: not a failure of the run).
  void add(const runtime::Sample& s);
  // Renames the CSV over its path (nothing without --csv); InputError when that fails.
  void commit_csv();

  runtime::TrackingSeries series;
  EnergyLog energy;
  std::optional<ReactionLog> reactions;  // closed chains only
  Eigen::VectorXd last_q;  // where the run last was

 private:
  const runtime::Model& plant_;
  const TrajectoryChoice& ref_;
  std::optional<SampleCsv> csv_;
  Eigen::VectorXd r_all_, r_d_, rd_d_, rdd_d_;
  Eigen::VectorXd no_reactions_;  // empty: the CSV's reactions of a serial mechanism
};

}  // namespace mechgen::tools
