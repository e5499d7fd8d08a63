#include "cse.hpp"

#include "shared_expressions.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <set>
#include <sstream>
#include <stdexcept>

namespace mechgen {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

namespace {

std::uint64_t fnv(std::uint64_t h, const std::string& s) {
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return (h ^ 0xff) * 1099511628211ull;
}
std::uint64_t fnv(std::uint64_t h, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) h = (h ^ ((v >> (8 * i)) & 0xff)) * 1099511628211ull;
  return h;
}

std::string exact_text(const numeric& v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

std::string c_literal(double v) {
  char buf[40];
  for (int precision = 15; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  std::string s = buf;
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

namespace {

std::string literal(double v) { return c_literal(v); }

const std::map<std::string, std::string>& c_functions() {
  static const std::map<std::string, std::string> f{
      {"tan", "std::tan"},   {"asin", "std::asin"}, {"acos", "std::acos"}, {"atan", "std::atan"},
      {"atan2", "std::atan2"}, {"exp", "std::exp"}, {"sinh", "std::sinh"}, {"cosh", "std::cosh"}, {"tanh", "std::tanh"}, {"log", "std::log"},   {"abs", "std::fabs"},
      {"sqrt", "std::sqrt"}, {"pow", "std::pow"}};
  return f;
}

}  // namespace

std::string OperationCounts::text() const {
  return std::to_string(add) + " add, " + std::to_string(mul) + " mul, " + std::to_string(div) +
         " div, " + std::to_string(trig) + " trig, " + std::to_string(call) + " other calls";
}

void ExpressionGraph::bind(const GiNaC::symbol& s, std::string spelling) {
  spelling_[s] = std::move(spelling);
}

bool ExpressionGraph::less(int a, int b) const {
  if (a == b) return false;
  const Node& x = node(a);
  const Node& y = node(b);
  if (x.hash != y.hash) return x.hash < y.hash;
  if (x.op != y.op) return x.op < y.op;
  if (x.text != y.text) return x.text < y.text;
  if (x.exponent != y.exponent) return x.exponent < y.exponent;
  if (x.coefficient_text != y.coefficient_text) return x.coefficient_text < y.coefficient_text;
  if (x.exact_hash != y.exact_hash) return x.exact_hash < y.exact_hash;  // values that print alike
  for (auto list : {&Node::args, &Node::den}) {
    const auto& u = x.*list;
    const auto& v = y.*list;
    if (u.size() != v.size()) return u.size() < v.size();
    for (std::size_t i = 0; i < u.size(); ++i) {
      if (less(u[i], v[i])) return true;
      if (less(v[i], u[i])) return false;
    }
  }
  return false;
}

int ExpressionGraph::intern(Node n) {
  auto by_order = [this](int a, int b) { return less(a, b); };
  if (n.op == Op::add || n.op == Op::mul) {
    std::sort(n.args.begin(), n.args.end(), by_order);
    std::sort(n.den.begin(), n.den.end(), by_order);
  }
  std::string key = std::to_string(static_cast<int>(n.op)) + "|" + n.text + "|" +
                    std::to_string(n.exponent) + "|" + n.coefficient_text + "|";
  // Two hashes: `hash` of the numbers as printed orders the nodes (and so the emitted code);
  // `exact_hash` of their exact values tells apart two rationals that round to one double
  // (folded parameter products do), which the graph must not merge: which of them it kept, and
  // so the products formed from it, followed GiNaC's run-dependent order of conversion.
  const std::string exact = n.op == Op::number || n.op == Op::mul ? exact_text(n.exact) : "";
  std::uint64_t h = fnv(fnv(1469598103934665603ull, key), 0);
  std::uint64_t x = fnv(fnv(1469598103934665603ull, key), exact);
  key += exact + "|";
  for (int a : n.args) {
    key += std::to_string(a) + ",";
    h = fnv(h, node(a).hash);
    x = fnv(x, node(a).exact_hash);
  }
  key += "/";
  h = fnv(h, 0x2f);
  x = fnv(x, 0x2f);
  for (int a : n.den) {
    key += std::to_string(a) + ",";
    h = fnv(h, node(a).hash);
    x = fnv(x, node(a).exact_hash);
  }
  if (auto it = index_.find(key); it != index_.end()) return it->second;
  n.hash = h;
  n.exact_hash = x;
  nodes_.push_back(std::move(n));
  const int id = static_cast<int>(nodes_.size() - 1);
  index_[key] = id;
  return id;
}

int ExpressionGraph::number(const numeric& v) {
  if (!v.is_real()) throw std::runtime_error("complex number in an emitted expression");
  Node n;
  n.op = Op::number;
  n.exact = v;
  n.value = v.to_double();
  n.text = literal(n.value);
  return intern(n);
}

int ExpressionGraph::negate(int id) {
  Node n = node(id);
  if (n.op == Op::number) return number(-n.exact);
  if (n.op == Op::mul) return product(-n.exact, n.args, n.den);
  return product(-1, {id}, {});
}

// A sum in canonical sign: GiNaC may write the same sum as (a - b) or -(b - a) depending on
// its run-dependent order, so the terms are ordered by magnitude (sign-free) and the first is
// made positive, the sign going to a factor -1 outside.
int ExpressionGraph::signed_sum(std::vector<int> terms) {
  struct Term {
    int magnitude;
    bool negative;
  };
  std::vector<Term> t;
  for (int id : terms) {
    const Node& n = node(id);
    const bool negative = (n.op == Op::number && n.value < 0) || (n.op == Op::mul && n.coefficient < 0);
    t.push_back({negative ? negate(id) : id, negative});
  }
  std::sort(t.begin(), t.end(), [this](const Term& a, const Term& b) { return less(a.magnitude, b.magnitude); });
  const bool flip = t.front().negative;
  Node n;
  n.op = Op::add;
  for (const Term& x : t) n.args.push_back(x.negative != flip ? negate(x.magnitude) : x.magnitude);
  const int id = intern(n);
  return flip ? negate(id) : id;
}

// c * prod(num) / prod(den), with factors that are products themselves merged in.
int ExpressionGraph::product(numeric coefficient, const std::vector<int>& num, const std::vector<int>& den) {
  Node n;
  n.op = Op::mul;
  for (int f : num) {
    const Node& fn = node(f);
    if (fn.op == Op::mul) {
      coefficient *= fn.exact;
      n.args.insert(n.args.end(), fn.args.begin(), fn.args.end());
      n.den.insert(n.den.end(), fn.den.begin(), fn.den.end());
    } else if (fn.op == Op::number) {
      coefficient *= fn.exact;
    } else {
      n.args.push_back(f);
    }
  }
  for (int f : den) {
    const Node& fn = node(f);
    if (fn.op == Op::mul) {
      coefficient /= fn.exact;
      n.den.insert(n.den.end(), fn.args.begin(), fn.args.end());
      n.args.insert(n.args.end(), fn.den.begin(), fn.den.end());
    } else if (fn.op == Op::number) {
      coefficient /= fn.exact;
    } else {
      n.den.push_back(f);
    }
  }
  if (n.args.empty() && n.den.empty()) return number(coefficient);
  if (coefficient == 1 && n.den.empty() && n.args.size() == 1) return n.args.front();
  n.exact = coefficient;
  n.coefficient = coefficient.to_double();
  n.coefficient_text = literal(n.coefficient);
  return intern(n);
}

int ExpressionGraph::add(const ex& e) { return convert(e); }

int ExpressionGraph::convert(const ex& e) {
  if (auto it = memo_.find(e); it != memo_.end()) return it->second;
  int id = -1;
  if (is_a<numeric>(e)) {
    id = number(ex_to<numeric>(e));
  } else if (is_a<GiNaC::constant>(e)) {
    id = number(ex_to<numeric>(e.evalf()));
  } else if (is_a<GiNaC::symbol>(e)) {
    id = convert_symbol(e);
  } else if (is_a<GiNaC::add>(e)) {
    std::vector<int> terms;
    for (std::size_t i = 0; i < e.nops(); ++i) terms.push_back(convert(e.op(i)));
    id = signed_sum(terms);
  } else if (is_a<GiNaC::mul>(e)) {
    id = convert_product(e);
  } else if (is_a<GiNaC::power>(e)) {
    id = convert_power(e.op(0), e.op(1));
  } else if (is_shared(e)) {
    id = convert(e.op(0));  // only a wrapper (shared_expressions.hpp)
  } else if (is_a<GiNaC::function>(e)) {
    id = convert_function(e);
  } else {
    throw std::runtime_error("expression of an unsupported kind in emission");
  }
  memo_[e] = id;
  return id;
}

int ExpressionGraph::convert_symbol(const ex& e) {
  auto it = spelling_.find(e);
  if (it == spelling_.end())
    throw std::runtime_error("symbol '" + ex_to<GiNaC::symbol>(e).get_name() + "' has no spelling in the emitted code");
  Node n;
  n.op = Op::leaf;
  n.text = it->second;
  return intern(n);
}

// A product as coefficient * numerator / denominator: factors with a negative exponent go below.
int ExpressionGraph::convert_product(const ex& e) {
  numeric coefficient = 1;
  std::vector<int> num, den;
  for (std::size_t i = 0; i < e.nops(); ++i) {
    const ex f = e.op(i);
    if (is_a<numeric>(f)) {
      coefficient *= ex_to<numeric>(f);
    } else if (is_a<GiNaC::power>(f) && is_a<numeric>(f.op(1)) && ex_to<numeric>(f.op(1)).is_negative()) {
      den.push_back(convert(GiNaC::pow(f.op(0), -f.op(1))));
    } else {
      num.push_back(convert(f));
    }
  }
  return product(coefficient, num, den);
}

// base^exponent: a reciprocal, a positive integer power (multiplied out when printed), a square
// root, or std::pow.
int ExpressionGraph::convert_power(const ex& base, const ex& exponent) {
  const numeric k = is_a<numeric>(exponent) ? ex_to<numeric>(exponent) : numeric(0);
  Node n;
  if (is_a<numeric>(exponent) && k.is_negative()) return product(1, {}, {convert(GiNaC::pow(base, -exponent))});
  if (is_a<numeric>(exponent) && k.is_pos_integer()) {
    // (-x)^n: the sign of a sum was pulled out; put it back outside the power.
    int b = convert(base);
    bool negative = false;
    const Node& bn = node(b);
    if (bn.op == Op::mul && bn.exact == -1 && bn.den.empty() && bn.args.size() == 1) {
      b = bn.args.front();
      negative = k.is_odd();
    }
    n.op = Op::pow;
    n.exponent = k.to_int();
    n.args.push_back(b);
    const int id = intern(n);
    return negative ? negate(id) : id;
  }
  n.op = Op::call;
  if (is_a<numeric>(exponent) && k == numeric(1, 2)) {
    n.text = "std::sqrt";
    n.args.push_back(convert(base));
  } else {
    n.text = "std::pow";
    n.args = {convert(base), convert(exponent)};
  }
  return intern(n);
}

int ExpressionGraph::convert_function(const ex& e) {
  const std::string name = ex_to<GiNaC::function>(e).get_name();
  Node n;
  for (std::size_t i = 0; i < e.nops(); ++i) n.args.push_back(convert(e.op(i)));
  if (name == "sin" || name == "cos") {
    n.op = name == "sin" ? Op::sin : Op::cos;
  } else {
    auto it = c_functions().find(name);
    if (it == c_functions().end()) throw std::runtime_error("function '" + name + "' cannot be emitted as C++");
    n.op = Op::call;
    n.text = it->second;
  }
  return intern(n);
}

std::vector<ExpressionGraph::Statement> ExpressionGraph::emit(
    const std::vector<std::pair<std::string, int>>& outputs, OperationCounts& counts) const {
  return emit(outputs, counts, true);
}

std::string ExpressionGraph::inline_text(int id) const {
  OperationCounts ignored;
  return emit({{"", id}}, ignored, false).back().rhs;
}

namespace {

// One function's straight-line code over the graph: the nodes used more than once (and calls,
// and the bases of powers) become temporaries, defined right before their first use.
class StatementWriter {
 public:
  using Statement = ExpressionGraph::Statement;
  StatementWriter(const ExpressionGraph& g, OperationCounts& counts, bool share)
      : g_(g), counts_(counts), share_(share) {}

  std::vector<Statement> write(const std::vector<std::pair<std::string, int>>& outputs) {
    for (const auto& o : outputs) count_uses(o.second);
    for (const auto& o : outputs) {
      define(o.second);
      code_.push_back({o.first, value(o.second)});
    }
    return std::move(code_);
  }

 private:
  void count_uses(int id) {
    if (uses_[id]++ > 0) return;
    const Node& n = g_.node(id);
    if (n.op == Op::sin || n.op == Op::cos || n.op == Op::call) forced_.insert(id);  // sin/cos pair up
    if (n.op == Op::pow && g_.node(n.args[0]).op != Op::leaf) forced_.insert(n.args[0]);
    if (n.op == Op::mul && !n.den.empty()) ++den_uses_[n.den];
    for (int a : n.args) count_uses(a);
    for (int a : n.den) count_uses(a);
  }

  bool is_temporary(int id) {
    const Op op = g_.node(id).op;
    if (op == Op::number || op == Op::leaf || !share_) return false;
    return uses_[id] > 1 || forced_.count(id) > 0;
  }

  std::string new_name() const { return "t" + std::to_string(temporary_.size() + reciprocal_.size()); }

  // Post-order: a temporary is defined right before its first use.
  void define(int id) {
    if (temporary_.count(id)) return;
    const Node& n = g_.node(id);
    for (int a : n.args) define(a);
    for (int a : n.den) define(a);
    // A denominator shared by several products (the five-bar's C has one per leg) is inverted
    // once and multiplied: one division instead of one per use.
    if (share_ && n.op == Op::mul && !n.den.empty() && den_uses_[n.den] > 1 && !reciprocal_.count(n.den)) {
      const std::string d = denominator(n.den);
      const std::string name = new_name();
      code_.push_back({"const double " + name, "1.0/" + d});
      reciprocal_[n.den] = name;
    }
    if (is_temporary(id)) {
      const std::string name = new_name();
      code_.push_back({"const double " + name, value(id)});
      temporary_[id] = name;
    }
  }

  std::string value(int id) {
    bool negative = false;
    std::string s = text(id, negative);
    return negative ? "-" + s : s;
  }

  // As an operand of * or /.
  std::string factor(int id) {
    if (auto it = temporary_.find(id); it != temporary_.end()) return it->second;
    const Node& n = g_.node(id);
    bool negative = false;
    std::string s = text(id, negative);
    const bool compound = n.op == Op::add || (n.op == Op::mul && (!n.den.empty() || negative));
    if (negative) s = "-" + s;
    return (compound || (n.op == Op::number && negative)) ? "(" + s + ")" : s;
  }

  // A '*' outside parentheses: a power multiplied out (t0*t0) is a product too.
  static bool top_level_product(const std::string& s) {
    int depth = 0;
    for (char c : s) {
      depth += c == '(' ? 1 : (c == ')' ? -1 : 0);
      if (c == '*' && depth == 0) return true;
    }
    return false;
  }

  // The divisor of a product, parenthesised when it is a product (several factors, or one power
  // multiplied out: a/t0*t0 would be a); one division.
  std::string denominator(const std::vector<int>& den) {
    std::string d;
    for (std::size_t i = 0; i < den.size(); ++i) {
      if (i) d += '*';
      d += factor(den[i]);
    }
    counts_.mul += static_cast<int>(den.size()) - 1;
    ++counts_.div;
    if (!top_level_product(d)) return d;
    std::string grouped = "(";  // built in steps: GCC 12 warns falsely (-Wrestrict) on a + chain
    grouped += d;
    grouped += ')';
    return grouped;
  }

  // Text of a node; `negative` reports a leading minus that the caller may fold into a sum.
  std::string text(int id, bool& negative) {
    negative = false;
    if (auto it = temporary_.find(id); it != temporary_.end()) return it->second;
    const Node& n = g_.node(id);
    switch (n.op) {
      case Op::number:
        if (n.value < 0) {
          negative = true;
          return literal(-n.value);
        }
        return n.text;
      case Op::leaf: return n.text;
      case Op::add: return sum(n);
      case Op::mul: return product(n, negative);
      case Op::pow: return power(n);
      case Op::sin:
      case Op::cos:
      case Op::call: return call(n);
    }
    return {};
  }

  std::string sum(const Node& n) {
    std::string s;
    for (std::size_t i = 0; i < n.args.size(); ++i) {
      bool neg = false;
      const std::string t = text(n.args[i], neg);
      if (i == 0) {
        s = neg ? "-" + t : t;
      } else {
        s += neg ? " - " + t : " + " + t;
        ++counts_.add;
      }
    }
    return s;
  }

  std::string product(const Node& n, bool& negative) {
    double c = n.coefficient;
    if (c < 0) {
      negative = true;
      c = -c;
    }
    std::vector<std::string> parts;
    if (c != 1 || n.args.empty()) parts.push_back(literal(c));
    for (int a : n.args) parts.push_back(factor(a));
    std::string s;
    for (std::size_t i = 0; i < parts.size(); ++i) s += (i ? "*" : "") + parts[i];
    counts_.mul += static_cast<int>(parts.size()) - 1;
    if (auto it = reciprocal_.find(n.den); !n.den.empty() && it != reciprocal_.end()) {
      if (n.args.empty() && c == 1) return it->second;
      ++counts_.mul;
      return s + "*" + it->second;
    }
    if (!n.den.empty()) s += "/" + denominator(n.den);
    return s;
  }

  std::string power(const Node& n) {
    const std::string b = factor(n.args[0]);
    if (n.exponent > 4) {
      ++counts_.call;
      return "std::pow(" + b + ", " + std::to_string(n.exponent) + ")";
    }
    std::string s = b;
    for (int i = 1; i < n.exponent; ++i) s += "*" + b;
    counts_.mul += n.exponent - 1;
    return s;
  }

  std::string call(const Node& n) {
    std::string s = n.op == Op::sin ? "std::sin(" : n.op == Op::cos ? "std::cos(" : n.text + "(";
    for (std::size_t i = 0; i < n.args.size(); ++i) s += (i ? ", " : "") + value(n.args[i]);
    if (n.op == Op::call)
      ++counts_.call;
    else
      ++counts_.trig;
    return s + ")";
  }

  const ExpressionGraph& g_;
  OperationCounts& counts_;
  const bool share_;
  std::map<int, int> uses_;                   // uses of each node within this function's code
  std::set<int> forced_;                      // always a temporary: calls and pow bases
  std::map<std::vector<int>, int> den_uses_;  // products dividing by each denominator
  std::map<std::vector<int>, std::string> reciprocal_;
  std::map<int, std::string> temporary_;
  std::vector<Statement> code_;
};

}  // namespace

std::vector<ExpressionGraph::Statement> ExpressionGraph::emit(
    const std::vector<std::pair<std::string, int>>& outputs, OperationCounts& counts, bool share) const {
  return StatementWriter(*this, counts, share).write(outputs);
}

}  // namespace mechgen
