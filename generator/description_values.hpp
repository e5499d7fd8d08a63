// description_values.hpp — the numbers of a description as the loader checks them (internal to
// the loader).
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <utility>

#include "description.hpp"

namespace mechgen::loader {

// True when e contains no symbol (numbers, pi, functions of them).
bool is_constant(const GiNaC::ex& e);

// The value of a constant expression when it is a finite real number, else null.
std::optional<GiNaC::numeric> finite_value(const GiNaC::ex& e);

// A value for a message, as a double prints it ("-1", "0.25").
std::string number_text(const GiNaC::numeric& v);

// Whether a symmetric 3x3 matrix of numbers is positive semidefinite (up to rounding); null when
// an entry is no number.
std::optional<bool> positive_semidefinite(const GiNaC::matrix& m);

// An expression 0 and a vector, placed at m.
inline Expr zero(const Mark& m) { return {0, m}; }
inline Vec3 vec(Expr x, Expr y, Expr z, const Mark& m) {
  return {std::move(x), std::move(y), std::move(z), m};
}

}  // namespace mechgen::loader
