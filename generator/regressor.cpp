// regressor.cpp — see regressor.hpp.
#include "regressor.hpp"

#include "kinematics.hpp"
#include "trig.hpp"

#include <algorithm>
#include <cstdint>
#include <map>
#include <optional>
#include <random>

namespace mechgen {

using GiNaC::ex;
using GiNaC::exmap;
using GiNaC::matrix;
using GiNaC::numeric;
using GiNaC::symbol;

namespace {

// One standard inertial parameter of a subsystem: its name, its column of the subsystem's
// regressor (one entry per coordinate of the subsystem) and its value in the description's
// parameters.
struct StandardColumn {
  std::string name;
  std::vector<ex> y;
  ex value;
  std::size_t group = 0;  // the body's (or point mass's) index in the subsystem
};

ex dot(const matrix& a, const matrix& b) {
  ex d = 0;
  for (unsigned i = 0; i < a.rows(); ++i) d += a(i, 0) * b(i, 0);
  return d;
}

matrix time_derivative(const matrix& x, const std::vector<Coordinate>& coordinates) {
  matrix d(x.rows(), x.cols());
  for (unsigned i = 0; i < x.rows(); ++i)
    for (unsigned j = 0; j < x.cols(); ++j) d(i, j) = time_derivative(x(i, j), coordinates);
  return d;
}

matrix rate_column(const matrix& linear_in_rates, const Coordinate& c) {
  matrix col(3, 1);
  for (unsigned k = 0; k < 3; ++k) col(k, 0) = linear_in_rates(k, 0).diff(c.rate);
  return col;
}

// The standard parameters of one body, in their order of preference as base parameters (the
// inertia first, so that the mass and first moments are the ones merged into it).
struct BodySymbols {
  symbol m{"m"}, hx{"hx"}, hy{"hy"}, hz{"hz"}, Ixx{"Ixx"}, Ixy{"Ixy"}, Ixz{"Ixz"}, Iyy{"Iyy"}, Iyz{"Iyz"},
      Izz{"Izz"};
  std::vector<std::pair<std::string, symbol>> order(bool planar) const {
    if (planar) return {{"Izz", Izz}, {"hx", hx}, {"hy", hy}, {"m", m}};
    return {{"Ixx", Ixx}, {"Ixy", Ixy}, {"Ixz", Ixz}, {"Iyy", Iyy}, {"Iyz", Iyz},
            {"Izz", Izz}, {"hx", hx},   {"hy", hy},   {"hz", hz},   {"m", m}};
  }
};

// The body's standard parameters as functions of the description's: h = m c and the inertia
// about the frame's origin in the frame's basis (parallel axes).
exmap body_values(const BodySymbols& s, const RigidBody& b, bool planar) {
  const ex m = b.mass.value;
  const matrix c = column(b.com);
  exmap v{{s.m, m}, {s.hx, m * c(0, 0)}, {s.hy, m * c(1, 0)}, {s.hz, m * c(2, 0)}};
  if (planar) {
    v[s.Izz] = b.inertia.value + m * (c(0, 0) * c(0, 0) + c(1, 0) * c(1, 0));
    return v;
  }
  const matrix Rb = inertia_basis(b);
  const matrix IG = Rb.mul(inertia_matrix(b.tensor)).mul(Rb.transpose());
  const ex cc = dot(c, c);
  auto entry = [&](unsigned i, unsigned j) { return (IG(i, j) + m * ((i == j ? cc : ex(0)) - c(i, 0) * c(j, 0))).expand(); };
  v[s.Ixx] = entry(0, 0);
  v[s.Ixy] = entry(0, 1);
  v[s.Ixz] = entry(0, 2);
  v[s.Iyy] = entry(1, 1);
  v[s.Iyz] = entry(1, 2);
  v[s.Izz] = entry(2, 2);
  return v;
}

// Newton-Euler in the body's frame (origin O, basis of the frame): with a the acceleration of O
// less gravity, F = m a + alpha x h + omega x (omega x h) and N_O = I_O alpha + omega x (I_O omega)
// + h x a; the generalized force on coordinate j is J_v,j . F + J_omega,j . N_O. Linear in the
// standard parameters: the columns are its derivatives with respect to them.
void body_columns(std::vector<StandardColumn>& out, const Subsystem& sub, const SubsystemKinematics& kin,
                  const RigidBody& b, std::size_t group, const matrix& gravity, bool planar,
                  const std::vector<symbol>& angles) {
  const FrameState& f = kin.frames.at(b.frame);
  const auto& coords = sub.coordinates;
  const matrix alpha = time_derivative(f.omega, coords);
  const matrix a = time_derivative(f.v, coords).add(cross(f.omega, f.v)).sub(f.R.transpose().mul(gravity));
  const BodySymbols s;
  const matrix h(3, 1, GiNaC::lst{s.hx, s.hy, planar ? ex(0) : ex(s.hz)});
  const matrix I = planar ? matrix(3, 3, GiNaC::lst{0, 0, 0, 0, 0, 0, 0, 0, s.Izz})
                          : matrix(3, 3, GiNaC::lst{s.Ixx, s.Ixy, s.Ixz, s.Ixy, s.Iyy, s.Iyz, s.Ixz, s.Iyz, s.Izz});
  const matrix F = a.mul_scalar(s.m).add(cross(alpha, h)).add(cross(f.omega, cross(f.omega, h)));
  const matrix N = I.mul(alpha).add(cross(f.omega, I.mul(f.omega))).add(cross(h, a));
  std::vector<ex> tau;
  for (const Coordinate& c : coords) tau.push_back((dot(rate_column(f.v, c), F) + dot(rate_column(f.omega, c), N)).expand());
  const exmap values = body_values(s, b, planar);
  for (const auto& [name, p] : s.order(planar)) {
    StandardColumn col{sub.name + "." + b.name + "." + name, {}, values.at(p), group};
    for (const ex& t : tau) col.y.push_back(linearize_trig(t.diff(p), angles));
    out.push_back(std::move(col));
  }
}

// A point mass: J^T (r'' - g), with r its position in ground coordinates.
void mass_column(std::vector<StandardColumn>& out, const Subsystem& sub, const SubsystemKinematics& kin,
                 const PointMass& pm, std::size_t group, const matrix& gravity, const std::vector<symbol>& angles) {
  const matrix r = kin.position(pm.frame, column(pm.at));
  const matrix a = time_derivative(time_derivative(r, sub.coordinates), sub.coordinates).sub(gravity);
  StandardColumn col{sub.name + "." + pm.name + ".m", {}, pm.mass.value, group};
  for (const Coordinate& c : sub.coordinates) {
    matrix Jc(3, 1);
    for (unsigned k = 0; k < 3; ++k) Jc(k, 0) = r(k, 0).diff(c.symbol);
    col.y.push_back(linearize_trig(dot(Jc, a), angles));
  }
  out.push_back(std::move(col));
}

// Rational values drawn from a fixed seed: the same in every run.
class ExactDraws {
 public:
  // p / 8 with p in [-11, 11] \ {0}: small heights keep the exact eliminations cheap (with p / 100
  // a 6-link chain's ranks took seconds).
  numeric small() {
    const int p = static_cast<int>(rng_() % 23) - 11;
    return numeric(p == 0 ? 5 : p, 8);
  }
  // A parameter near its default, so that a geometry stays generic but plausible.
  numeric near(const numeric& value) { return value * (1 + small() / 3) + small() / 10; }

 private:
  std::mt19937 rng_{20261225u};
};

// A state of one subsystem as exact rationals: each coordinate's sine and cosine a rational point
// of the unit circle (t = tan(q/2) rational), the coordinate itself where it appears bare (a
// slider), its rate and acceleration. Sines and cosines of integer combinations of the
// coordinates are evaluated exactly from the points' complex powers, without expanding them into
// polynomials of the single angles (2^k terms for link k of a chain).
struct ExactState {
  std::vector<symbol> angles;
  std::vector<numeric> unit;  // cos + i sin of each coordinate
  exmap symbols;              // bare coordinates, rates, accelerations

  ExactState(const std::vector<Coordinate>& coords, ExactDraws& draws) {
    for (const Coordinate& c : coords) {
      const numeric t = draws.small();
      angles.push_back(c.symbol);
      unit.push_back((1 - t * t) / (1 + t * t) + GiNaC::I * (2 * t / (1 + t * t)));
      symbols[c.symbol] = draws.small();
      symbols[c.rate] = draws.small();
      symbols[c.acceleration] = draws.small();
    }
  }

  // cos + i sin of x, when x is an integer combination of the coordinates.
  std::optional<numeric> unit_of(const ex& x) const {
    numeric z = 1;
    ex rest = x;
    for (std::size_t i = 0; i < angles.size(); ++i) {
      const ex k = x.diff(angles[i]);
      if (!GiNaC::is_a<numeric>(k) || !GiNaC::ex_to<numeric>(k).is_integer()) return std::nullopt;
      z *= unit[i].power(GiNaC::ex_to<numeric>(k));
      rest -= k * angles[i];
    }
    if (!rest.expand().is_zero()) return std::nullopt;
    return z;
  }

  ex operator()(const ex& e) const {
    struct Trig : GiNaC::map_function {
      const ExactState& state;
      explicit Trig(const ExactState& s) : state(s) {}
      ex operator()(const ex& x) override {
        if (GiNaC::is_a<GiNaC::function>(x) && x.nops() == 1) {
          const std::string name = GiNaC::ex_to<GiNaC::function>(x).get_name();
          if (name == "sin" || name == "cos")
            if (const std::optional<numeric> z = state.unit_of(x.op(0)))
              return name == "sin" ? GiNaC::imag(*z) : GiNaC::real(*z);
        }
        return x.map(*this);
      }
    } trig(*this);
    return trig(e).subs(symbols).expand();
  }
};

// The regrouping of one subsystem's columns (see regressor.hpp).
class Regrouping {
 public:
  Regrouping(const Subsystem& sub, std::vector<StandardColumn> columns, const std::vector<ModelParameter>& parameters)
      : columns_(std::move(columns)) {
    ExactDraws draws;
    for (const ModelParameter& p : parameters) at_random_[p.symbol] = draws.near(p.default_value);
    const std::size_t n = sub.coordinates.size();
    const std::size_t states = n == 0 ? 0 : (columns_.size() + n - 1) / n + 3;
    for (std::size_t k = 0; k < states + kCheckStates && exact_; ++k) {
      const ExactState state(sub.coordinates, draws);
      for (std::size_t i = 0; i < n && exact_; ++i) {
        std::vector<ex> row;
        for (const StandardColumn& col : columns_) row.push_back(state(col.y[i]));
        // A sine of a coordinate plus a parameter (an angle offset, an axis in parameters) stays
        // a function of the geometry: exact elimination on such entries is too slow, and the
        // subsystem keeps its standard parameters.
        for (const ex& e : row) exact_ = exact_ && !e.has(GiNaC::sin(GiNaC::wild())) && !e.has(GiNaC::cos(GiNaC::wild()));
        if (k >= states) {
          check_rows_.push_back(row);
          continue;
        }
        symbolic_rows_.push_back(row);
        std::vector<ex> numeric_row;
        for (const ex& e : row) numeric_row.push_back(e.subs(at_random_).expand());
        random_rows_.push_back(numeric_row);
      }
    }
    rows_ = symbolic_rows_.size();
  }

  // Each column in order: dropped when it vanishes, merged when earlier base columns give it.
  // The merge is looked for among the nearest columns first (the column's own body, then its
  // predecessors one at a time) and composed through their own merges: a chain link's mass is
  // the previous link's Izz, hx and mass, not ten base columns solved for at once (a symbolic
  // solve that took a 6-link chain 40 s).
  void run() {
    if (!exact_) {
      for (std::size_t j = 0; j < columns_.size(); ++j) {
        bool zero = true;
        for (const ex& e : columns_[j].y) zero = zero && e.is_zero();
        if (zero) continue;
        base_.push_back(j);
        theta_.push_back(columns_[j].value);
      }
      return;
    }
    std::size_t groups = 0;
    for (const StandardColumn& col : columns_) groups = std::max(groups, col.group + 1);
    windows_.assign(groups, {});
    for (std::size_t j = 0; j < columns_.size(); ++j) {
      expressed_.emplace_back();
      if (vanishes(j)) continue;
      struct Extend {
        Regrouping& r;
        std::size_t j;
        ~Extend() { r.extend_windows(j); }
      } extend{*this, j};
      if (!base_.empty() && rank_of(with(base_, j)) == base_.size()) {
        std::map<std::size_t, ex> total;
        if (merged_nearby(j, total)) {
          for (auto& [b, coefficient] : total) {
            coefficient = canonical(coefficient);
            theta_[b] += coefficient * columns_[j].value;
          }
          expressed_[j] = std::move(total);
          continue;
        }
      }
      expressed_[j] = {{base_.size(), ex(1)}};
      base_.push_back(j);
      theta_.push_back(columns_[j].value);
    }
  }

  const std::vector<std::size_t>& base() const { return base_; }
  const std::vector<ex>& theta() const { return theta_; }
  const StandardColumn& column(std::size_t j) const { return columns_[j]; }

 private:
  std::vector<std::size_t> with(std::vector<std::size_t> set, std::size_t j) const {
    set.push_back(j);
    return set;
  }

  matrix sampled(const std::vector<std::vector<ex>>& rows, const std::vector<std::size_t>& cols) const {
    matrix a(static_cast<unsigned>(rows.size()), static_cast<unsigned>(cols.size()));
    for (unsigned i = 0; i < a.rows(); ++i)
      for (unsigned k = 0; k < a.cols(); ++k) a(i, k) = rows[i][cols[k]];
    return a;
  }

  std::size_t rank_of(const std::vector<std::size_t>& cols) const {
    return sampled(random_rows_, cols).rank(GiNaC::solve_algo::gauss);
  }

  // Zero at every sampled state, the geometry symbolic.
  bool vanishes(std::size_t j) const {
    for (const std::vector<ex>& row : random_rows_)
      if (!row[j].is_zero()) return false;
    for (const auto* rows : {&symbolic_rows_, &check_rows_})
      for (const std::vector<ex>& row : *rows)
        if (!row[j].is_zero()) return false;
    return true;
  }

  // After column j: each window of the groups from `first` on (first <= j's group) keeps its
  // earlier columns that are independent of each other, j too if it adds to their rank.
  void extend_windows(std::size_t j) {
    for (std::size_t first = 0; first <= columns_[j].group; ++first)
      if (rank_of(with(windows_[first], j)) == windows_[first].size() + 1) windows_[first].push_back(j);
  }

  bool merged_nearby(std::size_t j, std::map<std::size_t, ex>& total) const {
    for (std::size_t first = columns_[j].group + 1; first-- > 0;) {
      const std::vector<std::size_t>& window = windows_[first];
      std::vector<ex> beta;
      if (window.empty() || rank_of(with(window, j)) > window.size() || !merge_coefficients(j, window, beta)) continue;
      for (std::size_t k = 0; k < window.size(); ++k)
        for (const auto& [b, coefficient] : expressed_[window[k]]) total[b] += beta[k] * coefficient;
      return true;
    }
    return false;
  }

  // y_j = sum beta_k y_set[k] for every state and geometry: the support of beta from the random
  // geometry, beta itself from as many sampled rows with the geometry symbolic, then checked
  // exactly, the geometry symbolic, on every sampled row and on kCheckStates states drawn for the
  // check alone. False when the check fails.
  bool merge_coefficients(std::size_t j, const std::vector<std::size_t>& set, std::vector<ex>& beta) const {
    const matrix at_random = solve_rows(random_rows_, set, j, GiNaC::solve_algo::gauss);
    std::vector<std::size_t> support, support_index;
    for (std::size_t b = 0; b < set.size(); ++b)
      if (!at_random(static_cast<unsigned>(b), 0).is_zero()) {
        support.push_back(set[b]);
        support_index.push_back(b);
      }
    std::vector<std::size_t> rows;  // rows that determine beta on the support
    for (std::size_t i = 0; i < rows_ && rows.size() < support.size(); ++i) {
      rows.push_back(i);
      std::vector<std::vector<ex>> chosen;
      for (std::size_t r : rows) chosen.push_back(random_rows_[r]);
      if (sampled(chosen, support).rank(GiNaC::solve_algo::gauss) < rows.size()) rows.pop_back();
    }
    if (rows.size() < support.size()) return false;
    std::vector<std::vector<ex>> chosen;
    for (std::size_t r : rows) chosen.push_back(symbolic_rows_[r]);
    const matrix coefficients = solve_rows(chosen, support, j);
    beta.assign(set.size(), 0);
    for (std::size_t k = 0; k < support.size(); ++k)
      beta[support_index[k]] = canonical(coefficients(static_cast<unsigned>(k), 0));
    for (const auto* sampled_rows : {&symbolic_rows_, &check_rows_})
      for (const std::vector<ex>& row : *sampled_rows) {
        ex residual = row[j];
        for (std::size_t k = 0; k < support.size(); ++k) residual -= beta[support_index[k]] * row[support[k]];
        if (!GiNaC::normal(residual).is_zero()) return false;
      }
    return true;
  }

  // Gauss for rational rows (fraction-free elimination took seconds on them), the default for
  // symbolic ones.
  static matrix solve_rows(const std::vector<std::vector<ex>>& rows, const std::vector<std::size_t>& cols, std::size_t j,
                           unsigned algorithm = GiNaC::solve_algo::automatic) {
    matrix a(static_cast<unsigned>(rows.size()), static_cast<unsigned>(cols.size()));
    matrix rhs(static_cast<unsigned>(rows.size()), 1), vars(static_cast<unsigned>(cols.size()), 1);
    for (unsigned i = 0; i < a.rows(); ++i) {
      for (unsigned k = 0; k < a.cols(); ++k) a(i, k) = rows[i][cols[k]];
      rhs(i, 0) = rows[i][j];
    }
    for (unsigned k = 0; k < vars.rows(); ++k) vars(k, 0) = symbol("beta" + std::to_string(k));
    return a.solve(vars, rhs, algorithm);
  }

  // Numerator and denominator multiplied out: one printed form in every run.
  static ex canonical(const ex& x) {
    const ex nd = GiNaC::numer_denom(GiNaC::normal(x));
    return nd.op(0).expand() / nd.op(1).expand();
  }

  static constexpr std::size_t kCheckStates = 4;

  bool exact_ = true;  // the sampled entries are free of sines of the geometry

  std::vector<StandardColumn> columns_;
  exmap at_random_;
  std::vector<std::vector<ex>> symbolic_rows_, random_rows_, check_rows_;  // sampled rows x columns
  std::size_t rows_ = 0;
  std::vector<std::size_t> base_;
  std::vector<ex> theta_;
  std::vector<std::map<std::size_t, ex>> expressed_;  // each column so far in the base columns (empty: vanishes)
  std::vector<std::vector<std::size_t>> windows_;     // per first group: independent columns of it and after
};

std::vector<StandardColumn> standard_columns(const Subsystem& sub, const SubsystemKinematics& kin,
                                             const matrix& gravity, bool planar) {
  std::vector<symbol> angles;
  for (const Coordinate& c : sub.coordinates) angles.push_back(c.symbol);
  std::vector<StandardColumn> columns;
  std::size_t group = 0;
  for (const RigidBody& b : sub.bodies) body_columns(columns, sub, kin, b, group++, gravity, planar, angles);
  for (const PointMass& pm : sub.masses) mass_column(columns, sub, kin, pm, group++, gravity, angles);
  return columns;
}

// q'' = C q#'' + D put in for the dependent coordinates' accelerations, then C^T on the left.
matrix reduced(const MechanismModel& m, const matrix& Y) {
  if (m.constraints.empty()) return Y;
  exmap accelerations;
  for (unsigned k = 0; k < m.coordinates.size(); ++k) {
    if (std::find(m.independent.begin(), m.independent.end(), static_cast<int>(k)) != m.independent.end()) continue;
    ex qdd = m.D(k, 0);
    for (unsigned j = 0; j < m.independent.size(); ++j)
      qdd += m.C(k, j) * m.coordinates[static_cast<std::size_t>(m.independent[j])].acceleration;
    accelerations[m.coordinates[k].acceleration] = qdd;
  }
  matrix Y_on_motion(Y.rows(), Y.cols());
  for (unsigned i = 0; i < Y.rows(); ++i)
    for (unsigned j = 0; j < Y.cols(); ++j) Y_on_motion(i, j) = Y(i, j).subs(accelerations);
  return m.C.transpose().mul(Y_on_motion);
}

}  // namespace

void derive_regressor(MechanismModel& m, const Description& d) {
  std::vector<std::vector<ex>> columns;  // base columns over all coordinates
  std::vector<ex> theta;
  std::size_t offset = 0;
  const std::size_t nq = m.coordinates.size();
  for (std::size_t si = 0; si < d.subsystems.size(); ++si) {
    const Subsystem& sub = d.subsystems[si];
    Regrouping regrouping(sub, standard_columns(sub, m.subsystems[si].kinematics, m.gravity, d.planar), m.parameters);
    regrouping.run();
    for (std::size_t b = 0; b < regrouping.base().size(); ++b) {
      const StandardColumn& col = regrouping.column(regrouping.base()[b]);
      std::vector<ex> full(nq, ex(0));
      for (std::size_t i = 0; i < col.y.size(); ++i) full[offset + i] = col.y[i];
      columns.push_back(full);
      theta.push_back(regrouping.theta()[b].expand());
      m.base_parameter_names.push_back(col.name);
    }
    offset += sub.coordinates.size();
  }
  matrix Y(static_cast<unsigned>(nq), static_cast<unsigned>(columns.size()));
  m.base_parameters = matrix(static_cast<unsigned>(theta.size()), 1);
  for (unsigned j = 0; j < columns.size(); ++j) {
    for (unsigned i = 0; i < nq; ++i) Y(i, j) = columns[j][i];
    m.base_parameters(j, 0) = theta[j];
  }
  m.regressor = reduced(m, Y);
  m.has_regressor = true;
}

}  // namespace mechgen
