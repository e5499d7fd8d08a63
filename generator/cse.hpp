// cse.hpp — expressions as one hash-consed DAG with a deterministic order, printed as C++.
//
// GiNaC's own operand order follows hashes seeded from addresses, so it changes from run to
// run. Here every node gets a structural hash computed from names and exact values only, and
// the operands of sums and products are sorted by it: the same expressions give the same
// graph, the same temporaries and the same text in every process. Equal subexpressions are
// one node (common-subexpression elimination across every output given to one graph).
#pragma once

#include <ginac/ginac.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace mechgen {

// Shortest text of a double that reads back to the same double, with a '.' or an exponent.
std::string c_literal(double v);

enum class Op { number, leaf, add, mul, pow, sin, cos, call };

struct Node {
  Op op = Op::number;
  std::string text;        // number: C literal; leaf: C spelling; call: function name
  double value = 0;        // number
  GiNaC::numeric exact = 0; // number (value), mul (coefficient): exact, so that merged factors round once
  int exponent = 0;        // pow: positive integer
  double coefficient = 1;  // mul: numeric factor
  std::string coefficient_text;
  std::vector<int> args;   // add: terms; mul: numerator factors; pow, sin, cos, call: arguments
  std::vector<int> den;    // mul: denominator factors
  std::uint64_t hash = 0;        // of the structure as printed: orders the nodes
  std::uint64_t exact_hash = 0;  // of the structure with exact numbers: tells apart nodes that print alike
};

struct OperationCounts {
  int add = 0, mul = 0, div = 0, trig = 0, call = 0;
  std::string text() const;  // "3 add, 5 mul, 0 div, 2 trig, 0 other calls"
};

class ExpressionGraph {
 public:
  // How a symbol is spelled in the emitted code (P.l1, q[0], qd[1]).
  void bind(const GiNaC::symbol& s, std::string spelling);
  // The node of an expression; equal expressions give the same node.
  int add(const GiNaC::ex& e);
  const Node& node(int id) const { return nodes_[static_cast<std::size_t>(id)]; }

  struct Statement {
    std::string lhs;   // "const double t3" or "M[2]"
    std::string rhs;
  };
  // Straight-line code computing `outputs` (target, node): shared nodes become temporaries,
  // in a deterministic order. Counts the operations of the code it returns.
  std::vector<Statement> emit(const std::vector<std::pair<std::string, int>>& outputs,
                              OperationCounts& counts) const;
  // One expression as a single line of text, nothing shared (for messages and closed forms).
  std::string inline_text(int id) const;

 private:
  std::vector<Statement> emit(const std::vector<std::pair<std::string, int>>& outputs,
                              OperationCounts& counts, bool share) const;
  int intern(Node n);
  int convert(const GiNaC::ex& e);
  int convert_symbol(const GiNaC::ex& e);
  int convert_product(const GiNaC::ex& e);
  int convert_power(const GiNaC::ex& base, const GiNaC::ex& exponent);
  int convert_function(const GiNaC::ex& e);
  int number(const GiNaC::numeric& v);
  int negate(int id);                 // -x, as a number, a mul with flipped sign, or -1 * x
  int signed_sum(std::vector<int> terms);
  int product(GiNaC::numeric coefficient, const std::vector<int>& num, const std::vector<int>& den);
  bool less(int a, int b) const;  // deterministic structural order

  std::vector<Node> nodes_;
  std::map<std::string, int> index_;  // structural key -> node
  std::map<GiNaC::ex, int, GiNaC::ex_is_less> memo_;
  std::map<GiNaC::ex, std::string, GiNaC::ex_is_less> spelling_;
};

}  // namespace mechgen
