// mechgen_output_test — the built mechgen writing its output set, as users (often root) run it:
// a refused set (a folder at a target, --report naming the description, a part file, a template
// or the header) exits 1 with one line and touches nothing; planted symbolic links are never
// written through; SIGINT, SIGTERM and SIGHUP before the renames leave the old set and no
// temporary, and during them wait for the new set to be whole; a set left mixed by a kill between
// two renames does not compile (the generation stamp).
#include "file_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <poll.h>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace {

namespace fs = std::filesystem;

using file_support::put;
using file_support::slurp;
using file_support::temporaries;

std::string quoted(const std::string& arg) {
  std::string q = "'";
  for (char c : arg) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct Outcome {
  int exit_code = -1;  // -1: killed
  int signal = 0;
  std::string err;
};

// stderr without the progress lines a slow run (under the sanitizers) may print.
std::string without_progress(const std::string& err) {
  std::string kept;
  for (std::size_t start = 0; start < err.size();) {
    const std::size_t end = std::min(err.find('\n', start), err.size() - 1) + 1;
    const std::string line = err.substr(start, end - start);
    if (!(line.rfind("mechgen: ", 0) == 0 && line.find(": still deriving (") != std::string::npos)) kept += line;
    start = end;
  }
  return kept;
}

// mechgen in a child process held before exec until go(), so that a test can plant files where
// the child's pid predicts names, and read its stderr while it runs (the pause hook's line).
class Mechgen {
 public:
  explicit Mechgen(const std::vector<std::string>& args, const char* pause_before_rename = nullptr) {
    std::vector<std::string> argv_text = {MECHGEN_PATH};
    argv_text.insert(argv_text.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : argv_text) argv.push_back(a.data());
    argv.push_back(nullptr);
    int err[2], hold[2];
    if (::pipe(err) != 0 || ::pipe(hold) != 0) throw std::runtime_error("pipe");
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(err[1], 2);
      ::close(err[0]);
      ::close(hold[1]);
      char go;
      if (::read(hold[0], &go, 1) != 1) ::_exit(99);
      if (pause_before_rename) ::setenv("MECHGEN_TEST_PAUSE_BEFORE_RENAME", pause_before_rename, 1);
      ::execv(argv[0], argv.data());
      ::_exit(98);
    }
    ::close(err[1]);
    ::close(hold[0]);
    err_ = err[0];
    hold_ = hold[1];
  }
  ~Mechgen() {
    if (hold_ >= 0) ::close(hold_);
    if (err_ >= 0) ::close(err_);
  }
  pid_t pid() const { return pid_; }
  void go() {
    (void)!::write(hold_, "g", 1);
    ::close(hold_);
    hold_ = -1;
  }
  // Reads stderr until it holds `text` (true) or ends, or two minutes pass (false).
  bool wait_for(const std::string& text) {
    while (err_text_.find(text) == std::string::npos)
      if (!read_some(120000)) return false;
    return true;
  }
  Outcome finish() {
    if (hold_ >= 0) go();
    while (read_some(300000)) {
    }
    int status = 0;
    ::waitpid(pid_, &status, 0);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, WIFSIGNALED(status) ? WTERMSIG(status) : 0,
            without_progress(err_text_)};
  }

 private:
  bool read_some(int timeout_ms) {
    pollfd p{err_, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) return false;
    char buffer[4096];
    const ssize_t n = ::read(err_, buffer, sizeof buffer);
    if (n <= 0) return false;
    err_text_.append(buffer, static_cast<std::size_t>(n));
    return true;
  }
  pid_t pid_ = -1;
  int err_ = -1, hold_ = -1;
  std::string err_text_;
};

Outcome mechgen(const std::vector<std::string>& args) { return Mechgen(args).finish(); }

// Compiles DIR/rr.cpp against DIR/rr.hpp (syntax only): empty when it compiles, else the
// compiler's output.
std::string compile_errors(const fs::path& dir) {
  const fs::path log = dir / "compile.log";
  const std::string command = quoted(MECHGEN_CXX) + " -std=c++20 -fsyntax-only -Wall -Wextra -Werror -I " +
                              quoted(dir.string()) + " " + quoted((dir / "rr.cpp").string()) + " 2>" +
                              quoted(log.string());
  const int status = std::system(command.c_str());
  std::string output = slurp(log);
  fs::remove(log);
  return status == 0 ? "" : output.empty() ? "(failed, no output)" : output;
}

const std::string kStampMessage = "rr.hpp and rr.cpp are from different runs of mechgen: regenerate both";

class MechgenOutput : public ::testing::Test {
 protected:
  void SetUp() override {
    work_ = fs::temp_directory_path() / ("mechgen_output_test." + std::to_string(::getpid()) + "." +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(work_);
    fs::create_directories(out_ = work_ / "out");
    // Copies: a test of a refusal that failed would otherwise overwrite the project's files.
    fs::create_directories(work_ / "parts");
    for (const char* f : {"rr.yaml", "five_bar.yaml", "parts/rr_arm.yaml"})
      fs::copy_file(fs::path(MECHGEN_SOURCE_DIR) / "mechanisms" / f, work_ / f);
    rr_ = (work_ / "rr.yaml").string();
  }
  void TearDown() override { fs::remove_all(work_); }
  // Old files in out/: what a refused or interrupted run must leave as they are.
  void put_old_set() {
    put(out_ / "rr.hpp", "// old header\n");
    put(out_ / "rr.cpp", "// old source\n");
  }
  void expect_old_set() {
    EXPECT_EQ(slurp(out_ / "rr.hpp"), "// old header\n");
    EXPECT_EQ(slurp(out_ / "rr.cpp"), "// old source\n");
  }
  // The one line and exit code of a refusal.
  void expect_refused(const Outcome& r, const std::string& reason) {
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(r.err, rr_ + ": error: " + reason + "\n");
  }
  fs::path work_, out_;
  std::string rr_;
};

TEST_F(MechgenOutput, AFolderAtTheSourceExitsOneAndTouchesNothing) {
  put(out_ / "rr.hpp", "// old header\n");
  fs::create_directory(out_ / "rr.cpp");
  expect_refused(mechgen({rr_, "-o", out_.string()}), "cannot write " + (out_ / "rr.cpp").string() + ": it is a directory");
  EXPECT_EQ(slurp(out_ / "rr.hpp"), "// old header\n");
  EXPECT_TRUE(temporaries(work_).empty());
}

TEST_F(MechgenOutput, AReportNamingAnInputIsRefused) {
  const std::string rr_text = slurp(rr_);
  const std::string other_spelling = (work_ / "." / "rr.yaml").string();
  expect_refused(mechgen({rr_, "-o", out_.string(), "--report", other_spelling}),
                 "cannot write " + other_spelling + ": it is the input file " + rr_);
  EXPECT_EQ(slurp(rr_), rr_text);
  // five_bar includes parts/rr_arm.yaml.
  const std::string five_bar = (work_ / "five_bar.yaml").string(), part = (work_ / "parts/rr_arm.yaml").string();
  const std::string part_text = slurp(part);
  const Outcome r = mechgen({five_bar, "-o", out_.string(), "--report", part});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, five_bar + ": error: cannot write " + part + ": it is the input file " + part + "\n");
  EXPECT_EQ(slurp(part), part_text);
  // A template.
  const fs::path templates = work_ / "templates";
  fs::copy(fs::path(MECHGEN_SOURCE_DIR) / "templates", templates);
  const std::string kernel = (templates / "kernel.cpp.mustache").string(), kernel_text = slurp(kernel);
  expect_refused(mechgen({rr_, "-o", out_.string(), "--templates", templates.string(), "--report", kernel}),
                 "cannot write " + kernel + ": it is the input file " + kernel);
  EXPECT_EQ(slurp(kernel), kernel_text);
  EXPECT_TRUE(fs::is_empty(out_));
}

TEST_F(MechgenOutput, AReportNamingTheHeaderOrTheSourceIsRefused) {
  put_old_set();
  for (const std::string name : {"rr.hpp", "./rr.cpp"}) {
    const std::string report = (out_ / name).string(), output = (out_ / fs::path(name).filename()).string();
    expect_refused(mechgen({rr_, "-o", out_.string(), "--report", report}),
                   "cannot write " + report + ": it is the same file as the output " + output);
  }
  expect_old_set();
  EXPECT_TRUE(temporaries(work_).empty());
}

TEST_F(MechgenOutput, PlantedSymbolicLinksAreReplacedOrLeftNeverWrittenThrough) {
  // A link at the header, and links at the names the temporaries had (<target>.tmp.<pid>).
  fs::create_directory(work_ / "elsewhere");
  for (const char* victim : {"header", "source", "report"}) put(work_ / "elsewhere" / victim, "precious\n");
  fs::create_symlink(work_ / "elsewhere/header", out_ / "rr.hpp");
  Mechgen run({rr_, "-o", out_.string(), "--report", (out_ / "rr.md").string()});
  const std::string pid = std::to_string(run.pid());
  fs::create_symlink(work_ / "elsewhere/source", out_ / ("rr.cpp.tmp." + pid));
  fs::create_symlink(work_ / "elsewhere/report", out_ / ("rr.md.tmp." + pid));
  run.go();
  const Outcome r = run.finish();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* victim : {"header", "source", "report"})
    EXPECT_EQ(slurp(work_ / "elsewhere" / victim), "precious\n") << victim;
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(out_ / "rr.hpp")));
  EXPECT_EQ(compile_errors(out_), "");
  EXPECT_TRUE(fs::is_symlink(out_ / ("rr.cpp.tmp." + pid)));  // not ours: left alone
}

TEST_F(MechgenOutput, ASignalBeforeTheRenamesLeavesTheOldSetAndNoTemporary) {
  put_old_set();
  for (int signal : {SIGINT, SIGTERM, SIGHUP}) {
    Mechgen run({rr_, "-o", out_.string()}, "1");
    run.go();
    ASSERT_TRUE(run.wait_for("mechgen: test pause before rename 1\n"));
    EXPECT_EQ(temporaries(out_).size(), 2u);  // both written, none renamed
    ::kill(run.pid(), signal);
    const Outcome r = run.finish();
    EXPECT_EQ(r.signal, signal) << r.err;  // ended as the signal ends it, after the cleanup
    EXPECT_TRUE(temporaries(work_).empty()) << strsignal(signal);
    expect_old_set();
  }
}

TEST_F(MechgenOutput, ASignalDuringTheRenamesWaitsForTheWholeSet) {
  put_old_set();
  Mechgen run({rr_, "-o", out_.string()}, "2,3");  // 3 s between the two renames
  run.go();
  ASSERT_TRUE(run.wait_for("mechgen: test pause before rename 2\n"));
  ::kill(run.pid(), SIGTERM);
  const Outcome r = run.finish();
  EXPECT_EQ(r.signal, SIGTERM) << r.err;
  EXPECT_NE(slurp(out_ / "rr.cpp"), "// old source\n");
  EXPECT_EQ(compile_errors(out_), "");
  EXPECT_TRUE(temporaries(work_).empty());
}

TEST_F(MechgenOutput, HeaderAndSourceOfDifferentRunsDoNotCompile) {
  // Two generations of rr.hpp and rr.cpp with the same declarations: rr.yaml's, and rr.yaml's
  // folded. Each pair compiles; mixed, the stamp's static_assert says to regenerate.
  const fs::path folded = work_ / "folded";
  ASSERT_EQ(mechgen({rr_, "-o", out_.string()}).exit_code, 0);
  ASSERT_EQ(mechgen({rr_, "-o", folded.string(), "--fold-parameters", "--name", "rr"}).exit_code, 0);
  EXPECT_EQ(compile_errors(out_), "");
  EXPECT_EQ(compile_errors(folded), "");
  fs::copy_file(folded / "rr.cpp", out_ / "rr.cpp", fs::copy_options::overwrite_existing);
  EXPECT_NE(compile_errors(out_).find(kStampMessage), std::string::npos) << compile_errors(out_);
}

TEST_F(MechgenOutput, AKillBetweenTheRenamesLeavesASetThatDoesNotCompile) {
  ASSERT_EQ(mechgen({rr_, "-o", out_.string(), "--fold-parameters", "--name", "rr"}).exit_code, 0);
  const std::string old_source = slurp(out_ / "rr.cpp");
  Mechgen run({rr_, "-o", out_.string()}, "2");
  run.go();
  ASSERT_TRUE(run.wait_for("mechgen: test pause before rename 2\n"));
  ::kill(run.pid(), SIGKILL);
  EXPECT_EQ(run.finish().signal, SIGKILL);
  EXPECT_EQ(slurp(out_ / "rr.cpp"), old_source);  // the header is new, the source old
  EXPECT_NE(compile_errors(out_).find(kStampMessage), std::string::npos) << compile_errors(out_);
  // Regenerating mends it (SIGKILL cannot be handled: the source's temporary stays).
  ASSERT_EQ(mechgen({rr_, "-o", out_.string()}).exit_code, 0);
  EXPECT_EQ(compile_errors(out_), "");
}

}  // namespace
