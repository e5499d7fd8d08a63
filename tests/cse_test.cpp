// The emitter's expression graph (generator/cse.hpp): exam_ cases whose statements, counts and
// literals are worked out by hand, and check_ cases on pseudo-random expressions (the emitted
// statements, run by a small interpreter, against GiNaC's evalf; the text independent of the
// order in which expressions and symbols were made).
#include "algebra_support.hpp"
#include "cse.hpp"
#include "shared_expressions.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using GiNaC::ex;
using GiNaC::numeric;
using GiNaC::symbol;
using mechgen::ExpressionGraph;
using mechgen::Node;
using mechgen::OperationCounts;
using namespace mechgen::algebra_test;

namespace {

using Code = std::vector<ExpressionGraph::Statement>;

std::string text_of(const Code& code) {
  std::string s;
  for (const auto& st : code) s += st.lhs + " = " + st.rhs + ";\n";
  return s;
}

// The symbols of the exam cases, bound as the generator binds a mechanism's.
struct Exam {
  symbol q0{"q0"}, q1{"q1"}, l1{"l1"}, l2{"l2"};
  ExpressionGraph g;
  Exam() {
    g.bind(q0, "q[0]");
    g.bind(q1, "q[1]");
    g.bind(l1, "P.l1");
    g.bind(l2, "P.l2");
  }
  Code emit(const std::vector<std::pair<std::string, ex>>& outputs, OperationCounts& counts) {
    std::vector<std::pair<std::string, int>> targets;
    for (const auto& [name, e] : outputs) targets.emplace_back(name, g.add(e));
    return g.emit(targets, counts);
  }
};

void expect_counts(const OperationCounts& c, int add, int mul, int div, int trig, int call) {
  EXPECT_EQ(c.add, add);
  EXPECT_EQ(c.mul, mul);
  EXPECT_EQ(c.div, div);
  EXPECT_EQ(c.trig, trig);
  EXPECT_EQ(c.call, call);
}

// Runs the statements emit prints: `lhs = rhs;`, lhs "const double tN" or a target, rhs made of
// + - * / (and unary -), parentheses, numbers, variables (q[i], qd[i], P.name, temporaries) and
// std::sin, std::cos, std::sqrt, std::pow. Every name is assigned once and only after the names
// it reads; it counts the operations it performs as OperationCounts does (a binary + or - is an
// add, a unary minus nothing).
class Interpreter {
 public:
  explicit Interpreter(std::map<std::string, double> variables) : values_(std::move(variables)) {}

  void run(const Code& code) {
    for (const auto& st : code) {
      std::string name = st.lhs;
      if (name.rfind("const double ", 0) == 0) name = name.substr(13);
      if (values_.count(name)) throw std::runtime_error("'" + name + "' assigned twice");
      s_ = st.rhs;
      i_ = 0;
      const double v = sum();
      skip();
      if (i_ != s_.size()) throw std::runtime_error("unread text in '" + s_ + "'");
      values_[name] = v;
    }
  }
  double at(const std::string& name) const { return values_.at(name); }
  OperationCounts counts;

 private:
  void skip() {
    while (i_ < s_.size() && s_[i_] == ' ') ++i_;
  }
  bool accept(char c) {
    skip();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  void expect(char c) {
    if (!accept(c)) throw std::runtime_error(std::string("expected '") + c + "' in '" + s_ + "'");
  }
  double sum() {
    double v = product();
    while (true) {
      if (accept('+')) {
        v += product();
      } else if (accept('-')) {
        v -= product();
      } else {
        return v;
      }
      ++counts.add;
    }
  }
  double product() {
    double v = unary();
    while (true) {
      if (accept('*')) {
        v *= unary();
        ++counts.mul;
      } else if (accept('/')) {
        v /= unary();
        ++counts.div;
      } else {
        return v;
      }
    }
  }
  double unary() { return accept('-') ? -unary() : primary(); }
  double primary() {
    skip();
    if (accept('(')) {
      const double v = sum();
      expect(')');
      return v;
    }
    if (i_ < s_.size() && (std::isdigit(static_cast<unsigned char>(s_[i_])) || s_[i_] == '.')) {
      const char* start = s_.c_str() + i_;
      char* end = nullptr;
      const double v = std::strtod(start, &end);
      i_ += static_cast<std::size_t>(end - start);
      return v;
    }
    std::string name;
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || std::strchr("_.:", s_[i_])))
      name += s_[i_++];
    if (i_ < s_.size() && s_[i_] == '[') {
      while (s_[i_] != ']') name += s_[i_++];
      name += s_[i_++];
    }
    if (name.empty()) throw std::runtime_error("nothing to read at " + std::to_string(i_) + " in '" + s_ + "'");
    if (!accept('(')) {
      auto it = values_.find(name);
      if (it == values_.end()) throw std::runtime_error("'" + name + "' read before it is assigned");
      return it->second;
    }
    std::vector<double> args{sum()};
    while (accept(',')) args.push_back(sum());
    expect(')');
    if (name == "std::sin" || name == "std::cos") {
      ++counts.trig;
      return name == "std::sin" ? std::sin(args.at(0)) : std::cos(args.at(0));
    }
    ++counts.call;
    if (name == "std::sqrt") return std::sqrt(args.at(0));
    if (name == "std::pow") return std::pow(args.at(0), args.at(1));
    throw std::runtime_error("unknown function " + name);
  }

  std::map<std::string, double> values_;
  std::string s_;
  std::size_t i_ = 0;
};

// ---- c_literal --------------------------------------------------------------------------

TEST(CLiteral, KnownValues) {
  EXPECT_EQ(mechgen::c_literal(0.1), "0.1");  // 15 digits read back: the shortest
  EXPECT_EQ(mechgen::c_literal(1.0), "1.0");  // "%g" gives "1": a '.' is appended (a double, not an int)
  EXPECT_EQ(mechgen::c_literal(-2.5), "-2.5");
  EXPECT_EQ(mechgen::c_literal(123456.0), "123456.0");
  EXPECT_EQ(mechgen::c_literal(1e300), "1e+300");  // has an exponent: nothing appended
  EXPECT_EQ(mechgen::c_literal(1e16), "1e+16");
  EXPECT_EQ(mechgen::c_literal(0.0), "0.0");
  EXPECT_EQ(mechgen::c_literal(-0.0), "-0.0");  // the sign of zero is kept
  EXPECT_EQ(mechgen::c_literal(1.0 / 3.0), "0.3333333333333333");  // 16 digits: 15 do not read back
  EXPECT_EQ(mechgen::c_literal(0.1 + 0.2), "0.30000000000000004");  // 17 digits
  EXPECT_EQ(mechgen::c_literal(DBL_MAX), "1.7976931348623157e+308");
}

// Every finite double, drawn from its bits: the text reads back to the same double (the sign of
// zero included) and is a floating literal (a '.' or an exponent).
TEST(CLiteral, ReadsBackExactlyForRandomDoubles) {
  std::mt19937_64 rng(20240611);
  int tested = 0;
  while (tested < 20000) {
    const std::uint64_t bits = rng();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isfinite(v)) continue;
    ++tested;
    const std::string s = mechgen::c_literal(v);
    const double back = std::strtod(s.c_str(), nullptr);
    ASSERT_EQ(std::memcmp(&back, &v, sizeof v), 0) << s;
    ASSERT_NE(s.find_first_of(".e"), std::string::npos) << s;
  }
}

// ---- OperationCounts ----------------------------------------------------------------------

TEST(OperationCounts, TextNamesEachCount) {
  OperationCounts c;
  c.add = 3;
  c.mul = 5;
  c.trig = 2;
  c.call = 1;
  EXPECT_EQ(c.text(), "3 add, 5 mul, 0 div, 2 trig, 1 other calls");
}

// ---- structural hashing ---------------------------------------------------------------------

// Equal expressions are one node, also when GiNaC holds them as different objects: -(sin(q0) l1
// + l2) is a sum of its own in GiNaC (the sign distributed over the terms); in the graph it is
// -1 times the node of sin(q0) l1 + l2.
TEST(ExpressionGraph, EqualExpressionsAreOneNode) {
  Exam x;
  const ex sum = GiNaC::sin(x.q0) * x.l1 + x.l2;
  const int a = x.g.add(sum);
  EXPECT_EQ(x.g.add(x.l2 + x.l1 * GiNaC::sin(x.q0)), a);
  const ex negative = -sum;
  ASSERT_TRUE(GiNaC::is_a<GiNaC::add>(negative));  // another GiNaC object, not -1 * sum
  const Node& n = x.g.node(x.g.add(negative));
  EXPECT_EQ(n.op, mechgen::Op::mul);
  EXPECT_EQ(n.coefficient, -1.0);
  EXPECT_EQ(n.args, std::vector<int>{a});
  EXPECT_NE(x.g.add(GiNaC::cos(x.q0) * x.l1 + x.l2), a);
}

// The hash is made of names and exact values: another graph, with other nodes added first and
// the symbols made in another order, gives the expression the same hash.
TEST(ExpressionGraph, HashDependsOnStructureOnly) {
  World a(false), b(true);
  ExpressionGraph ga, gb;
  for (std::size_t i = 0; i < 3; ++i) {
    ga.bind(a.q[i], "q[" + std::to_string(i) + "]");
    gb.bind(b.q[i], "q[" + std::to_string(i) + "]");
    ga.bind(a.p[i], "P.p" + std::to_string(i));
    gb.bind(b.p[i], "P.p" + std::to_string(i));
  }
  gb.add(b.p[2] * GiNaC::cos(b.q[2]) + 7);  // other nodes first in gb
  auto make = [](const World& w) { return (w.p[0] - 2 * w.p[1]) * GiNaC::sin(w.q[0] + w.q[1]) / (w.p[2] + 1); };
  EXPECT_EQ(ga.node(ga.add(make(a))).hash, gb.node(gb.add(make(b))).hash);
}

// Two rationals that round to one double are two nodes with one text: merged, the node would
// keep whichever came first, and products formed from it would follow the insertion order.
TEST(ExpressionGraph, ValuesThatPrintAlikeStayApart) {
  Exam x;
  const numeric third = numeric(1, 3);
  const numeric near_third = third + numeric(1, 3) / numeric(2).power(80);
  ASSERT_EQ(third.to_double(), near_third.to_double());
  const int a = x.g.add(third * x.l1), b = x.g.add(near_third * x.l1);
  ASSERT_NE(a, b);
  EXPECT_EQ(x.g.node(a).coefficient_text, x.g.node(b).coefficient_text);
  EXPECT_EQ(x.g.node(b).exact, near_third);
  EXPECT_EQ(x.g.node(a).hash, x.g.node(b).hash);  // the order of nodes follows the text
  EXPECT_NE(x.g.node(a).exact_hash, x.g.node(b).exact_hash);
  EXPECT_NE(x.g.add(GiNaC::numeric(near_third)), x.g.add(GiNaC::numeric(third)));
}

// a - b and b - a are one sum with the sign outside (canonical sign of sums).
TEST(ExpressionGraph, OppositeSumsShareOneNode) {
  Exam x;
  OperationCounts c;
  const Code code = x.emit({{"x", x.l1 - x.l2}, {"y", x.l2 - x.l1}}, c);
  ASSERT_EQ(code.size(), 3u);
  EXPECT_EQ(code[0].lhs, "const double t0");
  EXPECT_EQ(code[0].rhs, "P.l1 - P.l2");
  EXPECT_EQ(code[1].rhs, "t0");
  EXPECT_EQ(code[2].rhs, "-t0");
  expect_counts(c, 1, 0, 0, 0, 0);
}

// ---- emit and inline_text: known statements -----------------------------------------------
// Operands of sums and products come in the order of their structural hashes (FNV-1a of names
// and values: the same on every run and platform); here that puts P.l2 before P.l1.

// sin(q0) l1 + sin(q0) l2: a sine always becomes a temporary (its cosine may pair with it),
// used twice; the sum of the two products is 1 add, the products 2 mul.
TEST(Emit, SharedSineBecomesOneTemporary) {
  Exam x;
  OperationCounts c;
  const Code code = x.emit({{"x", GiNaC::sin(x.q0) * x.l1 + GiNaC::sin(x.q0) * x.l2}}, c);
  EXPECT_EQ(text_of(code),
            "const double t0 = std::sin(q[0]);\n"
            "x = P.l2*t0 + P.l1*t0;\n");
  expect_counts(c, 1, 2, 0, 1, 0);
}

TEST(InlineText, SharesNothing) {
  Exam x;
  EXPECT_EQ(x.g.inline_text(x.g.add(GiNaC::sin(x.q0) * x.l1 + GiNaC::sin(x.q0) * x.l2)),
            "P.l2*std::sin(q[0]) + P.l1*std::sin(q[0])");
}

// l1/(l1 + l2) and q0/(l1 + l2): the sum once, its reciprocal once (1 div), two multiplications.
TEST(Emit, SharedDenominatorIsInvertedOnce) {
  Exam x;
  OperationCounts c;
  const Code code = x.emit({{"x", x.l1 / (x.l1 + x.l2)}, {"y", x.q0 / (x.l1 + x.l2)}}, c);
  EXPECT_EQ(text_of(code),
            "const double t0 = P.l1 + P.l2;\n"
            "const double t1 = 1.0/t0;\n"
            "x = P.l1*t1;\n"
            "y = q[0]*t1;\n");
  expect_counts(c, 1, 2, 1, 0, 0);
}

// Integer powers up to 4 are multiplied out (n - 1 mul), higher ones call std::pow; a compound
// base is a temporary; (l1 - l2)^3 keeps the sum's canonical sign (l1 first).
TEST(Emit, PowersAreMultipliedOutUpToFour) {
  Exam x;
  OperationCounts c;
  const Code code = x.emit({{"a", GiNaC::pow(x.q0, 2)},
                            {"b", GiNaC::pow(x.q0, 5)},
                            {"c", GiNaC::pow(x.l1 + x.l2, 4)},
                            {"d", GiNaC::pow(x.l2 - x.l1, 3)}},
                           c);
  EXPECT_EQ(text_of(code),
            "a = q[0]*q[0];\n"
            "b = std::pow(q[0], 5);\n"
            "const double t0 = P.l1 + P.l2;\n"
            "c = t0*t0*t0*t0;\n"
            "const double t1 = P.l1 - P.l2;\n"
            "d = -t1*t1*t1;\n");
  expect_counts(c, 2, 6, 0, 0, 1);
}

// A power in a divisor is multiplied out inside parentheses: l1 / q0^2 is not l1/q[0]*q[0] (= l1).
TEST(Emit, PowerInADivisorIsParenthesised) {
  Exam x;
  OperationCounts c;
  const Code code = x.emit({{"a", x.l1 / GiNaC::pow(x.q0, 2)}, {"b", x.l2 / GiNaC::pow(x.q0, 3)}}, c);
  EXPECT_EQ(text_of(code),
            "a = P.l1/(q[0]*q[0]);\n"
            "b = P.l2/(q[0]*q[0]*q[0]);\n");
  expect_counts(c, 0, 3, 2, 0, 0);
}

// Coefficients are exact rationals, printed as doubles; a negative one is a leading minus, which
// a sum turns into a subtraction.
TEST(Emit, NegativeCoefficientsBecomeSubtractions) {
  Exam x;
  OperationCounts c;
  const Code code =
      x.emit({{"a", -2 * x.l1}, {"b", x.l1 - 2 * x.l2}, {"c", numeric(-1, 3)}, {"d", x.l1 * x.q0 / 10}}, c);
  EXPECT_EQ(text_of(code),
            "a = -2.0*P.l1;\n"
            "b = P.l1 - 2.0*P.l2;\n"
            "c = -0.3333333333333333;\n"
            "d = 0.1*P.l1*q[0];\n");
  expect_counts(c, 1, 4, 0, 0, 0);
}

TEST(Emit, SquareRootAndOtherPowersAreCalls) {
  Exam x;
  OperationCounts c;
  const Code code = x.emit({{"a", GiNaC::sqrt(x.l1)}, {"b", GiNaC::pow(x.l1, numeric(1, 3))}}, c);
  EXPECT_EQ(text_of(code),
            "const double t0 = std::sqrt(P.l1);\n"
            "a = t0;\n"
            "const double t1 = std::pow(P.l1, 0.3333333333333333);\n"
            "b = t1;\n");
  expect_counts(c, 0, 0, 0, 0, 2);
}

// shared() is only a wrapper: the graph sees through it.
TEST(ExpressionGraph, SeesThroughSharedSums) {
  Exam x;
  EXPECT_EQ(x.g.add(mechgen::shared(x.l1 + x.l2)), x.g.add(x.l1 + x.l2));
}

TEST(ExpressionGraph, UnboundSymbolAndUnknownFunctionAreErrors) {
  Exam x;
  const symbol stranger("stranger");
  EXPECT_THROW(x.g.add(x.l1 * stranger), std::runtime_error);
  EXPECT_THROW(x.g.add(GiNaC::zeta(x.l1)), std::runtime_error);
}

// ---- check_: random expressions ----------------------------------------------------------

// Binds a World's symbols as the generator does: q[i], qd[i], P.name.
void bind(ExpressionGraph& g, const World& w) {
  for (std::size_t i = 0; i < w.q.size(); ++i) {
    g.bind(w.q[i], "q[" + std::to_string(i) + "]");
    g.bind(w.qd[i], "qd[" + std::to_string(i) + "]");
  }
  for (const symbol& s : w.p) g.bind(s, "P." + s.get_name());
}

std::map<std::string, double> variables(const World& w, const GiNaC::exmap& at) {
  std::map<std::string, double> v;
  for (std::size_t i = 0; i < w.q.size(); ++i) {
    v["q[" + std::to_string(i) + "]"] = GiNaC::ex_to<numeric>(at.at(w.q[i])).to_double();
    v["qd[" + std::to_string(i) + "]"] = GiNaC::ex_to<numeric>(at.at(w.qd[i])).to_double();
  }
  for (const symbol& s : w.p) v["P." + s.get_name()] = GiNaC::ex_to<numeric>(at.at(s)).to_double();
  return v;
}

// Outputs that share subexpressions (four parts, each in two of the four outputs), as a
// kernel's do.
std::vector<ex> outputs(RandomExpressions& r) {
  const ex a = r.emittable(2), b = r.emittable(2), c = r.emittable(2), d = r.emittable(2);
  return {a + b, b * c, a - d, c * d * GiNaC::cos(r.combination())};
}

// The emitted code computes what GiNaC's evalf computes, to the tolerance of algebra_support.hpp
// (the code computes in double and in another order: temporaries, reciprocals, rounded
// coefficients), and its OperationCounts are the operations it performs.
TEST(EmitCheck, InterpretedStatementsMatchEvalf) {
  const World w;
  RandomExpressions r(w, 1001);
  for (int n = 0; n < random_cases; ++n) {
    const std::vector<ex> out = outputs(r);
    ExpressionGraph g;
    bind(g, w);
    std::vector<std::pair<std::string, int>> targets;
    for (std::size_t k = 0; k < out.size(); ++k) targets.emplace_back("x[" + std::to_string(k) + "]", g.add(out[k]));
    OperationCounts counts;
    const Code code = g.emit(targets, counts);
    for (int p = 0; p < points_per_case; ++p) {
      const GiNaC::exmap at = r.point();
      Interpreter run(variables(w, at));
      run.run(code);
      for (std::size_t k = 0; k < out.size(); ++k) {
        const double expected = evaluate(out[k], at), actual = run.at(targets[k].first);
        ASSERT_TRUE(close(actual, expected, magnitude(out[k], at))) << "case " << n << ": " << out[k] << "\n" << text_of(code)
                                             << "emitted " << actual << ", evalf " << expected;
      }
      if (p == 0) {
        EXPECT_EQ(run.counts.text(), counts.text()) << text_of(code);
      }
    }
  }
}

// Two graphs, one with the symbols made in reverse order (so GiNaC orders operands otherwise,
// as it does between runs) and its expressions added in reverse order after unrelated ones,
// print byte-identical code for the same targets.
TEST(EmitCheck, TextIndependentOfInsertionAndSymbolOrder) {
  const World a(false), b(true);
  RandomExpressions ra(a, 2002), rb(b, 2002);
  int reordered = 0;  // expressions that GiNaC writes differently in the two worlds
  for (int n = 0; n < random_cases / 10; ++n) {
    std::vector<ex> ea, eb;
    for (int k = 0; k < 10; ++k) {
      for (const ex& e : outputs(ra)) ea.push_back(e);
      for (const ex& e : outputs(rb)) eb.push_back(e);
    }
    ExpressionGraph ga, gb;
    bind(ga, a);
    bind(gb, b);
    gb.add(GiNaC::pow(b.p[0] + b.q[1], 3) + GiNaC::sin(b.q[2]));
    std::vector<int> ia(ea.size()), ib(eb.size());
    for (std::size_t k = 0; k < ea.size(); ++k) ia[k] = ga.add(ea[k]);
    for (std::size_t k = eb.size(); k-- > 0;) ib[k] = gb.add(eb[k]);
    std::vector<std::pair<std::string, int>> ta, tb;
    for (std::size_t k = 0; k < ea.size(); ++k) {
      ta.emplace_back("x[" + std::to_string(k) + "]", ia[k]);
      tb.emplace_back("x[" + std::to_string(k) + "]", ib[k]);
      std::ostringstream sa, sb;
      sa << ea[k];
      sb << eb[k];
      reordered += sa.str() != sb.str();
    }
    OperationCounts ca, cb;
    ASSERT_EQ(text_of(ga.emit(ta, ca)), text_of(gb.emit(tb, cb))) << "case " << n;
  }
  EXPECT_GT(reordered, 0);  // the two worlds do differ in GiNaC's order
}

}  // namespace
