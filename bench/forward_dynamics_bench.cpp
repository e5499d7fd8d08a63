// forward_dynamics_bench — time per call of forward dynamics (state -> accelerations of every
// coordinate) through the generated kernels, against the references of issue #6:
//   rr:       the kernels at fixed size (runtime/fixed_dynamics.hpp), also with the parameters
//             folded in at generation time (rr_folded: --fold-parameters), and through the Model
//             interface; the hand closed form of the paper's eq. (47) with the same trig savings (two
//             sincos), its parameter products folded once outside the loop; MuJoCo's mj_forward.
//   five_bar: the kernels at fixed size (also folded), through the Model interface (reduced form), through the
//             paper's stacked system; MuJoCo's mj_forward on the same closed chain (its loop closed
//             by a soft `connect`).
//   delta:    the kernels at fixed size; MuJoCo's mj_forward on an equivalent Delta (each rod a
//             dumbbell on a universal joint, three soft `connect`s, 12 dofs for our 3).
//   delta_rods: the same with the rods as bodies (ours: 21 coordinates, 18 constraints; MuJoCo's
//             rods given the cylinder's inertia).
// The MuJoCo mechanisms are built from the models' own parameters (tests/mujoco_models.hpp) and
// checked against ours in the set-up: mass matrix and bias forces to 1e-10 relative (rr,
// five_bar); the Delta's reduced mass matrix and hard-constrained accelerations (see delta_mujoco).
#include "bench_states.hpp"
#include "mujoco_models.hpp"

#include "runtime/fixed_dynamics.hpp"

#include "delta.hpp"
#include "delta_rods.hpp"
#include "five_bar.hpp"
#include "five_bar_folded.hpp"
#include "rr.hpp"
#include "rr_folded.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string_view>
#include <string>
#include <vector>

namespace {

using mechgen::bench::cycle;
using mechgen::bench::State;
using mechgen::runtime::Model;
using Eigen::VectorXd;

// The model's parameter values as the kernels' Params (the defaults unless a test changed them).
template <class K>
typename K::Params params_of(const Model& m) {
  typename K::Params P;
  for (int i = 0; i < K::n_parameters; ++i) K::set_parameter(P, i, m.parameter(i));
  return P;
}

void require_close(const Eigen::MatrixXd& ours, const Eigen::MatrixXd& theirs, const std::string& what) {
  const double scale = std::max(1.0, theirs.cwiseAbs().maxCoeff());
  if ((ours - theirs).cwiseAbs().maxCoeff() > 1e-10 * scale)
    throw std::runtime_error("the MuJoCo " + what + " does not match ours: the benchmark compares different mechanisms");
}

template <class K>
void rr_fixed(benchmark::State& bench) {
  const auto model = mechgen::runtime::make_model("rr");
  const auto P = params_of<K>(*model);
  double qdd[2];
  cycle(bench, mechgen::bench::rr_states(), [&](const State& s) {
    if (!mechgen::runtime::FixedDynamics<K>::forward(P, s.q.data(), s.qd.data(), s.u.data(), qdd))
      throw std::runtime_error("M# not positive definite");
    return qdd;
  });
}

// The kernel alone: M#, v# and g# (what forward dynamics adds to it is the solve).
void rr_kernel(benchmark::State& bench) {
  using K = mechgen::rr::Kernels;
  const auto model = mechgen::runtime::make_model("rr");
  const auto P = params_of<K>(*model);
  double out[8];
  cycle(bench, mechgen::bench::rr_states(), [&](const State& s) {
    K::reduced_model(P, s.q.data(), s.qd.data(), out, out + 4, out + 6);
    return out;
  });
}

void rr_dynamic(benchmark::State& bench) {
  const auto model = mechgen::runtime::make_model("rr");
  mechgen::runtime::Workspace ws(*model);
  VectorXd qdd(2);
  cycle(bench, mechgen::bench::rr_states(), [&](const State& s) {
    if (!mechgen::runtime::forward_dynamics(*model, ws, s.q, s.qd, s.u, qdd)) throw std::runtime_error("singular");
    return qdd.data();
  });
}

// The paper's eq. (47) by hand: M = [a + 2 b c2, d + b c2; d + b c2, d], v = b s2 [-(2 th1' th2' + th2'^2);
// th1'^2], g = [e c1 + f c12; f c12], with the parameter products a..f folded once, two sincos,
// and the 2 x 2 solve by Cramer's rule.
void rr_closed_form(benchmark::State& bench) {
  const auto model = mechgen::runtime::make_model("rr");
  const double l1 = model->parameter("l1"), lg1 = model->parameter("lg1"), lg2 = model->parameter("lg2");
  const double m1 = model->parameter("m1"), m2 = model->parameter("m2"), g = model->parameter("g");
  const double J1 = model->parameter("Jz1"), J2 = model->parameter("Jz2");
  const double a = m1 * lg1 * lg1 + J1 + m2 * (l1 * l1 + lg2 * lg2) + J2 - (m2 * lg2 * lg2 + J2);
  const double b = m2 * l1 * lg2, d = m2 * lg2 * lg2 + J2, e = g * (m1 * lg1 + m2 * l1), f = g * m2 * lg2;
  // Checked against the kernels once, so that the reference computes the same thing.
  {
    const auto states = mechgen::bench::rr_states();
    VectorXd ours(2);
    mechgen::runtime::Workspace ws(*model);
    if (!mechgen::runtime::forward_dynamics(*model, ws, states[0].q, states[0].qd, states[0].u, ours))
      throw std::runtime_error("singular");
    const double s1 = std::sin(states[0].q(0)), c1 = std::cos(states[0].q(0));
    const double s2 = std::sin(states[0].q(1)), c2 = std::cos(states[0].q(1));
    const double w1 = states[0].qd(0), w2 = states[0].qd(1), c12 = c1 * c2 - s1 * s2;
    const double M11 = a + d + 2 * b * c2, M12 = d + b * c2, M22 = d;
    const double r1 = states[0].u(0) + b * s2 * (2 * w1 * w2 + w2 * w2) - e * c1 - f * c12;
    const double r2 = states[0].u(1) - b * s2 * w1 * w1 - f * c12;
    const double det = M11 * M22 - M12 * M12;
    require_close(Eigen::Vector2d((M22 * r1 - M12 * r2) / det, (M11 * r2 - M12 * r1) / det), ours,
                  "closed form (not MuJoCo: the hand closed form)");
  }
  double qdd[2];
  cycle(bench, mechgen::bench::rr_states(), [&](const State& s) {
    const double s1 = std::sin(s.q(0)), c1 = std::cos(s.q(0));
    const double s2 = std::sin(s.q(1)), c2 = std::cos(s.q(1));
    const double w1 = s.qd(0), w2 = s.qd(1), c12 = c1 * c2 - s1 * s2, bc2 = b * c2, bs2 = b * s2;
    const double M12 = d + bc2, M11 = a + M12 + bc2;
    const double fc12 = f * c12;
    const double r1 = s.u(0) + bs2 * (2 * w1 + w2) * w2 - e * c1 - fc12;
    const double r2 = s.u(1) - bs2 * w1 * w1 - fc12;
    const double inv = 1.0 / (M11 * d - M12 * M12);
    qdd[0] = (d * r1 - M12 * r2) * inv;
    qdd[1] = (M11 * r2 - M12 * r1) * inv;
    return qdd;
  });
}

void rr_mujoco(benchmark::State& bench) {
  const auto model = mechgen::runtime::make_model("rr");
  mechgen::mujoco::Instance mj(mechgen::mujoco::rr_mjcf(*model));
  mjModel* m = mj.model();
  mjData* d = mj.data();
  const auto states = mechgen::bench::rr_states();
  {  // set-up check: M and the bias forces v + g at a few states
    Eigen::Matrix2d M, Mmj;
    Eigen::Vector2d v, g, bias;
    for (int k = 0; k < 4; ++k) {
      const State& s = states[static_cast<std::size_t>(k)];
      model->model(s.q.data(), s.qd.data(), M.data(), v.data(), g.data());
      for (int i = 0; i < 2; ++i) d->qpos[i] = s.q(i), d->qvel[i] = s.qd(i);
      mj_forward(m, d);
      mj_fullM(m, Mmj.data(), d->qM);
      for (int i = 0; i < 2; ++i) bias(i) = d->qfrc_bias[i];
      require_close(M, Mmj, "rr mass matrix");
      require_close(v + g, bias, "rr bias forces");
    }
  }
  cycle(bench, states, [&](const State& s) {
    for (int i = 0; i < 2; ++i) {
      d->qpos[i] = s.q(i);
      d->qvel[i] = s.qd(i);
      d->qfrc_applied[i] = s.u(i);
    }
    mj_forward(m, d);
    return d->qacc;
  });
}

template <class K>
void five_bar_fixed(benchmark::State& bench) {
  const auto model = mechgen::runtime::make_model("five_bar");
  const auto P = params_of<K>(*model);
  double qdd[6];
  cycle(bench, mechgen::bench::five_bar_states(*model), [&](const State& s) {
    if (!mechgen::runtime::FixedDynamics<K>::forward(P, s.q.data(), s.qd.data(), s.u.data(), qdd))
      throw std::runtime_error("M# not positive definite");
    return qdd;
  });
}

void five_bar_reduced(benchmark::State& bench) {
  const auto model = mechgen::runtime::make_model("five_bar");
  mechgen::runtime::Workspace ws(*model);
  VectorXd qdd(6);
  cycle(bench, mechgen::bench::five_bar_states(*model), [&](const State& s) {
    if (!mechgen::runtime::forward_dynamics(*model, ws, s.q, s.qd, s.u, qdd)) throw std::runtime_error("singular");
    return qdd.data();
  });
}

void five_bar_stacked(benchmark::State& bench) {
  const auto model = mechgen::runtime::make_model("five_bar");
  mechgen::runtime::StackedWorkspace ws(*model);
  VectorXd qdd(6);
  cycle(bench, mechgen::bench::five_bar_states(*model), [&](const State& s) {
    if (!mechgen::runtime::forward_dynamics_stacked(*model, ws, s.q, s.qd, s.u, qdd))
      throw std::runtime_error("singular");
    return qdd.data();
  });
}

// MuJoCo's five-bar: the two legs (joints th11, th12, th21, th22) and a connect equality. The
// effector point mass of our description is set to 0 in both (MuJoCo's legs carry no effector
// body), so that the two mechanisms are the same.
void five_bar_mujoco(benchmark::State& bench) {
  auto model = mechgen::runtime::make_model("five_bar");
  model->set_parameter("mP", 0.0);
  const auto states = mechgen::bench::five_bar_states(*model);
  mechgen::mujoco::Instance mj(mechgen::mujoco::five_bar_mjcf(*model, states[0].q, 1e-4));
  mjModel* m = mj.model();
  mjData* d = mj.data();
  {  // set-up check: the legs' mass matrix and bias forces against our open-tree M, v + g
    mechgen::runtime::RowMatrix M(6, 6);
    VectorXd v(6), g(6);
    Eigen::Matrix4d Mmj;
    for (int k = 0; k < 4; ++k) {
      const State& s = states[static_cast<std::size_t>(k)];
      model->model(s.q.data(), s.qd.data(), M.data(), v.data(), g.data());
      for (int i = 0; i < 4; ++i) d->qpos[i] = s.q(2 + i), d->qvel[i] = s.qd(2 + i);
      mj_forward(m, d);
      mj_fullM(m, Mmj.data(), d->qM);
      Eigen::Vector4d bias;
      for (int i = 0; i < 4; ++i) bias(i) = d->qfrc_bias[i];
      require_close(M.block(2, 2, 4, 4), Mmj, "five_bar legs' mass matrix");
      require_close((v + g).tail(4), bias, "five_bar legs' bias forces");
    }
  }
  cycle(bench, states, [&](const State& s) {
    for (int i = 0; i < 4; ++i) {
      d->qpos[i] = s.q(2 + i);
      d->qvel[i] = s.qd(2 + i);
    }
    d->qfrc_applied[0] = s.u(0);
    d->qfrc_applied[2] = s.u(1);
    mj_forward(m, d);
    return d->qacc;
  });
}

// A deviation for a message, 3 significant digits.
std::string sci(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", x);
  return text;
}

// delta (rods lumped) or delta_rods (rods as bodies; every coordinate's acceleration, 21).
template <class K>
void delta_fixed(benchmark::State& bench) {
  const auto model = mechgen::runtime::make_model(K::mechanism_name);
  const auto P = params_of<K>(*model);
  std::array<double, K::n_coordinates> qdd{};
  cycle(bench, mechgen::bench::delta_states(*model), [&](const State& s) {
    if (!mechgen::runtime::FixedDynamics<K>::forward(P, s.q.data(), s.qd.data(), s.u.data(), qdd.data()))
      throw std::runtime_error("M# not positive definite");
    return qdd.data();
  });
}

// The MuJoCo Delta's rods: inertia along the rod (MuJoCo needs it positive; the lumped model's is
// 0) as a fraction of the inertia across them, mb lb^2 / 4 (0.032 kg m^2: 3.2e-11 kg m^2).
constexpr double kDeltaRodSpinFraction = 1e-9;
// Set-up bounds, relative to the largest entry. The rod spin inertia is the only modelling
// difference (the universal joints spin the rods, by up to 0.33 rad/s at these states), and its
// effect is linear in it: measured over the ring, reduced mass matrices within 1.47e-11 and
// hard-constrained accelerations within 1.04e-11 of ours at 3.2e-11 kg m^2; 1.47e-8 and 1.04e-8 at
// 3.2e-8; 1.47e-5 and 1.04e-5 at 3.2e-5; 1.5e-14 and 1.0e-14 (rounding) at 3.2e-14. The bounds are
// 10 times the measured values; a modelling error is far larger (the rods' mass halved: 0.14).
constexpr double kDeltaMassMatrixBound = 1.5e-10;
constexpr double kDeltaAccelerationBound = 1e-10;
// The loop as MuJoCo sees our state: closed (efc_pos, m) and moving tangentially (J qvel, m/s)
// to rounding (measured 4.7e-16 and 1.3e-15).
constexpr double kDeltaLoopBound = 1e-12;

// MuJoCo's Delta (tests/mujoco_models.hpp: delta_mjcf), written in the first state's pose; each
// state of the ring in its joints by delta_mujoco_state. Set-up checks at every state, from
// MuJoCo's own M, qfrc_bias and constraint Jacobian efc_J (SkipWithError when one fails):
//   * the loops are closed and the rates consistent (MuJoCo's efc_pos and efc_J qvel);
//   * its reduced mass matrix C^T M C, C the null space of efc_J parametrised by the platform's
//     velocities, against our M#;
//   * its hard-constrained accelerations (hard_constrained_accelerations: a KKT solve, not MuJoCo's
//     soft constraints) against FixedDynamics<delta> at the slides and the proximal hinges.
// What is timed is mj_forward with MuJoCo's own constraints (solref 2 timesteps of 1e-4 s, the
// default solimp), and its qacc is not the rigid mechanism's: measured over the ring, it differs
// from the hard-constrained accelerations by up to 47 % of the largest (42 % at rest: the
// softness, with the rods' low inertia against the platform's). With solimp 0.99999 that falls
// to 4.4e-4 at rest but stays 4.5 % in motion: MuJoCo's constraint model leaves out J' qvel
// (its qacc is then within 4.6e-4 of a KKT solve without J' qvel). MuJoCo corrects the drift
// over the following steps; one call's accelerations are an approximation by design.
// delta_rods: the same MuJoCo Delta with the rods' cylinder inertia (delta_rods_mjcf), the rods
// thin (rb = 1e-6 m, in ours and MuJoCo's) for the set-up checks: the universal joints' axes
// differ, and so the rods' spin, whose effect is proportional to the spin inertia (mujoco_delta_test).
template <class K>
void delta_mujoco(benchmark::State& bench) {
  constexpr bool rods = K::mechanism_name == std::string_view("delta_rods");
  auto model = mechgen::runtime::make_model(K::mechanism_name);
  if (rods) model->set_parameter("rb", 1e-6);
  const auto P = params_of<K>(*model);
  const auto states = mechgen::bench::delta_states(*model);
  const double mb = model->parameter("mb"), lb = model->parameter("lb");
  mechgen::mujoco::Instance mj(
      rods ? mechgen::mujoco::delta_rods_mjcf(*model, states[0].q, 1e-4)
           : mechgen::mujoco::delta_mjcf(*model, states[0].q, 1e-4, kDeltaRodSpinFraction * mb * lb * lb / 4));
  mjModel* m = mj.model();
  mjData* d = mj.data();
  const int nv = m->nv;
  // MuJoCo's inputs per state: qpos, qvel, qfrc_applied (nq = nv: hinges and slides only).
  std::vector<State> inputs;
  try {
    std::array<double, K::n_coordinates> qdd{};
    for (const State& s : states) {
      if (!mechgen::runtime::FixedDynamics<K>::forward(P, s.q.data(), s.qd.data(), s.u.data(), qdd.data()))
        throw std::runtime_error("M# not positive definite");
      const Eigen::Map<const Eigen::Matrix<double, 6, 1>> ours(qdd.data());  // x, y, z, th1, th2, th3
      const auto c = mechgen::mujoco::compare_delta(*model, m, d, s.q, s.qd, s.u, ours);
      if (c.loop_gap > kDeltaLoopBound || c.loop_drift > kDeltaLoopBound * std::max(1.0, s.qd.cwiseAbs().maxCoeff()))
        throw std::runtime_error("our state is not closed in MuJoCo's Delta: loop gap " + sci(c.loop_gap) +
                                 " m, J qvel " + sci(c.loop_drift) + " m/s");
      if (!(c.mass_error <= kDeltaMassMatrixBound))
        throw std::runtime_error("the MuJoCo Delta's reduced mass matrix differs from ours by " +
                                 sci(c.mass_error) + " relative: the benchmark compares different mechanisms");
      if (!(c.kkt_residual <= 1e-12 * std::max(1.0, c.acceleration_scale)) || !(c.acceleration_error <= kDeltaAccelerationBound))
        throw std::runtime_error("the MuJoCo Delta's hard-constrained accelerations differ from ours by " +
                                 sci(c.acceleration_error) + " relative (KKT residual " + sci(c.kkt_residual) +
                                 "): the benchmark compares different mechanisms");
      State in{VectorXd(nv), VectorXd(nv), VectorXd(nv), s.qdd_independent};
      for (int i = 0; i < nv; ++i) {
        in.q(i) = d->qpos[i];
        in.qd(i) = d->qvel[i];
        in.u(i) = d->qfrc_applied[i];
      }
      inputs.push_back(in);
    }
  } catch (const std::exception& e) {
    bench.SkipWithError(e.what());
    return;
  }
  cycle(bench, inputs, [&](const State& s) {
    for (int i = 0; i < nv; ++i) {
      d->qpos[i] = s.q(i);
      d->qvel[i] = s.qd(i);
      d->qfrc_applied[i] = s.u(i);
    }
    mj_forward(m, d);
    return d->qacc;
  });
}

BENCHMARK(rr_fixed<mechgen::rr::Kernels>)->Name("rr/forward_dynamics/generated");
BENCHMARK(rr_fixed<mechgen::rr_folded::Kernels>)->Name("rr/forward_dynamics/generated_folded");
BENCHMARK(rr_kernel)->Name("rr/reduced_model/generated");
BENCHMARK(rr_dynamic)->Name("rr/forward_dynamics/generated_model_interface");
BENCHMARK(rr_closed_form)->Name("rr/forward_dynamics/closed_form");
BENCHMARK(rr_mujoco)->Name("rr/forward_dynamics/mujoco");
BENCHMARK(five_bar_fixed<mechgen::five_bar::Kernels>)->Name("five_bar/forward_dynamics/generated");
BENCHMARK(five_bar_fixed<mechgen::five_bar_folded::Kernels>)->Name("five_bar/forward_dynamics/generated_folded");
BENCHMARK(five_bar_reduced)->Name("five_bar/forward_dynamics/generated_model_interface");
BENCHMARK(five_bar_stacked)->Name("five_bar/forward_dynamics/stacked");
BENCHMARK(five_bar_mujoco)->Name("five_bar/forward_dynamics/mujoco");
BENCHMARK(delta_fixed<mechgen::delta::Kernels>)->Name("delta/forward_dynamics/generated");
BENCHMARK(delta_mujoco<mechgen::delta::Kernels>)->Name("delta/forward_dynamics/mujoco");
BENCHMARK(delta_fixed<mechgen::delta_rods::Kernels>)->Name("delta_rods/forward_dynamics/generated");
BENCHMARK(delta_mujoco<mechgen::delta_rods::Kernels>)->Name("delta_rods/forward_dynamics/mujoco");

}  // namespace
