// kernel_contract_test — what every generated kernel promises its caller (docs/runtime.md): it writes
// every entry of its outputs (an output needs no clearing, even where most entries are always 0 and
// are written by std::fill_n runs), and the functions that compute the same output agree, whichever
// of them calls which. Checked on every built-in kernel set at assembled random postures: each
// output array starts as NaN, so an entry a kernel skips stays NaN. Every built-in set has the
// regressor (--regressor): regressor() and base_parameters() are held to the same.
//
// The agreement is to 1e-14 relative to the array's largest entry: every function evaluates the
// same expression graph (one form per output, docs/method.md §8), so only the order in which a
// compiler contracts or reassociates the same operations could differ.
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

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace {

using Eigen::VectorXd;

// An output array that starts as NaN in every entry.
struct Output {
  explicit Output(int size) : values(static_cast<std::size_t>(std::max(size, 0)), std::numeric_limits<double>::quiet_NaN()) {}
  double* data() { return values.data(); }
  std::vector<double> values;
};

void expect_all_written(const std::string& what, const Output& out) {
  for (std::size_t k = 0; k < out.values.size(); ++k)
    EXPECT_TRUE(std::isfinite(out.values[k])) << what << "[" << k << "] was not written (or is not finite)";
}

void expect_same(const std::string& what, const Output& a, const Output& b) {
  ASSERT_EQ(a.values.size(), b.values.size()) << what;
  double scale = 1;
  for (double x : a.values) scale = std::max(scale, std::abs(x));
  for (std::size_t k = 0; k < a.values.size(); ++k)
    EXPECT_NEAR(a.values[k], b.values[k], 1e-14 * scale) << what << "[" << k << "]";
}

template <class K>
void check_kernels() {
  const mechgen::runtime::GeneratedModel<K> model;
  const typename K::Params& P = model.params();
  constexpr int n = K::n_coordinates, ni = K::n_independent, nc = K::n_constraints, na = K::n_actuators;
  constexpr int np = K::n_points * K::n_dimensions;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> rate(-1, 1);
  for (const VectorXd& q : mechgen::check::postures<K>(model, 4)) {
    std::vector<double> qd(static_cast<std::size_t>(n));
    for (double& x : qd) x = rate(rng);
    const double* qp = q.data();
    const double* qdp = qd.data();

    Output M(n * n), v(n), g(n), Mc(n * n), vc(n), gc(n);
    K::mass_matrix(P, qp, M.data());
    K::velocity_terms(P, qp, qdp, v.data());
    K::gravity(P, qp, g.data());
    K::model(P, qp, qdp, Mc.data(), vc.data(), gc.data());
    for (const auto& [name, out] : {std::pair{"M", &M}, {"v", &v}, {"g", &g}, {"model M", &Mc}, {"model v", &vc}, {"model g", &gc}})
      expect_all_written(name, *out);
    expect_same("M", M, Mc);
    expect_same("v", v, vc);
    expect_same("g", g, gc);

    Output phi(nc), A(nc * n), phis(nc), As(nc * n), b(nc);
    K::constraints(P, qp, phi.data());
    K::constraint_jacobian(P, qp, A.data());
    K::constraint_system(P, qp, phis.data(), As.data());
    K::constraint_bias(P, qp, qdp, b.data());
    for (const auto& [name, out] : {std::pair{"phi", &phi}, {"A", &A}, {"system phi", &phis}, {"system A", &As}, {"b", &b}})
      expect_all_written(name, *out);
    expect_same("phi", phi, phis);
    expect_same("A", A, As);

    Output C(n * ni), D(n), Q(ni * na), Mr(ni * ni), vr(ni), gr(ni);
    Output Mrm(ni * ni), vrm(ni), grm(ni), Mrd(ni * ni), vrd(ni), grd(ni), Qd(ni * na), Cd(n * ni), Dd(n);
    K::complement(P, qp, C.data());
    K::complement_bias(P, qp, qdp, D.data());
    K::actuation(P, qp, Q.data());
    K::reduced_mass_matrix(P, qp, Mr.data());
    K::reduced_velocity_terms(P, qp, qdp, vr.data());
    K::reduced_gravity(P, qp, gr.data());
    K::reduced_model(P, qp, qdp, Mrm.data(), vrm.data(), grm.data());
    K::reduced_dynamics(P, qp, qdp, Mrd.data(), vrd.data(), grd.data(), Qd.data(), Cd.data(), Dd.data());
    for (const auto& [name, one, model_out, dynamics_out] :
         {std::tuple{"M#", &Mr, &Mrm, &Mrd}, {"v#", &vr, &vrm, &vrd}, {"g#", &gr, &grm, &grd}}) {
      expect_all_written(name, *one);
      expect_all_written(std::string("reduced_model ") + name, *model_out);
      expect_all_written(std::string("reduced_dynamics ") + name, *dynamics_out);
      expect_same(name, *one, *model_out);
      expect_same(name, *one, *dynamics_out);
    }
    for (const auto& [name, one, dynamics_out] : {std::tuple{"Q", &Q, &Qd}, {"C", &C, &Cd}, {"D", &D, &Dd}}) {
      expect_all_written(name, *one);
      expect_all_written(std::string("reduced_dynamics ") + name, *dynamics_out);
      expect_same(name, *one, *dynamics_out);
    }

    Output r(np), J(np * n), c(np);
    K::point_positions(P, qp, r.data());
    K::point_jacobian(P, qp, J.data());
    K::point_bias(P, qp, qdp, c.data());
    for (const auto& [name, out] : {std::pair{"r", &r}, {"J", &J}, {"c", &c}}) expect_all_written(name, *out);

    static_assert(K::has_regressor, "the built-in kernel sets are generated with --regressor");
    std::vector<double> qdd(static_cast<std::size_t>(ni));
    for (double& x : qdd) x = rate(rng);
    Output Y(ni * K::n_base_parameters), theta(K::n_base_parameters);
    K::regressor(P, qp, qdp, qdd.data(), Y.data());
    K::base_parameters(P, theta.data());
    for (const auto& [name, out] : {std::pair{"Y", &Y}, {"theta_b", &theta}}) expect_all_written(name, *out);
  }
}

TEST(KernelContract, Delta) { check_kernels<mechgen::delta::Kernels>(); }
TEST(KernelContract, DeltaBalanced) { check_kernels<mechgen::delta_balanced::Kernels>(); }
TEST(KernelContract, DeltaRods) { check_kernels<mechgen::delta_rods::Kernels>(); }
TEST(KernelContract, FiveBar) { check_kernels<mechgen::five_bar::Kernels>(); }
TEST(KernelContract, FiveBarBalanced) { check_kernels<mechgen::five_bar_balanced::Kernels>(); }
TEST(KernelContract, FiveBarCounterMasses) { check_kernels<mechgen::five_bar_counter_masses::Kernels>(); }
TEST(KernelContract, FiveBarFolded) { check_kernels<mechgen::five_bar_folded::Kernels>(); }
TEST(KernelContract, FiveBarSprings) { check_kernels<mechgen::five_bar_springs::Kernels>(); }
TEST(KernelContract, FiveBarSpringsFree) { check_kernels<mechgen::five_bar_springs_free::Kernels>(); }
TEST(KernelContract, PointMass) { check_kernels<mechgen::point_mass::Kernels>(); }
TEST(KernelContract, Rr) { check_kernels<mechgen::rr::Kernels>(); }
TEST(KernelContract, RrBalanced) { check_kernels<mechgen::rr_balanced::Kernels>(); }
TEST(KernelContract, RrFolded) { check_kernels<mechgen::rr_folded::Kernels>(); }
TEST(KernelContract, RrMasses) { check_kernels<mechgen::rr_masses::Kernels>(); }
TEST(KernelContract, SpatialArm) { check_kernels<mechgen::spatial_arm::Kernels>(); }
TEST(KernelContract, SpringArm) { check_kernels<mechgen::spring_arm::Kernels>(); }
TEST(KernelContract, SpringArmBalanced) { check_kernels<mechgen::spring_arm_balanced::Kernels>(); }

}  // namespace
