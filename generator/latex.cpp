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

// `index_short`: a short name is a letter with an index (not in the tail after an underscore,
// a label: m_leg -> m_{\mathrm{leg}}).
Pieces pieces(const std::string& name, bool index_short = true) {
  // head_tail: the tail becomes (part of) the subscript, x_link1 -> x_{\mathrm{link1}}.
  const std::size_t us = name.find('_');
  if (us != std::string::npos && us > 0 && us + 1 < name.size()) {
    Pieces p = pieces(name.substr(0, us));
    const std::string tail = latex_of(pieces(name.substr(us + 1), false));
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
  // A short name of a letter, then letters and digits: the letter with the rest as its index
  // (c2x -> c_{2x}, I3xy -> I_{3xy}, lga -> l_{ga}, Jax -> J_{ax}); longer names are words, upright.
  const bool indexed = index_short && name.size() <= 4 && std::isalpha(static_cast<unsigned char>(name[0])) &&
                       std::all_of(name.begin(), name.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; });
  if (indexed) return {name.substr(0, 1), name.substr(1)};
  return {"\\mathrm{" + escaped(name) + "}", ""};
}

struct Signed {
  bool negative = false;
  std::string text;  // without the sign
  std::string key;   // the text without its numeric coefficient: the sort key of a sum's terms
  ex value = 0;      // the term (text is that of -value when negative)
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

  std::vector<std::string> lines(const ex& e, double width) const {
    const std::string whole = text(e);
    if (latex_width(whole) <= width) return {whole};
    if (is_a<GiNaC::add>(e)) return sum_lines(terms(e), false, width);
    if (is_a<GiNaC::mul>(e) || is_a<GiNaC::power>(e)) return product_lines(e, width);
    return {whole};
  }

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
    Signed s;
    if (is_a<numeric>(e)) {
      const numeric n = ex_to<numeric>(e);
      if (n.is_real() && n.is_negative()) s = {true, leaf(-n), ""};
      else s = {false, leaf(n), ""};
    } else if (is_a<GiNaC::mul>(e) || is_a<GiNaC::power>(e)) {
      s = product(e);
    } else {
      const std::string t = text(e);
      s = {false, t, t};
    }
    s.value = e;
    return s;
  }

  std::vector<Signed> terms(const ex& sum) const {
    std::vector<Signed> t;
    for (std::size_t i = 0; i < sum.nops(); ++i) t.push_back(signed_term(sum.op(i)));
    std::sort(t.begin(), t.end(), [](const Signed& a, const Signed& b) {
      return std::tie(a.key, a.text, a.negative) < std::tie(b.key, b.text, b.negative);
    });
    return t;
  }

  // The terms packed greedily into lines; a term too wide alone is broken itself.
  std::vector<std::string> sum_lines(const std::vector<Signed>& t, bool flip, double width) const {
    std::vector<std::string> out;
    std::string line;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const bool negative = t[i].negative != flip;
      const std::string sign = i == 0 ? (negative ? "-" : "") : (negative ? "- " : "+ ");
      const std::string piece = sign + t[i].text;
      if (latex_width(piece) > width) {
        if (!line.empty()) out.push_back(line);
        std::vector<std::string> inner = lines(t[i].negative ? -t[i].value : t[i].value, width - latex_width(sign));
        inner.front() = sign + inner.front();
        out.insert(out.end(), inner.begin(), inner.end());
        line.clear();
      } else if (!line.empty() && latex_width(line) + 1 + latex_width(piece) > width) {
        out.push_back(line);
        line = piece;
      } else {
        line += (line.empty() ? "" : " ") + piece;
      }
    }
    if (!line.empty()) out.push_back(line);
    return out;
  }

  // A fraction as 1/denominator times its numerator broken; a product around its widest sum.
  std::vector<std::string> product_lines(const ex& e, double width) const {
    const std::string whole = text(e);
    ex den = 1;
    const ex factors = is_a<GiNaC::mul>(e) ? e : GiNaC::lst{e};
    for (std::size_t i = 0; i < factors.nops(); ++i) {
      const ex& x = factors.op(i);
      if (is_a<numeric>(x)) den *= ex_to<numeric>(x).denom();
      if (is_a<GiNaC::power>(x) && is_a<numeric>(x.op(1)) && ex_to<numeric>(x.op(1)).is_real() &&
          ex_to<numeric>(x.op(1)).is_negative())
        den *= GiNaC::pow(x.op(0), -x.op(1));
    }
    if (!den.is_equal(1)) return fraction_lines(e, den, width);
    ex widest = 0;
    ex exponent = 1;
    double widest_width = -1;
    for (std::size_t i = 0; i < factors.nops(); ++i) {
      const ex& x = factors.op(i);
      const ex base = is_a<GiNaC::power>(x) ? x.op(0) : x;
      const ex k = is_a<GiNaC::power>(x) ? x.op(1) : ex(1);
      if (!is_a<GiNaC::add>(base) || !is_a<numeric>(k) || !ex_to<numeric>(k).is_pos_integer()) continue;
      const double w = latex_width(text(base));
      if (w > widest_width) {
        widest_width = w;
        widest = base;
        exponent = k;
      }
    }
    if (widest_width < 0) return {whole};
    const std::vector<Signed> t = terms(widest);
    const bool flip = t.front().negative;
    ex rest = e / GiNaC::pow(widest, exponent);
    if (flip && ex_to<numeric>(exponent).is_odd()) rest = -rest;
    std::string prefix = rest.is_equal(1) ? "" : rest.is_equal(-1) ? "-" : text(rest) + " ";
    std::vector<std::string> inner = sum_lines(t, flip, width - latex_width(prefix) - 1);
    inner.front() = prefix + "\\bigl(" + inner.front();
    inner.back() += " \\bigr)" + (exponent.is_equal(1) ? std::string() : "^{" + text(exponent) + "}");
    return inner;
  }

  std::vector<std::string> fraction_lines(const ex& e, ex den, double width) const {
    if (text(den).front() == '-') den = -den;
    const std::string d = text(den);
    const ex num = e * den;
    const std::string prefix = "\\frac{1}{" + d + "} \\Bigl(";
    if (latex_width(prefix) <= width / 2) {
      std::vector<std::string> n = lines(num, width - latex_width(prefix));
      if (n.size() == 1) return {text(e)};
      n.front() = prefix + n.front();
      n.back() += " \\Bigr)";
      return n;
    }
    std::vector<std::string> n = lines(num, width - 2), dl = lines(den, width - 4);
    n.front() = "\\Bigl(" + n.front();
    n.back() += " \\Bigr)";
    dl.front() = "\\Bigm/ \\Bigl(" + dl.front();
    dl.back() += " \\Bigr)";
    n.insert(n.end(), dl.begin(), dl.end());
    return n;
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

std::vector<std::string> LatexPrinter::lines(const ex& e, double width) const {
  register_print_functions();
  return Render(*this).lines(e, width);
}

namespace {

// latex_width's reader: one pass over the text, a brace group read as its width.
class WidthReader {
 public:
  explicit WidthReader(const std::string& s) : s_(s) {}

  double all() {
    double w = 0;
    while (i_ < s_.size()) {
      w += sequence();
      if (i_ < s_.size()) ++i_;  // an unmatched }
    }
    return w;
  }

 private:
  double sequence() {
    double w = 0;
    while (i_ < s_.size() && s_[i_] != '}') w += token();
    return w;
  }

  double argument() {
    while (i_ < s_.size() && s_[i_] == ' ') ++i_;
    if (i_ >= s_.size()) return 0;
    if (s_[i_] != '{') return token();
    ++i_;
    const double w = sequence();
    if (i_ < s_.size()) ++i_;
    return w;
  }

  std::string command() {
    const std::size_t begin = ++i_;
    while (i_ < s_.size() && std::isalpha(static_cast<unsigned char>(s_[i_]))) ++i_;
    if (i_ == begin && i_ < s_.size()) ++i_;  // \\, \#, \,
    return s_.substr(begin, i_ - begin);
  }

  double command_width(const std::string& c) {
    static const std::set<std::string> accents{"dot", "ddot", "mathbf", "mathrm", "text", "hat", "bar", "tilde"};
    static const std::set<std::string> sized{"left", "right", "bigl", "bigr", "Bigl", "Bigr", "Bigm", "big", "Big"};
    if (c == "frac") {
      const double a = argument();
      return std::max(a, argument()) + 0.4;
    }
    if (c == "sqrt") return argument() + 1.2;
    if (accents.count(c)) return argument();
    if (sized.count(c)) return argument();
    if (c == "begin" || c == "end") {
      argument();
      if (c == "begin" && i_ < s_.size() && s_[i_] == '{') argument();  // array's column spec
      return 0;
    }
    if (c == "quad") return 2;
    if (c == "qquad") return 4;
    if (c == "," || c == ";" || c == "\\") return 0.3;
    if (c == "sin" || c == "cos" || c == "tan") return 2.4;
    return 1;  // a Greek letter, a symbol
  }

  double token() {
    const char c = s_[i_];
    if (c == '\\') return command_width(command());
    if (c == '{') return argument();
    ++i_;
    if (c == '_' || c == '^') return 0.7 * argument();
    if (c == ' ' || c == '&') return 0;
    if (c == '+' || c == '-' || c == '=' || c == '<' || c == '>') return 2;  // with the spaces around
    if (c == ',' || c == ':' || c == ';' || c == '.') return 0.7;
    return 1;
  }

  const std::string& s_;
  std::size_t i_ = 0;
};

}  // namespace

double latex_width(const std::string& tex) { return WidthReader(tex).all(); }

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
