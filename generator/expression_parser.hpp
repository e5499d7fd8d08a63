// expression_parser.hpp — the text of one expression in a description -> a GiNaC expression.
//
// A small pre-lexer runs before GiNaC's parser: it gives errors real columns, rejects what
// GiNaC would misread or crash on (sin(), a^b^c, 2*-x), checks every name against what the
// field may depend on, and turns decimals into exact fractions (0.25 -> 1/4) so that the
// symbolic checks downstream are exact.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <optional>
#include <string>

#include "description.hpp"
#include "diagnostic.hpp"

namespace mechgen {

// What an expression may depend on. Cumulative: each level allows the ones before it.
enum class Allowed {
  constants,    // numbers, pi, functions of them
  parameters,   // + parameters
  coordinates,  // + coordinates q
  rates,        // + coordinate rates q' (written th1')
};

// Throws a DescriptionError at `start` when a number in e, or the value of a part of e that
// depends on no symbol but those `values` gives numbers for, is not one a double holds: not
// real (sqrt(-1), acos(2)), beyond double's range, or not 0 but rounding to 0 (an underflow).
// The emitted code would compute NaN, inf or a wrong 0 there. `when` qualifies the message
// (" at the parameters' defaults").
void check_values(const GiNaC::ex& e, const GiNaC::exmap& values, const Mark& start,
                  const std::string& when = "");

class ExpressionParser {
 public:
  // Every name of d.symbols is known: a coordinate if some subsystem declares it, a parameter
  // otherwise; `pi` is the constant. Rates are d.symbols["th1'"] or else Coordinate::rate.
  explicit ExpressionParser(const Description& d);
  // The same, but coordinates and rates of subsystems other than `scope` are errors.
  ExpressionParser(const Description& d, const Subsystem& scope);

  // `start` is the mark of the text's first character; errors point at the offending token
  // (column = start.column + byte offset in text). `what` names the value in messages, as in
  // "mass of body 'link1' must not depend on coordinate 'th1'". Throws DescriptionError, also
  // when a constant in the expression is no double's value (check_values).
  GiNaC::ex parse(const std::string& text, const Mark& start, Allowed allowed,
                  const std::string& what = "expression") const;

  // The functions expressions may call, with their number of arguments. Their names are
  // reserved: no parameter or coordinate may take one.
  static const std::map<std::string, int>& functions();

 private:
  friend class ExpressionTranslator;  // one parse's grammar check (expression_parser.cpp)
  enum class Kind { parameter, coordinate };
  struct Name {
    Kind kind;
    GiNaC::ex symbol;
    GiNaC::ex rate;         // coordinates only
    std::string subsystem;  // coordinates only
  };
  std::map<std::string, Name> names_;
  std::optional<std::string> scope_;  // subsystem whose coordinates may be used; none: any
};

}  // namespace mechgen
