// mechsim_options_test — `mechsim simulate`'s options have their documented effect (docs/cli.md),
// judged against numbers worked out here, not against an earlier run: the gains against the
// closed-form error dynamics their law gives with an exact model (runtime/control.hpp), the
// torque limit and the control rate in the summary and in every CSV row, the quintic against its
// polynomial, --plot with and without gnuplot on PATH.
#include "csv_support.hpp"
#include "file_support.hpp"
#include "process_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace {

namespace fs = std::filesystem;

using file_support::slurp;
using process_support::RunResult;

// mechsim with `env` (shell assignments, e.g. "PATH=/nowhere") set for it alone.
RunResult mechsim(const std::vector<std::string>& args, const std::string& env = "") {
  return process_support::run(MECHSIM_PATH, args, env);
}

// A CSV of numbers by column name.
struct Csv {
  std::map<std::string, std::vector<double>> columns;
  std::size_t rows = 0;
  const std::vector<double>& operator[](const std::string& name) const { return columns.at(name); }
};

Csv read_csv(const fs::path& path) {
  const csv_support::Table table = csv_support::read_csv(path);
  Csv csv;
  for (const std::string& name : table.names) csv.columns[name] = table.values(name);
  csv.rows = table.rows.size();
  return csv;
}

// One folder per test for the CSV and the plot; `run` simulates into it.
class SimulateOptions : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "mechsim_options_test_XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { fs::remove_all(dir_); }
  // `mechsim simulate ARGS --csv DIR/run.csv`: the summary (empty when the run failed) and the rows.
  nlohmann::json run(std::vector<std::string> args, Csv* csv = nullptr) {
    args.insert(args.begin(), "simulate");
    args.insert(args.end(), {"--csv", (dir_ / "run.csv").string()});
    const RunResult r = mechsim(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    if (r.exit_code != 0) return nlohmann::json::object();
    if (csv) *csv = read_csv(dir_ / "run.csv");
    return nlohmann::json::parse(r.out);
  }
  fs::path dir_;
};

// The largest |csv error - |reference(t)|| over the rows.
template <class Reference>
double largest_deviation(const Csv& csv, Reference reference) {
  double worst = 0;
  for (std::size_t i = 0; i < csv.rows; ++i)
    worst = std::max(worst, std::abs(csv["error"][i] - std::abs(reference(csv["t"][i]))));
  return worst;
}

// rr's joint sine starts off by `offset` (0.05 rad) on th1 only, at the reference's rates: the
// error of th1 starts at e0 = -0.05 with e' = 0, th2's stays 0 (an exact model decouples them).
constexpr double kOffset = 0.05;
// The closed forms are of a controller that runs continuously; mechsim's holds its effort over a
// control period, which deviates to first order in it (measured: 10 times less at 10 kHz than at
// 1 kHz). At 10 kHz (and dt 1e-4 s) the deviation is ~1e-4 rad for computed torque and ~1e-5 for
// sliding mode, a gain ignored gives ~1e-2: the bounds below are about 3 times the measured.
const std::vector<std::string> kFastHold = {"--duration", "1", "--control-rate", "10000", "--dt", "1e-4"};

std::vector<std::string> joined(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// Computed torque with an exact model: e'' + kd e' + kp e = 0, here underdamped.
double computed_torque_error(double t, double kp, double kd) {
  const double w = std::sqrt(kp), zeta = kd / (2 * w), wd = w * std::sqrt(1 - zeta * zeta);
  return kOffset * std::exp(-zeta * w * t) * (std::cos(wd * t) + zeta * w / wd * std::sin(wd * t));
}

TEST_F(SimulateOptions, ComputedTorqueGainsSetTheErrorDynamics) {
  for (const auto& [kp, kd] : {std::pair{100.0, 5.0}, std::pair{400.0, 10.0}}) {
    Csv csv;
    const auto j = run(joined({"rr", "--controller", "ctc", "--kp", std::to_string(kp), "--kd", std::to_string(kd)},
                              kFastHold),
                       &csv);
    ASSERT_FALSE(j.empty());
    const double deviation = largest_deviation(csv, [&](double t) { return computed_torque_error(t, kp, kd); });
    EXPECT_LE(deviation, 4e-4) << "kp " << kp << ", kd " << kd;  // measured 1.2e-4 (100, 5), 4.1e-5 (400, 10)
    std::printf("ctc kp %g kd %g: largest deviation from the closed form %.3g rad\n", kp, kd, deviation);
  }
}

// Model-based sliding mode with an exact model: s = e' + lambda e obeys s' = -k sgn(s) (sign, or
// sat(s / phi) with a boundary layer). s falls linearly from lambda e0 until |s| = phi (0 with
// sign), then stays 0 (sign) or decays as exp(-k t / phi); e follows e' = s - lambda e.
double sliding_error(double t, double lambda, double k, double phi) {
  const double e0 = kOffset, s0 = lambda * e0;
  const double t1 = (s0 - phi) / k;  // end of the linear fall
  // e' + lambda e = a + b t from e(0) = e0: e = (a/lambda - b/lambda^2) + (b/lambda) t + rest.
  const double a = s0, b = -k, offset = a / lambda - b / (lambda * lambda);
  auto linear_phase = [&](double u) {
    return offset + b / lambda * u + (e0 - offset) * std::exp(-lambda * u);
  };
  if (t <= t1) return linear_phase(t);
  const double e1 = linear_phase(t1), u = t - t1;
  if (phi == 0) return e1 * std::exp(-lambda * u);
  const double mu = k / phi, c = phi / (lambda - mu);  // s = phi exp(-mu u); mu != lambda here
  return c * std::exp(-mu * u) + (e1 - c) * std::exp(-lambda * u);
}

TEST_F(SimulateOptions, SlidingModeGainsSetTheReachingAndTheSurface) {
  struct Gains {
    double lambda, k, phi;
  };
  for (const Gains g : {Gains{5, 1, 0}, Gains{5, 1, 0.1}, Gains{20, 4, 0}}) {
    Csv csv;
    const auto j = run(joined({"rr", "--controller", "smc", "--lambda", std::to_string(g.lambda), "--k",
                               std::to_string(g.k), "--phi", std::to_string(g.phi)},
                              kFastHold),
                       &csv);
    ASSERT_FALSE(j.empty());
    const double deviation = largest_deviation(csv, [&](double t) { return sliding_error(t, g.lambda, g.k, g.phi); });
    EXPECT_LE(deviation, 3e-5) << "lambda " << g.lambda << ", k " << g.k << ", phi " << g.phi;  // measured 8.5e-6
    std::printf("smc lambda %g k %g phi %g: largest deviation from the closed form %.3g rad\n", g.lambda, g.k, g.phi,
                deviation);
  }
}

// --torque-limit clamps every effort: the summary's peak is the limit where the unlimited run
// went past it, and no CSV row exceeds it.
TEST_F(SimulateOptions, TorqueLimitCapsThePeakInTheSummaryAndTheCsv) {
  const std::vector<std::string> task = {"rr", "--controller", "ctc", "--duration", "0.5"};
  const auto free_run = run(task);
  const double limit = 1.0;
  ASSERT_GT(free_run["peak_torque"]["tau1"].get<double>(), 2 * limit);  // the limit bites on tau1
  std::vector<std::string> limited_task = task;
  limited_task.insert(limited_task.end(), {"--torque-limit", "1"});
  Csv csv;
  const auto j = run(limited_task, &csv);
  ASSERT_FALSE(j.empty());
  EXPECT_EQ(j["peak_torque"]["tau1"].get<double>(), limit);
  EXPECT_LE(j["peak_torque"]["tau2"].get<double>(), limit);
  int at_limit = 0;
  for (const char* actuator : {"tau1", "tau2"})
    for (double u : csv[actuator]) {
      EXPECT_LE(std::abs(u), limit) << actuator;
      at_limit += std::abs(u) == limit;
    }
  EXPECT_GT(at_limit, 0);
}

// --control-rate sets how often the controller runs (the summary's control_updates, one per
// period) and the zero-order hold: at 250 Hz and dt 1 ms the efforts in the CSV change only at
// every fourth sample.
TEST_F(SimulateOptions, ControlRateSetsTheUpdatesAndTheHold) {
  const std::vector<std::string> task = {"rr", "--controller", "ctc", "--duration", "1"};
  const auto default_rate = run(task);
  std::vector<std::string> slow_task = task;
  slow_task.insert(slow_task.end(), {"--control-rate", "250"});
  Csv csv;
  const auto slow = run(slow_task, &csv);
  ASSERT_FALSE(slow.empty());
  EXPECT_EQ(slow["control_rate"], 250.0);
  const long updates = slow["control_updates"].get<long>(), default_updates = default_rate["control_updates"];
  EXPECT_GE(updates, 250);
  EXPECT_LE(updates, 251);
  EXPECT_GE(default_updates, 1000);
  EXPECT_LE(default_updates, 1001);
  ASSERT_EQ(csv.rows, 1001u);
  int changes = 0;
  for (std::size_t i = 1; i < csv.rows; ++i)
    if (csv["tau1"][i] != csv["tau1"][i - 1]) {
      ++changes;
      EXPECT_EQ(i % 4, 0u) << "the effort changed between updates, at t = " << csv["t"][i];
    }
  EXPECT_GE(changes, 240);  // it does change at (nearly) every update
}

// quintic:delta=D,T=T moves every independent coordinate from its rest value by D over T, rest
// to rest: q_d = rest + D (10 u^3 - 15 u^4 + 6 u^5), u = t / T, then rest + D.
TEST_F(SimulateOptions, QuinticGoesRestToRestAlongItsPolynomial) {
  Csv csv;
  const auto j = run({"rr", "--controller", "ctc", "--duration", "0.6", "--trajectory", "quintic:delta=0.3,T=0.4"},
                     &csv);
  ASSERT_FALSE(j.empty());
  EXPECT_EQ(j["trajectory"], "quintic:delta=0.3,T=0.4");
  for (const char* q : {"th1", "th2"}) {
    const std::vector<double>& ref = csv[std::string("ref_") + q];
    const double rest = ref.front();
    double worst = 0;
    for (std::size_t i = 0; i < csv.rows; ++i) {
      const double u = std::min(csv["t"][i] / 0.4, 1.0);
      worst = std::max(worst, std::abs(ref[i] - (rest + 0.3 * u * u * u * (10 - 15 * u + 6 * u * u))));
    }
    EXPECT_LE(worst, 1e-14) << q;  // the same polynomial, summed in another order: rounding
  }
  EXPECT_LE(j["final_error"].get<double>(), 1e-3);  // no offset by default; measured 9.4e-5 (the 1 kHz hold)
}

// --plot draws an SVG through gnuplot, and names it in the summary; with no gnuplot on PATH it is
// one line and exit 1 before anything runs (no file, no summary).
TEST_F(SimulateOptions, PlotWritesAnSvgAndWithoutGnuplotIsOneLine) {
  const std::string svg = (dir_ / "run.svg").string();
  if (std::system("command -v gnuplot >/dev/null") == 0) {  // gnuplot is optional (docs/cli.md)
    const RunResult drawn = mechsim({"simulate", "rr", "--duration", "0.2", "--plot", svg});
    ASSERT_EQ(drawn.exit_code, 0) << drawn.err;
    EXPECT_EQ(nlohmann::json::parse(drawn.out)["plot"], svg);
    const std::string text = slurp(svg);
    EXPECT_NE(text.find("<svg"), std::string::npos) << text.substr(0, 200);
    EXPECT_NE(text.find("</svg>"), std::string::npos);  // whole
    fs::remove(svg);
  } else {
    std::printf("gnuplot is not on PATH: only the run without it is tested\n");
  }
  const RunResult missing = mechsim({"simulate", "rr", "--duration", "0.2", "--plot", svg}, "PATH=/nonexistent");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_EQ(missing.out, "");
  EXPECT_EQ(missing.err, "mechsim: error: --plot: gnuplot is not installed (Debian: apt-get install gnuplot-nox)\n");
  EXPECT_FALSE(fs::exists(svg));
}

}  // namespace
