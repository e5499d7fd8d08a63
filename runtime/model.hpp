// model.hpp — a generated mechanism behind one run-time interface.
//
// The runtime (dynamics, integration, control, mechsim) is written once against `Model`; each
// generated kernel set (generated/<name>.hpp, struct Kernels) becomes a Model through
// `GeneratedModel<Kernels>`. A Model holds only the parameters (the model, in Pinocchio's
// sense); everything computed from it lives in a caller's workspace.
//
// Kernel conventions (templates/kernel.hpp.mustache): raw pointers, row-major matrices, sizes
// given by the accessors below; q and qd always hold every coordinate, q# = q[independent_indices()].
#pragma once

#include <array>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

namespace mechgen::runtime {

class Model {
 public:
  virtual ~Model() = default;

  std::string_view name() const noexcept { return name_; }
  int n_coordinates() const noexcept { return static_cast<int>(coordinate_names_.size()); }
  int n_independent() const noexcept { return static_cast<int>(independent_indices_.size()); }
  int n_constraints() const noexcept { return n_constraints_; }
  int n_actuators() const noexcept { return static_cast<int>(actuator_names_.size()); }
  int n_parameters() const noexcept { return static_cast<int>(parameter_names_.size()); }
  int n_points() const noexcept { return static_cast<int>(point_names_.size()); }
  int n_dimensions() const noexcept { return n_dimensions_; }

  std::span<const std::string_view> coordinate_names() const noexcept { return coordinate_names_; }
  // "rad", "m" or "" per coordinate, as the generator read them from the kinematics.
  std::span<const std::string_view> coordinate_units() const noexcept { return coordinate_units_; }
  std::span<const int> independent_indices() const noexcept { return independent_indices_; }
  std::span<const std::string_view> actuator_names() const noexcept { return actuator_names_; }
  std::span<const int> actuator_coordinates() const noexcept { return actuator_coordinates_; }
  std::span<const std::string_view> parameter_names() const noexcept { return parameter_names_; }
  std::span<const std::string_view> point_names() const noexcept { return point_names_; }
  // The description's assembly guess, one value per coordinate (closed chains start Newton here).
  std::span<const double> assembly_guess() const noexcept { return assembly_guess_; }
  std::span<const std::string_view> constraint_names() const noexcept { return constraint_names_; }

  // Static balancing (empty for a mechanism without a balance: section): the unknown
  // parameters, their closed forms as text, how a family was fixed, and what balancing did to
  // the model (1 yes, 0 no, -1 not decided symbolically).
  std::span<const std::string_view> balance_unknowns() const noexcept { return balance_.unknowns; }
  std::span<const std::string_view> balance_closed_forms() const noexcept { return balance_.closed_forms; }
  std::span<const std::string_view> balance_fixed_by() const noexcept { return balance_.fixed_by; }
  int mass_matrix_constant() const noexcept { return balance_.mass_matrix_constant; }
  int velocity_terms_vanish() const noexcept { return balance_.velocity_terms_vanish; }
  // Sets the unknowns from the other parameters (after those changed: adaptive re-balancing).
  virtual void balance() noexcept = 0;

  // Parameters by index in parameter_names(); std::out_of_range on a bad index. set_parameter
  // throws std::logic_error on kernels generated with --fold-parameters (they ignore Params), unless
  // the value is the one folded in.
  virtual double parameter(int index) const = 0;
  virtual double default_parameter(int index) const = 0;
  virtual void set_parameter(int index, double value) = 0;
  // By name: std::out_of_range naming the model and the name when it has no such parameter.
  int parameter_index(std::string_view name) const;
  double parameter(std::string_view name) const { return parameter(parameter_index(name)); }
  void set_parameter(std::string_view name, double value) { set_parameter(parameter_index(name), value); }

  // The kernels, with this model's parameters (shapes: see the kernel template).
  virtual void mass_matrix(const double* q, double* M) const noexcept = 0;
  virtual void velocity_terms(const double* q, const double* qd, double* v) const noexcept = 0;
  virtual void gravity(const double* q, double* g) const noexcept = 0;
  virtual void model(const double* q, const double* qd, double* M, double* v, double* g) const noexcept = 0;
  virtual void constraints(const double* q, double* phi) const noexcept = 0;
  virtual void constraint_jacobian(const double* q, double* A) const noexcept = 0;
  virtual void constraint_bias(const double* q, const double* qd, double* b) const noexcept = 0;
  // phi and A in one call (one evaluation of the sines and cosines).
  virtual void constraint_system(const double* q, double* phi, double* A) const noexcept = 0;
  virtual void complement(const double* q, double* C) const noexcept = 0;
  virtual void complement_bias(const double* q, const double* qd, double* D) const noexcept = 0;
  virtual void actuation(const double* q, double* Q) const noexcept = 0;
  virtual void reduced_mass_matrix(const double* q, double* Mr) const noexcept = 0;
  virtual void reduced_velocity_terms(const double* q, const double* qd, double* vr) const noexcept = 0;
  virtual void reduced_gravity(const double* q, double* gr) const noexcept = 0;
  virtual void reduced_model(const double* q, const double* qd, double* Mr, double* vr,
                             double* gr) const noexcept = 0;
  // M#, v#, g#, Q, C and D in one call (one evaluation of the sines and cosines).
  virtual void reduced_dynamics(const double* q, const double* qd, double* Mr, double* vr, double* gr,
                                double* Q, double* C, double* D) const noexcept = 0;
  virtual void point_positions(const double* q, double* r) const noexcept = 0;
  virtual void point_jacobian(const double* q, double* J) const noexcept = 0;
  virtual void point_bias(const double* q, const double* qd, double* c) const noexcept = 0;

 protected:
  struct Description {
    std::string_view name;
    int n_constraints;
    int n_dimensions;
    std::span<const std::string_view> coordinate_names;
    std::span<const int> independent_indices;
    std::span<const std::string_view> actuator_names;
    std::span<const int> actuator_coordinates;
    std::span<const std::string_view> parameter_names;
    std::span<const std::string_view> point_names;
    std::span<const double> assembly_guess;
    std::span<const std::string_view> constraint_names;
    std::span<const std::string_view> coordinate_units;
  };
  struct BalanceInfo {
    std::span<const std::string_view> unknowns, closed_forms, fixed_by;
    int mass_matrix_constant = -1, velocity_terms_vanish = -1;
  };
  void set_balance_info(const BalanceInfo& b) { balance_ = b; }

  explicit Model(const Description& d)
      : name_(d.name), n_constraints_(d.n_constraints), n_dimensions_(d.n_dimensions),
        coordinate_names_(d.coordinate_names), independent_indices_(d.independent_indices),
        actuator_names_(d.actuator_names), actuator_coordinates_(d.actuator_coordinates),
        parameter_names_(d.parameter_names), point_names_(d.point_names),
        assembly_guess_(d.assembly_guess), constraint_names_(d.constraint_names),
        coordinate_units_(d.coordinate_units) {}

  void check_parameter_index(int index) const {
    if (index < 0 || index >= n_parameters())
      throw std::out_of_range("parameter index " + std::to_string(index) + " out of range for " +
                              std::string(name_));
  }

 private:
  std::string_view name_;
  int n_constraints_;
  int n_dimensions_;
  std::span<const std::string_view> coordinate_names_;
  std::span<const int> independent_indices_;
  std::span<const std::string_view> actuator_names_;
  std::span<const int> actuator_coordinates_;
  std::span<const std::string_view> parameter_names_;
  std::span<const std::string_view> point_names_;
  std::span<const double> assembly_guess_;
  std::span<const std::string_view> constraint_names_;
  std::span<const std::string_view> coordinate_units_;
  BalanceInfo balance_;
};

// Position of `name` in `names`, or -1: how the CLI and tests address coordinates, actuators and
// parameters by name.
inline int index_of(std::span<const std::string_view> names, std::string_view name) noexcept {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

inline int Model::parameter_index(std::string_view name) const {
  const int i = index_of(parameter_names(), name);
  if (i < 0) throw std::out_of_range(std::string(name_) + " has no parameter '" + std::string(name) + "'");
  return i;
}

// A generated kernel set K (struct Kernels of generated/<name>.hpp) as a Model.
template <class K>
class GeneratedModel final : public Model {
 public:
  using Params = typename K::Params;
  using Model::parameter;  // the by-name overloads, next to the overrides below
  using Model::set_parameter;

  explicit GeneratedModel(const Params& params = Params{})
      : Model(Description{K::mechanism_name, K::n_constraints, K::n_dimensions, K::coordinate_names,
                          K::independent_indices, K::actuator_names, K::actuator_coordinates,
                          K::parameter_names, K::point_names, K::assembly_guess,
                          K::constraint_names, units()}),
        params_(params) {
    set_balance_info({K::balance_unknowns, K::balance_closed_forms, K::balance_fixed_by,
                      K::mass_matrix_constant, K::velocity_terms_vanish});
    K::balance(params_);  // a balanced mechanism's unknowns follow its other parameters
  }

  void balance() noexcept override { K::balance(params_); }

  // Typed access, for code that knows which mechanism it holds.
  const Params& params() const noexcept { return params_; }
  Params& params() noexcept { return params_; }

  double parameter(int index) const override {
    check_parameter_index(index);
    return K::get_parameter(params_, index);
  }
  double default_parameter(int index) const override {
    check_parameter_index(index);
    return K::get_parameter(Params{}, index);
  }
  // Hand-written kernel sets (tests) may lack what later generators added.
  static constexpr std::array<std::string_view, K::n_coordinates> no_units{};
  static constexpr std::span<const std::string_view> units() {
    if constexpr (requires { K::coordinate_units; }) return K::coordinate_units;
    return no_units;
  }
  static constexpr bool folded = [] {
    if constexpr (requires { K::parameters_folded; }) return K::parameters_folded;
    return false;
  }();

  void set_parameter(int index, double value) override {
    check_parameter_index(index);
    if constexpr (folded) {
      if (value != K::get_parameter(Params{}, index))
        throw std::logic_error(std::string(K::mechanism_name) + " was generated with --fold-parameters: its kernels ignore " +
                               std::string(K::parameter_names[static_cast<std::size_t>(index)]));
    }
    K::set_parameter(params_, index, value);
  }

  void mass_matrix(const double* q, double* M) const noexcept override {
    K::mass_matrix(params_, q, M);
  }
  void velocity_terms(const double* q, const double* qd, double* v) const noexcept override {
    K::velocity_terms(params_, q, qd, v);
  }
  void gravity(const double* q, double* g) const noexcept override { K::gravity(params_, q, g); }
  void model(const double* q, const double* qd, double* M, double* v,
             double* g) const noexcept override {
    K::model(params_, q, qd, M, v, g);
  }
  void constraints(const double* q, double* phi) const noexcept override {
    K::constraints(params_, q, phi);
  }
  void constraint_jacobian(const double* q, double* A) const noexcept override {
    K::constraint_jacobian(params_, q, A);
  }
  void constraint_bias(const double* q, const double* qd, double* b) const noexcept override {
    K::constraint_bias(params_, q, qd, b);
  }
  void complement(const double* q, double* C) const noexcept override {
    K::complement(params_, q, C);
  }
  void complement_bias(const double* q, const double* qd, double* D) const noexcept override {
    K::complement_bias(params_, q, qd, D);
  }
  void actuation(const double* q, double* Q) const noexcept override {
    K::actuation(params_, q, Q);
  }
  void reduced_mass_matrix(const double* q, double* Mr) const noexcept override {
    K::reduced_mass_matrix(params_, q, Mr);
  }
  void reduced_velocity_terms(const double* q, const double* qd, double* vr) const noexcept override {
    K::reduced_velocity_terms(params_, q, qd, vr);
  }
  void reduced_gravity(const double* q, double* gr) const noexcept override {
    K::reduced_gravity(params_, q, gr);
  }
  void reduced_model(const double* q, const double* qd, double* Mr, double* vr,
                     double* gr) const noexcept override {
    K::reduced_model(params_, q, qd, Mr, vr, gr);
  }
  void constraint_system(const double* q, double* phi, double* A) const noexcept override {
    if constexpr (requires { &K::constraint_system; }) {
      K::constraint_system(params_, q, phi, A);
    } else {
      K::constraints(params_, q, phi);
      K::constraint_jacobian(params_, q, A);
    }
  }
  void reduced_dynamics(const double* q, const double* qd, double* Mr, double* vr, double* gr, double* Q,
                        double* C, double* D) const noexcept override {
    if constexpr (requires { &K::reduced_dynamics; }) {
      K::reduced_dynamics(params_, q, qd, Mr, vr, gr, Q, C, D);
    } else {
      K::reduced_model(params_, q, qd, Mr, vr, gr);
      K::actuation(params_, q, Q);
      K::complement(params_, q, C);
      K::complement_bias(params_, q, qd, D);
    }
  }
  void point_positions(const double* q, double* r) const noexcept override {
    K::point_positions(params_, q, r);
  }
  void point_jacobian(const double* q, double* J) const noexcept override {
    K::point_jacobian(params_, q, J);
  }
  void point_bias(const double* q, const double* qd, double* c) const noexcept override {
    K::point_bias(params_, q, qd, c);
  }

 private:
  Params params_;
};

}  // namespace mechgen::runtime
