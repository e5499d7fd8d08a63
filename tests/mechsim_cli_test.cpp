// mechsim_cli_test — the mechsim binary as users and scripts call it (tools/mechsim.cpp): JSON with
// the documented keys on stdout and exit 0; on bad input exit 1 and exactly one line on stderr.
#include "file_support.hpp"
#include "process_support.hpp"
#include "tools/message_text.hpp"

#include "runtime/dynamics.hpp"
#include "runtime/model.hpp"
#include "runtime/registry.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <span>
#include <stdexcept>
#include <sstream>
#include <string>
#include <string_view>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace {

using file_support::slurp;
using process_support::quoted;
using process_support::RunResult;

RunResult mechsim(const std::vector<std::string>& args, int timeout_s = 0) {
  return process_support::run(MECHSIM_PATH, args, "", timeout_s);
}

// Bad input: exit 1, nothing on stdout, one line "mechsim: error: ..." on stderr.
void expect_rejected(const std::vector<std::string>& args, const std::string& reason_part, int timeout_s = 0) {
  std::string shown;  // for a failure's message: arguments to 200 characters, as the output to 500
  for (const auto& a : args) shown += a.substr(0, 200) + " ";
  const RunResult r = mechsim(args, timeout_s);
  EXPECT_EQ(r.exit_code, 1) << shown;
  EXPECT_EQ(r.out, "") << shown;
  EXPECT_EQ(r.err.rfind("mechsim: error: ", 0), 0u) << shown << "\n" << r.err.substr(0, 500);
  ASSERT_FALSE(r.err.empty()) << shown;
  EXPECT_EQ(r.err.back(), '\n') << shown;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << shown << "\n" << r.err.substr(0, 500);
  EXPECT_NE(r.err.find(reason_part), std::string::npos) << shown << "\n" << r.err.substr(0, 500);
}

TEST(MechsimCli, ListsTheBuiltInMechanisms) {
  const RunResult r = mechsim({"list"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, "delta\ndelta_balanced\ndelta_rods\nfive_bar\nfive_bar_balanced\nfive_bar_counter_masses\nfive_bar_springs\npoint_mass\nrr\nrr_balanced\nrr_masses\nspatial_arm\nspring_arm\nspring_arm_balanced\n");
  EXPECT_EQ(r.err, "");
}

TEST(MechsimCli, InfoGivesNamesAndDefaults) {
  const RunResult r = mechsim({"info", "rr"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["mechanism"], "rr");
  EXPECT_EQ(j["coordinates"], nlohmann::json({"th1", "th2"}));
  EXPECT_EQ(j["independent"], nlohmann::json({"th1", "th2"}));
  EXPECT_EQ(j["actuators"], nlohmann::json({"tau1", "tau2"}));
  EXPECT_EQ(j["parameters"]["l1"], 0.25);
  EXPECT_EQ(j["parameters"]["g"], 9.81);
  EXPECT_EQ(j["parameters"].size(), 9u);
  EXPECT_EQ(j["coordinate_units"], nlohmann::json({"rad", "rad"}));
}

// Units come from the kinematics (docs/format.md "Coordinate units"): the five-bar's effector
// coordinates are lengths, its joint angles angles.
TEST(MechsimCli, InfoGivesTheCoordinatesUnits) {
  const RunResult r = mechsim({"info", "five_bar"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["coordinates"], nlohmann::json({"x", "y", "th11", "th12", "th21", "th22"}));
  EXPECT_EQ(j["coordinate_units"], nlohmann::json({"m", "m", "rad", "rad", "rad", "rad"}));
}

TEST(MechsimCli, EvalInverseDynamicsMatchesCaseRR1) {
  const RunResult r = mechsim({"eval", "rr", "--q", "th1=0.3,th2=-0.7", "--qd", "th1=1.2,th2=-0.5",
                         "--qdd", "th1=0.4,th2=2.0"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"mechanism", "coordinates", "independent", "actuators", "params", "q", "qd",
                          "M", "v", "g", "tau"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_FALSE(j.contains("qdd"));
  EXPECT_EQ(j["mechanism"], "rr");
  EXPECT_EQ(j["params"].size(), 9u);
  EXPECT_EQ(j["q"]["th1"], 0.3);  // inputs round-trip exactly
  EXPECT_EQ(j["qd"]["th2"], -0.5);
  ASSERT_EQ(j["M"].size(), 2u);
  ASSERT_EQ(j["M"][0].size(), 2u);
  // The rr numbers of docs/method.md §4.1 (1e-12 relative: the JSON carries full precision).
  EXPECT_NEAR(j["M"][0][0].get<double>(), 1.1923242498965544e-1, 1e-12 * 0.12);
  EXPECT_NEAR(j["v"][1].get<double>(), -2.2264163270934603e-2, 1e-12 * 0.023);
  EXPECT_NEAR(j["g"][0].get<double>(), 3.6789736892088156, 1e-12 * 3.7);
  EXPECT_NEAR(j["tau"]["tau1"].get<double>(), 3.7817309209253138, 1e-12 * 3.8);
  EXPECT_NEAR(j["tau"]["tau2"].get<double>(), 8.9214472343915354e-1, 1e-12 * 0.9);
}

TEST(MechsimCli, EvalForwardDynamicsInvertsInverse) {
  // tau of RR-1 gives back its accelerations.
  const RunResult r = mechsim({"eval", "rr", "--q", "th1=0.3,th2=-0.7", "--qd", "th1=1.2,th2=-0.5", "--tau",
                         "tau1=3.7817309209253138,tau2=8.9214472343915354e-1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j.contains("tau"));
  EXPECT_NEAR(j["qdd"]["th1"].get<double>(), 0.4, 1e-11);
  EXPECT_NEAR(j["qdd"]["th2"].get<double>(), 2.0, 1e-11);
}

TEST(MechsimCli, EvalDefaultsAndParameters) {
  const RunResult r = mechsim({"eval", "point_mass", "--q", "x=1,y=2", "--param", "m=2.5", "--tau", "fy=1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["params"]["m"], 2.5);
  EXPECT_EQ(j["qd"]["x"], 0.0);  // missing rates are 0
  EXPECT_EQ(j["M"], nlohmann::json::parse("[[2.5, 0.0], [0.0, 2.5]]"));
  EXPECT_EQ(j["qdd"]["x"], 0.0);
  EXPECT_NEAR(j["qdd"]["y"].get<double>(), 1 / 2.5 - 9.81, 1e-14);
}

TEST(MechsimCli, BadInputExitsOneWithOneLine) {
  const std::vector<std::string> rr = {"eval", "rr", "--q", "th1=0.3,th2=-0.7"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = rr;
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  expect_rejected({}, "subcommand");
  expect_rejected({"info"}, "NAME");
  expect_rejected({"info", "nope"}, "unknown mechanism 'nope' (mechanisms: delta, delta_balanced, delta_rods, five_bar, five_bar_balanced, five_bar_counter_masses, five_bar_springs, point_mass, rr, rr_balanced, rr_masses, spatial_arm, spring_arm, spring_arm_balanced)");
  expect_rejected({"eval", "nope", "--q", "x=1"}, "unknown mechanism 'nope'");
  expect_rejected({"eval", "rr"}, "--q");
  expect_rejected({"eval", "rr", "--q", "th1=0.3,th3=1"},
                  "unknown coordinate 'th3' in --q (coordinates: th1, th2)");
  expect_rejected({"eval", "rr", "--q", "th1=0.3"}, "missing coordinate 'th2' in --q");
  expect_rejected({"eval", "rr", "--q", "th1=0.3,th2=abc"}, "value 'abc' of 'th2' in --q is not a number");
  expect_rejected({"eval", "rr", "--q", "th1=0.3,th2=0.1x"}, "not a number");
  expect_rejected({"eval", "rr", "--q", "th1=0.3,th2="}, "missing value for 'th2' in --q");
  expect_rejected({"eval", "rr", "--q", "th1=0.3,th2"}, "expected NAME=VALUE in --q");
  expect_rejected({"eval", "rr", "--q", "th1=0.3,,th2=1"}, "empty entry in --q");
  expect_rejected({"eval", "rr", "--q", "th1=nan,th2=0"}, "is not finite");
  expect_rejected({"eval", "rr", "--q", "th1=inf,th2=0"}, "is not finite");
  expect_rejected({"eval", "rr", "--q", "th1=1e999,th2=0"}, "out of range");
  expect_rejected({"eval", "rr", "--q", "th1=0.3,th2=1,th1=2"}, "duplicate 'th1' in --q");
  expect_rejected(with({"--param", "l9=1"}), "unknown parameter 'l9' in --param (parameters: l1, l2,");
  expect_rejected(with({"--param", "m1=1,m1=2"}), "duplicate 'm1' in --param");
  expect_rejected(with({"--qd", "th9=1"}), "unknown coordinate 'th9' in --qd");
  expect_rejected(with({"--qdd", "x=1"}), "unknown independent coordinate 'x' in --qdd (independent: th1, th2)");
  expect_rejected(with({"--tau", "tau3=1"}), "unknown actuator 'tau3' in --tau (actuators: tau1, tau2)");
  expect_rejected(with({"--tau", "tau1=1", "--qdd", "th1=1"}), "cannot be combined");
  expect_rejected(with({"--bogus"}), "--bogus");
}

TEST(MechsimCli, SerialHasNoConstraintResidual) {
  const RunResult r = mechsim({"eval", "rr", "--q", "th1=0.3,th2=-0.7"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["constraint_residual"], 0.0);
}

// ---- closed chains: five_bar ------------------------------------------------------------------

const std::vector<std::string> five_bar_coordinates = {"x", "y", "th11", "th12", "th21", "th22"};

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

// "x=..,y=.." from a JSON object of named values (full precision).
std::string assignments(const nlohmann::json& values, const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ",") + n + "=" + number(values.at(n).get<double>());
  return out;
}

std::vector<double> ordered(const nlohmann::json& values) {
  std::vector<double> v;
  for (const auto& n : five_bar_coordinates) v.push_back(values.at(n).get<double>());
  return v;
}

nlohmann::json eval_ok(const std::vector<std::string>& args) {
  const RunResult r = mechsim(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
}

// The kernels' view of a state, through the runtime's registry.
struct FiveBarKernels {
  std::unique_ptr<mechgen::runtime::Model> model = mechgen::runtime::make_model("five_bar");
  std::vector<double> phi(const std::vector<double>& q) const {
    std::vector<double> out(4);
    model->constraints(q.data(), out.data());
    return out;
  }
  // A x + b (b = 0 for rates).
  std::vector<double> level(const std::vector<double>& q, const std::vector<double>& qd,
                            const std::vector<double>& x, bool with_bias) const {
    std::vector<double> A(24), b(4, 0.0), out(4);
    model->constraint_jacobian(q.data(), A.data());
    if (with_bias) model->constraint_bias(q.data(), qd.data(), b.data());
    for (int i = 0; i < 4; ++i) {
      out[i] = b[i];
      for (int j = 0; j < 6; ++j) out[i] += A[i * 6 + j] * x[j];
    }
    return out;
  }
};

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

const std::vector<std::string> done_when = {"eval", "five_bar", "--q", "th11=2.1,th21=1.0", "--qd",
                                            "th11=1,th21=-0.5", "--qdd", "th11=3,th21=2"};

TEST(MechsimCliClosedChain, ActuatedAnglesGiveAConsistentState) {
  const auto j = eval_ok(done_when);
  ASSERT_FALSE(j.empty());
  for (const char* key : {"constraint_residual", "q", "qd", "qdd", "M", "v", "g", "tau"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_LE(j["constraint_residual"].get<double>(), 1e-12);
  for (const char* key : {"q", "qd", "qdd"}) EXPECT_EQ(j[key].size(), 6u) << key;
  EXPECT_EQ(j["q"]["th11"], 2.1);  // given values are kept exactly
  EXPECT_EQ(j["q"]["th21"], 1.0);
  EXPECT_EQ(j["qd"]["th11"], 1.0);
  EXPECT_EQ(j["qdd"]["th21"], 2.0);
  EXPECT_EQ(j["M"].size(), 2u);
  EXPECT_EQ(j["tau"].size(), 2u);

  // The loop closes: both leg tips, from the returned angles alone (docs/method.md §4.2), are at (x, y).
  const double l1 = j["params"]["l1"], l2 = j["params"]["l2"], d = j["params"]["d"];
  const auto& q = j["q"];
  const double x = q["x"], y = q["y"], t11 = q["th11"], t12 = q["th12"], t21 = q["th21"], t22 = q["th22"];
  EXPECT_NEAR(-d / 2 + l1 * std::cos(t11) + l2 * std::cos(t11 + t12), x, 1e-12);
  EXPECT_NEAR(l1 * std::sin(t11) + l2 * std::sin(t11 + t12), y, 1e-12);
  EXPECT_NEAR(d / 2 + l1 * std::cos(t21) + l2 * std::cos(t21 + t22), x, 1e-12);
  EXPECT_NEAR(l1 * std::sin(t21) + l2 * std::sin(t21 + t22), y, 1e-12);
  EXPECT_LT(t12, 0);  // the guess's assembly mode: elbows out
  EXPECT_GT(t22, 0);

  // The rates and accelerations satisfy A q' = 0 and A q'' + b = 0.
  const FiveBarKernels k;
  EXPECT_LE(max_abs(k.level(ordered(q), {}, ordered(j["qd"]), false)), 1e-12);
  EXPECT_LE(max_abs(k.level(ordered(q), ordered(j["qd"]), ordered(j["qdd"]), true)), 1e-11);

  // x, y back as --q (and x', y', x'', y'') give the same state and the same torques.
  const auto back = eval_ok({"eval", "five_bar", "--q", assignments(q, {"x", "y"}), "--qd",
                             assignments(j["qd"], {"x", "y"}), "--qdd", assignments(j["qdd"], {"x", "y"})});
  ASSERT_FALSE(back.empty());
  for (const auto& n : five_bar_coordinates) {
    EXPECT_NEAR(back["q"][n].get<double>(), q[n].get<double>(), 1e-12) << n;
    EXPECT_NEAR(back["qd"][n].get<double>(), j["qd"][n].get<double>(), 1e-11) << n;
    EXPECT_NEAR(back["qdd"][n].get<double>(), j["qdd"][n].get<double>(), 1e-10) << n;
  }
  for (const char* a : {"tau1", "tau2"})
    EXPECT_NEAR(back["tau"][a].get<double>(), j["tau"][a].get<double>(), 1e-10) << a;
}

TEST(MechsimCliClosedChain, NoRatesGivenMeansAtRest) {
  const auto j = eval_ok({"eval", "five_bar", "--q", "x=0,y=0.3"});
  ASSERT_FALSE(j.empty());
  for (const auto& n : five_bar_coordinates) EXPECT_EQ(j["qd"][n], 0.0) << n;
  EXPECT_FALSE(j.contains("qdd"));
  EXPECT_FALSE(j.contains("tau"));
  // The five-bar's effector at (0, 0.3): the posture in this assembly mode.
  EXPECT_NEAR(j["q"]["th11"].get<double>(), 2.1351228961908681, 1e-12);
  EXPECT_NEAR(j["q"]["th22"].get<double>(), 1.7721542475852274, 1e-12);
}

TEST(MechsimCliClosedChain, ConsistentOverDeterminedInputIsAccepted) {
  const auto j = eval_ok(done_when);
  ASSERT_FALSE(j.empty());
  const std::string all_q = assignments(j["q"], five_bar_coordinates);
  const auto all = eval_ok({"eval", "five_bar", "--q", all_q, "--qd", assignments(j["qd"], five_bar_coordinates)});
  ASSERT_FALSE(all.empty());
  EXPECT_EQ(all["q"], j["q"]);  // every value given: kept as given
  EXPECT_EQ(all["qd"], j["qd"]);
  EXPECT_LE(all["constraint_residual"].get<double>(), 1e-12);
  // Partly over-determined: x, y and th11.
  const auto part = eval_ok({"eval", "five_bar", "--q", assignments(j["q"], {"x", "y", "th11"})});
  ASSERT_FALSE(part.empty());
  for (const auto& n : five_bar_coordinates)
    EXPECT_NEAR(part["q"][n].get<double>(), j["q"][n].get<double>(), 1e-12) << n;
}

TEST(MechsimCliClosedChain, InconsistentInputIsRejectedNamingTheConstraint) {
  const auto j = eval_ok(done_when);
  ASSERT_FALSE(j.empty());
  nlohmann::json q = j["q"];
  q["th22"] = q["th22"].get<double>() + 0.01;
  // The constraint the kernels find most violated, and by how much.
  const FiveBarKernels k;
  const std::vector<double> phi = k.phi(ordered(q));
  const auto worst = static_cast<std::size_t>(
      std::max_element(phi.begin(), phi.end(), [](double a, double b) { return std::abs(a) < std::abs(b); }) -
      phi.begin());
  ASSERT_GE(worst, 2u);  // a row of leg 2
  char violated[32];
  std::snprintf(violated, sizeof violated, "%.3g", std::abs(phi[worst]));
  expect_rejected({"eval", "five_bar", "--q", assignments(q, five_bar_coordinates)},
                  "inconsistent coordinates: constraint '" + std::string(k.model->constraint_names()[worst]) +
                      "' violated by " + violated);

  nlohmann::json qd = j["qd"];
  qd["x"] = qd["x"].get<double>() + 0.1;
  expect_rejected({"eval", "five_bar", "--q", assignments(j["q"], {"th11", "th21"}), "--qd",
                   assignments(qd, five_bar_coordinates)},
                  "inconsistent rates: constraint '");
}

TEST(MechsimCliClosedChain, ForwardDynamicsSatisfiesTheConstraintsAndRoundTrips) {
  const std::vector<std::string> state = {"eval", "five_bar", "--q", "th11=2.1,th21=1.0", "--qd", "th11=1,th21=-0.5"};
  std::vector<std::string> forward = state;
  forward.insert(forward.end(), {"--tau", "tau1=0.7,tau2=-0.4"});
  const auto j = eval_ok(forward);
  ASSERT_FALSE(j.empty());
  ASSERT_EQ(j["qdd"].size(), 6u);
  EXPECT_FALSE(j.contains("tau"));
  const FiveBarKernels k;
  const std::vector<double> residual = k.level(ordered(j["q"]), ordered(j["qd"]), ordered(j["qdd"]), true);
  EXPECT_LE(max_abs(residual), 1e-12 * (1 + max_abs(ordered(j["qdd"]))));

  // Those accelerations, given by the actuated angles or by x, y, give back the torques.
  for (const std::vector<std::string>& names : {std::vector<std::string>{"th11", "th21"},
                                               std::vector<std::string>{"x", "y"}}) {
    std::vector<std::string> inverse = state;
    inverse.insert(inverse.end(), {"--qdd", assignments(j["qdd"], names)});
    const auto back = eval_ok(inverse);
    ASSERT_FALSE(back.empty());
    EXPECT_NEAR(back["tau"]["tau1"].get<double>(), 0.7, 1e-10) << names[0];
    EXPECT_NEAR(back["tau"]["tau2"].get<double>(), -0.4, 1e-10) << names[0];
    for (const auto& n : five_bar_coordinates)
      EXPECT_NEAR(back["qdd"][n].get<double>(), j["qdd"][n].get<double>(), 1e-10) << n;
  }
}

// Given only independent coordinates, a closed chain's missing independent rates and
// accelerations are 0, as on a serial mechanism: `--qd x=1` is `--qd x=1,y=0` (five-bar), and
// the Delta's `--qd x=0.1` is x' = 0.1, y' = z' = 0; the dependent ones follow from A q' = 0.
TEST(MechsimCliClosedChain, MissingIndependentRatesAreZero) {
  const auto eval = [](const std::vector<std::string>& args) {
    const RunResult r = mechsim(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json();
  };
  const auto part = eval({"eval", "five_bar", "--q", "x=0,y=0.3", "--qd", "x=1", "--qdd", "y=2"});
  const auto full = eval({"eval", "five_bar", "--q", "x=0,y=0.3", "--qd", "x=1,y=0", "--qdd", "x=0,y=2"});
  ASSERT_FALSE(part.empty());
  ASSERT_FALSE(full.empty());
  EXPECT_EQ(part["qd"], full["qd"]);
  EXPECT_EQ(part["qdd"], full["qdd"]);
  EXPECT_EQ(part["tau"], full["tau"]);
  EXPECT_NE(part["qd"]["th11"].get<double>(), 0.0);  // the dependent rates were solved, not zeroed
  const auto delta = eval({"eval", "delta", "--q", "x=0.1,y=0,z=-0.8", "--qd", "x=0.1"});
  ASSERT_FALSE(delta.empty());
  EXPECT_EQ(delta["qd"]["x"], 0.1);
  EXPECT_EQ(delta["qd"]["y"], 0.0);
  EXPECT_EQ(delta["qd"]["z"], 0.0);
  EXPECT_NE(delta["qd"]["th1"].get<double>(), 0.0);
}

TEST(MechsimCliClosedChain, UnsolvableInputExitsOneWithOneLine) {
  expect_rejected({"eval", "five_bar", "--q", "th11=2.1"}, "--q: the given coordinates do not determine the posture");
  expect_rejected({"eval", "five_bar", "--q", "x=0,y=0.6"}, "--q: out of reach: the loops close only up to x = 0, y = 0.489898");
  // (x, y) at l1 + l2 from leg 1's base: the leg is stretched.
  expect_rejected({"eval", "five_bar", "--q", "x=" + number(-0.1 + 0.5 * std::cos(M_PI / 3)) + ",y=" +
                                                    number(0.5 * std::sin(M_PI / 3))},
                  "--q: the path from the start meets a singular posture");
  // A dependent rate alone leaves the motion free (x, y given alone would have their missing
  // partner at 0: MissingIndependentRatesAreZero).
  expect_rejected({"eval", "five_bar", "--q", "x=0,y=0.3", "--qd", "th11=1"},
                  "--qd: the given rates do not determine the motion");
  expect_rejected({"eval", "five_bar", "--q", "x=0,y=0.3", "--qdd", "th12=1"},
                  "--qdd: the given accelerations do not determine");
  expect_rejected({"eval", "five_bar", "--q", "x=0,y=0.3", "--qdd", "th9=1"},
                  "unknown coordinate 'th9' in --qdd (coordinates: x, y, th11, th12, th21, th22)");
}

// ---- balanced mechanisms: info's closed forms, eval's values --------------------------------

// The value of a closed form's right-hand side as `info` prints it (numbers, names, + - * /,
// parentheses), the names taken from `values`.
class FormulaValue {
 public:
  FormulaValue(std::string_view text, const nlohmann::json& values) : text_(text), values_(values) {}
  double value() {
    const double v = sum();
    if (pos_ != text_.size()) throw std::runtime_error("unexpected '" + std::string(text_.substr(pos_)) + "'");
    return v;
  }

 private:
  double sum() {
    double v = product();
    while (skip(), pos_ < text_.size() && (text_[pos_] == '+' || text_[pos_] == '-'))
      v = text_[pos_++] == '+' ? v + product() : v - product();
    return v;
  }
  double product() {
    double v = factor();
    while (skip(), pos_ < text_.size() && (text_[pos_] == '*' || text_[pos_] == '/'))
      v = text_[pos_++] == '*' ? v * factor() : v / factor();
    return v;
  }
  double factor() {
    skip();
    if (text_[pos_] == '-') return ++pos_, -factor();
    if (text_[pos_] == '(') {
      ++pos_;
      const double v = sum();
      skip();
      if (text_[pos_++] != ')') throw std::runtime_error("expected ')'");
      return v;
    }
    const std::size_t start = pos_;
    if (std::isdigit(static_cast<unsigned char>(text_[pos_]))) {
      while (pos_ < text_.size() && (std::isdigit(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '.')) ++pos_;
      return std::stod(std::string(text_.substr(start, pos_ - start)));
    }
    while (pos_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_')) ++pos_;
    if (pos_ == start) throw std::runtime_error("unexpected '" + std::string(text_.substr(pos_)) + "'");
    return values_.at(std::string(text_.substr(start, pos_ - start))).get<double>();
  }
  void skip() {
    while (pos_ < text_.size() && text_[pos_] == ' ') ++pos_;
  }
  std::string_view text_;
  const nlohmann::json& values_;
  std::size_t pos_ = 0;
};

// info's closed forms ("L1 = ...") evaluated at `params`, by unknown.
std::map<std::string, double> closed_form_values(const nlohmann::json& info, const nlohmann::json& params) {
  std::map<std::string, double> out;
  for (const auto& form : info.at("balance").at("closed_forms")) {
    const std::string text = form.get<std::string>();
    const auto equals = text.find(" = ");
    if (equals == std::string::npos) throw std::runtime_error("not NAME = FORM: " + text);
    out[text.substr(0, equals)] = FormulaValue(std::string_view(text).substr(equals + 3), params).value();
  }
  return out;
}

// The balanced arm by the static moments about each joint (counter-mass Mi at Li on link i): link
// 2's centre of mass at the elbow, link 1's and everything beyond it at the shoulder.
std::map<std::string, double> rr_balance_by_hand(const nlohmann::json& p) {
  auto v = [&](const char* n) { return p.at(n).get<double>(); };
  return {{"L1", -(v("m1") * v("lg1") + (v("m2") + v("M2")) * v("l1")) / v("M1")},
          {"L2", -v("m2") * v("lg2") / v("M2")}};
}

// The balanced five-bar: each leg the balanced arm carrying half the payload mP at its tip (the
// share info's fixed_by names).
std::map<std::string, double> five_bar_balance_by_hand(const nlohmann::json& p) {
  auto v = [&](const std::string& n) { return p.at(n).get<double>(); };
  std::map<std::string, double> out;
  for (const std::string leg : {"1", "2"}) {
    const double tip = v("mP") / 2, M2 = v("M" + leg + "2");
    out["L" + leg + "2"] = -(v("m2") * v("lg2") + tip * v("l2")) / M2;
    out["L" + leg + "1"] = -(v("m1") * v("lg1") + (v("m2") + M2 + tip) * v("l1")) / v("M" + leg + "1");
  }
  return out;
}

void expect_same_values(const std::map<std::string, double>& actual, const std::map<std::string, double>& expected,
                        const std::string& where) {
  ASSERT_EQ(actual.size(), expected.size()) << where;
  for (const auto& [name, value] : expected) {
    ASSERT_TRUE(actual.contains(name)) << where << ": " << name;
    EXPECT_NEAR(actual.at(name), value, 1e-12 * std::abs(value)) << where << ": " << name;
  }
}

std::map<std::string, double> balance_of(const nlohmann::json& eval) {
  std::map<std::string, double> out;
  for (const auto& [name, value] : eval.at("balance").items()) out[name] = value.get<double>();
  return out;
}

// rr_balanced: the closed forms printed by info are the static moments, at the defaults the
// reference case BAL (tests/data/cases.json: L1 = -6/25, L2 = -2/25, M# constant and exact);
// eval re-balances after --param.
TEST(MechsimCliBalance, RRBalancedClosedFormsAndValuesAreTheStaticMoments) {
  const auto info = eval_ok({"info", "rr_balanced"});
  ASSERT_FALSE(info.empty());
  const auto& b = info.at("balance");
  EXPECT_EQ(b.at("unknowns"), nlohmann::json({"L1", "L2"}));
  EXPECT_TRUE(b.at("fixed_by").empty());  // a unique solution
  EXPECT_EQ(b.at("mass_matrix_constant"), true);
  EXPECT_EQ(b.at("velocity_terms_vanish"), true);
  const auto& defaults = info.at("parameters");
  expect_same_values(closed_form_values(info, defaults), {{"L1", -6.0 / 25}, {"L2", -2.0 / 25}}, "closed forms");
  // The unknowns are printed solved, not as the description's placeholders (L1: -0.15).
  expect_same_values(b.at("values").get<std::map<std::string, double>>(), {{"L1", -6.0 / 25}, {"L2", -2.0 / 25}}, "info values");
  EXPECT_NEAR(defaults.at("L1").get<double>(), -6.0 / 25, 1e-15);
  expect_same_values(closed_form_values(info, defaults), rr_balance_by_hand(defaults), "by hand");
  const auto at_defaults = eval_ok({"eval", "rr_balanced", "--q", "th1=0.3,th2=-0.7"});
  expect_same_values(balance_of(at_defaults), {{"L1", -6.0 / 25}, {"L2", -2.0 / 25}}, "eval");
  const double exact_M[2][2] = {{773.0 / 2500, 121.0 / 5000}, {121.0 / 5000, 121.0 / 5000}};
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 2; ++c) EXPECT_NEAR(at_defaults["M"][r][c].get<double>(), exact_M[r][c], 1e-12 * 0.31);
  // Other parameters: eval's values, the closed forms and the moments agree, and L1, L2 moved.
  const auto moved = eval_ok({"eval", "rr_balanced", "--param", "M2=3,m1=1.4,lg2=0.1", "--q", "th1=0.4,th2=1.1",
                              "--qd", "th1=1.5,th2=-2"});
  ASSERT_FALSE(moved.empty());
  expect_same_values(balance_of(moved), rr_balance_by_hand(moved.at("params")), "eval --param");
  expect_same_values(closed_form_values(info, moved.at("params")), balance_of(moved), "closed forms --param");
  EXPECT_NE(balance_of(moved).at("L1"), -6.0 / 25);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(moved["g"][i].get<double>(), 0.0, 1e-12 * 9.81) << i;  // balanced: no gravity torque
    EXPECT_NEAR(moved["v"][i].get<double>(), 0.0, 1e-12) << i;           // M# constant: v# = 0 moving too
  }
}

// five_bar_balanced: a one-parameter family, fixed by sharing the payload equally between the
// legs; the closed forms and eval's values are each leg balanced with half the payload.
TEST(MechsimCliBalance, FiveBarBalancedClosedFormsShareThePayloadBetweenTheLegs) {
  const auto info = eval_ok({"info", "five_bar_balanced"});
  ASSERT_FALSE(info.empty());
  const auto& b = info.at("balance");
  EXPECT_EQ(b.at("unknowns"), nlohmann::json({"L11", "L12", "L21", "L22"}));
  ASSERT_EQ(b.at("fixed_by").size(), 1u);
  EXPECT_NE(b.at("fixed_by")[0].get<std::string>().find("shared equally"), std::string::npos) << b.at("fixed_by");
  const auto& defaults = info.at("parameters");
  expect_same_values(closed_form_values(info, defaults), five_bar_balance_by_hand(defaults), "closed forms");
  const auto moved = eval_ok({"eval", "five_bar_balanced", "--param", "mP=0.9,M12=2,M21=3", "--q", "x=0.02,y=0.28"});
  ASSERT_FALSE(moved.empty());
  expect_same_values(balance_of(moved), five_bar_balance_by_hand(moved.at("params")), "eval --param");
  expect_same_values(closed_form_values(info, moved.at("params")), balance_of(moved), "closed forms --param");
  for (int i = 0; i < 2; ++i)  // balanced: g# = 0 at any posture (the payload's weight included)
    EXPECT_NEAR(moved["g"][i].get<double>(), 0.0, 1e-12 * 9.81 * 10) << i;
}

// ---- simulate ------------------------------------------------------------------------------

nlohmann::json simulate(const std::vector<std::string>& extra) {
  std::vector<std::string> args{"simulate"};
  args.insert(args.end(), extra.begin(), extra.end());
  const RunResult r = mechsim(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
}

// The acceptance run: the balanced five-bar on its default circle (5 cm, 1 Hz about (0, 0.3),
// starting 1 cm off it), model-based sliding mode at 1 kHz, RK4 at 1 ms.
TEST(MechsimCliSimulate, FiveBarBalancedSlidingModeTracksTheCircleAndReportsItsSpeed) {
  const auto j = simulate({"five_bar_balanced", "--controller", "smc", "--duration", "2"});
  for (const char* key : {"rms_error", "max_error", "final_error", "peak_torque", "rms_torque",
                          "max_constraint_residual", "steps", "wall_time_s", "realtime_factor", "cpu_time_s"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_FALSE(j.contains("energy_drift"));  // only in free motion
  EXPECT_EQ(j["error_unit"], "m");
  EXPECT_NEAR(j["max_error"].get<double>(), 0.01, 1e-12);  // the initial offset
  // A behaviour bound, not an accuracy one: 1 mm at the end of the run, measured 9.2e-5 m (the
  // sign law's chattering about the surface at a 1 kHz hold; the closed-form error of each law is
  // mechsim_options_test's).
  EXPECT_LE(j["final_error"].get<double>(), 1e-3);
  EXPECT_LE(j["max_constraint_residual"].get<double>(), 1e-13);  // the assembly tolerance; measured 1.7e-16
  // Speed is the benchmarks' (bench/control_bench.cpp): on a shared machine any bound on it is a
  // bound on the load (the cpu factor measured 119-214 with two ctest jobs on two cores). The
  // summary reports it: positive times, and the factor is simulated time over wall time.
  const double wall = j["wall_time_s"].get<double>(), cpu = j["cpu_time_s"].get<double>();
  const double realtime = j["realtime_factor"].get<double>();
  EXPECT_GT(wall, 0.0);
  EXPECT_GT(cpu, 0.0);
  EXPECT_GT(realtime, 0.0);
  EXPECT_NEAR(realtime, 2.0 / wall, 1e-12 * realtime);
  EXPECT_EQ(j["steps"], 2000);
  EXPECT_EQ(j["peak_torque"].size(), 2u);
  EXPECT_GT(j["rms_torque"]["tau1"].get<double>(), 0.0);
  std::printf("five_bar_balanced smc 2 s: final_error %.3g m, residual %.3g, realtime factor %.0f "
              "(wall), %.0f (cpu)\n", j["final_error"].get<double>(), j["max_constraint_residual"].get<double>(),
              realtime, 2.0 / cpu);
}

// Behaviour bounds (each controller converges on each default task): final errors measured 7.6e-6
// to 4.7e-4 (rad or m; the largest is computed torque on rr's sine, the lag of the 1 kHz
// zero-order hold), so 1e-3 only says "converged"; accuracy is checked in closed form by
// mechsim_options_test.
TEST(MechsimCliSimulate, EveryControllerOnEveryDefaultTask) {
  for (const char* c : {"smc", "smc-paper", "ctc"}) {
    const auto fb = simulate({"five_bar_balanced", "--controller", c});
    EXPECT_LE(fb["final_error"].get<double>(), 1e-3) << c;
    const auto rr = simulate({"rr", "--controller", c});  // joint-space sine
    EXPECT_EQ(rr["error_unit"], "rad");
    EXPECT_LE(rr["final_error"].get<double>(), 1e-3) << c;
  }
  // The paper's law and the model-based one on the unbalanced five-bar (v#, g# != 0), and DP5.
  const auto paper = simulate({"five_bar", "--controller", "smc-paper", "--param", "mP=0.2"});
  EXPECT_LE(paper["final_error"].get<double>(), 1e-3);
  const auto dp5 = simulate({"five_bar", "--controller", "ctc", "--integrator", "dp5", "--tol", "1e-10"});
  EXPECT_LE(dp5["final_error"].get<double>(), 1e-3);
}

TEST(MechsimCliSimulate, FreeMotionReportsEnergyDrift) {
  const auto j = simulate({"rr", "--controller", "none", "--duration", "1", "--integrator", "dp5",
                           "--tol", "1e-12", "--dt", "0.01"});
  ASSERT_TRUE(j.contains("energy_drift"));
  EXPECT_LE(j["energy_drift"].get<double>(), 4e-11);  // measured 3.7e-13
  EXPECT_EQ(j["peak_torque"]["tau1"], 0.0);
}

// --param sets both models, --plant-param only the plant: a 20 % heavier plant changes the result,
// and the same value through --param (an exact model again) restores the exact tracking.
TEST(MechsimCliSimulate, PlantParametersMakeModelErrors) {
  const auto exact = simulate({"five_bar", "--controller", "ctc", "--duration", "1"});
  const auto wrong = simulate({"five_bar", "--controller", "ctc", "--duration", "1", "--plant-param", "m1=1.2"});
  const auto both = simulate({"five_bar", "--controller", "ctc", "--duration", "1", "--param", "m1=1.2"});
  EXPECT_GT(wrong["final_error"].get<double>(), 2 * exact["final_error"].get<double>());
  EXPECT_LT(both["final_error"].get<double>(), wrong["final_error"].get<double>());
}

TEST(MechsimCliSimulate, WritesCsv) {
  const std::string path = "/tmp/mechsim_cli_test_" + std::to_string(getpid()) + ".csv";
  (void)simulate({"five_bar", "--duration", "0.1", "--csv", path});
  std::istringstream lines(slurp(path));
  std::remove(path.c_str());
  std::string header, line;
  std::getline(lines, header);
  EXPECT_EQ(header.rfind("t,x,y,th11", 0), 0u) << header;
  int rows = 0;
  while (std::getline(lines, line)) ++rows;
  EXPECT_EQ(rows, 101);  // t = 0, 0.001, ..., 0.1
}

TEST(MechsimCliSimulate, BadInputExitsOneWithOneLine) {
  expect_rejected({"simulate", "nope"}, "unknown mechanism 'nope'");
  expect_rejected({"simulate", "rr", "--controller", "pid"}, "--controller");
  expect_rejected({"simulate", "rr", "--duration", "0"}, "--duration must be positive");
  expect_rejected({"simulate", "rr", "--duration", "nan"}, "--duration");
  expect_rejected({"simulate", "rr", "--dt", "-1e-3"}, "--dt must be positive");
  expect_rejected({"simulate", "rr", "--control-rate", "0"}, "--control-rate must be positive");
  expect_rejected({"simulate", "rr", "--param", "m9=1"}, "unknown parameter 'm9' in --param");
  expect_rejected({"simulate", "rr", "--plant-param", "g=nan"}, "is not finite");
  expect_rejected({"simulate", "rr", "--trajectory", "spiral"}, "unknown trajectory 'spiral'");
  expect_rejected({"simulate", "rr", "--trajectory", "sine:amp=0.1,w=2"}, "unknown key 'w'");
  expect_rejected({"simulate", "five_bar_balanced", "--param", "L11=1"}, "solved by balancing");
  // Out of reach: a circle the five-bar cannot follow ends in one line, not a crash.
  expect_rejected({"simulate", "five_bar", "--trajectory", "circle:cy=0.6"}, "simulation failed");
}

// The paper's law is `smc-paper`; its old name `smc-seed` is refused like any unknown controller
// (CLI11's check, before anything runs), and the help names only the new one.
TEST(MechsimCliSimulate, TheOldNameOfThePapersLawIsRefused) {
  expect_rejected({"simulate", "rr", "--controller", "smc-seed"},
                  "--controller: smc-seed not in {smc,smc-paper,ctc,none}");
  const RunResult help = mechsim({"simulate", "--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("smc-paper (the paper's law"), std::string::npos) << help.out;
  EXPECT_EQ(help.out.find("seed"), std::string::npos) << help.out;
}

TEST(MechsimCli, SingularPosturesAreNamedNeverPrintedAsNaN) {
  // Leg 1 stretched (th12 = 0): C and D would divide by l1 l2 sin(th12).
  expect_rejected({"eval", "five_bar", "--q", "th11=1.2,th12=0"}, "singular posture: the constraints do not fix");
  // The distal links aligned (effector between the elbows): inverse dynamics cannot solve Q u.
  expect_rejected({"eval", "five_bar", "--q", "x=0,y=0.2", "--qdd", "x=0,y=0"},
                  "singular posture: the actuators cannot move the mechanism");
  // The same posture is fine for forward dynamics, which does not invert Q.
  const RunResult r = mechsim({"eval", "five_bar", "--q", "x=0,y=0.2", "--tau", "tau1=0,tau2=0"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("NaN"), std::string::npos);
  EXPECT_EQ(r.out.find("nan"), std::string::npos);
}

TEST(MechsimCliSimulate, ASingularPostureStopsTheRunWithASummary) {
  // The unbalanced five-bar released from rest falls until leg 2 folds (about t = 0.26 s).
  const RunResult r = mechsim({"simulate", "five_bar", "--controller", "none", "--duration", "1"});
  EXPECT_EQ(r.exit_code, 1);
  const auto j = nlohmann::json::parse(r.out);
  const std::string stopped = j.at("stopped");
  EXPECT_EQ(stopped.rfind("singular posture at t=0.2", 0), 0u) << stopped;
  EXPECT_LT(j.at("steps").get<long>(), 1000);
  EXPECT_TRUE(j.at("max_constraint_residual").is_null());
  EXPECT_EQ(r.out.find("NaN"), std::string::npos);
  EXPECT_EQ(r.out.find("nan"), std::string::npos);
  EXPECT_EQ(r.err.rfind("mechsim: error: singular posture at t=", 0), 0u) << r.err;
}

TEST(MechsimCliSimulate, TheDeltaFallingToItsStretchedLegsStopsWithASummary) {
  // Released from rest, the platform falls until all three legs stretch at once (t = 0.24 s), where
  // A° stays diagonal with equal entries: named from each leg's grip, not A°'s condition number.
  const RunResult r = mechsim({"simulate", "delta", "--controller", "none", "--duration", "0.5"});
  EXPECT_EQ(r.exit_code, 1);
  const auto j = nlohmann::json::parse(r.out);
  const std::string stopped = j.at("stopped");
  EXPECT_EQ(stopped.rfind("singular posture at t=0.2", 0), 0u) << stopped;
  EXPECT_EQ(r.out.find("nan"), std::string::npos);
}

TEST(MechsimCliSimulate, ThePointOfASerialArmFollowsACircleInTaskSpace) {
  const RunResult r = mechsim({"simulate", "rr", "--controller", "ctc", "--duration", "1", "--trajectory",
                               "point:tip,circle:cx=0.3,cy=0.1,r=0.05"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("error_unit"), "m");
  EXPECT_LE(j.at("max_error").get<double>(), 1e-3);  // 1 kHz zero-order hold; measured 1.2e-4
}

// ---- spatial mechanisms: delta (closed chain), spatial_arm (serial) ---------------------------

using mechgen::runtime::RowMatrix;

// A JSON object of named values as a vector in the model's coordinate (or actuator) order.
Eigen::VectorXd by_names(const nlohmann::json& values, std::span<const std::string_view> names) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(names.size()));
  for (std::size_t k = 0; k < names.size(); ++k) v(static_cast<Eigen::Index>(k)) = values.at(std::string(names[k])).get<double>();
  return v;
}

std::string vector_assignments(const Eigen::VectorXd& values, const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t k = 0; k < names.size(); ++k)
    out += (out.empty() ? "" : ",") + names[k] + "=" + number(values(static_cast<Eigen::Index>(k)));
  return out;
}

// The Delta given by its platform, moving, with torques: mechsim's q'' is the runtime's forward
// dynamics at mechsim's (q, q'), satisfies A q'' + b = 0, and given back as x'', y'', z'' gives
// back the torques.
TEST(MechsimCliSpatial, DeltaEvalForwardDynamicsIsTheRuntimesAndRoundTrips) {
  const std::vector<std::string> state = {"eval", "delta", "--q", "x=0.05,y=-0.03,z=-0.8", "--qd", "x=0.3,y=0.2,z=-0.1"};
  std::vector<std::string> forward = state;
  forward.insert(forward.end(), {"--tau", "tau1=1.5,tau2=0.5,tau3=-0.2"});
  const auto j = eval_ok(forward);
  ASSERT_FALSE(j.empty());
  auto model = mechgen::runtime::make_model("delta");
  const auto names = model->coordinate_names();
  ASSERT_EQ(j["q"].size(), 6u);
  ASSERT_EQ(j["qdd"].size(), 6u);
  EXPECT_FALSE(j.contains("tau"));
  EXPECT_EQ(j["q"]["z"], -0.8);  // given values are kept exactly
  EXPECT_EQ(j["qd"]["x"], 0.3);
  EXPECT_LE(j["constraint_residual"].get<double>(), 1e-12);
  const Eigen::VectorXd q = by_names(j["q"], names), qd = by_names(j["qd"], names), qdd = by_names(j["qdd"], names);
  // The legs' angles close the loops, in the guess's assembly mode (elbows out, th near 0.5).
  Eigen::VectorXd phi(3), b(3);
  RowMatrix A(3, 6);
  model->constraints(q.data(), phi.data());
  model->constraint_jacobian(q.data(), A.data());
  model->constraint_bias(q.data(), qd.data(), b.data());
  EXPECT_LE(phi.cwiseAbs().maxCoeff(), 1e-12);
  for (int i = 3; i < 6; ++i) EXPECT_NEAR(q(i), 0.5, 0.3) << names[static_cast<std::size_t>(i)];
  EXPECT_LE((A * qd).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LE((A * qdd + b).cwiseAbs().maxCoeff(), 1e-12 * (1 + qdd.cwiseAbs().maxCoeff()));
  // The runtime's forward dynamics at that state.
  mechgen::runtime::Workspace ws(*model);
  Eigen::VectorXd expected(6);
  ASSERT_TRUE(mechgen::runtime::forward_dynamics(*model, ws, q, qd, Eigen::Vector3d(1.5, 0.5, -0.2), expected));
  EXPECT_LE((qdd - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff())
      << "mechsim " << qdd.transpose() << "\nruntime " << expected.transpose();
  // The reduced model mechsim prints is the kernels'.
  RowMatrix Mr(3, 3);
  model->reduced_mass_matrix(q.data(), Mr.data());
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(j["M"][r][c].get<double>(), Mr(r, c), 1e-14) << r << c;

  std::vector<std::string> inverse = state;
  inverse.insert(inverse.end(), {"--qdd", vector_assignments(qdd.head(3), {"x", "y", "z"})});
  const auto back = eval_ok(inverse);
  ASSERT_FALSE(back.empty());
  EXPECT_NEAR(back["tau"]["tau1"].get<double>(), 1.5, 1e-10);
  EXPECT_NEAR(back["tau"]["tau2"].get<double>(), 0.5, 1e-10);
  EXPECT_NEAR(back["tau"]["tau3"].get<double>(), -0.2, 1e-10);
  for (std::size_t k = 3; k < 6; ++k)
    EXPECT_NEAR(back["qdd"][std::string(names[k])].get<double>(), qdd(static_cast<Eigen::Index>(k)),
                1e-10 * qdd.cwiseAbs().maxCoeff()) << names[k];
}

// Forward kinematics: the actuated angles given, Newton finds the platform; that platform given
// back finds the same angles.
TEST(MechsimCliSpatial, DeltaLegAnglesAndPlatformGiveTheSamePosture) {
  const auto j = eval_ok({"eval", "delta", "--q", "th1=0.4,th2=0.6,th3=0.5"});
  ASSERT_FALSE(j.empty());
  EXPECT_LE(j["constraint_residual"].get<double>(), 1e-12);
  EXPECT_EQ(j["q"]["th2"], 0.6);
  // Leg 1 highest (smallest angle) and leg 2 lowest: the platform moves off the axis.
  EXPECT_GT(std::hypot(j["q"]["x"].get<double>(), j["q"]["y"].get<double>()), 0.01);
  const auto back = eval_ok({"eval", "delta", "--q", assignments(j["q"], {"x", "y", "z"})});
  ASSERT_FALSE(back.empty());
  for (const char* th : {"th1", "th2", "th3"})
    EXPECT_NEAR(back["q"][th].get<double>(), j["q"][th].get<double>(), 1e-12) << th;
}

// The balanced Delta: g# is the platform's weight alone, and the counter-masses are printed.
TEST(MechsimCliSpatial, DeltaBalancedCarriesOnlyThePlatformsWeight) {
  const auto j = eval_ok({"eval", "delta_balanced", "--q", "x=0.1,y=0.05,z=-0.9"});
  ASSERT_FALSE(j.empty());
  const double mp = j["params"]["mp"], mb = j["params"]["mb"], g = j["params"]["g"];
  const double weight = (mp + 1.5 * mb) * g;
  EXPECT_NEAR(j["g"][0].get<double>(), 0.0, 1e-12 * weight);
  EXPECT_NEAR(j["g"][1].get<double>(), 0.0, 1e-12 * weight);
  EXPECT_NEAR(j["g"][2].get<double>(), weight, 1e-12 * weight);
  const double ma = j["params"]["ma"], lga = j["params"]["lga"], la = j["params"]["la"], mc = j["params"]["mc"];
  for (const char* L : {"Lc1", "Lc2", "Lc3"})
    EXPECT_NEAR(j["balance"][L].get<double>(), -(ma * lga + mb * la / 2) / mc, 1e-15) << L;
  // Unbalanced, the same posture needs more than the platform's weight.
  const auto plain = eval_ok({"eval", "delta", "--q", "x=0.1,y=0.05,z=-0.9"});
  ASSERT_FALSE(plain.empty());
  EXPECT_GT(plain["g"][2].get<double>(), 1.5 * weight);
}

// The serial spatial arm: every coordinate given; mechsim's torques are the runtime's inverse
// dynamics, and given back as --tau they give back the accelerations.
TEST(MechsimCliSpatial, SpatialArmEvalIsTheRuntimesAndRoundTrips) {
  const std::vector<std::string> state = {"eval", "spatial_arm", "--q", "th1=0.3,th2=-0.4,th3=0.9", "--qd",
                                          "th1=0.5,th2=-1.0,th3=2.0"};
  std::vector<std::string> inverse = state;
  inverse.insert(inverse.end(), {"--qdd", "th1=1,th2=-2,th3=3"});
  const auto j = eval_ok(inverse);
  ASSERT_FALSE(j.empty());
  EXPECT_EQ(j["constraint_residual"], 0.0);
  auto model = mechgen::runtime::make_model("spatial_arm");
  const Eigen::VectorXd q = by_names(j["q"], model->coordinate_names()), qd = by_names(j["qd"], model->coordinate_names());
  const Eigen::VectorXd tau = by_names(j["tau"], model->actuator_names());
  mechgen::runtime::Workspace ws(*model);
  Eigen::VectorXd expected(3);
  ASSERT_TRUE(mechgen::runtime::inverse_dynamics(*model, ws, q, qd, Eigen::Vector3d(1, -2, 3), expected));
  EXPECT_LE((tau - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff())
      << "mechsim " << tau.transpose() << "\nruntime " << expected.transpose();
  // M# printed: the kernels', symmetric.
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(j["M"][r][c].get<double>(), ws.Mr(r, c), 1e-15) << r << c;
      EXPECT_EQ(j["M"][r][c], j["M"][c][r]) << r << c;
    }
  EXPECT_GT(std::abs(tau(0)), 0.01);  // the base yaw couples to the pitching links

  std::vector<std::string> forward = state;
  forward.insert(forward.end(), {"--tau", vector_assignments(tau, {"tau1", "tau2", "tau3"})});
  const auto back = eval_ok(forward);
  ASSERT_FALSE(back.empty());
  EXPECT_NEAR(back["qdd"]["th1"].get<double>(), 1.0, 1e-10);
  EXPECT_NEAR(back["qdd"]["th2"].get<double>(), -2.0, 1e-10);
  EXPECT_NEAR(back["qdd"]["th3"].get<double>(), 3.0, 1e-10);
}

// delta_rods (rods as bodies, 21 coordinates): it tracks its default circle with the 18 loop
// equations held, conserves energy in free motion, and carries its rods' own mass: the
// platform's M# is lighter than with the rods lumped (the rods' inertia is a third across them,
// not a half at each end).
TEST(MechsimCliSpatial, DeltaWithRodsAsBodies) {
  const auto tracked = simulate({"delta_rods", "--controller", "smc"});
  ASSERT_FALSE(tracked.empty());
  EXPECT_EQ(tracked["error_unit"], "m");
  EXPECT_LE(tracked["final_error"].get<double>(), 1e-3);  // measured 1.2e-4
  EXPECT_LE(tracked["max_constraint_residual"].get<double>(), 1e-12);
  const auto free = simulate({"delta_rods", "--controller", "none", "--trajectory", "sine:amp=0,offset=0", "--duration",
                              "0.2", "--integrator", "dp5", "--tol", "1e-12"});
  ASSERT_FALSE(free.empty());
  EXPECT_LE(free["energy_drift"].get<double>(), 1e-10);  // measured 8.2e-13
  EXPECT_LE(free["max_constraint_residual"].get<double>(), 1e-12);
  const auto rods = eval_ok({"eval", "delta_rods", "--q", "x=0.05,y=-0.02,z=-0.85"});
  const auto lumped = eval_ok({"eval", "delta", "--q", "x=0.05,y=-0.02,z=-0.85"});
  ASSERT_FALSE(rods.empty());
  ASSERT_FALSE(lumped.empty());
  EXPECT_EQ(rods["coordinates"].size(), 21u);
  EXPECT_LE(rods["constraint_residual"].get<double>(), 1e-12);
  for (int k = 0; k < 3; ++k) {
    const std::string th = "th" + std::to_string(k + 1);  // the same legs' posture, to Newton's tolerance
    EXPECT_NEAR(rods["q"][th].get<double>(), lumped["q"][th].get<double>(), 1e-12) << th;
    EXPECT_LT(rods["M"][k][k].get<double>(), lumped["M"][k][k].get<double>());
  }
}

// The Delta tracking a sine in x, y, z (3 cm, 0.5 Hz about its assembly guess), starting 1 cm off
// it (an effector's default offset): every controller brings the error down, the loops stay
// closed.
TEST(MechsimCliSpatial, DeltaTracksASineWithEveryController) {
  for (const char* c : {"smc", "smc-paper", "ctc"}) {
    const auto j = simulate({"delta", "--controller", c, "--trajectory", "sine:amp=0.03"});
    ASSERT_FALSE(j.empty()) << c;
    EXPECT_EQ(j["error_unit"], "m") << c;
    EXPECT_NEAR(j["max_error"].get<double>(), 0.01, 1e-12) << c;  // the initial offset
    EXPECT_LE(j["final_error"].get<double>(), 1e-3) << c;          // measured 3e-6 (ctc) to 1.2e-4 (smc)
    EXPECT_LE(j["max_constraint_residual"].get<double>(), 1e-12) << c;
    EXPECT_EQ(j["steps"], 2000) << c;
    EXPECT_EQ(j["peak_torque"].size(), 3u) << c;
    EXPECT_GT(j["rms_torque"]["tau1"].get<double>(), 0.5) << c;  // holding the platform up
    std::printf("delta %s: final error %.3g m, max |phi| %.3g\n", c, j["final_error"].get<double>(),
                j["max_constraint_residual"].get<double>());
  }
}

// Released at rest at its assembly guess, without torques: it falls (0.2 m in 0.2 s, before the
// stretched legs at the workspace's bottom), conserving T + W.
TEST(MechsimCliSpatial, DeltaFreeFallConservesEnergy) {
  const auto j = simulate({"delta", "--controller", "none", "--trajectory", "sine:amp=0,offset=0", "--duration", "0.2",
                           "--integrator", "dp5", "--tol", "1e-12", "--dt", "0.01"});
  ASSERT_FALSE(j.empty());
  EXPECT_GT(j["final_error"].get<double>(), 0.1);  // |P - P(0)|: it really fell
  EXPECT_LE(j["energy_drift"].get<double>(), 1e-10);  // measured 1.4e-12
  EXPECT_LE(j["max_constraint_residual"].get<double>(), 1e-12);
  EXPECT_EQ(j["peak_torque"]["tau2"], 0.0);
}

// Without --trajectory the Delta, whose independent coordinates are its platform's x, y, z, gets
// an effector's default (a 5 cm circle at 1 Hz about the assembly guess), not the serial arms'
// 0.5 rad sine, which would be 0.5 m and out of its reach.
TEST(MechsimCliSpatial, DeltaTracksItsDefaultCircle) {
  const auto j = simulate({"delta"});
  ASSERT_FALSE(j.empty());
  EXPECT_EQ(j["trajectory"], "circle");
  EXPECT_EQ(j["error_unit"], "m");
  EXPECT_NEAR(j["max_error"].get<double>(), 0.01, 1e-12);
  EXPECT_LE(j["final_error"].get<double>(), 1e-3);  // measured 1.2e-4
  EXPECT_LE(j["max_constraint_residual"].get<double>(), 1e-12);
}

TEST(MechsimCliSpatial, SpatialArmTracksItsDefaultSine) {
  for (const char* c : {"smc", "ctc"}) {
    const auto j = simulate({"spatial_arm", "--controller", c});
    ASSERT_FALSE(j.empty()) << c;
    EXPECT_EQ(j["error_unit"], "rad") << c;
    EXPECT_LE(j["final_error"].get<double>(), 1e-3) << c;  // measured 4e-5 (smc), 4e-4 (ctc)
    EXPECT_EQ(j["max_constraint_residual"], 0.0) << c;
    EXPECT_EQ(j["steps"], 2000) << c;
  }
  const auto free = simulate({"spatial_arm", "--controller", "none", "--duration", "1", "--integrator", "dp5",
                              "--tol", "1e-12", "--dt", "0.01"});
  ASSERT_FALSE(free.empty());
  EXPECT_GT(free["max_error"].get<double>(), 1.0);  // it swings far from the reference
  EXPECT_LE(free["energy_drift"].get<double>(), 1e-10);  // measured 1.1e-12
}

// Task-space paths in 3D: the arm's tip on a horizontal circle (cz its height) and the Delta's
// platform joint on a slanted segment, each tracked to a fraction of a millimetre; a planar
// mechanism refuses a third coordinate, a spatial one asks for it.
TEST(MechsimCliSpatial, PointsFollowPathsInSpace) {
  const auto arm = simulate({"spatial_arm", "--controller", "ctc", "--duration", "1", "--trajectory",
                             "point:tip,circle:cx=0.35,cy=0.15,cz=0.05,r=0.05"});
  ASSERT_FALSE(arm.empty());
  EXPECT_EQ(arm["error_unit"], "m");
  EXPECT_LE(arm["max_error"].get<double>(), 1e-3);  // 1 kHz zero-order hold; measured 5.4e-5 m
  const auto delta = simulate({"delta", "--controller", "smc", "--duration", "1", "--trajectory",
                               "point:A1,line:ax=0.05,ay=0,az=-0.83,bx=0.1,by=0.05,bz=-0.75"});
  ASSERT_FALSE(delta.empty());
  EXPECT_LE(delta["max_error"].get<double>(), 1e-3);  // measured 1.5e-4 m
  EXPECT_LE(delta["max_constraint_residual"].get<double>(), 1e-12);
  expect_rejected({"simulate", "rr", "--trajectory", "point:tip,circle:cx=0.3,cy=0.1,cz=0,r=0.05"},
                  "--trajectory point:tip,circle: 'cz' is for spatial mechanisms; rr is planar");
  expect_rejected({"simulate", "spatial_arm", "--trajectory", "point:tip,circle:cx=0.3,cy=0.1,r=0.05"},
                  "--trajectory point:tip,circle needs cz: spatial_arm is spatial");
  expect_rejected({"simulate", "spatial_arm", "--trajectory", "point:tip,line:ax=0.3,ay=0.1,az=0,bx=0.4,by=0"},
                  "--trajectory point:tip,line needs bz: spatial_arm is spatial");
  // Out of reach (the arm reaches 0.65 m from its shoulder): refused before the run.
  expect_rejected({"simulate", "spatial_arm", "--trajectory", "point:tip,circle:cx=0.9,cy=0.1,cz=0,r=0.05"},
                  "singular posture: the Jacobian of point 'tip' with respect to q# is singular (rcond 0)");
}

// ---- hostile input: numbers that overflow, work without end, files, long and odd values -------

// NaN and inf are never printed (nlohmann would print them as null, exit 0): the result is an
// error naming the quantity, checked once on the whole result before printing.
TEST(MechsimCliHostile, NonFiniteResultsAreErrorsNamingTheQuantity) {
  const std::vector<std::string> rr = {"eval", "rr", "--q", "th1=0.3,th2=-0.7"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = rr;
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  // v# is quadratic in the rates: (1e200)^2 overflows.
  expect_rejected(with({"--qd", "th1=1e200,th2=1e200"}),
                  "the velocity terms v# are not finite (overflow) at this state: v[0] = inf");
  // g# sums m1 and m2 terms: 1e308 each overflows (M# holds m l^2 ~ 1e307: finite).
  expect_rejected(with({"--param", "m1=1e308,m2=1e308"}),
                  "the gravity terms g# are not finite (overflow) at this state: g[0] = inf");
  expect_rejected(with({"--param", "m1=1e308,m2=1e308", "--tau", "tau1=1"}),
                  "the accelerations qdd are not finite (not a number) at this state: qdd.th1 = nan");
  // simulate: a sine reference at t = 1e308 is sin(inf) = NaN, so is the tracking error.
  expect_rejected({"simulate", "rr", "--controller", "none", "--param", "g=0", "--trajectory", "sine:amp=0,offset=0",
                   "--duration", "1e308", "--dt", "1e308"},
                  "the RMS tracking error is not finite (not a number) in this run: rms_error = nan");
  // A run at rest of 1.79e308 s in one step: duration / wall time overflows unless that one RK4
  // step of rr (microseconds) took a whole second. The old check missed it (null, exit 0).
  expect_rejected({"simulate", "rr", "--controller", "none", "--param", "g=0", "--trajectory", "quintic:delta=0",
                   "--duration", "1.79e308", "--dt", "1.79e308"},
                  "the realtime factor is not finite (overflow) in this run: realtime_factor = inf");
}

// The work a command may start is bounded before anything runs (runtime/work_bound.hpp: 1e7 steps,
// 1e7 controller updates). Each call is killed after 20 s: a rejection takes milliseconds (no
// step is taken), even under the sanitizers, while a broken bound would run for hours or until
// the memory is gone (--duration 1e9 grew 27 MB/s).
TEST(MechsimCliHostile, WorkIsBoundedBeforeTheRunStarts) {
  expect_rejected({"simulate", "rr", "--dt", "1e-300"},
                  "--duration 2 --dt 1e-300 asks for 2e300 steps; at most 1e7 (", 20);
  expect_rejected({"simulate", "rr", "--duration", "1e9"},
                  "--duration 1e9 --dt 0.001 asks for 1e12 steps; at most 1e7 (", 20);
  expect_rejected({"simulate", "rr", "--control-rate", "1e300"},
                  "--duration 2 --control-rate 1e300 asks for 2e300 controller updates; at most 1e7 (", 20);
  // Without a controller the control rate asks for nothing.
  const RunResult free = mechsim({"simulate", "rr", "--controller", "none", "--control-rate", "1e300",
                                  "--duration", "0.01"}, 20);
  EXPECT_EQ(free.exit_code, 0) << free.err;
  // DP5 at a tolerance below rounding rejects every step: it stops at its minimum step (1e-14 of
  // max(1, t)) instead of shrinking forever.
  expect_rejected({"simulate", "rr", "--integrator", "dp5", "--tol", "1e-300"},
                  "simulation failed: the DP5 step size underflowed at t = 0", 20);
}

// A fresh folder for the files of one test, removed afterwards.
class MechsimCliFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (std::filesystem::temp_directory_path() / "mechsim_cli_files_XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir = pattern;
  }
  void TearDown() override { std::filesystem::remove_all(dir); }
  std::vector<std::string> names() const {
    std::vector<std::string> found;
    for (const auto& e : std::filesystem::directory_iterator(dir)) found.push_back(e.path().filename());
    std::sort(found.begin(), found.end());
    return found;
  }
  std::filesystem::path dir;
};

TEST_F(MechsimCliFiles, CsvOrPlotOnADeviceOrADirectoryIsOneLine) {
  expect_rejected({"simulate", "rr", "--duration", "0.1", "--csv", "/dev/full"},
                  "--csv: cannot write '/dev/full': it is not a regular file");
  expect_rejected({"simulate", "rr", "--duration", "0.1", "--csv", dir.string()},
                  "--csv: cannot write '" + dir.string() + "': it is a directory");
  expect_rejected({"simulate", "rr", "--duration", "0.1", "--plot", dir.string()},
                  "--plot: cannot write '" + dir.string() + "': it is a directory");
}

// A run that fails (exit 1) leaves the file at its --csv path as it was, and no temporary: the
// rows go to a temporary beside it, renamed over it only when the run and its plot are done.
TEST_F(MechsimCliFiles, AFailedRunLeavesTheFileAtTheCsvPathAsItWas) {
  const std::string victim = (dir / "victim.csv").string(), before = "the user's data\n1,2,3\n";
  std::ofstream(victim) << before;
  // The simulation fails (the circle is out of reach) after the CSV was opened.
  expect_rejected({"simulate", "five_bar", "--trajectory", "circle:cy=0.6", "--csv", victim}, "simulation failed");
  EXPECT_EQ(slurp(victim), before);
  // Every row is written, then the plot fails (its path is a folder).
  std::filesystem::create_directory(dir / "taken.svg");
  expect_rejected({"simulate", "rr", "--duration", "0.2", "--csv", victim, "--plot", (dir / "taken.svg").string()},
                  "--plot: cannot write");
  EXPECT_EQ(slurp(victim), before);
  EXPECT_EQ(names(), (std::vector<std::string>{"taken.svg", "victim.csv"}));
}

// A singular posture stops the run with its summary and exit 1, by design: the samples up to the
// stop are valid (the summary's statistics are theirs), so the CSV is written with them.
TEST_F(MechsimCliFiles, ASingularStopWritesTheSamplesUpToIt) {
  const std::string csv = (dir / "run.csv").string();
  const RunResult r = mechsim({"simulate", "five_bar", "--controller", "none", "--duration", "1", "--csv", csv});
  EXPECT_EQ(r.exit_code, 1);
  ASSERT_FALSE(r.out.empty()) << r.err;  // the summary
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("stopped"));
  std::istringstream lines(slurp(csv));
  std::string line;
  long rows = -1;  // the header
  while (std::getline(lines, line)) ++rows;
  EXPECT_EQ(rows, j.at("steps").get<long>() + 1);  // t = 0 and every step up to the stop
  EXPECT_EQ(names(), std::vector<std::string>{"run.csv"});
}

// Two runs on one --csv path at once: the file is one run's output, whole, never rows of both.
// Each run alone gives the reference; 3 s of the five-bar (3001 rows, 1 MB) takes long enough
// that two started together overlap (written in place, they mixed in 8 tries of 8).
TEST_F(MechsimCliFiles, TwoRunsOnOneCsvLeaveOneRunsOutput) {
  const std::vector<std::string> a = {"simulate", "five_bar", "--duration", "3", "--csv"};
  std::vector<std::string> b = a;
  b.insert(b.begin() + 2, {"--param", "m1=1.2"});
  auto command = [&](std::vector<std::string> args, const std::filesystem::path& csv) {
    std::string c = quoted(MECHSIM_PATH);
    args.push_back(csv.string());
    for (const auto& arg : args) c.append(" ").append(quoted(arg));
    return c.append(" >/dev/null");
  };
  ASSERT_EQ(std::system(command(a, dir / "a.csv").c_str()), 0);
  ASSERT_EQ(std::system(command(b, dir / "b.csv").c_str()), 0);
  const std::string only_a = slurp(dir / "a.csv"), only_b = slurp(dir / "b.csv");
  ASSERT_NE(only_a, only_b);
  for (int round = 0; round < 2; ++round) {
    const std::string both = command(a, dir / "same.csv") + " & " + command(b, dir / "same.csv") + " & wait";
    ASSERT_EQ(std::system(both.c_str()), 0);
    const std::string same = slurp(dir / "same.csv");
    EXPECT_TRUE(same == only_a || same == only_b) << "round " << round << ": " << same.size() << " bytes";
  }
  EXPECT_EQ(names(), (std::vector<std::string>{"a.csv", "b.csv", "same.csv"}));
}

// A value echoed in a message is shown to 60 characters and its length; a control character in
// it is escaped, so that the message stays one line (tools/message_text.hpp), whoever made it:
// mechsim's checks or CLI11's.
TEST(MechsimCliHostile, MessagesShowLongValuesShortAndEscapeControlCharacters) {
  // 100 000 characters: near the kernel's limit for one argument (128 KiB, with the shell's -c).
  const std::string digits(100000, '1'), name(100000, 'a');
  expect_rejected({"eval", "rr", "--q", "th1=0.3,th2=x" + digits},
                  "value 'x" + digits.substr(0, 59) + "\u2026 (100001 characters)' of 'th2' in --q is not a number");
  expect_rejected({"info", name}, "unknown mechanism '" + name.substr(0, 60) + "\u2026 (100000 characters)' (mechanisms: ");
  expect_rejected({"list", name}, name.substr(0, 60) + "\u2026 (100000 characters)");
  const RunResult r = mechsim({"info", name});
  EXPECT_LT(r.err.size(), 400u);  // the message without the value is about 250 characters
  expect_rejected({"info", "no\npe"}, "unknown mechanism 'no\\npe'");
  expect_rejected({"info", "a\x1b[31mred\r"}, "unknown mechanism 'a\\x1b[31mred\\r'");
  expect_rejected({"simulate", "rr", "--controller", "p\tid"}, "p\\tid");
}

// The escaping itself, on what a command line cannot carry (a NUL) and on UTF-8.
TEST(MechsimCliHostile, MessageTextEscapesEveryControlCharacterAndCutsWholeCharacters) {
  using mechgen::tools::escape_control_characters;
  EXPECT_EQ(escape_control_characters(std::string("a\0b\x7f\x01", 5)), "a\\0b\\x7f\\x01");
  EXPECT_EQ(escape_control_characters("C1 \xc2\x85 kept: \xc3\xa9 \xe2\x80\xa6"), "C1 \\u0085 kept: \xc3\xa9 \xe2\x80\xa6");
  // 61 two-byte characters from the command line: the first 60 kept whole, the count in characters.
  std::string e_acute;
  for (int i = 0; i < 61; ++i) e_acute += "\xc3\xa9";
  const std::string_view inputs[] = {e_acute};
  std::string message = "'", expected = "'";  // append: GCC 12's -Wrestrict misfires on +
  message.append(e_acute).append("'");
  expected.append(e_acute.substr(0, 120)).append("\u2026 (61 characters)'");
  EXPECT_EQ(mechgen::tools::shorten_echoes(message, inputs), expected);
  // Text that is not from the command line is never cut, however long.
  const std::string own(200, 'x');
  EXPECT_EQ(mechgen::tools::shorten_echoes(own, inputs), own);
}

TEST(MechsimCli, HelpExitsZero) {
  const RunResult r = mechsim({"eval", "--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--tau"), std::string::npos);
}

}  // namespace
