// bounds_test.cpp — the generator's guards on work: the estimate of how many terms an expression
// expands to (generator/expansion_bound.hpp) and the progress line of a long generation
// (generator/progress.hpp), and what the report and the balancing do with an angle that is a
// large multiple of a coordinate (a gear, whose sin(1000 th2) is not reduced: generator/trig.hpp).
#include "balancing.hpp"
#include "expansion_bound.hpp"
#include "load_description.hpp"
#include "mechanism_model.hpp"
#include "progress.hpp"
#include "report.hpp"

#include <gtest/gtest.h>

#include <condition_variable>
#include <limits>
#include <mutex>
#include <regex>
#include <string>
#include <vector>

namespace mechgen {
namespace {

using GiNaC::ex;
using GiNaC::pow;

// The estimate is exact for powers of sums of distinct symbols: C(n+k-1, k) monomials.
TEST(ExpansionBound, CountsTheTermsOfPowersOfSums) {
  const GiNaC::symbol a("a"), b("b"), c("c"), d("d");
  for (int k : {1, 2, 5, 12}) {
    const ex e = pow(a + b + c + d, k);
    EXPECT_EQ(expansion_bound(e), e.expand().nops()) << "k = " << k;
  }
  EXPECT_EQ(expansion_bound(pow(a + b + c + d, 1000)), 167668501u);  // C(1003, 3)
  EXPECT_EQ(expansion_bound((a + b) * (c + d) + a), 5u);
  EXPECT_EQ(expansion_bound(pow(a + b, -3)), 4u);  // a denominator counts as its numerator would
  EXPECT_EQ(expansion_bound(pow(a + b, ex(1) / 2)), 2u);  // the base itself
  EXPECT_EQ(expansion_bound(a), 1u);
}

// A function's value is one term, its arguments are bounded on their own (expand() expands them).
TEST(ExpansionBound, BoundsFunctionArguments) {
  const GiNaC::symbol a("a"), b("b");
  EXPECT_EQ(expansion_bound(GiNaC::sin(pow(a + b, 9)) * (a + b)), 10u);
  EXPECT_EQ(expansion_bound(GiNaC::sin(a + b) * (a + b)), 2u);
}

// Counts beyond 64 bits saturate rather than wrap to something small.
TEST(ExpansionBound, Saturates) {
  GiNaC::exvector symbols;
  for (int i = 0; i < 40; ++i) {
    std::string name = "x";  // in steps: GCC 12 warns falsely (-Wrestrict) on "x" + to_string
    name += std::to_string(i);
    symbols.push_back(GiNaC::symbol(name));
  }
  const ex sum = GiNaC::add(symbols);
  const auto max = std::numeric_limits<std::uint64_t>::max();
  EXPECT_EQ(expansion_bound(pow(sum, 1000)), max);
  EXPECT_EQ(expansion_bound(pow(sum, 1000) * pow(sum, 999) * sum), max);
  EXPECT_EQ(expansion_bound(pow(pow(sum, 100), 100)), max);
}

// The watcher's lines, collected; wait_for blocks until one contains `text` and returns the first
// such line. The watcher writes a line every `every`: the minute is only there so that a broken
// watcher fails the test ("(none)") instead of hanging it, not a bound on its speed.
struct Lines {
  std::mutex mutex;
  std::condition_variable added;
  std::vector<std::string> lines;
  void write(const std::string& line) {
    std::lock_guard<std::mutex> lock(mutex);
    lines.push_back(line);
    added.notify_all();
  }
  std::string wait_for(const std::string& text) {
    std::unique_lock<std::mutex> lock(mutex);
    std::string found;
    added.wait_for(lock, std::chrono::minutes(1), [&] {
      for (const std::string& l : lines)
        if (l.find(text) != std::string::npos) {
          found = l;  // the first: written before a second could pass
          return true;
        }
      return false;
    });
    return found.empty() ? "(none)" : found;
  }
};

TEST(Progress, LineNamesTheMechanismTheStepAndTheSeconds) {
  EXPECT_EQ(Progress::line("rr", "derive", std::chrono::milliseconds(12700)),
            "mechgen: rr: still deriving (derive, 12 s)");
}

TEST(Progress, WritesTheRunningStepOnceTheThresholdHasPassed) {
  Lines lines;
  Progress::Options options;
  options.first = std::chrono::milliseconds(0);
  options.every = std::chrono::milliseconds(1);
  options.write = [&](const std::string& l) { lines.write(l); };
  Progress progress("five_bar", options);
  // The seconds are whatever the clock says (0 unless the machine stalls): only their form.
  const std::regex form(R"(mechgen: five_bar: still deriving \((starting|balance), [0-9]+ s\))");
  const std::string first = lines.wait_for("(starting, ");
  EXPECT_TRUE(std::regex_match(first, form)) << first;
  progress.step("balance");
  const std::string later = lines.wait_for("(balance, ");
  EXPECT_TRUE(std::regex_match(later, form)) << later;
}

// A generation that ends before the threshold prints nothing, and ending does not wait for it.
TEST(Progress, QuietBeforeTheThreshold) {
  Lines lines;
  {
    Progress::Options options;
    options.first = std::chrono::hours(1);
    options.write = [&](const std::string& l) { lines.write(l); };
    Progress progress("rr", options);
    progress.step("derive");
  }
  EXPECT_TRUE(lines.lines.empty());
}

// The balanced rr of mechanisms/rr_balanced.yaml with its second joint geared by `ratio`.
std::string geared_rr(const std::string& ratio) {
  return "mechanism: geared\n"
         "parameters: {l1: 0.25, lg1: 0.1, lg2: 0.12, m1: 1.0, m2: 0.8, Jz1: 0.006, Jz2: 0.005,\n"
         "             M1: 2.5, M2: 1.2, L1: -0.15, L2: -0.05, g: 9.81}\n"
         "gravity: [0, -g]\n"
         "subsystems:\n"
         "  arm:\n"
         "    coordinates: [th1, th2]\n"
         "    frames:\n"
         "      B1: {parent: ground, angle: th1}\n"
         "      B2: {parent: B1, angle: " + ratio + "*th2, origin: [l1, 0]}\n"
         "    bodies:\n"
         "      link1: {frame: B1, mass: m1, com: [lg1, 0], inertia: Jz1}\n"
         "      link2: {frame: B2, mass: m2, com: [lg2, 0], inertia: Jz2}\n"
         "    points:\n"
         "      P1: {frame: B1, at: [L1, 0]}\n"
         "      P2: {frame: B2, at: [L2, 0]}\n"
         "  cm1:\n"
         "    coordinates: [x1, y1]\n"
         "    frames: {F: {parent: ground, origin: [x1, y1]}}\n"
         "    masses: {mass: {frame: F, mass: M1}}\n"
         "    points: {at: {frame: F}}\n"
         "  cm2:\n"
         "    coordinates: [x2, y2]\n"
         "    frames: {F: {parent: ground, origin: [x2, y2]}}\n"
         "    masses: {mass: {frame: F, mass: M2}}\n"
         "    points: {at: {frame: F}}\n"
         "couplings: [[arm.P1, cm1.at], [arm.P2, cm2.at]]\n"
         "independent: [th1, th2]\n"
         "assembly: {x1: -0.15, y1: 0, x2: 0.2, y2: 0}\n"
         "balance: [L1, L2]\n";
}

// A gear changes where link 2 points, not where its weight must be balanced: the counter-masses
// are those of the ungeared arm (the paper's eq. 57), with sin(1000 th2) kept whole as an independent
// function of the posture.
TEST(GearedAngles, BalanceAsTheUngearedArmAndReportKeepTheMultiple) {
  // The closed forms with the parameters at fixed values (each description has its own symbols).
  const auto solve = [](const std::string& ratio) {
    const Description d = parse_description(geared_rr(ratio), "geared.yaml");
    const MechanismModel m = derive_mechanism(d);
    const BalanceSolution s = solve_balance(m);
    const MechanismModel b = balanced_model(m, s);
    GiNaC::exmap at;
    int value = 2;
    for (const char* name : {"l1", "lg1", "lg2", "m1", "m2", "M1", "M2"}) at[d.symbols.at(name)] = value++;
    std::vector<ex> values;
    for (const ex& f : s.closed_forms) values.push_back(f.subs(at));
    return std::make_pair(values, derivation_report(m, &s, &b, "geared.yaml"));
  };
  const auto [plain, plain_report] = solve("1");
  const auto [geared, report] = solve("1000");
  ASSERT_EQ(geared.size(), 2u);
  for (std::size_t i = 0; i < plain.size(); ++i) {
    EXPECT_TRUE(GiNaC::is_a<GiNaC::numeric>(geared[i])) << geared[i];
    EXPECT_TRUE((geared[i] - plain[i]).is_zero()) << geared[i] << " vs " << plain[i];
  }
  EXPECT_NE(report.find("\\sin(\\theta_{1} + 1000 \\theta_{2})"), std::string::npos);
}

}  // namespace
}  // namespace mechgen
