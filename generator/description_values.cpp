// description_values.cpp — what the loader checks of numbers: finite, positive (semi)definite.
#include "description_values.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>
#include <vector>

namespace mechgen::loader {

// True when e contains no symbol (numbers, pi, functions of them).
bool is_constant(const GiNaC::ex& e) {
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (GiNaC::is_a<GiNaC::symbol>(*it)) return false;
  return true;
}

// The value of a constant expression when it is a finite real number. Evaluated bottom-up with
// every step bounded: CLN silently returns nonsense for, e.g., exp(exp(1000)).
std::optional<GiNaC::numeric> finite_value(const GiNaC::ex& e) {
  struct Bounded : GiNaC::map_function {
    GiNaC::ex operator()(const GiNaC::ex& x) override {
      GiNaC::ex v = x.map(*this).evalf();
      if (GiNaC::is_a<GiNaC::numeric>(v) && GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(v)) > 1e300)
        throw std::overflow_error("too large");
      return v;
    }
  };
  try {
    Bounded bounded;
    GiNaC::ex v = bounded(e);
    if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real())
      return std::nullopt;
    return GiNaC::ex_to<GiNaC::numeric>(v);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// A value for a message, as a double prints it ("-1", "0.25").
std::string number_text(const GiNaC::numeric& v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v.to_double());
  return buf;
}

// Whether a symmetric 3x3 matrix of numbers is positive semidefinite: no principal minor
// negative beyond rounding (relative to the trace's scale). Null when an entry is no number.
std::optional<bool> positive_semidefinite(const GiNaC::matrix& m) {
  const auto trace = finite_value(m(0, 0) + m(1, 1) + m(2, 2));
  if (!trace) return std::nullopt;
  const double scale = std::max(1.0, std::fabs(trace->to_double()));
  // Each principal minor with its order (the power of the scale it goes with).
  const std::vector<std::pair<GiNaC::ex, int>> minors = {
      {m(0, 0), 1},
      {m(1, 1), 1},
      {m(2, 2), 1},
      {m(0, 0) * m(1, 1) - m(0, 1) * m(0, 1), 2},
      {m(0, 0) * m(2, 2) - m(0, 2) * m(0, 2), 2},
      {m(1, 1) * m(2, 2) - m(1, 2) * m(1, 2), 2},
      {m.determinant(), 3}};
  for (const auto& [minor, order] : minors) {
    const auto v = finite_value(minor);
    if (!v) return std::nullopt;
    if (v->to_double() < -1e-12 * std::pow(scale, order)) return false;
  }
  return true;
}

}  // namespace mechgen::loader
