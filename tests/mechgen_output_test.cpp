// mechgen_output_test — the built mechgen writing its output set, as users (often root) run it:
// a refused set (a folder at a target, --report naming the description, a part file, a template
// or the header) exits 1 with one line and touches nothing; planted symbolic links are never
// written through; SIGINT, SIGTERM and SIGHUP before the renames leave the old set and no
// temporary, and during them wait for the new set to be whole; a set left mixed by a kill between
// two renames does not compile (the generation stamp). The options as documented (docs/cli.md):
// a file whose content would not change is left as it is (inode and time), --stats reports and
// changes nothing, a bad --templates or --name is one line and touches nothing.
#include "file_support.hpp"
#include "process_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <poll.h>
#include <regex>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace {

namespace fs = std::filesystem;

using file_support::put;
using file_support::slurp;
using file_support::temporaries;

using process_support::quoted;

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

// ---- options ------------------------------------------------------------------------------

// A file as the file system knows it: a rewrite in place changes the time, a rename the inode.
struct FileIdentity {
  ino_t inode = 0;
  long long mtime_ns = 0;
  bool operator==(const FileIdentity&) const = default;
  friend std::ostream& operator<<(std::ostream& out, const FileIdentity& f) {
    return out << "inode " << f.inode << ", mtime " << f.mtime_ns << " ns";
  }
};

FileIdentity identity(const fs::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return {};
  return {st.st_ino, st.st_mtim.tv_sec * 1000000000LL + st.st_mtim.tv_nsec};
}

TEST_F(MechgenOutput, AFileWhoseContentWouldNotChangeIsLeftUntouched) {
  const std::vector<std::string> args = {rr_, "-o", out_.string(), "--report", (out_ / "rr.md").string()};
  ASSERT_EQ(mechgen(args).exit_code, 0);
  const std::string fresh_source = slurp(out_ / "rr.cpp");
  // A year back: a rewrite within the file system's clock tick would otherwise keep the time.
  const auto long_ago = fs::file_time_type::clock::now() - std::chrono::hours(24 * 365);
  for (const char* f : {"rr.hpp", "rr.cpp", "rr.md"}) fs::last_write_time(out_ / f, long_ago);
  put(out_ / "rr.cpp", fresh_source + "// edited\n");
  const FileIdentity header = identity(out_ / "rr.hpp"), report = identity(out_ / "rr.md");
  ASSERT_EQ(mechgen(args).exit_code, 0);
  EXPECT_EQ(identity(out_ / "rr.hpp"), header);
  EXPECT_EQ(identity(out_ / "rr.md"), report);
  EXPECT_EQ(slurp(out_ / "rr.cpp"), fresh_source);  // the changed one is written
  // Nothing to change: a third run leaves all three as the second left them.
  const FileIdentity source = identity(out_ / "rr.cpp");
  const Outcome again = mechgen(args);
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(identity(out_ / "rr.cpp"), source);
  EXPECT_EQ(identity(out_ / "rr.hpp"), header);
  EXPECT_TRUE(temporaries(work_).empty());
}

// --stats: the times of every step (and of the report) and one line of operation counts per
// emitted function, on stderr; the files are those of a run without it.
TEST_F(MechgenOutput, StatsPrintsTimesAndCountsAndWritesTheSameFiles) {
  const fs::path plain = work_ / "plain";
  const Outcome quiet = mechgen({rr_, "-o", plain.string()});
  ASSERT_EQ(quiet.exit_code, 0);
  EXPECT_EQ(quiet.err, "");
  const Outcome r = mechgen({rr_, "-o", out_.string(), "--stats", "--report", (work_ / "rr.md").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"rr.hpp", "rr.cpp"}) EXPECT_EQ(slurp(out_ / f), slurp(plain / f)) << f;
  std::istringstream lines(r.err);
  std::string line;
  std::getline(lines, line);
  const std::string ms = " [0-9.e+-]+ ms";
  EXPECT_TRUE(std::regex_match(line, std::regex("mechgen: rr: load" + ms + ", derive" + ms + ", cse" + ms +
                                                ", emit" + ms + ", report" + ms)))
      << line;
  const std::regex counts("  ([a-z_]+): ([0-9]+) add, ([0-9]+) mul, ([0-9]+) div, ([0-9]+) trig, ([0-9]+) other calls");
  const std::string source = slurp(out_ / "rr.cpp");
  std::vector<std::string> named;
  while (std::getline(lines, line)) {
    std::smatch m;
    ASSERT_TRUE(std::regex_match(line, m, counts)) << line;
    named.push_back(m[1]);
    EXPECT_NE(source.find("\nvoid " + m[1].str() + "("), std::string::npos) << m[1] << " is not emitted";
    // rr is serial: its constraint kernels compute nothing; its mass matrix does.
    if (m[1] == "constraints") {
      EXPECT_EQ(line, "  constraints: 0 add, 0 mul, 0 div, 0 trig, 0 other calls");
    }
    if (m[1] == "mass_matrix") {
      EXPECT_NE(m[3], "0") << line;
    }
  }
  for (const char* f : {"mass_matrix", "constraints", "reduced_dynamics", "point_bias"})
    EXPECT_NE(std::find(named.begin(), named.end(), f), named.end()) << f;
}

TEST_F(MechgenOutput, ABadTemplatesFolderIsOneLineAndTouchesNothing) {
  put_old_set();
  const std::string missing = (work_ / "no_templates").string();
  expect_refused(mechgen({rr_, "-o", out_.string(), "--templates", missing}),
                 "cannot read template " + missing +
                     "/kernel.hpp.mustache: no such file (--templates names the folder of kernel.hpp.mustache "
                     "and kernel.cpp.mustache)");
  // A folder where a template should be: it opens as an empty stream.
  const fs::path templates = work_ / "templates";
  fs::copy(fs::path(MECHGEN_SOURCE_DIR) / "templates", templates);
  fs::remove(templates / "kernel.hpp.mustache");
  fs::create_directory(templates / "kernel.hpp.mustache");
  expect_refused(mechgen({rr_, "-o", out_.string(), "--templates", templates.string()}),
                 "cannot read template " + templates.string() + "/kernel.hpp.mustache: it is a directory");
  // A template that is not Mustache.
  fs::remove(templates / "kernel.hpp.mustache");
  put(templates / "kernel.hpp.mustache", "{{#open}}\n");
  expect_refused(mechgen({rr_, "-o", out_.string(), "--templates", templates.string()}),
                 "template error: Unclosed section \"open\" at 0");
  expect_old_set();
  EXPECT_TRUE(temporaries(work_).empty());
}

// --name renames the namespace and the files; a name that is no identifier is refused.
TEST_F(MechgenOutput, NameRenamesTheMechanismAndABadOneTouchesNothing) {
  put_old_set();
  expect_refused(mechgen({rr_, "-o", out_.string(), "--name", "2arm"}),
                 "--name: '2arm' is not a valid mechanism name (letters, digits and '_', not starting with a digit)");
  expect_old_set();
  ASSERT_EQ(mechgen({rr_, "-o", out_.string(), "--name", "arm2"}).exit_code, 0);
  EXPECT_NE(slurp(out_ / "arm2.hpp").find("namespace mechgen::arm2 {"), std::string::npos);
  EXPECT_NE(slurp(out_ / "arm2.cpp").find("#include \"arm2.hpp\""), std::string::npos);
  expect_old_set();  // rr's files are not arm2's
}

}  // namespace
