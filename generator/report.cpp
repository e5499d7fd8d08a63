#include "report.hpp"

#include "cse.hpp"
#include "kinematics.hpp"
#include "latex.hpp"
#include "model_outputs.hpp"
#include "trig.hpp"

#include <algorithm>
#include <sstream>

namespace mechgen {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::matrix;

namespace {

// Rows of a bmatrix wider than this (LaTeX source characters) make the matrix a list of entries.
constexpr std::size_t max_row_chars = 200;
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
    const std::size_t n = term_count(e);
    if (n > report_max_terms) return "\\text{(" + std::to_string(n) + " terms)}";
    // A spatial fraction in the coordinates as derived: C and D are canonical fractions
    // (mechanism_model.cpp), the rest sums and products of them; normalising again would factor
    // them differently from run to run, and costs seconds of polynomial gcds for a Delta.
    if (!m_.planar() && posture_denominator(e, basis_.angles)) return tex_(e);
    std::string best = tex_(e);
    auto consider = [&](const ex& form) {
      const std::string t = tex_(form);
      if (t.size() < best.size()) best = t;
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

  std::string bmatrix(const std::vector<std::vector<std::string>>& cells) const {
    std::string s = "\\begin{bmatrix}";
    for (std::size_t i = 0; i < cells.size(); ++i) {
      s += i ? " \\\\ " : " ";
      for (std::size_t j = 0; j < cells[i].size(); ++j) s += (j ? " & " : "") + cells[i][j];
    }
    return s + " \\end{bmatrix}";
  }

  std::string column(const std::vector<std::string>& entries) const {
    std::vector<std::vector<std::string>> cells;
    for (const std::string& e : entries) cells.push_back({e});
    return bmatrix(cells);
  }

  std::string row_transposed(const std::vector<std::string>& entries) const {
    return bmatrix({entries}) + "^T";
  }

  // `lhs = M` as one display: a bmatrix when its rows are short, else a list of the entries
  // (equal entries together, zeros summarised), as the paper lists M#11, M#12 = M#21, ...
  void show(const std::string& lhs, const matrix& m) {
    if (m.rows() == 0 || m.cols() == 0) {
      line("$" + lhs + "$ is empty.");
      return;
    }
    std::vector<std::vector<std::string>> cells(m.rows());
    std::size_t widest = 0;
    for (unsigned i = 0; i < m.rows(); ++i) {
      std::size_t width = 0;
      for (unsigned j = 0; j < m.cols(); ++j) {
        cells[i].push_back(expr(m(i, j)));
        width += cells[i].back().size() + 3;
      }
      widest = std::max(widest, width);
    }
    if (widest <= max_row_chars) {
      math(lhs + " = " + bmatrix(cells));
      return;
    }
    auto index = [&](unsigned i, unsigned j) {
      const std::string row = std::to_string(i + 1);
      return lhs + "_{" + (m.cols() == 1 ? row : row + "," + std::to_string(j + 1)) + "}";
    };
    std::vector<std::pair<std::string, std::string>> rows;  // names, value
    bool zeros = false;
    std::vector<std::vector<bool>> done(m.rows(), std::vector<bool>(m.cols(), false));
    for (unsigned i = 0; i < m.rows(); ++i)
      for (unsigned j = 0; j < m.cols(); ++j) {
        if (done[i][j]) continue;
        if (cells[i][j] == "0") {
          zeros = true;
          continue;
        }
        std::string names = index(i, j);
        for (unsigned k = i; k < m.rows(); ++k)
          for (unsigned l = 0; l < m.cols(); ++l)
            if ((k > i || l > j) && !done[k][l] && cells[k][l] == cells[i][j]) {
              names += " = " + index(k, l);
              done[k][l] = true;
            }
        rows.emplace_back(names, cells[i][j]);
      }
    if (zeros) rows.emplace_back("\\text{other entries of } " + lhs, "0");
    std::string s = "\\begin{aligned}\n";
    for (const auto& [names, value] : rows) s += names + " &= " + value + " \\\\\n";
    math(s + "\\end{aligned}");
  }

  // ---- output ---------------------------------------------------------------------------

  void line(const std::string& s) { out_ << s << "\n\n"; }
  void math(const std::string& s) { out_ << "$$\n" << s << "\n$$\n\n"; }
  std::string inline_math(const std::string& s) const { return "$" + s + "$"; }
  std::string name(const std::string& s) const { return latex_name(s); }

  // The coordinates at `indices` (into q), as a transposed row.
  std::string coordinate_list(const std::vector<int>& indices) const {
    std::vector<std::string> names;
    for (int k : indices) names.push_back(name(m_.coordinates[static_cast<std::size_t>(k)].name));
    return row_transposed(names);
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

  std::string matrix_tex(const matrix& m) {
    std::vector<std::vector<std::string>> cells(m.rows());
    for (unsigned i = 0; i < m.rows(); ++i)
      for (unsigned j = 0; j < m.cols(); ++j) cells[i].push_back(expr(m(i, j)));
    return bmatrix(cells);
  }

  std::string vec(const matrix& v) {
    std::vector<std::string> e;
    for (unsigned i = 0; i < m_.dimensions && i < v.rows(); ++i) e.push_back(expr(v(i, 0)));
    return column(e);
  }

  // ---- sections -------------------------------------------------------------------------

  void header() {
    out_ << "# " << code(m_.name) << ": derivation\n\n";
    if (!m_.summary.empty()) line(m_.summary);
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
    out_ << "| parameter | symbol | default |\n|---|---|---|\n";
    for (const ModelParameter& p : m_.parameters)
      out_ << "| " << code(p.name) << " | " << inline_math(name(p.name)) << " | "
           << c_literal(p.default_value.to_double()) << " |\n";
    out_ << "\n";
    line("Gravity:");
    math("\\mathbf{g} = " + vec(m_.gravity));
    std::vector<std::string> subs;
    for (std::size_t k = 0; k < m_.subsystems.size(); ++k) {
      std::string q;
      for (int i : coordinates_of(k)) q += (q.empty() ? "" : ", ") + name(m_.coordinates[static_cast<std::size_t>(i)].name);
      subs.push_back(code(m_.subsystems[k].name) + ": coordinates " + inline_math(q));
    }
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
    math("q = " + coordinate_list(all) + ", \\quad q^{\\#} = " + coordinate_list(m_.independent));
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
         "($M^{\\#} \\ddot{q}^{\\#} + v^{\\#} + g^{\\#} = $ the efforts conjugate to $\\dot{q}^{\\#}$):");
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
        inertia = "central inertia tensor " +
                  inline_math("(I_{xx}, I_{yy}, I_{zz}, I_{xy}, I_{xz}, I_{yz}) = (" + expr(t.xx.value) + ", " +
                              expr(t.yy.value) + ", " + expr(t.zz.value) + ", " + expr(t.xy.value) + ", " +
                              expr(t.xz.value) + ", " + expr(t.yz.value) + ")");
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
    std::vector<std::string> p_sharp, p_sharp_def;
    for (std::size_t i = 0; i < s.n_independent; ++i) {
      p_sharp.push_back(tex_(s.p[i].p));
      p_sharp_def.push_back(expr(s.p[i].definition));
    }
    if (!s.speeds_given) {
      line("No `speeds`: the quasi-velocities $p^{\\#}$ are the coordinate rates, $\\Psi = I$.");
      math("q^{\\#} = " + coordinate_list(q) + ", \\quad p^{\\#} = \\dot{q}^{\\#}");
      return;
    }
    line("The description's `speeds`, $p^{\\#} = \\Psi \\dot{q}^{\\#}$:");
    math("q^{\\#} = " + coordinate_list(q) + ", \\quad p^{\\#} = " + column(p_sharp) + " = " + column(p_sharp_def));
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
      const std::string orientation =
          m_.planar() ? "\\theta_{" + fn + "} = " + expr(st.angle) : "R_{" + fn + "} = " + matrix_tex(st.R);
      const std::string omega = m_.planar() ? expr(st.omega(2, 0)) : vec(st.omega);
      math(fn + ":\\quad " + orientation + ", \\quad \\mathbf{r}_{" + fn + "} = " + vec(st.r) + ", \\quad \\omega_{" +
           fn + "} = " + omega + ", \\quad [\\mathbf{v}_{" + fn + "}]_{" + fn + "} = " + vec(st.v));
    }
    if (!s.q_dependent.empty()) {
      line("Centres of mass in ground coordinates, the dependent coordinates $q^{\\circ}$:");
      std::vector<std::string> names, values;
      std::size_t k = 0;
      auto add = [&](const std::string& frame, const Vec3& at) {
        const matrix r = kin.position(frame, mechgen::column(at));
        for (unsigned i = 0; i < m_.dimensions; ++i) {
          names.push_back(tex_(s.q_dependent[k++]));
          values.push_back(expr(r(i, 0)));
        }
      };
      for (const RigidBody& b : s.parts.bodies) add(b.frame, b.com);
      for (const PointMass& pm : s.parts.masses) add(pm.frame, pm.at);
      math(column(names) + " = " + column(values));
    }
    if (!s.points.empty()) {
      line("Points in ground coordinates:");
      std::string eqs;
      for (std::size_t i = 0; i < s.points.size(); ++i)
        eqs += std::string(i ? ", \\quad " : "") + "\\mathbf{r}_{" + roman(s.parts.points[i].name) + "} = " +
               vec(s.points[i]);
      math(eqs);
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
      std::vector<std::string> names, defs;
      for (std::size_t i = n; i < np; ++i) {
        names.push_back(tex_(s.p[i].p));
        defs.push_back(expr(s.p[i].definition));
      }
      math("p^{\\circ} = " + column(names) + " = " + column(defs));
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
    line("The coordinate rates through $p$, $\\dot{q} = \\Gamma p$, with $q = " + row_transposed(qall) + "$:");
    show("\\Gamma", s.Gamma);
  }

  void scalar(const std::string& lhs, const ex& e, const std::string& intro) {
    line(intro);
    math(lhs + " = " + expr(e));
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
         "coordinate)" + (u.empty() ? std::string(".") : ", $u = " + row_transposed(u) + "$:"));
    outputs(ReportPlace::reduced, m);
  }

  void balancing() {
    const BalanceSolution& b = *balance_;
    ++section_;
    out_ << "## " << section_ << ". Static balancing\n\n";
    std::string unknowns;
    for (std::size_t i = 0; i < b.unknowns.size(); ++i) unknowns += (i ? ", " : "") + name(b.unknowns[i].name);
    const bool whole = b.subsystems.empty();
    const ex Ep = balanced_potential_energy(m_, b);
    std::string listed;
    for (const SubsystemModel& s : m_.subsystems)
      if (balances(b, s.name)) listed += (listed.empty() ? "" : ", ") + code(s.name);
    const std::string doers = has_springs(m_) ? "gravity and the springs do" : "gravity does";
    if (whole)
      line("Unknowns " + inline_math(unknowns) + ". The mechanism is balanced when " + doers +
           " no work in any posture: $E_p - \\sum_j \\lambda_j "
           "\\phi_j$ is constant for constant multipliers $\\lambda_j$, one per constraint equation. The "
           "potential energy in the coordinates:");
    else
      line("Unknowns " + inline_math(unknowns) + ". Only the weight of " + listed +
           " is balanced (`balance.subsystems`): their potential energy must be constant in all their "
           "coordinates, with no multipliers; the other subsystems' weight stays in $g^{\\#}$. Their "
           "potential energy:");
    math("E_p = " + expr(Ep));
    line("With the sines and cosines of sums expanded and $\\sin^2 = 1 - \\cos^2$, the coefficient of "
         "every monomial must vanish (in the order solved):");
    std::string s = "\\begin{aligned}\n";
    for (const auto& c : b.conditions) s += expr(c.monomial) + ":\\quad & " + expr(c.coefficient) + " = 0 \\\\\n";
    for (const Expr& f : m_.balance->fix) s += "\\text{fix}:\\quad & " + expr(f.value) + " = 0 \\\\\n";
    math(s + "\\end{aligned}");
    for (const std::string& f : b.fixed_by) line("How the family of solutions was fixed: " + f + ".");
    line("The solution:");
    std::string sol = "\\begin{aligned}\n";
    for (std::size_t i = 0; i < b.unknowns.size(); ++i)
      sol += name(b.unknowns[i].name) + " &= " + expr(b.closed_forms[i]) + " \\\\\n";
    math(sol + "\\end{aligned}");
    auto decided = [](const std::optional<bool>& x, const std::string& yes, const std::string& no,
                      const std::string& question) {
      return !x ? question + " is not decided symbolically (the model depends on the dependent coordinates)"
                : *x ? yes : no;
    };
    const std::string gravity = whole ? "With it $g^{\\#} = 0$ exactly (" + doers + " no work); "
                                      : "With it the listed subsystems' entries of $g$ vanish and $g^{\\#} = C^T g$ "
                                        "is the others' weight alone; ";
    line(gravity +
         decided(b.mass_matrix_constant, "the mass matrix is constant", "the mass matrix depends on the posture",
                 "whether the mass matrix is constant") +
         "; " +
         decided(b.velocity_terms_vanish, "the velocity terms vanish", "the velocity terms remain",
                 "whether the velocity terms vanish") +
         ".");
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
};

}  // namespace

std::string derivation_report(const MechanismModel& derived, const BalanceSolution* balance,
                              const MechanismModel* balanced, const std::string& source_name) {
  return Report(derived, balance, balanced, source_name).text();
}

}  // namespace mechgen
