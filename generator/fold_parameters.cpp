#include "fold_parameters.hpp"

#include "shared_expressions.hpp"

namespace mechgen {

void fold_parameters(MechanismModel& model, const Description& d) {
  GiNaC::exmap values;
  for (const Parameter& p : d.parameters) values[p.symbol] = p.default_value;
  for (GiNaC::matrix* m : {&model.M, &model.v, &model.g, &model.phi, &model.A, &model.b, &model.C, &model.D,
                           &model.Q, &model.Mr, &model.vr, &model.gr, &model.points, &model.point_jacobian,
                           &model.point_bias, &model.evaluation.M, &model.evaluation.v, &model.evaluation.g,
                           &model.evaluation.Mr, &model.evaluation.vr, &model.evaluation.gr})
    for (unsigned i = 0; i < m->rows(); ++i)
      for (unsigned j = 0; j < m->cols(); ++j) (*m)(i, j) = substitute_shared((*m)(i, j), values);
}

}  // namespace mechgen
