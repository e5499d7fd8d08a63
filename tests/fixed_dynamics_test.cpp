// fixed_dynamics_test — the compile-time path (runtime/fixed_dynamics.hpp) and the kernels
// generated with --fold-parameters give the accelerations of the Model path (dynamics.hpp), at
// random states: 1e-12 relative (the same kernels' arithmetic in another order; rounding only).
// The folded model refuses parameter changes it would ignore.
#include "runtime/assembly.hpp"
#include "runtime/dynamics.hpp"
#include "runtime/fixed_dynamics.hpp"
#include "runtime/model.hpp"
#include "runtime/registry.hpp"

#include "five_bar.hpp"
#include "five_bar_folded.hpp"
#include "rr.hpp"
#include "rr_folded.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <stdexcept>
#include <string>

namespace {

using Eigen::VectorXd;

// Random consistent states of a model: q# drawn in [lo, hi], the rest assembled from the
// description's guess, rates through C; efforts in [-3, 3].
struct State {
  VectorXd q, qd, u;
};

std::vector<State> states(const mechgen::runtime::Model& m, double lo, double hi, int count) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coordinate(lo, hi), rate(-1, 1), torque(-3, 3);
  mechgen::runtime::AssemblyWorkspace aws(m);
  const auto n = static_cast<std::size_t>(m.n_coordinates());
  const auto held = std::make_unique<bool[]>(n);  // the independent coordinates
  for (int i : m.independent_indices()) held[static_cast<std::size_t>(i)] = true;
  std::vector<State> out;
  // Bounded: an assembly that always fails ends the test with a message instead of hanging it.
  const int attempts = 10 * count;
  for (int attempt = 0; static_cast<int>(out.size()) < count; ++attempt) {
    if (attempt == attempts)
      throw std::runtime_error(std::string(m.name()) + ": " + std::to_string(out.size()) + " of " +
                               std::to_string(count) + " random states assembled in " + std::to_string(attempts) +
                               " attempts");
    State s{VectorXd(m.n_coordinates()), VectorXd(m.n_coordinates()), VectorXd(m.n_actuators())};
    for (int k = 0; k < m.n_coordinates(); ++k) s.q(k) = m.assembly_guess()[static_cast<std::size_t>(k)];
    for (int i : m.independent_indices()) s.q(i) = coordinate(rng);
    if (m.n_constraints() > 0 &&
        !mechgen::runtime::assemble(m, aws, s.q, std::span<const bool>(held.get(), n)).ok)
      continue;
    mechgen::runtime::RowMatrix C(m.n_coordinates(), m.n_independent());
    m.complement(s.q.data(), C.data());
    VectorXd rates(m.n_independent());
    for (int i = 0; i < m.n_independent(); ++i) rates(i) = rate(rng);
    s.qd = C * rates;
    for (int a = 0; a < m.n_actuators(); ++a) s.u(a) = torque(rng);
    out.push_back(s);
  }
  return out;
}

template <class K>
void expect_same_accelerations(const char* name, double lo, double hi) {
  const auto model = mechgen::runtime::make_model(name);
  mechgen::runtime::Workspace ws(*model);
  const typename K::Params P{};
  for (const State& s : states(*model, lo, hi, 40)) {
    VectorXd expected(model->n_coordinates()), actual(model->n_coordinates());
    ASSERT_TRUE(mechgen::runtime::forward_dynamics(*model, ws, s.q, s.qd, s.u, expected));
    ASSERT_TRUE(mechgen::runtime::FixedDynamics<K>::forward(P, s.q.data(), s.qd.data(), s.u.data(), actual.data()));
    const double scale = std::max(1.0, expected.cwiseAbs().maxCoeff());
    EXPECT_LE((actual - expected).cwiseAbs().maxCoeff(), 1e-12 * scale) << K::mechanism_name << " at q = "
                                                                        << s.q.transpose();
  }
}

TEST(FixedDynamics, SerialArmMatchesTheModelPath) { expect_same_accelerations<mechgen::rr::Kernels>("rr", -3, 3); }

TEST(FixedDynamics, FoldedSerialArmMatchesTheModelPath) {
  expect_same_accelerations<mechgen::rr_folded::Kernels>("rr", -3, 3);
}

TEST(FixedDynamics, ClosedChainMatchesTheModelPath) {
  expect_same_accelerations<mechgen::five_bar::Kernels>("five_bar", 0.12, 0.25);
}

TEST(FixedDynamics, FoldedClosedChainMatchesTheModelPath) {
  expect_same_accelerations<mechgen::five_bar_folded::Kernels>("five_bar", 0.12, 0.25);
}

TEST(FoldedParameters, KernelsSayTheyAreFoldedAndTheModelRefusesChanges) {
  static_assert(mechgen::rr_folded::parameters_folded && !mechgen::rr::parameters_folded);
  mechgen::runtime::GeneratedModel<mechgen::rr_folded::Kernels> folded;
  const int m2 = folded.parameter_index("m2");
  EXPECT_NO_THROW(folded.set_parameter(m2, folded.default_parameter(m2)));  // the folded value
  EXPECT_THROW(folded.set_parameter(m2, 3.0), std::logic_error);
}

}  // namespace
