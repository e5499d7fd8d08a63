#include "report.hpp"

#include "cse.hpp"
#include "kinematics.hpp"
#include "latex.hpp"
#include "model_outputs.hpp"
#include "trig.hpp"

#include <algorithm>
#include <iomanip>
#include <map>
#include <optional>
#include <sstream>

namespace mechgen {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::matrix;

namespace {

constexpr double line_width = report_line_width;
constexpr std::size_t max_block_chars = report_max_math_chars;
// Sines and cosines of sums of more coordinates than this are not expanded (see Report::expr).
constexpr std::size_t max_trig_width = 3;
// Fractions whose denominators multiply more posture-dependent factors are not reduced.
constexpr std::size_t max_denominator_factors = 2;

std::size_t term_count(const ex& e) {
  const ex x = e.expand();
  if (x.is_zero()) return 0;
  return is_a<GiNaC::add>(x) ? x.nops() : 1;
}

// The most coordinates in the argument of one sine or cosine of e (0: none); expanding sin of a
// sum of k angles gives 2^(k-1) products.
std::size_t trig_width(const ex& e, const std::vector<GiNaC::symbol>& angles) {
  std::size_t width = 0;
  if (is_a<GiNaC::function>(e)) {
    const std::string name = ex_to<GiNaC::function>(e).get_name();
    if (name == "sin" || name == "cos")
      width = static_cast<std::size_t>(
          std::count_if(angles.begin(), angles.end(), [&](const GiNaC::symbol& a) { return e.op(0).has(a); }));
  }
  for (std::size_t i = 0; i < e.nops(); ++i) width = std::max(width, trig_width(e.op(i), angles));
  return width;
}

// The factors of a denominator that depend on the coordinates. Reducing a fraction whose
// denominator multiplies more of them (a Delta's reduced model: the three legs' Jacobians) costs
// GiNaC seconds of polynomial gcds and has not shortened one.
std::size_t posture_factors(const ex& d, const std::vector<GiNaC::symbol>& coordinates) {
  const ex factors = is_a<GiNaC::mul>(d) ? d : GiNaC::lst{d};
  std::size_t n = 0;
  for (std::size_t i = 0; i < factors.nops(); ++i)
    if (std::any_of(coordinates.begin(), coordinates.end(), [&](const GiNaC::symbol& q) { return factors.op(i).has(q); })) ++n;
  return n;
}

// Whether e divides by something that depends on the coordinates (a power with a negative
// exponent of such a base), found without normalising e.
bool posture_denominator(const ex& e, const std::vector<GiNaC::symbol>& coordinates) {
  if (is_a<GiNaC::power>(e) && is_a<GiNaC::numeric>(e.op(1)) && ex_to<GiNaC::numeric>(e.op(1)).is_negative() &&
      std::any_of(coordinates.begin(), coordinates.end(), [&](const GiNaC::symbol& q) { return e.op(0).has(q); }))
    return true;
  for (std::size_t i = 0; i < e.nops(); ++i)
    if (posture_denominator(e.op(i), coordinates)) return true;
  return false;
}

std::string code(const std::string& s) { return "`" + s + "`"; }

// A Markdown list, one item a line.
std::string bullets(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "- " : "\n- ") + item;
  return out;
}

// Names of subsystems, frames, bodies and points, upright: they are labels, not symbols.
std::string roman(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '_' ? std::string("\\_") : std::string(1, c);
  return "\\mathrm{" + out + "}";
}

// One displayed relation `lhs rel rhs`, its right side over lines. With no rhs, the row is a
// part of a long chain of names (`A_{1,4} = A_{2,5} =`) continued on the next row.
struct Equation {
  Equation(std::string l, std::vector<std::string> r) : lhs(std::move(l)), rhs(std::move(r)) {}
  std::string lhs;
  std::vector<std::string> rhs;
  std::string rel = "=";
  // The expression rhs shows, broken again by display() for the widest lhs beside it (an aligned
  // display's right column starts after its widest left side), and text after its last line.
  std::optional<GiNaC::ex> value;
  std::string suffix;
};

class Report {
 public:
  Report(const MechanismModel& m, const BalanceSolution* balance, const MechanismModel* balanced,
         const std::string& source_name)
      : m_(m), balance_(balance), balanced_(balanced), source_(source_name) {
    std::vector<GiNaC::symbol> angles;
    for (const ModelCoordinate& c : m.coordinates) angles.push_back(c.symbol);
    basis_ = make_trig_basis(angles);
    for (std::size_t i = 0; i < angles.size(); ++i) {
      back_[basis_.s[i]] = GiNaC::sin(angles[i]);
      back_[basis_.c[i]] = GiNaC::cos(angles[i]);
    }
    for (const SubsystemModel& s : m.subsystems) {
      // p# are the description's speeds (or rates); p° and q° are the generator's own
      // wz_<body>, vx_<body>, vy_<body> and x_<body>, y_<body>: omega_{z,body}, v_{x,body}, x_{body}.
      for (std::size_t i = 0; i < s.p.size(); ++i) {
        const QuasiVelocity& qv = s.p[i];
        if (i < s.n_independent) {
          tex_.bind(qv.p, latex_name(qv.name));
          tex_.bind(qv.p_rate, latex_name(qv.name + "'"));
          continue;
        }
        const std::string head = qv.name[0] == 'w' ? "\\omega" : "v";
        const std::string sub = "_{" + qv.name.substr(1, 1) + "," + roman(qv.name.substr(3)) + "}";
        tex_.bind(qv.p, head + sub);
        tex_.bind(qv.p_rate, "\\dot{" + head + "}" + sub);
      }
      for (const GiNaC::symbol& x : s.q_dependent)
        tex_.bind(x, x.get_name().substr(0, 1) + "_{" + roman(x.get_name().substr(2)) + "}");
    }
    if (balance_) {
      for (std::size_t i = 0; i < balance_->basis.angles.size(); ++i) {
        const std::string angle = tex_(balance_->basis.angles[i]);
        tex_.bind(balance_->basis.s[i], "\\sin(" + angle + ")");
        tex_.bind(balance_->basis.c[i], "\\cos(" + angle + ")");
      }
    }
  }

  std::string text() {
    out_ << "# " << code(m_.name) << ": derivation\n\n";
    if (!m_.summary.empty()) line(m_.summary);
    summary();
    header();
    mechanism();
    for (std::size_t k = 0; k < m_.subsystems.size(); ++k) subsystem(k);
    coupling();
    reduced("Reduced model", m_, "");
    if (balance_ && balanced_) balancing();
    return out_.str();
  }

 private:
  // ---- expressions ----------------------------------------------------------------------

  // The shortest of the derived form, the multiplied-out form (sin^2 folded) and the form with
  // sines and cosines of sums expanded (the paper's M#11 has cos(th2) where C^T M C has
  // sin(th1) sin(th1 + th2) + cos(th1) cos(th1 + th2)); its term count when too large.
  std::string expr(const ex& e) {
    const std::vector<std::string> l = expr_lines(e, 1e9);
    return l.front();
  }

  // e (its shortest form) over lines no wider than `width`, or its number of terms.
  std::vector<std::string> expr_lines(const ex& e, double width) {
    const std::size_t n = term_count(e);
    if (n > report_max_terms) return {"\\text{(" + std::to_string(n) + " terms)}"};
    auto known = forms_.find(e);
    if (known == forms_.end()) known = forms_.emplace(e, form(e)).first;
    return tex_.lines(known->second, width);
  }

  ex form(const ex& e) {
    // A spatial fraction in the coordinates as derived: C and D are canonical fractions
    // (mechanism_model.cpp), the rest sums and products of them; normalising again would factor
    // them differently from run to run, and costs seconds of polynomial gcds for a Delta.
    if (!m_.planar() && posture_denominator(e, basis_.angles)) return e;
    ex best = e;
    std::size_t best_size = tex_(e).size();
    auto consider = [&](const ex& form) {
      const std::size_t size = tex_(form).size();
      if (size < best_size) {
        best = form;
        best_size = size;
      }
    };
    consider(fold_squares(e.expand()));
    // Reduced forms of sines and cosines of long sums (a chain's) only grow: not tried.
    const std::size_t width = trig_width(e, basis_.angles);
    if (width > 0 && width <= max_trig_width) {
      // trig_reduce reduces a numerator; a closed chain's denominators (l1 l2 sin(th12) written
      // through sines of sums) need their own reduction.
      const ex nd = GiNaC::numer_denom(e);
      if (posture_factors(nd.op(1), basis_.angles) <= max_denominator_factors) {
        const ex num = reduced(nd.op(0)), den = denominator(nd.op(1));
        consider(reduced(e));
        consider(nd.op(0) / den);
        consider(num / den);
      }
      // C^T M C: a sum of fractions, each denominator reduced on its own, then over one.
      const ex x = e.expand();
      ex termwise = 0;
      for (std::size_t i = 0; i < (is_a<GiNaC::add>(x) ? x.nops() : 1); ++i) {
        const ex t = GiNaC::numer_denom(is_a<GiNaC::add>(x) ? x.op(i) : x);
        termwise += t.op(0) / denominator(t.op(1));
      }
      consider(termwise);
      if (posture_factors(nd.op(1), basis_.angles) <= max_denominator_factors) consider(reduced(termwise));
    }
    return best;
  }

  ex shorter(const ex& a, const ex& b) const { return tex_(b).size() < tex_(a).size() ? b : a; }

  // The shortest of a denominator, its reduction and that with 1 - cos^2 back as sin^2
  // (l1^2 sin(th12)^2, not l1^2 - l1^2 cos(th12)^2).
  ex denominator(const ex& d) const {
    const GiNaC::wildcard w(0);
    const ex r = reduced(d);
    const ex unfolded = r.subs(GiNaC::pow(GiNaC::cos(w), 2) == 1 - GiNaC::pow(GiNaC::sin(w), 2),
                               GiNaC::subs_options::algebraic)
                            .expand();
    return shorter(shorter(d, r), unfolded);
  }

  // Sines and cosines of sums expanded, reduced modulo sin^2 + cos^2 = 1, back in sin and cos.
  ex reduced(const ex& e) const { return trig_reduce(e, basis_).subs(back_, GiNaC::subs_options::no_pattern); }

  // A matrix as an array with its columns counted (amsmath's matrix stops at 10 columns).
  static std::string array(const std::vector<std::vector<std::string>>& cells) {
    std::string s = "\\left[\\begin{array}{" + std::string(cells.front().size(), 'c') + "}";
    for (std::size_t i = 0; i < cells.size(); ++i) {
      s += i ? " \\\\ " : " ";
      for (std::size_t j = 0; j < cells[i].size(); ++j) s += (j ? " & " : "") + cells[i][j];
    }
    return s + " \\end{array}\\right]";
  }

  static double array_width(const std::vector<std::vector<std::string>>& cells) {
    std::vector<double> columns(cells.front().size(), 0);
    for (const auto& row : cells)
      for (std::size_t j = 0; j < row.size(); ++j) columns[j] = std::max(columns[j], latex_width(row[j]));
    double w = 2;
    for (double c : columns) w += c + 2;
    return w;
  }

  // A list of names (coordinates) as a transposed tuple over lines.
  static std::vector<std::string> tuple_lines(const std::vector<std::string>& items, double width) {
    std::vector<std::string> out{"("};
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string piece = items[i] + (i + 1 < items.size() ? "," : ")^T");
      if (out.back() != "(" && latex_width(out.back()) + 1 + latex_width(piece) > width)
        out.push_back(piece);
      else
        out.back() += (out.back() == "(" ? "" : " ") + piece;
    }
    return out;
  }

  // `lhs = m`: one array when it fits the line, else its entries one by one (equal entries
  // together, zeros summarised), as the paper lists M#11, M#12 = M#21, ...
  std::vector<Equation> matrix_equations(const std::string& lhs, const matrix& m) {
    std::vector<std::vector<std::string>> cells(m.rows());
    for (unsigned i = 0; i < m.rows(); ++i)
      for (unsigned j = 0; j < m.cols(); ++j) cells[i].push_back(expr(m(i, j)));
    const std::string whole = array(cells);
    if (latex_width(lhs) + 2 + array_width(cells) <= line_width && whole.size() + 60 <= max_block_chars)
      return {{lhs, {whole}}};
    // An entry's index; a name with a subscript of its own is parenthesised: (R_{B1})_{1,2}.
    const std::string base = lhs.find('_') == std::string::npos ? lhs : "(" + lhs + ")";
    auto index = [&](unsigned i, unsigned j) {
      const std::string row = std::to_string(i + 1);
      return base + "_{" + (m.cols() == 1 ? row : row + "," + std::to_string(j + 1)) + "}";
    };
    std::vector<Equation> out;
    bool zeros = false;
    std::vector<std::vector<bool>> done(m.rows(), std::vector<bool>(m.cols(), false));
    for (unsigned i = 0; i < m.rows(); ++i)
      for (unsigned j = 0; j < m.cols(); ++j) {
        if (done[i][j]) continue;
        if (cells[i][j] == "0") {
          zeros = true;
          continue;
        }
        std::vector<std::string> names{index(i, j)};
        for (unsigned k = i; k < m.rows(); ++k)
          for (unsigned l = 0; l < m.cols(); ++l)
            if ((k > i || l > j) && !done[k][l] && cells[k][l] == cells[i][j]) {
              names.push_back(index(k, l));
              done[k][l] = true;
            }
        const std::vector<Equation> chain = name_chain(names);
        out.insert(out.end(), chain.begin(), chain.end() - 1);
        out.push_back(equation(chain.back().lhs, m(i, j)));
      }
    if (zeros) out.push_back({"\\text{other entries of } " + lhs, {"0"}});
    return out;
  }

  // Equal names as rows of a chain a third of a line wide at most; the last row's rhs is empty
  // for the caller to fill.
  static std::vector<Equation> name_chain(const std::vector<std::string>& names) {
    std::vector<Equation> out{{names.front(), {}}};
    for (std::size_t k = 1; k < names.size(); ++k) {
      if (latex_width(out.back().lhs) + 2 + latex_width(names[k]) > line_width / 3)
        out.push_back({names[k], {}});
      else
        out.back().lhs += " = " + names[k];
    }
    return out;
  }

  Equation equation(const std::string& lhs, const ex& value) {
    Equation e(lhs, expr_lines(value, line_width - latex_width(lhs) - 2));
    e.value = value;
    return e;
  }

  void show(const std::string& lhs, const matrix& m) {
    if (m.rows() == 0 || m.cols() == 0) {
      line("$" + lhs + "$ is empty.");
      return;
    }
    display(matrix_equations(lhs, m));
  }

  // Equations as numbered displays: one line when it is one, else aligned rows, split into
  // displays of at most max_block_chars.
  void display(std::vector<Equation> eqs) {
    double lhs_width = 0;
    for (const Equation& e : eqs) lhs_width = std::max(lhs_width, latex_width(e.lhs));
    for (Equation& e : eqs) {
      if (e.value) e.rhs = expr_lines(*e.value, line_width - lhs_width - 2 - latex_width(e.suffix));
      if (!e.rhs.empty()) e.rhs.back() += e.suffix;
    }
    if (eqs.size() == 1 && eqs[0].rhs.size() == 1) {
      math(eqs[0].lhs + " " + eqs[0].rel + " " + eqs[0].rhs[0]);
      return;
    }
    std::vector<std::string> rows;
    for (const Equation& e : eqs) {
      if (e.rhs.empty()) {
        rows.push_back(e.lhs + " " + e.rel);
        continue;
      }
      rows.push_back(e.lhs + " &" + e.rel + " " + e.rhs.front());
      for (std::size_t k = 1; k < e.rhs.size(); ++k) rows.push_back("&\\quad " + e.rhs[k]);
    }
    std::string block;
    for (const std::string& row : rows) {
      if (!block.empty() && block.size() + row.size() + 60 > max_block_chars) {
        math("\\begin{aligned}\n" + block + "\n\\end{aligned}");
        block.clear();
      }
      block += (block.empty() ? "" : " \\\\\n") + row;
    }
    math("\\begin{aligned}\n" + block + "\n\\end{aligned}");
  }

  // ---- output ---------------------------------------------------------------------------

  void line(const std::string& s) { out_ << s << "\n\n"; }
  void math(const std::string& s) { out_ << "$$\n" << s << " \\tag{" << ++equation_ << "}\n$$\n\n"; }
  std::string inline_math(const std::string& s) const { return "$" + s + "$"; }
  std::string name(const std::string& s) const { return latex_name(s); }
  static std::string join_names(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
  }

  // `lhs = (coordinates at indices into q)^T`, over lines.
  Equation coordinate_list(const std::string& lhs, const std::vector<int>& indices) const {
    std::vector<std::string> names;
    for (int k : indices) names.push_back(name(m_.coordinates[static_cast<std::size_t>(k)].name));
    return {lhs, tuple_lines(names, line_width - latex_width(lhs) - 2)};
  }

  // The coordinates at `indices`, each in its own inline math (text can break between them).
  std::string inline_coordinates(const std::vector<int>& indices) const {
    std::string out;
    for (int k : indices)
      out += (out.empty() ? "" : ", ") + inline_math(name(m_.coordinates[static_cast<std::size_t>(k)].name));
    return out;
  }

  // The indices into q of subsystem k's coordinates.
  std::vector<int> coordinates_of(std::size_t k) const {
    std::vector<int> out;
    for (std::size_t i = 0; i < m_.coordinates.size(); ++i)
      if (m_.coordinates[i].subsystem == k) out.push_back(static_cast<int>(i));
    return out;
  }

  // In running text a vector is a tuple: inline math keeps no \\ (Markdown may eat one).
  std::string pair(const Vec3& v) {
    std::string s = "(" + expr(v.x.value) + ", " + expr(v.y.value);
    if (!m_.planar()) s += ", " + expr(v.z.value);
    return s + ")";
  }

  // A position or velocity column: its first m_.dimensions entries.
  std::vector<Equation> vec(const std::string& lhs, const matrix& v) {
    matrix e(std::min<unsigned>(m_.dimensions, v.rows()), 1);
    for (unsigned i = 0; i < e.rows(); ++i) e(i, 0) = v(i, 0);
    return matrix_equations(lhs, e);
  }

  static void append(std::vector<Equation>& to, const std::vector<Equation>& more) {
    to.insert(to.end(), more.begin(), more.end());
  }

  // ---- sections -------------------------------------------------------------------------

  void header() {
    line("Derived by mechgen from " + code(source_) +
         " with the modular Gibbs–Appell method: per subsystem the quasi-velocities $p$, the maps "
         "$\\Psi$, $\\Upsilon$, $A$, $C$, $\\Gamma$, the acceleration energy $S$ and "
         "$M = \\partial^2 S / \\partial \\dot{p}^2$, $v = \\partial S / \\partial \\dot{p} - M \\dot{p}$, "
         "$g = \\Gamma^T \\partial E_p / \\partial q$; then the subsystems stacked in joint space, "
         "coupled by the constraints and reduced to the independent coordinates. " +
         std::string(balanced_ ? "The kernels " + code(m_.name + ".hpp") + " / " + code(m_.name + ".cpp") +
                                     " compute the balanced model of the last section."
                               : "These are the matrices the kernels " + code(m_.name + ".hpp") + " / " +
                                     code(m_.name + ".cpp") + " compute."));
    line("Notation: a dot is $d/dt$; $^{\\#}$ marks independent quantities, $^{\\circ}$ dependent ones. "
         "Each expression is printed in the shortest of its derived form, its multiplied-out form (with "
         "$\\sin^2 = 1 - \\cos^2$ where that shortens it) and its form with the sines and cosines of sums "
         "expanded; one of more than " +
         std::to_string(report_max_terms) + " terms multiplied out is given by its number of terms.");
  }

  void mechanism() {
    ++section_;
    out_ << "## " << section_ << ". Mechanism\n\n";
    line("Units are read from the roles the description gives a parameter: a mass (kg), a moment of "
         "inertia (kg m²), a length in a position (m), an angle (rad), gravity (m/s²); none is given "
         "for one with no such role or with two." +
         std::string(balance_ ? " The balancing unknowns are marked; the kernels use their balanced "
                                "values, not the defaults."
                              : ""));
    out_ << "| parameter | symbol | unit | default |" << (balance_ ? " balancing |" : "") << "\n|---|---|---|---|"
         << (balance_ ? "---|" : "") << "\n";
    for (const ModelParameter& p : m_.parameters) {
      out_ << "| " << code(p.name) << " | " << inline_math(name(p.name)) << " | " << unit_tex(p.unit) << " | "
           << c_literal(p.default_value.to_double()) << " |";
      if (balance_) {
        const int k = unknown_index(p.symbol);
        out_ << (k < 0 ? std::string(" |") : " **unknown**, balanced " + balanced_value(static_cast<std::size_t>(k)) + " |");
      }
      out_ << "\n";
    }
    out_ << "\n";
    line("Gravity:");
    display(vec("\\mathbf{g}", m_.gravity));
    std::vector<std::string> subs;
    for (std::size_t k = 0; k < m_.subsystems.size(); ++k)
      subs.push_back(code(m_.subsystems[k].name) + ": coordinates " + inline_coordinates(coordinates_of(k)));
    line("Subsystems:\n\n" + bullets(subs));
    if (!m_.actuators.empty()) {
      std::vector<std::string> acts;
      for (const ModelActuator& a : m_.actuators)
        acts.push_back(code(a.name) + " drives " +
                       inline_math(name(m_.coordinates[static_cast<std::size_t>(a.coordinate)].name)));
      line("Actuators (efforts $u$, each conjugate to the rate of its coordinate):\n\n" + bullets(acts));
    }
    std::vector<int> all(m_.coordinates.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    line("Coordinates and independent coordinates:");
    display({coordinate_list("q", all), coordinate_list("q^{\\#}", m_.independent)});
  }

  // A unit as inline math ("" when unknown).
  static std::string unit_tex(const std::string& unit) {
    if (unit.empty()) return "";
    if (unit == "kg m^2") return "$\\mathrm{kg\\,m^{2}}$";
    if (unit == "m/s^2") return "$\\mathrm{m/s^{2}}$";
    return "$\\mathrm{" + unit + "}$";
  }

  int unknown_index(const GiNaC::symbol& p) const {
    for (std::size_t i = 0; balance_ && i < balance_->unknowns.size(); ++i)
      if (balance_->unknowns[i].symbol.is_equal(p)) return static_cast<int>(i);
    return -1;
  }

  // Unknown k's closed form with the other parameters at their defaults ("" if not a number).
  std::string balanced_value(std::size_t k) const {
    GiNaC::exmap defaults;
    for (const ModelParameter& p : m_.parameters) defaults[p.symbol] = p.default_value;
    const ex v = balance_->closed_forms[k].subs(defaults).evalf();
    if (!is_a<GiNaC::numeric>(v) || !ex_to<GiNaC::numeric>(v).is_real()) return "";
    std::ostringstream text;
    text << std::setprecision(6) << ex_to<GiNaC::numeric>(v).to_double();  // six digits: a designer's figure
    return text.str();
  }

  // Where the result is, before how it was derived: the mechanism, its coordinates, the shape of
  // the reduced model and the balancing solution.
  void summary() {
    out_ << "## Summary\n\n";
    const std::size_t n = m_.independent.size(), subsystems = m_.subsystems.size();
    const std::size_t coupling = subsystems + 2, reduced_at = coupling + 1;
    std::vector<std::string> items;
    std::string subs;
    for (const SubsystemModel& s : m_.subsystems) subs += (subs.empty() ? "" : ", ") + code(s.name);
    items.push_back(std::string(m_.planar() ? "Planar" : "Spatial") + ", " + std::to_string(subsystems) +
                    (subsystems == 1 ? " subsystem (" : " subsystems (") + subs + "), " +
                    std::to_string(m_.actuators.size()) + " actuators.");
    std::string independent;
    for (int k : m_.independent) {
      const ModelCoordinate& c = m_.coordinates[static_cast<std::size_t>(k)];
      independent += (independent.empty() ? "" : ", ") + inline_math(name(c.name)) + (c.unit.empty() ? "" : " (" + c.unit + ")");
    }
    items.push_back(std::to_string(m_.coordinates.size()) + " coordinates, " + std::to_string(m_.phi.rows()) +
                    " constraint equations (section " + std::to_string(coupling) + "), " + std::to_string(n) +
                    " independent: " + independent + ".");
    std::string shape = "The reduced model (section " + std::to_string(reduced_at) +
                        "): $M^{\\#} \\ddot{q}^{\\#} + v^{\\#} + g^{\\#} = Q u$, $M^{\\#}$ " +
                        std::to_string(n) + " × " + std::to_string(n) + ", $v^{\\#}$ and $g^{\\#}$ " +
                        std::to_string(n) + " × 1";
    if (!m_.actuators.empty()) shape += ", $Q$ " + std::to_string(n) + " × " + std::to_string(m_.actuators.size());
    items.push_back(shape + ".");
    if (balance_)
      items.push_back("Statically balanced (section " + std::to_string(reduced_at + 1) + "): " + consequences() +
                      ". The solution, and its value with the other parameters at their defaults:");
    line(bullets(items));
    if (!balance_) return;
    std::vector<Equation> solution;
    for (std::size_t i = 0; i < balance_->unknowns.size(); ++i) {
      Equation e = equation(name(balance_->unknowns[i].name), balance_->closed_forms[i]);
      const std::string value = balanced_value(i);
      if (!value.empty()) e.suffix = " \\approx " + value;
      solution.push_back(e);
    }
    display(solution);
  }

  // Who does no work once balanced: the subject of "... do(es) no work".
  std::string work_doers() const { return has_springs(m_) ? "gravity and the springs do" : "gravity does"; }

  // What the balancing solution does to the model, in words.
  std::string consequences() const {
    const BalanceSolution& b = *balance_;
    auto decided = [](const std::optional<bool>& x, const std::string& yes, const std::string& no,
                      const std::string& question) {
      return !x ? question + " is not decided symbolically (the model depends on the dependent coordinates)"
                : *x ? yes : no;
    };
    const std::string gravity = b.subsystems.empty()
                                    ? "with it $g^{\\#} = 0$ exactly (" + work_doers() + " no work); "
                                    : "with it the listed subsystems' entries of $g$ vanish and $g^{\\#} = C^T g$ "
                                      "is the others' weight alone; ";
    return gravity +
           decided(b.mass_matrix_constant, "the mass matrix is constant", "the mass matrix depends on the posture",
                   "whether the mass matrix is constant") +
           "; " +
           decided(b.velocity_terms_vanish, "the velocity terms vanish", "the velocity terms remain",
                   "whether the velocity terms vanish");
  }

  // Subsystem k: its parts, then the steps of its derivation, each under its own heading.
  void subsystem(std::size_t k) {
    const SubsystemModel& s = m_.subsystems[k];
    ++section_;
    part_ = 0;
    out_ << "## " << section_ << ". Subsystem " << code(s.name) << "\n\n";
    parts(s.parts);
    heading("Coordinates and speeds");
    speeds(s, coordinates_of(k));
    heading("Kinematics");
    kinematics(s);
    heading("Quasi-velocities and their constraints");
    quasi_velocities(s, coordinates_of(k));
    heading("Acceleration energy and the model in the quasi-velocities");
    scalar("S", s.S, "The acceleration energy (terms free of accelerations omitted):");
    scalar("E_p", s.Ep, "The potential energy:");
    show("M", s.M);
    show("v", s.v);
    show("g", s.g);
    heading("Joint space");
    line("$M^{\\#} = \\Psi^T C^T M C \\Psi$, $v^{\\#} = \\Psi^T C^T (M (C \\dot{\\Psi} \\dot{q}^{\\#} + D) + v)$ "
         "with $D = [0; b]$, and $g^{\\#} = \\partial E_p / \\partial q^{\\#}$ "
         "($M^{\\#} \\ddot{q}^{\\#} + v^{\\#} + g^{\\#}$ equals the efforts conjugate to $\\dot{q}^{\\#}$):");
    show("M^{\\#}", s.Mr);
    show("v^{\\#}", s.vr);
    show("g^{\\#}", s.gr);
  }

  void heading(const std::string& title) { out_ << "### " << section_ << "." << ++part_ << " " << title << "\n\n"; }

  // The bodies, point masses, points and springs of a subsystem, one item each.
  void parts(const SubsystemParts& sub) {
    std::vector<std::string> items;
    for (const RigidBody& b : sub.bodies) {
      std::string inertia = "central moment of inertia " + inline_math(expr(b.inertia.value));
      if (!m_.planar()) {
        const InertiaTensor& t = b.tensor;
        // One inline math per component: the text can break between them.
        inertia = "central inertia tensor " + inline_math("I_{xx} = " + expr(t.xx.value)) + ", " +
                  inline_math("I_{yy} = " + expr(t.yy.value)) + ", " + inline_math("I_{zz} = " + expr(t.zz.value)) +
                  ", " + inline_math("I_{xy} = " + expr(t.xy.value)) + ", " +
                  inline_math("I_{xz} = " + expr(t.xz.value)) + ", " + inline_math("I_{yz} = " + expr(t.yz.value));
        if (!b.orientation_angle.value.is_zero())
          inertia += " in the frame's axes turned by " + inline_math(expr(b.orientation_angle.value)) + " about " +
                     inline_math(pair(b.orientation_axis));
      }
      items.push_back("body " + code(b.name) + " on frame " + code(b.frame) + ": mass " +
                      inline_math(expr(b.mass.value)) + ", centre of mass " + inline_math(pair(b.com)) +
                      " in the frame, " + inertia);
    }
    for (const PointMass& pm : sub.masses)
      items.push_back("point mass " + code(pm.name) + " on frame " + code(pm.frame) + ": mass " +
                      inline_math(expr(pm.mass.value)) + " at " + inline_math(pair(pm.at)) + " in the frame");
    for (const Point& pt : sub.points)
      items.push_back("point " + code(pt.name) + " on frame " + code(pt.frame) + " at " + inline_math(pair(pt.at)));
    for (const Spring& sp : sub.forces.springs) {
      std::string item = "spring " + code(sp.name) + " between points " + code(sp.point_a) + " and " + code(sp.point_b);
      item += ": stiffness " + inline_math(expr(sp.stiffness.value)) + ", free length " +
              inline_math(expr(sp.free_length.value));
      items.push_back(item);
    }
    for (const TorsionSpring& t : sub.forces.torsion_springs) {
      std::string item = "torsion spring " + code(t.name) + " on " + inline_math(expr(t.angle.value));
      item += ": stiffness " + inline_math(expr(t.stiffness.value)) + ", rest angle " +
              inline_math(expr(t.rest_angle.value));
      items.push_back(item);
    }
    if (!items.empty()) line(bullets(items));
  }

  // q# and p# of the subsystem (its coordinates are q at `q`), and Psi when speeds are given.
  void speeds(const SubsystemModel& s, const std::vector<int>& q) {
    if (!s.speeds_given) {
      line("No `speeds`: the quasi-velocities $p^{\\#}$ are the coordinate rates, $\\Psi = I$.");
      display({coordinate_list("q^{\\#}", q), {"p^{\\#}", {"\\dot{q}^{\\#}"}}});
      return;
    }
    line("The description's `speeds`, $p^{\\#} = \\Psi \\dot{q}^{\\#}$:");
    std::vector<Equation> eqs{coordinate_list("q^{\\#}", q)};
    for (std::size_t i = 0; i < s.n_independent; ++i) eqs.push_back(equation(tex_(s.p[i].p), s.p[i].definition));
    display(eqs);
    show("\\Psi", s.Psi);
    show("\\Psi^{-1}", s.Psi_inv);
  }

  // Every frame's orientation, origin and velocities; the centres of mass and the points.
  void kinematics(const SubsystemModel& s) {
    const SubsystemKinematics& kin = s.kinematics;
    if (m_.planar()) {
      line("Frames, from the ground outwards: the absolute angle about $z$, the origin in ground "
           "coordinates, the angular velocity and the origin's velocity in the frame's own basis.");
    } else {
      line("Frames, from the ground outwards: the rotation $R$ from the frame's basis to the ground's, "
           "the origin in ground coordinates, the angular velocity and the origin's velocity in the "
           "frame's own basis.");
    }
    for (const std::string& frame : s.parts.frames) {
      const FrameState& st = kin.frames.at(frame);
      const std::string fn = roman(frame);
      std::vector<Equation> eqs;
      if (m_.planar()) {
        eqs.push_back(equation("\\theta_{" + fn + "}", st.angle));
        append(eqs, vec("\\mathbf{r}_{" + fn + "}", st.r));
        eqs.push_back(equation("\\omega_{" + fn + "}", st.omega(2, 0)));
      } else {
        append(eqs, matrix_equations("R_{" + fn + "}", st.R));
        append(eqs, vec("\\mathbf{r}_{" + fn + "}", st.r));
        append(eqs, vec("\\omega_{" + fn + "}", st.omega));
      }
      append(eqs, vec("[\\mathbf{v}_{" + fn + "}]_{" + fn + "}", st.v));
      display(eqs);
    }
    if (!s.q_dependent.empty()) {
      line("Centres of mass in ground coordinates, the dependent coordinates $q^{\\circ}$:");
      std::vector<Equation> eqs;
      std::size_t k = 0;
      auto add = [&](const std::string& frame, const Vec3& at) {
        const matrix r = kin.position(frame, mechgen::column(at));
        for (unsigned i = 0; i < m_.dimensions; ++i) eqs.push_back(equation(tex_(s.q_dependent[k++]), r(i, 0)));
      };
      for (const RigidBody& b : s.parts.bodies) add(b.frame, b.com);
      for (const PointMass& pm : s.parts.masses) add(pm.frame, pm.at);
      display(eqs);
    }
    if (!s.points.empty()) {
      line("Points in ground coordinates:");
      std::vector<Equation> eqs;
      for (std::size_t i = 0; i < s.points.size(); ++i)
        append(eqs, vec("\\mathbf{r}_{" + roman(s.parts.points[i].name) + "}", s.points[i]));
      display(eqs);
    }
  }

  // p°, Upsilon, the velocity constraints A, b and their complement C, and Gamma.
  void quasi_velocities(const SubsystemModel& s, const std::vector<int>& q) {
    const std::size_t n = s.n_independent, np = s.p.size();
    if (np == n) {
      line("Every body velocity component is already in $p^{\\#}$: $p = p^{\\#}$, $C = I$, and there "
           "is no velocity constraint.");
    } else {
      line("The components of the bodies' absolute velocities that are not in $p^{\\#}$ (angular "
           "velocities and centre-of-mass velocities in body bases, point masses' in ground "
           "coordinates) are $p^{\\circ} = \\Upsilon \\dot{q}^{\\#}$:");
      std::vector<Equation> eqs;
      for (std::size_t i = n; i < np; ++i) eqs.push_back(equation(tex_(s.p[i].p), s.p[i].definition));
      display(eqs);
      show("\\Upsilon", s.Upsilon);
      line("Velocity constraints $A p = 0$ with $A = [\\Upsilon \\Psi^{-1}, -I]$, their bias "
           "($A \\dot{p} + b = 0$) and the orthogonal complement $C = [I; \\Upsilon \\Psi^{-1}]$ "
           "($A C = 0$, $p = C p^{\\#}$):");
      show("A", s.A);
      show("b", s.b);
      show("C", s.C);
    }
    std::vector<std::string> qall;
    for (int k : q) qall.push_back(name(m_.coordinates[static_cast<std::size_t>(k)].name));
    for (const GiNaC::symbol& x : s.q_dependent) qall.push_back(tex_(x));
    line("The coordinate rates through $p$, $\\dot{q} = \\Gamma p$, with");
    display({{"q", tuple_lines(qall, line_width - 3)}});
    show("\\Gamma", s.Gamma);
  }

  void scalar(const std::string& lhs, const ex& e, const std::string& intro) {
    line(intro);
    display({equation(lhs, e)});
  }

  void coupling() {
    ++section_;
    out_ << "## " << section_ << ". Coupling\n\n";
    std::string stacked;
    for (std::size_t k = 0; k < m_.subsystems.size(); ++k)
      stacked += (k ? ", " : "") + std::string("M^{\\#}_{") + roman(m_.subsystems[k].name) + "}";
    line("The subsystems in joint space, stacked: $M = \\mathrm{blockdiag}(" + stacked +
         ")$, and $v$, $g$ stack their $v^{\\#}$, $g^{\\#}$.");
    if (m_.phi.rows() == 0) {
      line("No constraints: every coordinate is independent, $C = I$ and $D = 0$.");
      return;
    }
    std::string list;
    for (std::size_t i = 0; i < m_.constraints.size(); ++i)
      list += (i ? "\n" : "") + std::to_string(i + 1) + ". " + code(m_.constraints[i].name);
    line("Constraints $\\phi(q) = 0$:\n\n" + list);
    outputs(ReportPlace::coupling, m_);
  }

  // The model outputs the report shows at `place` (model_outputs.hpp), in the list's order; an
  // output without entries (Q of a mechanism without actuators) is left out.
  void outputs(ReportPlace place, const MechanismModel& m) {
    for (const ModelOutput& o : model_outputs()) {
      const matrix& value = m.*o.exact;
      if (o.report != place || !derived(o, m) || value.rows() * value.cols() == 0) continue;
      if (!o.report_intro.empty()) line(std::string(o.report_intro));
      show(std::string(o.tex), value);
    }
  }

  void reduced(const std::string& title, const MechanismModel& m, const std::string& intro) {
    ++section_;
    out_ << "## " << section_ << ". " << title << "\n\n";
    if (!intro.empty()) line(intro);
    std::vector<std::string> u;
    for (const ModelActuator& a : m_.actuators) u.push_back(name(a.name));
    line("$M^{\\#} \\ddot{q}^{\\#} + v^{\\#} + g^{\\#} = Q u$ with $M^{\\#} = C^T M C$, "
         "$v^{\\#} = C^T (M D + v)$, $g^{\\#} = C^T g$ and $Q = C^T E$ ($E$ puts each actuator on its "
         "coordinate)" + (u.empty() ? std::string(".") : ", $u = (" + join_names(u) + ")^T$:"));
    outputs(ReportPlace::reduced, m);
  }

  void balancing() {
    const BalanceSolution& b = *balance_;
    ++section_;
    out_ << "## " << section_ << ". Static balancing\n\n";
    std::string unknowns;
    for (std::size_t i = 0; i < b.unknowns.size(); ++i)
      unknowns += (i ? ", " : "") + inline_math(name(b.unknowns[i].name));
    const bool whole = b.subsystems.empty();
    const ex Ep = balanced_potential_energy(m_, b);
    std::string listed;
    for (const SubsystemModel& s : m_.subsystems)
      if (balances(b, s.name)) listed += (listed.empty() ? "" : ", ") + code(s.name);
    if (whole)
      line("Unknowns " + unknowns + ". The mechanism is balanced when " + work_doers() +
           " no work in any posture: $E_p - \\sum_j \\lambda_j "
           "\\phi_j$ is constant for constant multipliers $\\lambda_j$, one per constraint equation. The "
           "potential energy in the coordinates:");
    else
      line("Unknowns " + unknowns + ". Only the weight of " + listed +
           " is balanced (`balance.subsystems`): their potential energy must be constant in all their "
           "coordinates, with no multipliers; the other subsystems' weight stays in $g^{\\#}$. Their "
           "potential energy:");
    display({equation("E_p", Ep)});
    line("With the sines and cosines of sums expanded and $\\sin^2 = 1 - \\cos^2$, the coefficient of "
         "every monomial must vanish (in the order solved):");
    std::vector<Equation> conditions;
    auto condition = [&](const std::string& label, const ex& value) {
      Equation e = equation(label + ":", value);
      e.rel = "\\quad";
      e.suffix = " = 0";
      conditions.push_back(e);
    };
    for (const auto& c : b.conditions) condition(expr(c.monomial), c.coefficient);
    for (const Expr& f : m_.balance->fix) condition("\\text{fix}", f.value);
    display(conditions);
    for (const std::string& f : b.fixed_by) line("How the family of solutions was fixed: " + f + ".");
    line("The solution:");
    std::vector<Equation> solution;
    for (std::size_t i = 0; i < b.unknowns.size(); ++i) solution.push_back(equation(name(b.unknowns[i].name), b.closed_forms[i]));
    display(solution);
    std::string consequence = consequences();
    consequence[0] = 'W';
    line(consequence + ".");
    reduced("Balanced reduced model", *balanced_, "The model with the solution put in, as the kernels compute it:");
  }

  const MechanismModel& m_;
  const BalanceSolution* balance_;
  const MechanismModel* balanced_;
  std::string source_;
  LatexPrinter tex_;
  TrigBasis basis_;
  GiNaC::exmap back_;  // s_i -> sin(q_i), c_i -> cos(q_i)
  std::ostringstream out_;
  int section_ = 0;
  int part_ = 0;  // the subsection within a subsystem's section
  int equation_ = 0;  // the displays' numbers
  std::map<ex, ex, GiNaC::ex_is_less> forms_;  // each expression's shortest form, once
};

}  // namespace

std::string derivation_report(const MechanismModel& derived, const BalanceSolution* balance,
                              const MechanismModel* balanced, const std::string& source_name) {
  return Report(derived, balance, balanced, source_name).text();
}

}  // namespace mechgen
