// regressor_option_test — the regressor is opt-in (mechgen --regressor, docs/cli.md):
//   * without it, rr's files have neither regressor() nor base_parameters(), the header says
//     has_regressor = false and defines no n_base_parameters, and the report shows no theta_b;
//     a kernel set built so (rr_plain, mechgen_add_model without the option) is told apart at
//     compile time;
//   * with it, the files and the report are byte for byte the committed generated/rr.* (which
//     the build makes with --regressor).
#include "file_support.hpp"
#include "generate.hpp"
#include "load_description.hpp"

#include "rr_plain.hpp"

#include <gtest/gtest.h>

#include <string>

namespace mechgen {
namespace {

Generated rr(bool regressor) {
  GenerateOptions options{MECHGEN_TEMPLATE_DIR, "rr.yaml"};
  options.report = true;
  options.regressor = regressor;
  return generate(load_description(MECHGEN_SOURCE_DIR "/mechanisms/rr.yaml"), options);
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(RegressorOption, WithoutItNothingOfTheRegressorIsEmitted) {
  const Generated g = rr(false);
  EXPECT_TRUE(has(g.kernels.header, "inline constexpr bool has_regressor = false;"));
  for (const std::string& text : {g.kernels.header, g.kernels.source}) {
    EXPECT_FALSE(has(text, "void regressor(")) << text;
    EXPECT_FALSE(has(text, "void base_parameters(")) << text;
    EXPECT_FALSE(has(text, "n_base_parameters =")) << text;
    EXPECT_FALSE(has(text, "base_parameter_names{")) << text;
  }
  ASSERT_TRUE(g.report);
  EXPECT_FALSE(has(*g.report, "\\theta_b"));
  EXPECT_TRUE(has(*g.report, "M^{\\#}"));  // the report's reduced model is there
}

TEST(RegressorOption, WithItTheFilesAreTheCommittedOnes) {
  const Generated g = rr(true);
  EXPECT_TRUE(has(g.kernels.header, "inline constexpr bool has_regressor = true;"));
  // EXPECT_TRUE, not EXPECT_EQ: a failure would print two whole files.
  EXPECT_TRUE(g.kernels.header == file_support::slurp(MECHGEN_SOURCE_DIR "/generated/rr.hpp"));
  EXPECT_TRUE(g.kernels.source == file_support::slurp(MECHGEN_SOURCE_DIR "/generated/rr.cpp"));
  ASSERT_TRUE(g.report);
  EXPECT_TRUE(*g.report == file_support::slurp(MECHGEN_SOURCE_DIR "/generated/rr.md"));
  EXPECT_TRUE(has(*g.report, "\\theta_b"));
}

// What code can test at compile time of a kernel set made without --regressor.
template <class K>
constexpr bool declares_regressor = requires { K::n_base_parameters; K::base_parameter_names; &K::regressor; };

TEST(RegressorOption, AKernelSetWithoutItSaysSoAtCompileTime) {
  static_assert(!rr_plain::has_regressor && !rr_plain::Kernels::has_regressor);
  static_assert(!declares_regressor<rr_plain::Kernels>);
  static_assert(rr_plain::Kernels::n_independent == 2);  // the rest of the interface is there
}

}  // namespace
}  // namespace mechgen
