// fixed_dynamics.hpp — forward dynamics straight over a kernel set K (struct Kernels of a
// generated header), every size a compile-time constant.
//
// The same equations as dynamics.hpp (M# q#'' = Q u - v# - g#, q'' = C q#'' + D), without the
// Model's virtual calls, the size checks or heap-sized matrices: fixed-size Eigen objects on the
// stack, Cholesky unrolled by the compiler (Cramer's rule for 2 x 2), and one kernel call
// (reduced_dynamics: M#, v#, g#, Q, C and D with their sines and cosines computed once). Serial
// mechanisms skip Q, C and D (C = I, D = 0, Q = E known at compile time). For a controller
// compiled against one mechanism; the Model interface stays the way to address mechanisms by name
// at run time.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <cstddef>

namespace mechgen::runtime {

template <class K>
struct FixedDynamics {
  static constexpr int nq = K::n_coordinates, ni = K::n_independent, na = K::n_actuators;
  // Row-major like the kernels' outputs; a one-column matrix must be column-major in Eigen (the
  // layouts coincide).
  template <int R, int C>
  using Matrix = Eigen::Matrix<double, R, C, (C == 1 && R != 1) ? Eigen::ColMajor : Eigen::RowMajor>;

  // No constraints and the independent coordinates in coordinate order: C = I and D = 0.
  static constexpr bool serial_identity = [] {
    if (K::n_constraints != 0) return false;
    for (int i = 0; i < ni; ++i)
      if (K::independent_indices[static_cast<std::size_t>(i)] != i) return false;
    return true;
  }();

  // q'' (every coordinate) from (q, q', u); false when M# is not positive definite at q.
  [[nodiscard]] static bool forward(const typename K::Params& P, const double* q, const double* qd,
                                    const double* u, double* qdd) noexcept {
    Matrix<ni, ni> Mr;
    Eigen::Matrix<double, ni, 1> vr, gr, qdd_independent;
    Matrix<ni, na> Q;
    Matrix<nq, ni> C;
    Eigen::Matrix<double, nq, 1> D;
    if constexpr (serial_identity) {
      K::reduced_model(P, q, qd, Mr.data(), vr.data(), gr.data());
    } else {
      K::reduced_dynamics(P, q, qd, Mr.data(), vr.data(), gr.data(), Q.data(), C.data(), D.data());
    }
    Eigen::Matrix<double, ni, 1> effort = -vr - gr;
    if constexpr (serial_identity) {
      // Q = C^T E = E: actuator a drives coordinate actuator_coordinates[a], known at compile time.
      for (int a = 0; a < na; ++a) effort(K::actuator_coordinates[static_cast<std::size_t>(a)]) += u[a];
    } else {
      effort.noalias() += Q * Eigen::Map<const Eigen::Matrix<double, na, 1>>(u);
    }
    if constexpr (ni == 2) {
      // 2 x 2: positive definite iff M11 > 0 and det > 0 (Sylvester); Cramer's rule.
      const double det = Mr(0, 0) * Mr(1, 1) - Mr(0, 1) * Mr(1, 0);
      if (!(Mr(0, 0) > 0) || !(det > 0)) return false;
      const double inv = 1.0 / det;
      qdd_independent(0) = (Mr(1, 1) * effort(0) - Mr(0, 1) * effort(1)) * inv;
      qdd_independent(1) = (Mr(0, 0) * effort(1) - Mr(1, 0) * effort(0)) * inv;
    } else {
      const Eigen::LLT<Eigen::Matrix<double, ni, ni>> llt(Mr);
      if (llt.info() != Eigen::Success) return false;
      qdd_independent = llt.solve(effort);
    }
    Eigen::Map<Eigen::Matrix<double, nq, 1>> out(qdd);
    if constexpr (serial_identity) {
      out = qdd_independent;
    } else {
      out.noalias() = C * qdd_independent;
      out += D;
    }
    return true;
  }
};

}  // namespace mechgen::runtime
