#include "mechanism_model.hpp"

#include "diagnostic.hpp"
#include "kinematics.hpp"
#include "recursive_dynamics.hpp"
#include "trig.hpp"

#include <algorithm>
#include <map>
#include <optional>

namespace mechgen {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

// x as n/d, both multiplied out, cancelled, with d's integer content divided out and d positive at
// `sample` (the description's defaults and assembly guess): the same expression in every run.
ex canonical_fraction(const ex& x, const GiNaC::exmap& sample) {
  const ex nd = GiNaC::numer_denom(x);
  const ex n = nd.op(0).expand(), d = nd.op(1).expand();
  GiNaC::numeric c = d.integer_content();
  const ex at = GiNaC::evalf(d.subs(sample));
  if (GiNaC::is_a<GiNaC::numeric>(at) && GiNaC::ex_to<GiNaC::numeric>(at).is_real() &&
      GiNaC::ex_to<GiNaC::numeric>(at).is_negative())
    c = -c;
  if (c.is_zero()) return x;
  return (n / c).expand() / (d / c).expand();
}

// Rows and columns of one connected component of a matrix's sparsity, each in increasing order.
struct DependentBlock {
  std::vector<unsigned> rows, columns;
};

// The components in the order of their first row: rows joined through the columns they share.
std::vector<DependentBlock> dependent_blocks(const matrix& a) {
  const unsigned nr = a.rows(), nc = a.cols();
  std::vector<int> row_block(nr, -1), column_block(nc, -1);
  std::vector<DependentBlock> blocks;
  for (unsigned start = 0; start < nr; ++start) {
    if (row_block[start] >= 0) continue;
    const int id = static_cast<int>(blocks.size());
    blocks.emplace_back();
    std::vector<unsigned> pending{start};
    row_block[start] = id;
    while (!pending.empty()) {
      const unsigned i = pending.back();
      pending.pop_back();
      for (unsigned j = 0; j < nc; ++j) {
        if (a(i, j).is_zero() || column_block[j] >= 0) continue;
        column_block[j] = id;
        for (unsigned k = 0; k < nr; ++k)
          if (row_block[k] < 0 && !a(k, j).is_zero()) {
            row_block[k] = id;
            pending.push_back(k);
          }
      }
    }
  }
  for (unsigned i = 0; i < nr; ++i) blocks[static_cast<std::size_t>(row_block[i])].rows.push_back(i);
  // A column no row involves belongs to no block (A° is then singular: the caller counts them).
  for (unsigned j = 0; j < nc; ++j)
    if (column_block[j] >= 0) blocks[static_cast<std::size_t>(column_block[j])].columns.push_back(j);
  return blocks;
}

// ---- the steps of derive_mechanism, in order --------------------------------------------

// The subsystems' joint-space models stacked (block-diagonal M), expanded and for evaluation.
void stack_subsystems(MechanismModel& m, const Description& d) {
  for (const Subsystem& s : d.subsystems) m.subsystems.push_back(derive_subsystem(s, d.gravity, d.planar));
  const unsigned nq = static_cast<unsigned>(m.coordinates.size());
  MechanismModel::Evaluation& e = m.evaluation;
  for (matrix* x : {&m.M, &e.M}) *x = matrix(nq, nq);
  for (matrix* x : {&m.v, &m.g, &e.v, &e.g}) *x = matrix(nq, 1);
  unsigned offset = 0;
  for (std::size_t si = 0; si < m.subsystems.size(); ++si) {
    const SubsystemModel& s = m.subsystems[si];
    const std::optional<RecursiveDynamics> r = recursive_dynamics(d.subsystems[si], d.gravity, m.dimensions);
    const unsigned n = s.Mr.rows();
    for (unsigned i = 0; i < n; ++i) {
      m.v(offset + i, 0) = s.vr(i, 0);
      m.g(offset + i, 0) = s.gr(i, 0);
      e.v(offset + i, 0) = r ? r->v(i, 0) : s.vr(i, 0);
      // The recursion computes gravity's forces; the subsystem's springs are added to them.
      const ex spring_force = s.Ep_springs.diff(d.subsystems[si].coordinates[i].symbol);
      e.g(offset + i, 0) = r ? r->g(i, 0) + spring_force : s.gr(i, 0);
      for (unsigned j = 0; j < n; ++j) {
        m.M(offset + i, offset + j) = s.Mr(i, j);
        e.M(offset + i, offset + j) = r ? r->M(i, j) : s.Mr(i, j);
      }
    }
    offset += n;
  }
}

// Every point of every subsystem, by its qualified name "subsystem.point".
std::map<std::string, matrix> point_positions(const MechanismModel& m, const Description& d) {
  std::map<std::string, matrix> out;
  for (std::size_t si = 0; si < d.subsystems.size(); ++si)
    for (std::size_t pi = 0; pi < d.subsystems[si].points.size(); ++pi)
      out[d.subsystems[si].name + "." + d.subsystems[si].points[pi].name] = m.subsystems[si].points[pi];
  return out;
}

// Forces between subsystems: their energies (Ep_between) and their generalised forces dEp/dq,
// added to g and to its evaluation form.
void forces_between(MechanismModel& m, const Description& d) {
  const std::map<std::string, matrix> position = point_positions(m, d);
  auto point = [&](const std::string& name) { return position.at(name); };
  std::vector<GiNaC::symbol> angles;
  for (const ModelCoordinate& c : m.coordinates) angles.push_back(c.symbol);
  auto add = [&](const Forces& one) {
    const ex energy = spring_energy(one, point, angles);
    m.Ep_between.push_back(energy);
    for (unsigned k = 0; k < m.coordinates.size(); ++k) {
      const ex force = linearize_trig(energy.diff(m.coordinates[k].symbol), angles);
      m.g(k, 0) += force;
      m.evaluation.g(k, 0) += force;
    }
  };
  for (const Spring& s : d.forces.springs) add(Forces{{s}, {}});
  for (const TorsionSpring& t : d.forces.torsion_springs) add(Forces{{}, {t}});
}

// The rows of phi (docs/method.md §1.6): each coupling equates two points (one row per dimension),
// each distance fixes one, then the free-form expressions.
std::vector<ConstraintRow> constraint_rows(const MechanismModel& m, const Description& d) {
  // Every point named exists: the loader refuses a coupling or a distance to an unknown point.
  const std::map<std::string, matrix> position = point_positions(m, d);
  auto point = [&](const std::string& name) -> const matrix& { return position.at(name); };
  using Origin = ConstraintRow::Origin;
  std::vector<ConstraintRow> rows;
  for (std::size_t i = 0; i < d.couplings.size(); ++i) {
    const Coupling& c = d.couplings[i];
    const matrix& ra = point(c.point_a);
    const matrix& rb = point(c.point_b);
    for (unsigned k = 0; k < m.dimensions; ++k)
      rows.push_back({ra(k, 0) - rb(k, 0), c.point_a + " = " + c.point_b + " (" + "xyz"[k] + ")", c.mark,
                      Origin::coupling, i, k, c.point_a, c.point_b});
  }
  for (std::size_t i = 0; i < d.distances.size(); ++i) {
    const Distance& c = d.distances[i];
    const matrix ab = point(c.point_a).sub(point(c.point_b));
    ex squared = 0;
    for (unsigned k = 0; k < m.dimensions; ++k) squared += ab(k, 0) * ab(k, 0);
    rows.push_back({squared - c.length.value * c.length.value, "|" + c.point_a + " - " + c.point_b + "| = length",
                    c.mark, Origin::distance, i, 0, c.point_a, c.point_b});
  }
  for (std::size_t i = 0; i < d.constraints.size(); ++i)
    rows.push_back({d.constraints[i].value,
                    "constraint " + std::to_string(i + 1) + " (line " + std::to_string(d.constraints[i].mark.line) + ")",
                    d.constraints[i].mark, Origin::expression, i, 0, "", ""});
  return rows;
}

std::string count(unsigned n, const std::string& what) { return std::to_string(n) + " " + what + (n == 1 ? "" : "s"); }

// As many independent coordinates as the constraints leave free, or a positioned error.
void check_independent_count(const MechanismModel& m, const Description& d) {
  const unsigned nq = static_cast<unsigned>(m.coordinates.size());
  const unsigned nc = static_cast<unsigned>(m.constraints.size());
  const unsigned ni = static_cast<unsigned>(m.independent.size());
  if (nc > 0 && nc >= nq)  // point at the first equation too many (or, with as many as coordinates, the last)
    throw DescriptionError(m.constraints[std::min(nc - 1, nq)].mark,
                           count(nc, "constraint equation") + " for " + count(nq, "coordinate") +
                               ": the constraints leave no coordinate independent");
  if (ni + nc == nq) return;
  const std::string need = "the " + count(nc, "constraint equation") + (nc == 1 ? " leaves " : " leave ") +
                           std::to_string(nq - nc) + " of the " + count(nq, "coordinate") + " free";
  if (d.independent_mark.line > 0)
    throw DescriptionError(d.independent_mark, "independent lists " + count(ni, "coordinate") + ", but " + need +
                                                   ": list " + std::to_string(nq - nc) + " independent coordinate" +
                                                   (nq - nc == 1 ? "" : "s"));
  throw DescriptionError(m.constraints.front().mark,
                         need + ": list " + std::to_string(nq - nc) + " of them in independent");
}

// phi, A = dphi/dq and b = A' q' (so that A q'' + b = 0).
void constraint_matrices(MechanismModel& m) {
  const unsigned nq = static_cast<unsigned>(m.coordinates.size());
  const unsigned nc = static_cast<unsigned>(m.constraints.size());
  m.phi = matrix(nc, 1);
  m.A = matrix(nc, nq);
  m.b = matrix(nc, 1);
  for (unsigned i = 0; i < nc; ++i) {
    const ex& phi = m.constraints[i].equation;
    m.phi(i, 0) = phi;
    ex A_qd = 0;
    for (unsigned k = 0; k < nq; ++k) {
      m.A(i, k) = phi.diff(m.coordinates[k].symbol);
      A_qd += m.A(i, k) * m.coordinates[k].rate;
    }
    ex b = 0;
    for (unsigned k = 0; k < nq; ++k) b += A_qd.diff(m.coordinates[k].symbol) * m.coordinates[k].rate;
    m.b(i, 0) = b.expand();
  }
}

// Values of the parameters, coordinates and rates at which a fraction's sign is fixed.
GiNaC::exmap sample_point(const MechanismModel& m) {
  GiNaC::exmap sample;
  for (const ModelParameter& p : m.parameters) sample[p.symbol] = p.default_value;
  for (unsigned k = 0; k < m.coordinates.size(); ++k) {
    const ModelCoordinate& c = m.coordinates[k];
    sample[c.symbol] = c.assembly_guess ? *c.assembly_guess : ex(GiNaC::numeric(k + 1, 7));
    sample[c.rate] = GiNaC::numeric(k + 2, 5);
  }
  return sample;
}

std::string coordinate_list(const MechanismModel& m, const std::vector<int>& indices) {
  std::string text;
  for (int k : indices) text += (text.empty() ? "" : ", ") + m.coordinates[static_cast<std::size_t>(k)].name;
  return "[" + text + "]";
}

// C = [I; -A°^-1 A#] and D = [0; -A°^-1 b] (rows in coordinate order), from the dependent block
// A° of A. Symbolic: the inverse of A° is a rational expression (for the five-bar, the inverse
// leg Jacobians of docs/method.md §4.2).
void orthogonal_complement(MechanismModel& m, const Description& d) {
  const unsigned nq = static_cast<unsigned>(m.coordinates.size());
  const unsigned nc = static_cast<unsigned>(m.constraints.size());
  const unsigned ni = static_cast<unsigned>(m.independent.size());
  std::vector<int> dependent;
  for (unsigned k = 0; k < nq; ++k)
    if (std::find(m.independent.begin(), m.independent.end(), static_cast<int>(k)) == m.independent.end())
      dependent.push_back(static_cast<int>(k));
  m.C = matrix(nq, ni);
  m.D = matrix(nq, 1);
  for (unsigned j = 0; j < ni; ++j) m.C(m.independent[j], j) = 1;
  if (nc == 0) return;
  matrix A_dep(nc, nc), A_ind(nc, ni);
  for (unsigned i = 0; i < nc; ++i) {
    for (unsigned j = 0; j < nc; ++j) A_dep(i, j) = m.A(i, dependent[j]);
    for (unsigned j = 0; j < ni; ++j) A_ind(i, j) = m.A(i, m.independent[j]);
  }
  auto singular = [&]() {
    return DescriptionError(d.independent_mark.line > 0 ? d.independent_mark : m.constraints.front().mark,
                            "the constraints do not determine the dependent coordinates " +
                                coordinate_list(m, dependent) + " from the independent ones " +
                                coordinate_list(m, m.independent) + ": their Jacobian with respect to " +
                                coordinate_list(m, dependent) + " is singular; choose other independent coordinates");
  };
  // A° block by block: the connected components of its sparsity (constraints and the dependent
  // coordinates they involve) are separate loops, each solved on its own. A symbolic inverse
  // grows fast with its size, and a mechanism of several loops (the Delta's legs, rods as
  // bodies) would otherwise invert them all as one matrix.
  matrix C_dep(nc, ni), D_dep(nc, 1);
  const std::vector<DependentBlock> blocks = dependent_blocks(A_dep);
  std::size_t covered = 0;
  for (const DependentBlock& block : blocks) covered += block.columns.size();
  if (covered != nc) throw singular();  // a dependent coordinate no constraint involves
  for (const DependentBlock& block : blocks) {
    if (block.rows.size() != block.columns.size()) throw singular();
    const unsigned n = static_cast<unsigned>(block.rows.size());
    matrix sub(n, n), sub_ind(n, ni), sub_b(n, 1);
    for (unsigned i = 0; i < n; ++i) {
      for (unsigned j = 0; j < n; ++j) sub(i, j) = A_dep(block.rows[i], block.columns[j]);
      for (unsigned j = 0; j < ni; ++j) sub_ind(i, j) = A_ind(block.rows[i], j);
      sub_b(i, 0) = m.b(block.rows[i], 0);
    }
    if (GiNaC::normal(sub.determinant()).is_zero()) throw singular();
    const matrix sub_inv = sub.inverse();
    const matrix C_block = sub_inv.mul(sub_ind).mul_scalar(-1);
    const matrix D_block = sub_inv.mul(sub_b).mul_scalar(-1);
    for (unsigned i = 0; i < n; ++i) {
      for (unsigned j = 0; j < ni; ++j) C_dep(block.columns[i], j) = C_block(i, j);
      D_dep(block.columns[i], 0) = D_block(i, 0);
    }
  }
  // Planar: GiNaC's normal form (the committed planar kernels and reports are made from it).
  // Spatial: one canonical fraction, since normal() of the same entry factors it differently
  // from run to run (a Delta's l_a (R sin - ...) or R l_a sin - ...) and reports print forms.
  const GiNaC::exmap sample = sample_point(m);
  auto simplified = [&](const ex& x) { return d.planar ? GiNaC::normal(x) : canonical_fraction(x, sample); };
  for (unsigned i = 0; i < nc; ++i) {
    for (unsigned j = 0; j < ni; ++j) m.C(dependent[i], j) = simplified(C_dep(i, j));
    m.D(dependent[i], 0) = simplified(D_dep(i, 0));
  }
}

// Actuation Q = C^T E (E selects the coordinate each actuator drives) and the reduced model.
void reduce(MechanismModel& m) {
  const unsigned nq = static_cast<unsigned>(m.coordinates.size());
  matrix E(nq, static_cast<unsigned>(m.actuators.size()));
  for (unsigned a = 0; a < m.actuators.size(); ++a) E(static_cast<unsigned>(m.actuators[a].coordinate), a) = 1;
  const matrix CT = m.C.transpose();
  MechanismModel::Evaluation& e = m.evaluation;
  m.Q = CT.mul(E);
  m.Mr = CT.mul(m.M).mul(m.C);
  m.vr = CT.mul(m.M.mul(m.D).add(m.v));
  m.gr = CT.mul(m.g);
  e.Mr = CT.mul(e.M).mul(m.C);
  e.vr = CT.mul(e.M.mul(m.D).add(e.v));
  e.gr = CT.mul(e.g);
}

// Named points (qualified by subsystem when a name repeats), their Jacobian J and bias c.
void named_points(MechanismModel& m, const Description& d) {
  std::map<std::string, int> name_count;
  for (const Subsystem& s : d.subsystems)
    for (const Point& p : s.points) ++name_count[p.name];
  std::vector<matrix> rows;
  for (std::size_t si = 0; si < d.subsystems.size(); ++si) {
    const Subsystem& s = d.subsystems[si];
    for (std::size_t pi = 0; pi < s.points.size(); ++pi) {
      const std::string& name = s.points[pi].name;
      m.point_names.push_back(name_count[name] > 1 ? s.name + "." + name : name);
      rows.push_back(m.subsystems[si].points[pi]);
    }
  }
  const unsigned nq = static_cast<unsigned>(m.coordinates.size());
  m.points = matrix(static_cast<unsigned>(rows.size()), m.dimensions);
  for (unsigned i = 0; i < rows.size(); ++i)
    for (unsigned j = 0; j < m.dimensions; ++j) m.points(i, j) = rows[i](j, 0);
  const unsigned np = static_cast<unsigned>(rows.size()) * m.dimensions;
  m.point_jacobian = matrix(np, nq);
  m.point_bias = matrix(np, 1);
  for (unsigned r = 0; r < np; ++r) {
    const ex position = m.points(r / m.dimensions, r % m.dimensions);
    ex velocity = 0;
    for (unsigned k = 0; k < nq; ++k) {
      m.point_jacobian(r, k) = position.diff(m.coordinates[k].symbol);
      velocity += m.point_jacobian(r, k) * m.coordinates[k].rate;
    }
    ex bias = 0;
    for (unsigned k = 0; k < nq; ++k) bias += velocity.diff(m.coordinates[k].symbol) * m.coordinates[k].rate;
    m.point_bias(r, 0) = bias;
  }
}

// What the model keeps of the description (model_values.hpp).
void copy_description(MechanismModel& m, const Description& d) {
  m.name = d.name;
  m.summary = d.summary;
  m.gravity = column(d.gravity);
  m.dimensions = d.planar ? 2 : 3;
  m.parameters = model_parameters(d);
  m.coordinates = model_coordinates(d);
  m.actuators = model_actuators(d, m.coordinates);
  m.balance = d.balance;
}

}  // namespace

MechanismModel derive_mechanism(const Description& d) {
  MechanismModel m;
  copy_description(m, d);
  stack_subsystems(m, d);
  forces_between(m, d);
  std::map<std::string, int> index;
  for (unsigned i = 0; i < m.coordinates.size(); ++i) index[m.coordinates[i].name] = static_cast<int>(i);
  // Without constraints every coordinate is independent.
  if (d.independent.empty())
    for (unsigned i = 0; i < m.coordinates.size(); ++i) m.independent.push_back(static_cast<int>(i));
  for (const std::string& name : d.independent) m.independent.push_back(index.at(name));
  m.constraints = constraint_rows(m, d);
  check_independent_count(m, d);
  constraint_matrices(m);
  orthogonal_complement(m, d);
  reduce(m);
  named_points(m, d);
  return m;
}

}  // namespace mechgen
