// tracking_output_test — the files a run writes (tools/tracking_plot.hpp, tools/tracking_csv.hpp,
// tools/atomic_file.hpp): a file name or a label can never run a command through gnuplot, an
// output is whole or absent, and a planted symlink or a directory at the target is never written
// through.
#include "tools/atomic_file.hpp"
#include "tools/tracking_csv.hpp"
#include "tools/tracking_plot.hpp"

#include <gtest/gtest.h>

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
