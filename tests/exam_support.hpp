// exam_support.hpp — what the exam_* tests share: a described mechanism, derived once, with
// its symbols by name, and exact comparison of symbolic matrices.
#pragma once

#include "load_description.hpp"
#include "mechanism_model.hpp"
#include "trig.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace mechgen::exam {

struct Derived {
  explicit Derived(const std::string& file) : d(load_description(file)), model(derive_mechanism(d)) {}
  Description d;
  MechanismModel model;

  GiNaC::ex sym(const std::string& name) const { return d.symbols.at(name); }
  // Every coordinate: the variables of the trigonometric reduction.
  std::vector<GiNaC::symbol> angles() const {
    std::vector<GiNaC::symbol> a;
    for (const ModelCoordinate& c : model.coordinates) a.push_back(c.symbol);
    return a;
  }
  const Coordinate& coordinate(const std::string& name) const {
    for (const Subsystem& s : d.subsystems)
      for (const Coordinate& c : s.coordinates)
        if (c.name == name) return c;
    throw std::runtime_error("no coordinate " + name);
  }
  GiNaC::ex rate(const std::string& name) const { return coordinate(name).rate; }
};

// Every entry of actual - expected vanishes identically (modulo sin^2 + cos^2 = 1).
inline ::testing::AssertionResult same(const GiNaC::matrix& actual, const GiNaC::matrix& expected,
                                       const std::vector<GiNaC::symbol>& angles) {
  if (actual.rows() != expected.rows() || actual.cols() != expected.cols())
    return ::testing::AssertionFailure() << "shape " << actual.rows() << "x" << actual.cols() << ", expected "
                                         << expected.rows() << "x" << expected.cols();
  for (unsigned i = 0; i < actual.rows(); ++i)
    for (unsigned j = 0; j < actual.cols(); ++j)
      if (!is_identically_zero(actual(i, j) - expected(i, j), angles))
        return ::testing::AssertionFailure() << "entry (" << i << "," << j << "): " << actual(i, j)
                                             << " != " << expected(i, j);
  return ::testing::AssertionSuccess();
}

}  // namespace mechgen::exam
