// sample_csv.cpp — see sample_csv.hpp.
#include "tools/sample_csv.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace mechgen::tools {

namespace {

constexpr std::size_t chunk = 64 * 1024;  // bytes handed to the file at a time

}  // namespace

SampleCsv::SampleCsv(const std::string& path, const runtime::Model& plant) : file_(path) {
  buffer_.push_back('t');  // not = "t": GCC 12 misreads that as an overlapping copy (-Wrestrict)
  for (std::string_view c : plant.coordinate_names()) buffer_.append(",").append(c);
  for (std::string_view c : plant.coordinate_names()) buffer_.append(",d_").append(c);
  for (std::string_view a : plant.actuator_names()) buffer_.append(",").append(a);
  for (int i : plant.independent_indices())
    buffer_.append(",ref_").append(plant.coordinate_names()[static_cast<std::size_t>(i)]);
  buffer_ += ",error";
  for (std::string_view c : plant.constraint_names()) buffer_.append(",reaction_").append(c);
  buffer_ += '\n';
}

void SampleCsv::number(double v) {
  finite_ = finite_ && std::isfinite(v);
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, v, std::chars_format::general, 17).ptr;
  buffer_.append(text, end);
}

void SampleCsv::add(const runtime::Sample& s, double error, const Eigen::VectorXd& reactions) {
  const std::size_t row_start = buffer_.size();
  finite_ = true;
  number(s.t);
  for (const Eigen::VectorXd* v : {&s.q, &s.qd, &s.u, &s.q_ref})
    for (Eigen::Index k = 0; k < v->size(); ++k) {
      buffer_ += ',';
      number((*v)(k));
    }
  buffer_ += ',';
  number(error);
  for (Eigen::Index k = 0; k < reactions.size(); ++k) {
    buffer_ += ',';
    number(reactions(k));
  }
  buffer_ += '\n';
  if (!finite_) {
    buffer_.resize(row_start);
    char text[96];
    std::snprintf(text, sizeof text, "the sample at t = %.6g is not finite", s.t);
    throw std::runtime_error(text);
  }
  flush_if_full();
}

void SampleCsv::flush_if_full() {
  if (buffer_.size() < chunk) return;
  file_.write(buffer_);
  buffer_.clear();
}

void SampleCsv::commit() {
  file_.write(buffer_);
  buffer_.clear();
  file_.commit();
}

}  // namespace mechgen::tools
