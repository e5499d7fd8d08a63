// tracking_output_test — the files a run writes (tools/tracking_plot.hpp, tools/tracking_csv.hpp,
// tools/atomic_file.hpp): a file name or a label can never run a command through gnuplot, an
// output is whole or absent, and a planted symlink or a directory at the target is never written
// through; and the statistics of a series (runtime/tracking.cpp) are those of the columns written.
#include "tools/atomic_file.hpp"
#include "tools/tracking_csv.hpp"
#include "tools/tracking_plot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using mechgen::runtime::TrackingSeries;
using mechgen::tools::AtomicFile;
using mechgen::tools::PlotOptions;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh folder per test, removed afterwards.
class TrackingOutput : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "tracking_output_XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir = pattern;
    marker = dir / "PWNED";
    // A command in a file name cannot hold a '/': run in the folder, so that `touch PWNED`
    // would make the marker there.
    previous = fs::current_path();
    fs::current_path(dir);
    series.label = "run";
    series.actuators = {"tau1"};
    series.effort = {{0.0, 1.0, 0.5}};
    series.t = {0.0, 0.1, 0.2};
    series.error = {0.0, 1e-3, 2e-3};
  }
  void TearDown() override {
    fs::current_path(previous);
    fs::remove_all(dir);
  }

  bool plot(const std::string& path, const PlotOptions& options, std::string& reason) const {
    const TrackingSeries* one[] = {&series};
    return mechgen::tools::plot_tracking_svg(path, one, options, reason);
  }
  // Every file name in the folder that looks like a temporary.
  std::vector<std::string> temporaries() const {
    std::vector<std::string> found;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().filename().string().find(".tmp.") != std::string::npos) found.push_back(e.path());
    return found;
  }

  fs::path dir, marker, previous;
  TrackingSeries series;
};

}  // namespace

TEST_F(TrackingOutput, FileNamesNeverRunCommands) {
  ASSERT_TRUE(mechgen::tools::gnuplot_available()) << "scripts/bootstrap.sh installs gnuplot-nox";
  for (const std::string& name : {std::string("p`touch PWNED`.svg"), std::string("a\nsystem 'touch PWNED'\nb.svg"),
                                  std::string("c\\\" . system(\"touch PWNED\") . \".svg")}) {
    const fs::path svg = dir / name;
    std::string reason;
    const bool written = plot(svg, PlotOptions{}, reason);
    EXPECT_FALSE(fs::exists(marker)) << "a command ran, for the file name " << name;
    ASSERT_TRUE(written) << reason;
    ASSERT_TRUE(fs::is_regular_file(svg)) << name;
    EXPECT_NE(slurp(svg).find("</svg>"), std::string::npos) << "not a whole SVG: " << name;
  }
  EXPECT_TRUE(temporaries().empty());
}

TEST_F(TrackingOutput, LabelsNeverRunCommands) {
  ASSERT_TRUE(mechgen::tools::gnuplot_available()) << "scripts/bootstrap.sh installs gnuplot-nox";
  PlotOptions options;
  options.title = "title `touch PWNED`\nsystem 'touch PWNED'\n";
  options.error_label = "e' . system('touch PWNED') . '";
  options.marker_t = 0.1;
  options.marker_label = "@touch \"`touch PWNED`\"";
  series.label = "label\\\"`touch PWNED`";
  std::string reason;
  const bool written = plot(dir / "plot.svg", options, reason);
  EXPECT_FALSE(fs::exists(marker)) << "a command ran from a label";
  ASSERT_TRUE(written) << reason;
  EXPECT_NE(slurp(dir / "plot.svg").find("</svg>"), std::string::npos);
}

TEST_F(TrackingOutput, PlotIntoADirectoryFailsAndLeavesNothing) {
  std::string reason;
  fs::create_directory(dir / "taken.svg");
  EXPECT_FALSE(plot(dir / "taken.svg", PlotOptions{}, reason));
  EXPECT_EQ(reason, "cannot write '" + (dir / "taken.svg").string() + "': it is a directory");
  EXPECT_TRUE(fs::is_directory(dir / "taken.svg"));
  EXPECT_TRUE(temporaries().empty());
}

TEST_F(TrackingOutput, ASymlinkAtTheTargetIsReplacedNotWrittenThrough) {
  const fs::path victim = dir / "victim.txt";
  std::ofstream(victim) << "precious\n";
  fs::create_symlink(victim, dir / "run.csv");
  mechgen::tools::write_csv(dir / "run.csv", series);
  EXPECT_EQ(slurp(victim), "precious\n");
  EXPECT_FALSE(fs::is_symlink(dir / "run.csv"));
  EXPECT_EQ(slurp(dir / "run.csv").substr(0, 15), "t,error,tau1\n0,");
}

TEST_F(TrackingOutput, CsvToADeviceOrADirectoryIsAnError) {
  EXPECT_THROW(mechgen::tools::write_csv("/dev/full", series), std::runtime_error);
  fs::create_directory(dir / "out.csv");
  try {
    mechgen::tools::write_csv(dir / "out.csv", series);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write '" + (dir / "out.csv").string() + "': it is a directory");
  }
  EXPECT_TRUE(temporaries().empty());
}

// The temporary is created exclusively with a random name: a symlink planted beside the target
// (at the old predictable name, or anywhere) is never followed, and an abandoned file leaves
// neither the target nor a temporary behind.
TEST_F(TrackingOutput, AnUncommittedFileLeavesNothing) {
  const fs::path victim = dir / "victim.txt";
  std::ofstream(victim) << "precious\n";
  for (int pid = 0; pid < 4; ++pid)
    fs::create_symlink(victim, dir / ("out.csv.tmp." + std::to_string(pid)));
  {
    AtomicFile f((dir / "out.csv").string());
    f.write("half");
  }
  EXPECT_FALSE(fs::exists(dir / "out.csv"));
  EXPECT_EQ(slurp(victim), "precious\n");
  {
    AtomicFile f((dir / "out.csv").string());
    f.write("whole\n");
    f.commit();
  }
  EXPECT_EQ(slurp(dir / "out.csv"), "whole\n");
  EXPECT_EQ(slurp(victim), "precious\n");
  EXPECT_EQ(temporaries().size(), 4u);  // the planted links, untouched
}

// A worked series: the RMS is the root of the mean square (of the error and of each effort), the
// peak is of |u|, a window holds both its ends, and the CSV gives back every value exactly (17
// digits). 1e-12 relative: the sums here and in stats() may round in another order.
TEST_F(TrackingOutput, StatisticsAreThoseOfTheWrittenColumns) {
  series.t = {0.0, 0.1, 0.2, 0.3};
  series.error = {3e-3, 4e-3, 0.0, 1e-3};
  series.effort = {{-2.0, 1.0, 0.5, -0.5}};
  const auto near = [](double actual, double expected) { return std::abs(actual - expected) <= 1e-12 * expected; };
  const auto all = series.stats();
  EXPECT_EQ(all.samples, 4);
  EXPECT_PRED2(near, all.rms_error, std::sqrt((9.0 + 16.0 + 0.0 + 1.0) / 4) * 1e-3);
  EXPECT_EQ(all.max_error, 4e-3);
  EXPECT_EQ(all.final_error, 1e-3);
  EXPECT_EQ(all.peak_effort(0), 2.0);
  EXPECT_PRED2(near, all.rms_effort(0), std::sqrt((4.0 + 1.0 + 0.25 + 0.25) / 4));
  const auto window = series.stats(0.1, 0.2);
  EXPECT_EQ(window.samples, 2);
  EXPECT_PRED2(near, window.rms_error, std::sqrt(16.0 / 2) * 1e-3);
  EXPECT_EQ(window.final_error, 0.0);
  EXPECT_EQ(window.peak_effort(0), 1.0);
  EXPECT_PRED2(near, window.rms_effort(0), std::sqrt((1.0 + 0.25) / 2));

  mechgen::tools::write_csv(dir / "run.csv", series, 1000.0, "error_mm");
  std::istringstream csv(slurp(dir / "run.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "t,error_mm,tau1");
  for (std::size_t i = 0; i < series.t.size(); ++i) {
    ASSERT_TRUE(std::getline(csv, line));
    double t = 0, e = 0, u = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf", &t, &e, &u), 3) << line;
    EXPECT_EQ(t, series.t[i]);
    EXPECT_EQ(e, series.error[i] * 1000.0);
    EXPECT_EQ(u, series.effort[0][i]);
  }
  EXPECT_FALSE(std::getline(csv, line)) << "a row too many: " << line;
}
