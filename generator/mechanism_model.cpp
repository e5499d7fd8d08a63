#include "mechanism_model.hpp"

#include "diagnostic.hpp"

#include <map>

namespace mechgen {

using GiNaC::ex;
using GiNaC::matrix;

MechanismModel derive_mechanism(const Description& d) {
  MechanismModel m;
  m.description = &d;
  m.dimensions = d.planar ? 2 : 3;
  for (const Subsystem& s : d.subsystems) {
    m.subsystems.push_back(derive_subsystem(s, d.gravity, d.planar));
    for (const Coordinate& c : s.coordinates) m.coordinates.push_back(&c);
  }
  const unsigned nq = static_cast<unsigned>(m.coordinates.size());
  std::map<std::string, int> index;
  for (unsigned i = 0; i < nq; ++i) index[m.coordinates[i]->name] = static_cast<int>(i);

  // Stacked joint-space subsystems (block diagonal M).
  m.M = matrix(nq, nq);
  m.v = matrix(nq, 1);
  m.g = matrix(nq, 1);
  unsigned offset = 0;
  for (const SubsystemModel& s : m.subsystems) {
    const unsigned n = s.Mr.rows();
    for (unsigned i = 0; i < n; ++i) {
      m.v(offset + i, 0) = s.vr(i, 0);
      m.g(offset + i, 0) = s.gr(i, 0);
      for (unsigned j = 0; j < n; ++j) m.M(offset + i, offset + j) = s.Mr(i, j);
    }
    offset += n;
  }

  // Independent coordinates. Without couplings every coordinate is independent.
  if (d.independent.empty()) {
    for (unsigned i = 0; i < nq; ++i) m.independent.push_back(static_cast<int>(i));
  } else {
    for (const std::string& name : d.independent) m.independent.push_back(index.at(name));
  }
  const unsigned ni = static_cast<unsigned>(m.independent.size());
  const unsigned nc = 0;  // couplings come with closed chains
  if (ni + nc != nq) {
    throw DescriptionError(d.mark, "the independent coordinates (" + std::to_string(ni) +
                                       ") and constraints (" + std::to_string(nc) +
                                       ") do not determine the posture of " + std::to_string(nq) +
                                       " coordinates");
  }
  m.phi = matrix(nc, 1);
  m.A = matrix(nc, nq);
  m.b = matrix(nc, 1);
  m.C = matrix(nq, ni);
  for (unsigned j = 0; j < ni; ++j) m.C(m.independent[j], j) = 1;
  m.D = matrix(nq, 1);

  // Actuation: E selects the coordinate each actuator drives; Q = C^T E.
  matrix E(nq, static_cast<unsigned>(d.actuators.size()));
  for (unsigned a = 0; a < d.actuators.size(); ++a) {
    const int qi = index.at(d.actuators[a].coordinate);
    m.actuator_coordinate.push_back(qi);
    E(qi, a) = 1;
  }
  const matrix CT = m.C.transpose();
  m.Q = CT.mul(E);
  m.Mr = CT.mul(m.M).mul(m.C);
  m.vr = CT.mul(m.M.mul(m.D).add(m.v));
  m.gr = CT.mul(m.g);

  // Named points; qualified by subsystem when a name repeats.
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
  m.points = matrix(static_cast<unsigned>(rows.size()), m.dimensions);
  for (unsigned i = 0; i < rows.size(); ++i)
    for (unsigned j = 0; j < m.dimensions; ++j) m.points(i, j) = rows[i](j, 0);
  return m;
}

}  // namespace mechgen
