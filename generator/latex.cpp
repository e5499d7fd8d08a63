#include "latex.hpp"

#include <algorithm>
#include <cctype>
#include <set>
#include <sstream>
#include <tuple>
#include <vector>

namespace mechgen {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

// GiNaC's latex context with our printer attached: GiNaC prints numbers, functions and
// constants, and hands every sum, product, power and symbol inside them back to us. (The
// registration macros name the parent unqualified: GiNaC finds it by that name.)
using GiNaC::print_latex;
class ReportLatex : public print_latex {
  GINAC_DECLARE_PRINT_CONTEXT(ReportLatex, print_latex)
 public:
  ReportLatex(std::ostream& os, const LatexPrinter& p) : print_latex(os), printer(&p) {}
  const LatexPrinter* printer = nullptr;
};

ReportLatex::ReportLatex() : print_latex() {}
GINAC_IMPLEMENT_PRINT_CONTEXT(ReportLatex, print_latex)

namespace {

struct Pieces {
  std::string head, sub;  // head_{sub}
};

std::string latex_of(const Pieces& p) { return p.sub.empty() ? p.head : p.head + "_{" + p.sub + "}"; }

bool is_greek(const std::string& s) {
  static const std::set<std::string> names{
      "alpha", "beta",  "gamma",   "delta", "epsilon", "zeta",  "eta",   "theta", "iota",  "kappa",  "lambda",
      "mu",    "nu",    "xi",      "rho",   "sigma",   "tau",   "upsilon", "phi", "chi",   "psi",    "omega",
      "Gamma", "Delta", "Theta",   "Lambda", "Xi",     "Pi",    "Sigma", "Upsilon", "Phi", "Psi",    "Omega"};
  return names.count(s) > 0;
}

std::string escaped(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '_' ? std::string("\\_") : std::string(1, c);
  return out;
}

Pieces pieces(const std::string& name) {
  // head_tail: the tail becomes (part of) the subscript, x_link1 -> x_{\mathrm{link1}}.
  const std::size_t us = name.find('_');
  if (us != std::string::npos && us > 0 && us + 1 < name.size()) {
    Pieces p = pieces(name.substr(0, us));
    const std::string tail = latex_name(name.substr(us + 1));
    p.sub = p.sub.empty() ? tail : p.sub + "," + tail;
    return p;
  }
  std::size_t k = name.size();
  while (k > 0 && std::isdigit(static_cast<unsigned char>(name[k - 1]))) --k;
  std::string letters = name.substr(0, k);
  const std::string digits = name.substr(k);
  const bool alphabetic = !letters.empty() && std::all_of(letters.begin(), letters.end(), [](char c) {
    return std::isalpha(static_cast<unsigned char>(c)) != 0;
  });
  if (alphabetic) {
    if (letters == "th") letters = "theta";  // the paper's joint angles
    if (is_greek(letters)) return {"\\" + letters, digits};
    if (letters.size() == 1) return {letters, digits};
    if (letters.size() == 2) return {letters.substr(0, 1), letters.substr(1) + digits};  // lg1, Jz1, mP
  }
  return {"\\mathrm{" + escaped(name) + "}", ""};
}

struct Signed {
  bool negative = false;
  std::string text;  // without the sign
  std::string key;   // the text without its numeric coefficient: the sort key of a sum's terms
};

struct Factor {
  int rank = 0;       // parameters, then functions, then rates, then sums
  std::string text;
  bool bare_sum = false;  // a sum to the power 1: parenthesised unless it stands alone
  std::string inner;      // its text without parentheses
  bool operator<(const Factor& o) const { return std::tie(rank, text) < std::tie(o.rank, o.text); }
};

class Render {
 public:
  explicit Render(const LatexPrinter& p) : p_(p) {}

  std::string text(const ex& e) const {
    if (is_a<GiNaC::add>(e)) return join(terms(e), false);
    if (is_a<GiNaC::mul>(e) || is_a<GiNaC::power>(e)) {
      const Signed s = product(e);
      return (s.negative ? "-" : "") + s.text;
    }
    if (is_a<GiNaC::symbol>(e)) return p_.name(ex_to<GiNaC::symbol>(e));
    return leaf(e);
  }

 private:
  // Numbers, functions, constants: GiNaC's latex printer (their operands come back to us).
  std::string leaf(const ex& e) const {
    std::ostringstream s;
    ReportLatex c(s, p_);
    e.print(c);
    return s.str();
  }

  Signed signed_term(const ex& e) const {
    if (is_a<numeric>(e)) {
      const numeric n = ex_to<numeric>(e);
      if (n.is_real() && n.is_negative()) return {true, leaf(-n), ""};
      return {false, leaf(n), ""};
    }
    if (is_a<GiNaC::mul>(e) || is_a<GiNaC::power>(e)) return product(e);
    const std::string t = text(e);
    return {false, t, t};
  }

  std::vector<Signed> terms(const ex& sum) const {
    std::vector<Signed> t;
    for (std::size_t i = 0; i < sum.nops(); ++i) t.push_back(signed_term(sum.op(i)));
    std::sort(t.begin(), t.end(), [](const Signed& a, const Signed& b) {
      return std::tie(a.key, a.text, a.negative) < std::tie(b.key, b.text, b.negative);
    });
    return t;
  }

  static std::string join(const std::vector<Signed>& t, bool flip) {
    std::string out;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const bool negative = t[i].negative != flip;
      out += i == 0 ? (negative ? "-" : "") : (negative ? " - " : " + ");
      out += t[i].text;
    }
    return out;
  }

  int rank(const ex& base, const std::string& t) const {
    if (is_a<GiNaC::symbol>(base)) return t.rfind("\\dot", 0) == 0 || t.rfind("\\ddot", 0) == 0 ? 2 : 0;
    if (is_a<GiNaC::add>(base)) return 3;
    return 1;
  }

  std::string power_base(const ex& base) const {
    const std::string t = text(base);
    if (is_a<GiNaC::symbol>(base) || is_a<GiNaC::function>(base)) return t;
    if (is_a<numeric>(base) && ex_to<numeric>(base).is_nonneg_integer()) return t;
    return "(" + t + ")";
  }

  // base^exponent with a positive (or symbolic) exponent; `negative` flips when a sum's sign
  // is turned to make its first term positive.
  Factor factor(const ex& base, const ex& exponent, bool& negative) const {
    Factor f;
    const bool integer = is_a<numeric>(exponent) && ex_to<numeric>(exponent).is_integer();
    if (is_a<GiNaC::add>(base) && integer) {
      const std::vector<Signed> t = terms(base);
      const bool flip = t.front().negative;
      if (flip && ex_to<numeric>(exponent).is_odd()) negative = !negative;
      f.inner = join(t, flip);
      f.text = "(" + f.inner + ")";
      if (exponent.is_equal(1))
        f.bare_sum = true;
      else
        f.text += "^{" + text(exponent) + "}";
    } else if (exponent.is_equal(1)) {
      f.text = is_a<GiNaC::add>(base) ? "(" + text(base) + ")" : text(base);
    } else if (exponent.is_equal(numeric(1, 2))) {
      f.text = "\\sqrt{" + text(base) + "}";
    } else {
      f.text = power_base(base) + "^{" + text(exponent) + "}";
    }
    f.rank = rank(base, f.text);
    return f;
  }

  static std::string join_factors(const std::string& coefficient, const std::vector<Factor>& f) {
    // A sum standing alone needs no parentheses: \frac{a + b}{c}.
    if (coefficient.empty() && f.size() == 1 && f[0].bare_sum) return f[0].inner;
    std::string out = coefficient;
    for (const Factor& x : f) out += (out.empty() ? "" : " ") + x.text;
    return out.empty() ? "1" : out;
  }

  Signed product(const ex& e) const {
    numeric coefficient = 1;
    std::vector<std::pair<ex, ex>> parts;  // base, exponent
    auto add_part = [&](const ex& x) {
      if (is_a<numeric>(x))
        coefficient *= ex_to<numeric>(x);
      else if (is_a<GiNaC::power>(x))
        parts.emplace_back(x.op(0), x.op(1));
      else
        parts.emplace_back(x, 1);
    };
    if (is_a<GiNaC::mul>(e))
      for (std::size_t i = 0; i < e.nops(); ++i) add_part(e.op(i));
    else
      add_part(e);
    Signed s;
    std::vector<Factor> num, den;
    for (const auto& [base, exponent] : parts) {
      const bool down = is_a<numeric>(exponent) && ex_to<numeric>(exponent).is_real() &&
                        ex_to<numeric>(exponent).is_negative();
      (down ? den : num).push_back(factor(base, down ? -exponent : exponent, s.negative));
    }
    std::sort(num.begin(), num.end());
    std::sort(den.begin(), den.end());
    std::string p, q;  // numerator and denominator of the coefficient ("" for 1)
    if (coefficient.is_real() && coefficient.is_negative()) {
      s.negative = !s.negative;
      coefficient = -coefficient;
    }
    if (coefficient.is_rational()) {
      if (!coefficient.numer().is_equal(1)) p = leaf(coefficient.numer());
      if (!coefficient.denom().is_equal(1)) q = leaf(coefficient.denom());
    } else {
      p = leaf(coefficient);
    }
    auto compose = [&](const std::string& cp, const std::string& cq) {
      if (den.empty()) {
        // A pure number in front stays one: \frac{1}{2} m_{1} (...)^{2}.
        std::string c = cq.empty() ? cp : "\\frac{" + (cp.empty() ? std::string("1") : cp) + "}{" + cq + "}";
        if (num.empty()) return c.empty() ? std::string("1") : c;
        return join_factors(c, num);
      }
      return "\\frac{" + join_factors(cp, num) + "}{" + join_factors(cq, den) + "}";
    };
    s.text = compose(p, q);
    s.key = compose("", "");
    return s;
  }

  const LatexPrinter& p_;
};

void print_symbol(const GiNaC::symbol& s, const ReportLatex& c, unsigned) { c.s << c.printer->name(s); }
void print_add(const GiNaC::add& e, const ReportLatex& c, unsigned) { c.s << Render(*c.printer).text(ex(e)); }
void print_mul(const GiNaC::mul& e, const ReportLatex& c, unsigned) { c.s << Render(*c.printer).text(ex(e)); }
void print_power(const GiNaC::power& e, const ReportLatex& c, unsigned) { c.s << Render(*c.printer).text(ex(e)); }

void register_print_functions() {
  static const bool done = [] {
    GiNaC::set_print_func<GiNaC::symbol, ReportLatex>(print_symbol);
    GiNaC::set_print_func<GiNaC::add, ReportLatex>(print_add);
    GiNaC::set_print_func<GiNaC::mul, ReportLatex>(print_mul);
    GiNaC::set_print_func<GiNaC::power, ReportLatex>(print_power);
    return true;
  }();
  (void)done;
}

}  // namespace

std::string latex_name(const std::string& name) {
  std::size_t primes = 0;
  while (primes < name.size() && name[name.size() - 1 - primes] == '\'') ++primes;
  Pieces p = pieces(name.substr(0, name.size() - primes));
  if (primes == 1) p.head = "\\dot{" + p.head + "}";
  if (primes == 2) p.head = "\\ddot{" + p.head + "}";
  if (primes > 2) p.head += "^{(" + std::to_string(primes) + ")}";
  return latex_of(p);
}

void LatexPrinter::bind(const GiNaC::symbol& s, std::string latex) { names_[s] = std::move(latex); }

std::string LatexPrinter::name(const GiNaC::symbol& s) const {
  const auto it = names_.find(s);
  return it != names_.end() ? it->second : latex_name(s.get_name());
}

std::string LatexPrinter::operator()(const ex& e) const {
  register_print_functions();
  return Render(*this).text(e);
}

}  // namespace mechgen
