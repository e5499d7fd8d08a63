// regressor_test — the regressor in base parameters (docs/method.md §9) through the generated kernels
// of every built-in mechanism:
//   * exactness: Y(q, q', q#'') theta_b(P) equals the inverse dynamics M# q#'' + v# + g# less the
//     springs' part of g# (springs are not inertial: their force is no column of Y) at assembled
//     random states, at the default parameters and at parameters moved by up to 5 %, to 1e-12
//     relative to the largest term (both sides evaluate exactly equal expressions, by different
//     derivations: only rounding, ~1e-16 per operation over a few hundred, separates them);
//   * minimality: the numeric rank of Y stacked over 24 random states is the number of base
//     parameters (columns scaled to unit norm; a singular value counts above 1e-9 of the largest,
//     far above the rounding of the scaled columns and far below the smallest one found). The
//     regrouping is per subsystem (docs/method.md §9): on an open chain theta_b is minimal; on a
//     closed chain the relations the loops create are not merged yet, so its rank is at most the
//     count, and the test prints both.
#include "posture_support.hpp"
#include "runtime/model.hpp"

#include "delta.hpp"
#include "delta_balanced.hpp"
#include "delta_rods.hpp"
#include "five_bar.hpp"
#include "five_bar_balanced.hpp"
#include "five_bar_counter_masses.hpp"
#include "five_bar_folded.hpp"
#include "five_bar_springs.hpp"
#include "five_bar_springs_free.hpp"
#include "point_mass.hpp"
#include "rr.hpp"
#include "rr_balanced.hpp"
#include "rr_folded.hpp"
#include "rr_masses.hpp"
#include "spatial_arm.hpp"
#include "spring_arm.hpp"
#include "spring_arm_balanced.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <random>
#include <type_traits>
#include <vector>

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// One state on the motion: assembled q, q' = C q#', and q#''.
struct State {
  VectorXd q, qd, qdd;
};

template <class K>
std::vector<State> states(const mechgen::runtime::Model& model, const typename K::Params& P, int count) {
  constexpr int n = K::n_coordinates, ni = K::n_independent;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uniform(-1, 1);
  std::vector<State> out;
  for (const VectorXd& q : mechgen::check::postures<K>(model, count, 5)) {
    RowMatrix C(n, ni);
    K::complement(P, q.data(), C.data());
    VectorXd qd_independent(ni), qdd(ni);
    for (int i = 0; i < ni; ++i) {
      qd_independent(i) = uniform(rng);
      qdd(i) = 2 * uniform(rng);
    }
    out.push_back({q, C * qd_independent, qdd});
  }
  return out;
}

template <class K>
RowMatrix regressor_at(const typename K::Params& P, const State& s) {
  RowMatrix Y(K::n_independent, K::n_base_parameters);
  K::regressor(P, s.q.data(), s.qd.data(), s.qdd.data(), Y.data());
  return Y;
}

// The springs' part of g#(q): g# with gravity off, the parameter g at 0 (every built-in description
// writes its gravity with g; the springs' energy does not depend on it). Folded kernel sets ignore
// their parameters; theirs (rr's and the five-bar's) have no springs.
template <class K>
VectorXd springs_part(const typename K::Params& P, const VectorXd& q) {
  VectorXd part = VectorXd::Zero(K::n_independent);
  if constexpr (K::parameters_folded) return part;
  const auto g = std::find(K::parameter_names.begin(), K::parameter_names.end(), "g");
  if (g == K::parameter_names.end()) {
    ADD_FAILURE() << K::mechanism_name << ": no parameter g to turn gravity off";
    return part;
  }
  typename K::Params weightless = P;
  K::set_parameter(weightless, static_cast<int>(g - K::parameter_names.begin()), 0.0);
  K::reduced_gravity(weightless, q.data(), part.data());
  return part;
}

// Whether a mechanism is held by springs: their part of g# must then be non-zero (the comparison
// below does subtract something) and is zero otherwise.
enum class Springs { none, held };

// P, a parameter set of K, as one of Plant: the same description generated with --no-balance
// (the same parameters, in the same order).
template <class K, class Plant>
typename Plant::Params as_plant(const typename K::Params& P) {
  if constexpr (std::is_same_v<K, Plant>) {
    return P;
  } else {
    static_assert(K::parameter_names == Plant::parameter_names, "the plant of another description");
    typename Plant::Params plant;
    for (int i = 0; i < K::n_parameters; ++i) Plant::set_parameter(plant, i, K::get_parameter(P, i));
    return plant;
  }
}

// Y theta_b against the inverse dynamics of Plant with K's parameters. A mechanism balanced by
// springs has g# = 0 exactly (gravity's part and the springs' cancel): its regressor, whose
// gravity columns are gravity's alone, is compared with its plant's M# q#'' + v# + g# less the
// springs' part.
template <class K, class Plant>
void expect_inverse_dynamics(const typename K::Params& P, Springs springs) {
  constexpr int ni = K::n_independent, nb = K::n_base_parameters;
  const mechgen::runtime::GeneratedModel<K> model(P);
  const typename Plant::Params plant = as_plant<K, Plant>(P);
  VectorXd theta(nb);
  K::base_parameters(P, theta.data());
  for (const State& s : states<K>(model, P, 6)) {
    RowMatrix Mr(ni, ni);
    VectorXd vr(ni), gr(ni);
    Plant::reduced_model(plant, s.q.data(), s.qd.data(), Mr.data(), vr.data(), gr.data());
    const VectorXd inertial = Mr * s.qdd;
    const VectorXd spring = springs_part<Plant>(plant, s.q);
    if (springs == Springs::held)
      EXPECT_GT(spring.norm(), 0.0) << "the springs do nothing";
    else
      EXPECT_EQ(spring.norm(), 0.0) << "a mechanism without springs has a springs' part";
    const VectorXd tau = inertial + vr + gr - spring;
    const RowMatrix Y = regressor_at<K>(P, s);
    double scale = 0;
    for (int i = 0; i < ni; ++i) {
      scale = std::max({scale, std::abs(inertial(i)), std::abs(vr(i)), std::abs(gr(i)), std::abs(spring(i))});
      for (int j = 0; j < nb; ++j) scale = std::max(scale, std::abs(Y(i, j) * theta(j)));
    }
    const VectorXd Ytheta = Y * theta;
    for (int i = 0; i < ni; ++i) EXPECT_NEAR(Ytheta(i), tau(i), 1e-12 * scale) << "row " << i;
  }
}

// The default parameters moved by up to 5 % each (balanced kernels put their closed forms in).
template <class K>
typename K::Params moved_parameters() {
  typename K::Params P;
  if (K::parameters_folded) return P;
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> factor(0.95, 1.05);
  for (int i = 0; i < K::n_parameters; ++i) K::set_parameter(P, i, K::get_parameter(P, i) * factor(rng));
  K::balance(P);
  return P;
}

template <class K>
int stacked_rank() {
  constexpr int ni = K::n_independent, nb = K::n_base_parameters;
  const typename K::Params P;
  const mechgen::runtime::GeneratedModel<K> model(P);
  const std::vector<State> all = states<K>(model, P, 24);
  MatrixXd stacked(static_cast<Eigen::Index>(all.size()) * ni, nb);
  for (std::size_t k = 0; k < all.size(); ++k)
    stacked.middleRows(static_cast<Eigen::Index>(k) * ni, ni) = regressor_at<K>(P, all[k]);
  for (int j = 0; j < nb; ++j) {
    const double norm = stacked.col(j).norm();
    EXPECT_GT(norm, 0) << "column " << K::base_parameter_names[static_cast<std::size_t>(j)] << " vanishes";
    if (norm > 0) stacked.col(j) /= norm;
  }
  const Eigen::JacobiSVD<MatrixXd> svd(stacked);
  const VectorXd sigma = svd.singularValues();
  int rank = 0;
  for (Eigen::Index i = 0; i < sigma.size(); ++i) rank += sigma(i) > 1e-9 * sigma(0) ? 1 : 0;
  return rank;
}

template <class K, class Plant = K>
void check_regressor(Springs springs = Springs::none) {
  static_assert(K::has_regressor, "the built-in kernel sets are generated with --regressor");
  expect_inverse_dynamics<K, Plant>(typename K::Params{}, springs);
  expect_inverse_dynamics<K, Plant>(moved_parameters<K>(), springs);
  const int rank = stacked_rank<K>();
  std::printf("%s: %d base parameters, stacked rank %d\n", K::mechanism_name.data(), K::n_base_parameters, rank);
  if (K::n_constraints == 0)
    EXPECT_EQ(rank, K::n_base_parameters) << "the base parameters of an open chain are not minimal";
  else
    EXPECT_LE(rank, K::n_base_parameters);
}

TEST(Regressor, Delta) { check_regressor<mechgen::delta::Kernels>(); }
TEST(Regressor, DeltaBalanced) { check_regressor<mechgen::delta_balanced::Kernels>(); }
TEST(Regressor, DeltaRods) { check_regressor<mechgen::delta_rods::Kernels>(); }
TEST(Regressor, FiveBar) { check_regressor<mechgen::five_bar::Kernels>(); }
TEST(Regressor, FiveBarBalanced) { check_regressor<mechgen::five_bar_balanced::Kernels>(); }
TEST(Regressor, FiveBarCounterMasses) { check_regressor<mechgen::five_bar_counter_masses::Kernels>(); }
TEST(Regressor, FiveBarFolded) { check_regressor<mechgen::five_bar_folded::Kernels>(); }
TEST(Regressor, FiveBarSpringsFree) { check_regressor<mechgen::five_bar_springs_free::Kernels>(Springs::held); }
TEST(Regressor, FiveBarSprings) { check_regressor<mechgen::five_bar_springs::Kernels, mechgen::five_bar_springs_free::Kernels>(Springs::held); }
TEST(Regressor, PointMass) { check_regressor<mechgen::point_mass::Kernels>(); }
TEST(Regressor, Rr) { check_regressor<mechgen::rr::Kernels>(); }
TEST(Regressor, RrBalanced) { check_regressor<mechgen::rr_balanced::Kernels>(); }
TEST(Regressor, RrFolded) { check_regressor<mechgen::rr_folded::Kernels>(); }
TEST(Regressor, RrMasses) { check_regressor<mechgen::rr_masses::Kernels>(); }
TEST(Regressor, SpatialArm) { check_regressor<mechgen::spatial_arm::Kernels>(); }
TEST(Regressor, SpringArm) { check_regressor<mechgen::spring_arm::Kernels>(Springs::held); }
TEST(Regressor, SpringArmBalanced) { check_regressor<mechgen::spring_arm_balanced::Kernels, mechgen::spring_arm::Kernels>(Springs::held); }

}  // namespace
