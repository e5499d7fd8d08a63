#include "fold_parameters.hpp"

namespace mechgen {

void fold_parameters(MechanismModel& model, const Description& d) {
  GiNaC::exmap values;
  for (const Parameter& p : d.parameters) values[p.symbol] = p.default_value;
  for (GiNaC::matrix* m : {&model.M, &model.v, &model.g, &model.phi, &model.A, &model.b, &model.C, &model.D,
                           &model.Q, &model.Mr, &model.vr, &model.gr, &model.points, &model.point_jacobian,
                           &model.point_bias})
    for (unsigned i = 0; i < m->rows(); ++i)
      for (unsigned j = 0; j < m->cols(); ++j) (*m)(i, j) = (*m)(i, j).subs(values);
}

}  // namespace mechgen
