// regressor.cpp — see regressor.hpp.
#include "regressor.hpp"

#include "kinematics.hpp"
#include "trig.hpp"

#include <algorithm>
#include <cstdint>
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
                  const RigidBody& b, const matrix& gravity, bool planar, const std::vector<symbol>& angles) {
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
    StandardColumn col{sub.name + "." + b.name + "." + name, {}, values.at(p)};
    for (const ex& t : tau) col.y.push_back(linearize_trig(t.diff(p), angles));
    out.push_back(std::move(col));
  }
}

// A point mass: J^T (r'' - g), with r its position in ground coordinates.
void mass_column(std::vector<StandardColumn>& out, const Subsystem& sub, const SubsystemKinematics& kin,
                 const PointMass& pm, const matrix& gravity, const std::vector<symbol>& angles) {
  const matrix r = kin.position(pm.frame, column(pm.at));
  const matrix a = time_derivative(time_derivative(r, sub.coordinates), sub.coordinates).sub(gravity);
  StandardColumn col{sub.name + "." + pm.name + ".m", {}, pm.mass.value};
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
  // p / 100 with p in [-99, 99] \ {0}.
  numeric small() {
    const int p = static_cast<int>(rng_() % 199) - 99;
    return numeric(p == 0 ? 37 : p, 100);
  }
  // A parameter near its default, so that a geometry stays generic but plausible.
  numeric near(const numeric& value) { return value * (1 + small() / 3) + small() / 10; }

 private:
  std::mt19937 rng_{20261225u};
};

// A state of one subsystem as exact rationals: each coordinate's sine and cosine on the unit
// circle (t = tan(q/2) rational), the coordinate itself where it appears bare, rates, accelerations.
exmap exact_state(const TrigBasis& basis, const std::vector<Coordinate>& coords, ExactDraws& draws) {
  exmap s;
  for (std::size_t i = 0; i < coords.size(); ++i) {
    const numeric t = draws.small();
    s[basis.s[i]] = 2 * t / (1 + t * t);
    s[basis.c[i]] = (1 - t * t) / (1 + t * t);
    s[coords[i].symbol] = draws.small();
    s[coords[i].rate] = draws.small();
    s[coords[i].acceleration] = draws.small();
  }
  return s;
}

// The regrouping of one subsystem's columns (see regressor.hpp).
class Regrouping {
 public:
  Regrouping(const Subsystem& sub, std::vector<StandardColumn> columns, const std::vector<ModelParameter>& parameters)
      : columns_(std::move(columns)) {
    for (const Coordinate& c : sub.coordinates) angles_.push_back(c.symbol);
    const TrigBasis basis = make_trig_basis(angles_);
    ExactDraws draws;
    for (const ModelParameter& p : parameters) at_random_[p.symbol] = draws.near(p.default_value);
    const std::size_t n = sub.coordinates.size();
    std::vector<std::vector<ex>> polynomial(n);  // entry i of each column, in s_k and c_k
    for (std::size_t i = 0; i < n; ++i)
      for (const StandardColumn& col : columns_) polynomial[i].push_back(trig_reduce(col.y[i], basis));
    const std::size_t states = n == 0 ? 0 : (columns_.size() + n - 1) / n + 3;
    for (std::size_t k = 0; k < states; ++k) {
      const exmap state = exact_state(basis, sub.coordinates, draws);
      for (std::size_t i = 0; i < n; ++i) {
        std::vector<ex> row;
        for (const ex& e : polynomial[i]) row.push_back(e.subs(state).expand());
        symbolic_rows_.push_back(row);
        std::vector<ex> numeric_row;
        for (const ex& e : row) numeric_row.push_back(e.subs(at_random_).expand());
        random_rows_.push_back(numeric_row);
      }
    }
    rows_ = symbolic_rows_.size();
  }

  // Each column in order: dropped when it vanishes, merged when earlier base columns give it.
  void run() {
    for (std::size_t j = 0; j < columns_.size(); ++j) {
      if (vanishes(j)) continue;
      std::vector<ex> beta;
      if (!base_.empty() && rank_of(with(base_, j)) == base_.size() && merge_coefficients(j, beta)) {
        for (std::size_t b = 0; b < base_.size(); ++b) theta_[b] += beta[b] * columns_[j].value;
        continue;
      }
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

  std::size_t rank_of(const std::vector<std::size_t>& cols) const { return sampled(random_rows_, cols).rank(); }

  bool vanishes(std::size_t j) const {
    for (const std::vector<ex>& row : random_rows_)
      if (!row[j].is_zero()) return false;
    for (const ex& e : columns_[j].y)
      if (!is_identically_zero(e, angles_)) return false;
    return true;
  }

  // y_j = sum beta_b y_base[b] for every state and geometry: the support of beta from the random
  // geometry, beta itself from as many sampled rows with the geometry symbolic, then checked on
  // the columns themselves. False when the check fails (the column is then kept).
  bool merge_coefficients(std::size_t j, std::vector<ex>& beta) const {
    const matrix at_random = solve_rows(random_rows_, base_, j);
    std::vector<std::size_t> support, support_index;
    for (std::size_t b = 0; b < base_.size(); ++b)
      if (!at_random(static_cast<unsigned>(b), 0).is_zero()) {
        support.push_back(base_[b]);
        support_index.push_back(b);
      }
    std::vector<std::size_t> rows;  // rows that determine beta on the support
    for (std::size_t i = 0; i < rows_ && rows.size() < support.size(); ++i) {
      rows.push_back(i);
      std::vector<std::vector<ex>> chosen;
      for (std::size_t r : rows) chosen.push_back(random_rows_[r]);
      if (sampled(chosen, support).rank() < rows.size()) rows.pop_back();
    }
    if (rows.size() < support.size()) return false;
    std::vector<std::vector<ex>> chosen;
    for (std::size_t r : rows) chosen.push_back(symbolic_rows_[r]);
    const matrix coefficients = solve_rows(chosen, support, j);
    beta.assign(base_.size(), 0);
    for (std::size_t k = 0; k < support.size(); ++k)
      beta[support_index[k]] = canonical(coefficients(static_cast<unsigned>(k), 0));
    for (std::size_t i = 0; i < columns_[j].y.size(); ++i) {
      ex residual = columns_[j].y[i];
      for (std::size_t k = 0; k < support.size(); ++k) residual -= beta[support_index[k]] * columns_[support[k]].y[i];
      if (!is_identically_zero(residual, angles_)) return false;
    }
    return true;
  }

  static matrix solve_rows(const std::vector<std::vector<ex>>& rows, const std::vector<std::size_t>& cols, std::size_t j) {
    matrix a(static_cast<unsigned>(rows.size()), static_cast<unsigned>(cols.size()));
    matrix rhs(static_cast<unsigned>(rows.size()), 1), vars(static_cast<unsigned>(cols.size()), 1);
    for (unsigned i = 0; i < a.rows(); ++i) {
      for (unsigned k = 0; k < a.cols(); ++k) a(i, k) = rows[i][cols[k]];
      rhs(i, 0) = rows[i][j];
    }
    for (unsigned k = 0; k < vars.rows(); ++k) vars(k, 0) = symbol("beta" + std::to_string(k));
    return a.solve(vars, rhs);
  }

  // Numerator and denominator multiplied out: one printed form in every run.
  static ex canonical(const ex& x) {
    const ex nd = GiNaC::numer_denom(GiNaC::normal(x));
    return nd.op(0).expand() / nd.op(1).expand();
  }

  std::vector<StandardColumn> columns_;
  std::vector<symbol> angles_;
  exmap at_random_;
  std::vector<std::vector<ex>> symbolic_rows_, random_rows_;  // sampled states x columns
  std::size_t rows_ = 0;
  std::vector<std::size_t> base_;
  std::vector<ex> theta_;
};

std::vector<StandardColumn> standard_columns(const Subsystem& sub, const SubsystemKinematics& kin,
                                             const matrix& gravity, bool planar) {
  std::vector<symbol> angles;
  for (const Coordinate& c : sub.coordinates) angles.push_back(c.symbol);
  std::vector<StandardColumn> columns;
  for (const RigidBody& b : sub.bodies) body_columns(columns, sub, kin, b, gravity, planar, angles);
  for (const PointMass& pm : sub.masses) mass_column(columns, sub, kin, pm, gravity, angles);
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
}

}  // namespace mechgen
