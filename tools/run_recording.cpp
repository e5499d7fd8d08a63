// run_recording.cpp — see run_recording.hpp.
#include "tools/run_recording.hpp"

#include "tools/input_error.hpp"

#include "runtime/work_bound.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mechgen::tools {

RunRecording::RunRecording(const runtime::Model& plant, const TrajectoryChoice& ref, std::string label,
                           double duration, double dt, const std::string& csv_path)
    : series(std::move(label), plant), last_q(plant.n_coordinates()), plant_(plant), ref_(ref),
      r_all_(plant.n_points() * plant.n_dimensions()) {
  if (ref.point) r_d_ = rd_d_ = rdd_d_ = Eigen::VectorXd(plant.n_dimensions());
  // No copies as the series grows; min() keeps the cast defined whatever was asked.
  const double samples = std::min(std::ceil(duration / dt), runtime::max_run_events);
  series.reserve(static_cast<std::size_t>(samples) + 2);
  if (plant.n_constraints() > 0) reactions.emplace(plant);
  if (csv_path.empty()) return;
  try {
    csv_.emplace(csv_path, plant);
  } catch (const std::runtime_error& e) {
    throw InputError(std::string("--csv: ") + e.what());
  }
}

void RunRecording::add(const runtime::Sample& s) {
  last_q = s.q;
  if (reactions) reactions->add(s);
  energy.add(s);
  series.add(s);
  if (ref_.point) {
    plant_.point_positions(s.q.data(), r_all_.data());
    ref_.point->target().evaluate(s.t, r_d_, rd_d_, rdd_d_);
    const int nd = plant_.n_dimensions();
    series.error.back() = (r_all_.segment(ref_.point->point_index() * nd, nd) - r_d_).norm();
  }
  if (!csv_) return;
  try {
    csv_->add(s, series.error.back(), reactions ? reactions->lambda() : no_reactions_);
  } catch (const std::runtime_error& e) {
    throw InputError(std::string("--csv: ") + e.what());
  }
}

void RunRecording::commit_csv() {
  if (!csv_) return;
  try {
    csv_->commit();
  } catch (const std::runtime_error& e) {
    throw InputError(std::string("--csv: ") + e.what());
  }
}

}  // namespace mechgen::tools
