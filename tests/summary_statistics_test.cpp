// summary_statistics_test — the statistics the programs print, against the CSV they were computed
// from (runtime/tracking.cpp's TrackingSeries::stats behind both):
//   * `mechsim simulate ... --csv FILE`: the JSON summary's rms_error, max_error, final_error,
//     peak_torque and rms_torque are those of FILE's error and effort columns, and FILE's error
//     column is |q#_d - q#| of its own ref_ and coordinate columns (on a joint-space reference);
//     on a closed chain (five_bar, delta) peak_reaction is the largest |value| of each of FILE's
//     reaction_ columns;
//   * `mechgen_study --out DIR`: every number of its table is that of DIR/study_<case>.csv over the
//     row's window, to the table's three decimals; and the table shows the study's claim: after
//     the payload step the re-balanced five-bar needs less peak and RMS torque and tracks better
//     (RMS error) than the one balanced for 0 kg, which beats the unbalanced one.
//
// Tolerances. The CSV holds 17 significant digits and JSON numbers are printed to round trip, so a
// statistic recomputed here differs from the printed one only by the order of a sum: 1e-12
// relative. The error column recomputed from q#_d and q# loses the digits the subtraction
// cancels: 1e-12 of |q#|'s size, absolute. The study's table prints %.3f: half its last digit.
#include "csv_support.hpp"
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

namespace fs = std::filesystem;

namespace {

constexpr double kRelative = 1e-12;

using csv_support::read_csv;
using csv_support::Table;

// The statistics of one column, recomputed here.
struct ColumnStats {
  double rms = 0, peak = 0, last = 0;
  long n = 0;
};

ColumnStats column_stats(const std::vector<double>& t, const std::vector<double>& x, double t0, double t1,
                         bool include_t1) {
  ColumnStats s;
  double sum = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (t[i] < t0 || t[i] > t1 || (!include_t1 && t[i] == t1)) continue;
    sum += x[i] * x[i];
    s.peak = std::max(s.peak, std::abs(x[i]));
    s.last = x[i];
    ++s.n;
  }
  s.rms = s.n > 0 ? std::sqrt(sum / static_cast<double>(s.n)) : 0;
  return s;
}

// Runs `program args...`; its stdout, and its exit code in `exit_code`.
std::string run(const std::string& program, const std::vector<std::string>& args, int& exit_code) {
  const process_support::RunResult r = process_support::run(program, args);
  exit_code = r.exit_code;
  return r.out;
}

// A fresh folder per test, removed afterwards.
class SummaryStatistics : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "summary_statistics_XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir = pattern;
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir;
};

void expect_relative(double actual, double expected, const std::string& what) {
  EXPECT_NEAR(actual, expected, kRelative * std::abs(expected)) << what;
}

// A closed chain's peak_reaction: per constraint row, the largest |reaction_<row>| of the CSV,
// with a unit for each row; a serial mechanism has neither the key nor the columns.
void check_reaction_peaks(const nlohmann::json& summary, const Table& table, const std::string& what) {
  const bool columns = std::any_of(table.names.begin(), table.names.end(),
                                   [](const std::string& c) { return c.starts_with("reaction_"); });
  ASSERT_EQ(summary.contains("peak_reaction"), columns) << what;
  if (!columns) return;
  const std::vector<double> t = table.values("t");
  ASSERT_FALSE(summary["peak_reaction"].empty()) << what;
  ASSERT_EQ(summary["reaction_unit"].size(), summary["peak_reaction"].size()) << what;
  for (const auto& [row, peak] : summary["peak_reaction"].items()) {
    const ColumnStats r = column_stats(t, table.values("reaction_" + row), -INFINITY, INFINITY, true);
    ASSERT_GT(r.peak, 0.0) << what << ": " << row;
    expect_relative(peak.get<double>(), r.peak, what + ": peak_reaction." + row);
    EXPECT_TRUE(summary["reaction_unit"].contains(row)) << what << ": " << row;
  }
}

// One mechsim run: its summary against its CSV.
void check_simulate_summary(const fs::path& dir, const std::vector<std::string>& args) {
  const fs::path csv = dir / "run.csv";
  std::vector<std::string> all{"simulate"};
  all.insert(all.end(), args.begin(), args.end());
  all.insert(all.end(), {"--csv", csv.string()});
  int code = -1;
  const std::string out = run(MECHSIM_PATH, all, code);
  ASSERT_EQ(code, 0) << out;
  const nlohmann::json summary = nlohmann::json::parse(out);
  const Table table = read_csv(csv);
  const std::string what = args.front();
  ASSERT_EQ(table.rows.size(),
            static_cast<std::size_t>(std::llround(summary["duration"].get<double>() / summary["dt"].get<double>())) + 1)
      << what;

  // The error column is |q#_d - q#| of the row's own columns (on a point path it is the point's
  // |r - r_d|, which the CSV does not hold: only the statistics are checked then).
  const bool point_path =
      std::any_of(args.begin(), args.end(), [](const std::string& a) { return a.rfind("point:", 0) == 0; });
  const std::vector<double> t = table.values("t"), error = table.values("error");
  for (std::size_t i = 0; i < table.rows.size() && !point_path; ++i) {
    double e2 = 0, size = 0;
    for (std::size_t c = 0; c < table.names.size(); ++c) {
      if (table.names[c].rfind("ref_", 0) != 0) continue;
      const double q = table.rows[i][table.column(table.names[c].substr(4))], q_ref = table.rows[i][c];
      e2 += (q_ref - q) * (q_ref - q);
      size = std::max({size, std::abs(q), std::abs(q_ref)});
    }
    ASSERT_GT(size, 0.0) << what << ": no ref_ columns";
    ASSERT_NEAR(error[i], std::sqrt(e2), kRelative * size) << what << " at t = " << t[i];
  }

  const ColumnStats e = column_stats(t, error, -INFINITY, INFINITY, true);
  expect_relative(summary["rms_error"].get<double>(), e.rms, what + ": rms_error");
  expect_relative(summary["max_error"].get<double>(), e.peak, what + ": max_error");
  expect_relative(summary["final_error"].get<double>(), e.last, what + ": final_error");
  ASSERT_FALSE(summary["peak_torque"].empty()) << what;
  for (const auto& [actuator, peak] : summary["peak_torque"].items()) {
    const ColumnStats u = column_stats(t, table.values(actuator), -INFINITY, INFINITY, true);
    ASSERT_GT(u.peak, 0.0) << what << ": " << actuator;
    expect_relative(peak.get<double>(), u.peak, what + ": peak_torque." + actuator);
    expect_relative(summary["rms_torque"][actuator].get<double>(), u.rms, what + ": rms_torque." + actuator);
  }
  check_reaction_peaks(summary, table, what);
}

TEST_F(SummaryStatistics, SimulateSummaryIsTheStatisticsOfItsCsv) {
  // rr on its sine (rad), the five-bar on its circle with a payload its controller does not know
  // (m), the computed-torque controller on rr_balanced, and rr's tip on a circle (the point's
  // error): torques of several sizes and signs.
  check_simulate_summary(dir, {"rr", "--duration", "0.5"});
  check_simulate_summary(dir, {"rr", "--duration", "0.5", "--trajectory", "point:tip,circle:cx=0.3,cy=0.1,r=0.05"});
  check_simulate_summary(dir, {"five_bar", "--duration", "0.5", "--param", "mP=0", "--plant-param", "mP=0.5",
                               "--phi", "0.05", "--k", "10"});
  check_simulate_summary(dir, {"rr_balanced", "--duration", "0.5", "--controller", "ctc"});
  // The Delta's legs close by distances (multipliers in N/m), its effector on its circle.
  check_simulate_summary(dir, {"delta", "--duration", "0.2"});
}

// One row of the study's table: a case and a window "A-B s", then six numbers.
struct StudyRow {
  std::string name;
  double t0 = 0, t1 = 0;
  double peak[2]{}, rms[2]{}, rms_error_mm = 0, max_error_mm = 0;
};

std::vector<StudyRow> study_rows(const std::string& out) {
  std::vector<StudyRow> rows;
  std::istringstream lines(out);
  std::string line, name;
  while (std::getline(lines, line)) {
    StudyRow r;
    double a = 0, b = 0;
    char s = 0;
    // %-24s %-13s then the numbers: the window at column 25.
    if (line.size() < 40 || std::sscanf(line.c_str() + 25, "%lf-%lf %c %lf %lf %lf %lf %lf %lf", &a, &b, &s,
                                        &r.peak[0], &r.peak[1], &r.rms[0], &r.rms[1], &r.rms_error_mm,
                                        &r.max_error_mm) != 9 || s != 's')
      continue;
    std::string label = line.substr(0, 24);
    label.erase(label.find_last_not_of(' ') + 1);
    if (!label.empty()) name = label;
    r.name = name;
    r.t0 = a;
    r.t1 = b;
    rows.push_back(r);
  }
  return rows;
}

const std::map<std::string, std::string>& study_slugs() {
  static const std::map<std::string, std::string> slugs{
      {"unbalanced", "unbalanced"}, {"balanced for 0 kg", "balanced_0kg"}, {"re-balanced at the step", "rebalanced"}};
  return slugs;
}

TEST_F(SummaryStatistics, StudyTableIsTheStatisticsOfItsCsvAndShowsItsClaim) {
  int code = -1;
  const std::string out = run(MECHGEN_STUDY_PATH, {"--out", dir.string()}, code);
  ASSERT_EQ(code, 0) << out;
  const std::vector<StudyRow> rows = study_rows(out);
  ASSERT_EQ(rows.size(), 9u) << out;  // three cases, three windows each

  const double printed = 0.5e-3 + 1e-9;  // %.3f: half the last digit, and the CSV's rounding
  std::map<std::string, StudyRow> after;  // the window that starts at the step
  for (const StudyRow& r : rows) {
    ASSERT_TRUE(study_slugs().contains(r.name)) << r.name;
    const Table csv = read_csv(dir / ("study_" + study_slugs().at(r.name) + ".csv"));
    const std::vector<double> t = csv.values("t");
    // Before the step: t < t_step (the sample at t_step is the second run's, after the payload
    // arrived); the other windows hold both ends.
    const bool include_t1 = r.t0 > 0;
    const ColumnStats e = column_stats(t, csv.values("error_mm"), r.t0, r.t1, include_t1);
    ASSERT_GT(e.n, 100) << r.name << " " << r.t0 << "-" << r.t1;
    EXPECT_NEAR(r.rms_error_mm, e.rms, printed) << r.name << " " << r.t0 << "-" << r.t1;
    EXPECT_NEAR(r.max_error_mm, e.peak, printed) << r.name << " " << r.t0 << "-" << r.t1;
    for (int a = 0; a < 2; ++a) {
      const ColumnStats u = column_stats(t, csv.values("tau" + std::to_string(a + 1)), r.t0, r.t1, include_t1);
      EXPECT_NEAR(r.peak[a], u.peak, printed) << r.name << " tau" << a + 1 << " " << r.t0 << "-" << r.t1;
      EXPECT_NEAR(r.rms[a], u.rms, printed) << r.name << " tau" << a + 1 << " " << r.t0 << "-" << r.t1;
    }
    if (r.t0 > 0 && (after.count(r.name) == 0 || r.t0 < after[r.name].t0)) after[r.name] = r;
  }

  // The claim, after the step, actuator by actuator: re-balanced < balanced for 0 kg < unbalanced.
  ASSERT_EQ(after.size(), 3u);
  const StudyRow &rebalanced = after["re-balanced at the step"], &for_0kg = after["balanced for 0 kg"],
                 &unbalanced = after["unbalanced"];
  for (int a = 0; a < 2; ++a) {
    EXPECT_LT(rebalanced.peak[a], for_0kg.peak[a]) << "peak tau" << a + 1;
    EXPECT_LT(for_0kg.peak[a], unbalanced.peak[a]) << "peak tau" << a + 1;
    EXPECT_LT(rebalanced.rms[a], for_0kg.rms[a]) << "rms tau" << a + 1;
    EXPECT_LT(for_0kg.rms[a], unbalanced.rms[a]) << "rms tau" << a + 1;
  }
  EXPECT_LT(rebalanced.rms_error_mm, for_0kg.rms_error_mm);
  EXPECT_LT(for_0kg.rms_error_mm, unbalanced.rms_error_mm);
}

}  // namespace
