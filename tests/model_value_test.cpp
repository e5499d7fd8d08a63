// model_value_test.cpp — the derived model is a value: once derive_mechanism has returned, its
// Description may be overwritten and destroyed, and the kernels and the report made from the
// model alone are byte for byte those of the ordinary generation. Under the sanitizer build a
// model that still pointed into the description would also be a use after free.
#include "generate.hpp"
#include "load_description.hpp"
#include "mechanism_model.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <ostream>
#include <string>
#include <utility>

namespace mechgen {
namespace {

struct Case {
  std::string file;
  bool fold = false;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.file << (c.fold ? " folded" : ""); }

GenerateOptions options(const Case& c) { return {MECHGEN_TEMPLATE_DIR, c.file, true, c.fold, true}; }

// Every name, number and text the model could read from the description replaced by another:
// a model that still reached into it would emit or report something else.
void overwrite(Description& d) {
  const GiNaC::symbol other("overwritten");
  const Expr one{GiNaC::numeric(1), {}};
  d.name = "overwritten";
  d.summary = "overwritten";
  d.planar = !d.planar;
  d.gravity = {one, one, one, {}};
  for (Parameter& p : d.parameters) {
    p.name += "_overwritten";
    p.symbol = other;
    p.default_value = 17;
  }
  for (Subsystem& s : d.subsystems) {
    s.name += "_overwritten";
    for (Coordinate& c : s.coordinates) c = {c.name + "_overwritten", other, other, other, {}};
    s.speeds.clear();
    for (Frame& f : s.frames) f.name += "_overwritten";
    for (RigidBody& b : s.bodies) b = {};
    for (PointMass& m : s.masses) m = {};
    for (Point& p : s.points) p = {};
  }
  for (Actuator& a : d.actuators) a = {"overwritten", "overwritten", {}};
  for (Coupling& c : d.couplings) c = {"overwritten", "overwritten", {}};
  for (auto& [name, value] : d.assembly) value = one;
  if (d.balance) *d.balance = Balance{};
}

// derive, overwrite and destroy the description, then balance, report, fold and emit.
Generated from_the_model_alone(const Case& c) {
  auto d = std::make_unique<Description>(load_description(MECHGEN_SOURCE_DIR "/mechanisms/" + c.file));
  MechanismModel model = derive_mechanism(*d);
  overwrite(*d);
  d.reset();
  return generate(std::move(model), options(c));
}

class ModelValue : public ::testing::TestWithParam<Case> {};

TEST_P(ModelValue, KernelsAndReportNeedNoDescription) {
  const Case& c = GetParam();
  const Generated alone = from_the_model_alone(c);
  const Generated usual = generate(load_description(MECHGEN_SOURCE_DIR "/mechanisms/" + c.file), options(c));
  EXPECT_EQ(alone.kernels.header_name, usual.kernels.header_name);
  EXPECT_EQ(alone.kernels.source_name, usual.kernels.source_name);
  // EXPECT_TRUE, not EXPECT_EQ: a failure would print two files of up to a megabyte.
  EXPECT_TRUE(alone.kernels.header == usual.kernels.header) << c.file << ": the headers differ";
  EXPECT_TRUE(alone.kernels.source == usual.kernels.source) << c.file << ": the sources differ";
  ASSERT_TRUE(alone.report && usual.report);
  EXPECT_TRUE(*alone.report == *usual.report) << c.file << ": the reports differ";
}

// Serial and closed, planar and spatial, point masses, speeds, balancing of the whole mechanism
// (shared loads) and of chosen subsystems, folded parameters.
INSTANTIATE_TEST_SUITE_P(Mechanisms, ModelValue,
                         ::testing::Values(Case{"rr_balanced.yaml"}, Case{"rr_masses.yaml"}, Case{"point_mass.yaml"},
                                           Case{"five_bar_balanced.yaml"}, Case{"spatial_arm.yaml"},
                                           Case{"delta_balanced.yaml"}, Case{"rr.yaml", true}),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           std::string name = info.param.file.substr(0, info.param.file.find('.'));
                           return name + (info.param.fold ? "_folded" : "");
                         });

}  // namespace
}  // namespace mechgen
