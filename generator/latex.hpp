// latex.hpp — expressions as LaTeX, the same text in every run.
//
// GiNaC's latex printer prints the leaves (numbers, \sin, \sqrt, \pi, ...) through a print
// context of our own; sums, products, powers and symbols are printed here, because GiNaC's
// operand order follows hashes seeded from addresses and changes from run to run. Operands are
// sorted by their own text, and a sum inside a product takes the sign that makes its first term
// positive, so (b - a)/(d - c) and (a - b)/(c - d) print alike.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <vector>

namespace mechgen {

// A deterministic LaTeX spelling of a description's name: th1 -> \theta_{1}, lg1 -> l_{g1},
// Jz1 -> J_{z1}, M1 -> M_{1}, lambda2 -> \lambda_{2}, x_link1 -> x_{\mathrm{link1}}; a name of at
// most 4 characters, a letter then letters and digits, is the letter indexed by the rest (c2x ->
// c_{2x}, I3xy -> I_{3xy}, lga -> l_{ga}); a rate
// th1' -> \dot{\theta}_{1}, an acceleration th1'' -> \ddot{\theta}_{1}; other names \mathrm{name}.
std::string latex_name(const std::string& name);

// The width of LaTeX math as typeset, roughly, in letters (an italic letter is 1, a binary
// operator with its spaces 2, a subscript 0.7 of its text, a fraction its wider part): enough
// to decide where to break a line, not to measure it.
double latex_width(const std::string& tex);

class LatexPrinter {
 public:
  // How a symbol is spelled; unbound symbols are spelled latex_name(their name).
  void bind(const GiNaC::symbol& s, std::string latex);
  std::string operator()(const GiNaC::ex& e) const;
  // e over lines no wider than `width` (latex_width): a sum breaks before its + and - signs, a
  // product around its widest sum (a \bigl( on one line, its \bigr) on a later one), a fraction
  // as 1/denominator times its broken numerator. Continuation lines start with their sign; a
  // part that cannot be broken stays whole on its line.
  std::vector<std::string> lines(const GiNaC::ex& e, double width) const;
  // The spelling of a symbol (bound or by latex_name).
  std::string name(const GiNaC::symbol& s) const;

 private:
  std::map<GiNaC::ex, std::string, GiNaC::ex_is_less> names_;
};

}  // namespace mechgen
