// fold_parameters.hpp — every parameter replaced by its value from the description, so that the
// emitted kernels compute with numbers: parameter products are folded at generation time, once,
// instead of in every call (mechgen --fold-parameters). The kernels then ignore Params; the
// runtime refuses to change such a model's parameters.
#pragma once

#include "mechanism_model.hpp"

namespace mechgen {

void fold_parameters(MechanismModel& model);

}  // namespace mechgen
