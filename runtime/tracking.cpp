// tracking.cpp — see tracking.hpp.
#include "runtime/tracking.hpp"

#include <algorithm>
#include <cmath>

namespace mechgen::runtime {

TrackingSeries::TrackingSeries(std::string label_in, const Model& plant)
    : label(std::move(label_in)), independent(plant.independent_indices().begin(), plant.independent_indices().end()),
      effort(static_cast<std::size_t>(plant.n_actuators())) {
  for (std::string_view a : plant.actuator_names()) actuators.emplace_back(a);
}

void TrackingSeries::add(const Sample& s, double time_offset) {
  double e2 = 0;
  for (std::size_t i = 0; i < independent.size(); ++i) {
    const double e = s.q_ref(static_cast<Eigen::Index>(i)) - s.q(independent[i]);
    e2 += e * e;
  }
  t.push_back(s.t + time_offset);
  error.push_back(std::sqrt(e2));
  for (std::size_t a = 0; a < effort.size(); ++a) effort[a].push_back(s.u(static_cast<Eigen::Index>(a)));
}

void TrackingSeries::reserve(std::size_t samples) {
  t.reserve(samples);
  error.reserve(samples);
  for (auto& column : effort) column.reserve(samples);
}

TrackingStats TrackingSeries::stats(double t0, double t1) const {
  TrackingStats out;
  const auto na = static_cast<Eigen::Index>(effort.size());
  out.peak_effort = Eigen::VectorXd::Zero(na);
  out.rms_effort = Eigen::VectorXd::Zero(na);
  double sum_e2 = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t0 || t[i] > t1) continue;
    ++out.samples;
    sum_e2 += error[i] * error[i];
    out.max_error = std::max(out.max_error, error[i]);
    out.final_error = error[i];
    for (Eigen::Index a = 0; a < na; ++a) {
      const double u = effort[static_cast<std::size_t>(a)][i];
      out.peak_effort(a) = std::max(out.peak_effort(a), std::abs(u));
      out.rms_effort(a) += u * u;
    }
  }
  if (out.samples > 0) {
    const double n = static_cast<double>(out.samples);
    out.rms_error = std::sqrt(sum_e2 / n);
    out.rms_effort = (out.rms_effort / n).cwiseSqrt();
  }
  return out;
}

}  // namespace mechgen::runtime
