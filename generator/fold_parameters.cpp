#include "fold_parameters.hpp"

#include "model_outputs.hpp"
#include "shared_expressions.hpp"

namespace mechgen {

void fold_parameters(MechanismModel& model) {
  GiNaC::exmap values;
  for (const ModelParameter& p : model.parameters) values[p.symbol] = p.default_value;
  auto fold = [&](GiNaC::matrix& m) {
    for (unsigned i = 0; i < m.rows(); ++i)
      for (unsigned j = 0; j < m.cols(); ++j) m(i, j) = substitute_shared(m(i, j), values);
  };
  for (const ModelOutput& o : model_outputs()) {
    if (!derived(o, model)) continue;
    fold(model.*o.exact);
    if (o.nested) fold(model.evaluation.*o.nested);
  }
}

}  // namespace mechgen
