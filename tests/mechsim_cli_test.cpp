// mechsim_cli_test — the mechsim binary as users and scripts call it (DESIGN.md §6): JSON with
// the documented keys on stdout and exit 0; on bad input exit 1 and exactly one line on stderr.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace {

struct RunResult {
  int exit_code;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string quoted(const std::string& arg) {
  std::string q = "'";
  for (char c : arg) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

RunResult mechsim(const std::vector<std::string>& args) {
  const std::string base = "/tmp/mechsim_cli_test_" + std::to_string(getpid());
  std::string command = quoted(MECHSIM_PATH);
  for (const auto& a : args) command.append(" ").append(quoted(a));  // append: GCC 12's -Wrestrict
  command.append(" >").append(base).append(".out 2>").append(base).append(".err");  // misfires on +
  const int status = std::system(command.c_str());
  RunResult r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(base + ".out"), slurp(base + ".err")};
  std::remove((base + ".out").c_str());
  std::remove((base + ".err").c_str());
  return r;
}

// Bad input: exit 1, nothing on stdout, one line "mechsim: error: ..." on stderr.
void expect_rejected(const std::vector<std::string>& args, const std::string& reason_part) {
  std::string shown;
  for (const auto& a : args) shown += a + " ";
  const RunResult r = mechsim(args);
  EXPECT_EQ(r.exit_code, 1) << shown;
  EXPECT_EQ(r.out, "") << shown;
  EXPECT_EQ(r.err.rfind("mechsim: error: ", 0), 0u) << shown << "\n" << r.err;
  ASSERT_FALSE(r.err.empty()) << shown;
  EXPECT_EQ(r.err.back(), '\n') << shown;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << shown << "\n" << r.err;
  EXPECT_NE(r.err.find(reason_part), std::string::npos) << shown << "\n" << r.err;
}

TEST(MechsimCli, ListsTheBuiltInMechanisms) {
  const RunResult r = mechsim({"list"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, "five_bar\npoint_mass\nrr\nrr_masses\n");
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
  // CASES.md RR-1 (1e-12 relative: the JSON carries full precision).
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
  expect_rejected({"info", "nope"}, "unknown mechanism 'nope' (mechanisms: five_bar, point_mass, rr, rr_masses)");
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

TEST(MechsimCli, HelpExitsZero) {
  const RunResult r = mechsim({"eval", "--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--tau"), std::string::npos);
}

}  // namespace
