// model_outputs.cpp — see model_outputs.hpp.
#include "model_outputs.hpp"

#include <stdexcept>
#include <string>

namespace mechgen {

const std::vector<ModelOutput>& model_outputs() {
  using MM = MechanismModel;
  using E = MechanismModel::Evaluation;
  static const std::vector<ModelOutput> outputs = {
      {"M", &MM::M, &E::M, BalanceRule::reduce},
      {"v", &MM::v, &E::v, BalanceRule::reduce},
      {"g", &MM::g, &E::g, BalanceRule::reduce},
      {"phi", &MM::phi, nullptr, BalanceRule::substitute},
      {"A", &MM::A, nullptr, BalanceRule::substitute},
      {"b", &MM::b, nullptr, BalanceRule::substitute},
      {"C", &MM::C, nullptr, BalanceRule::substitute},
      {"D", &MM::D, nullptr, BalanceRule::substitute},
      {"Q", &MM::Q, nullptr, BalanceRule::substitute},
      {"Mr", &MM::Mr, &E::Mr, BalanceRule::reduce_independent},
      {"vr", &MM::vr, &E::vr, BalanceRule::reduce_independent},
      {"gr", &MM::gr, &E::gr, BalanceRule::reduced_gravity},
      {"r", &MM::points, nullptr, BalanceRule::substitute},
      {"J", &MM::point_jacobian, nullptr, BalanceRule::substitute},
      {"c", &MM::point_bias, nullptr, BalanceRule::substitute},
  };
  return outputs;
}

const ModelOutput& model_output(std::string_view array) {
  for (const ModelOutput& o : model_outputs())
    if (o.array == array) return o;
  throw std::logic_error("no model output named '" + std::string(array) + "'");
}

}  // namespace mechgen
