// write_files_test.cpp — mechgen's output set written whole or not at all: targets that are not
// files, named twice or inputs refused before anything is written; never a write through a
// symbolic link (at the target or at a temporary's predictable name); a failed write or a signal
// leaves every target as it was and no temporary behind; an unchanged file keeps its timestamp.
#include "temporary_file.hpp"
#include "write_files.hpp"

#include "file_support.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

namespace mechgen {
namespace {

namespace fs = std::filesystem;

using file_support::put;
using file_support::slurp;
using file_support::temporaries;

// What write_files throws ("" when it does not).
std::string error_of(const std::vector<OutputFile>& files, const std::vector<std::string>& inputs = {}) {
  try {
    write_files(files, inputs);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

// One fresh folder per test, and per process: ctest runs the tests in parallel processes.
class WriteFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("write_files_test." + std::to_string(::getpid()) + "." +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string at(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(WriteFiles, WritesEveryFileWithTheUmasksModeAndLeavesNoTemporary) {
  const mode_t previous = ::umask(027);
  write_files({{at("a.hpp"), "header\n"}, {at("sub/b.cpp"), "source\n"}});
  ::umask(previous);
  EXPECT_EQ(slurp(at("a.hpp")), "header\n");
  EXPECT_EQ(slurp(at("sub/b.cpp")), "source\n");
  EXPECT_EQ(fs::status(at("a.hpp")).permissions(), fs::perms(0640));
  EXPECT_TRUE(temporaries(dir_).empty());
}

TEST_F(WriteFiles, AnUnchangedFileKeepsItsTimestamp) {
  write_files({{at("a.hpp"), "same\n"}, {at("b.cpp"), "old\n"}});
  const auto long_ago = fs::file_time_type::clock::now() - std::chrono::hours(24 * 365);
  fs::last_write_time(at("a.hpp"), long_ago);
  fs::last_write_time(at("b.cpp"), long_ago);
  write_files({{at("a.hpp"), "same\n"}, {at("b.cpp"), "new\n"}});
  EXPECT_EQ(fs::last_write_time(at("a.hpp")), long_ago);
  EXPECT_NE(fs::last_write_time(at("b.cpp")), long_ago);
  EXPECT_EQ(slurp(at("b.cpp")), "new\n");
}

TEST_F(WriteFiles, ADirectoryAtATargetIsRefusedBeforeAnythingIsWritten) {
  put(at("a.hpp"), "old header\n");
  fs::create_directory(at("a.cpp"));
  EXPECT_EQ(error_of({{at("a.hpp"), "new header\n"}, {at("a.cpp"), "new source\n"}}),
            "cannot write " + at("a.cpp") + ": it is a directory");
  EXPECT_EQ(slurp(at("a.hpp")), "old header\n");
  EXPECT_TRUE(temporaries(dir_).empty());
}

TEST_F(WriteFiles, AFifoAtATargetIsRefusedAndNeverOpened) {
  put(at("a.hpp"), "old header\n");
  ASSERT_EQ(::mkfifo(at("a.cpp").c_str(), 0644), 0);
  EXPECT_EQ(stale_files({{at("a.cpp"), "x"}}), std::vector<std::string>{at("a.cpp")});  // no hang
  EXPECT_EQ(error_of({{at("a.hpp"), "new header\n"}, {at("a.cpp"), "new source\n"}}),
            "cannot write " + at("a.cpp") + ": it is a FIFO");
  EXPECT_EQ(slurp(at("a.hpp")), "old header\n");
  EXPECT_TRUE(temporaries(dir_).empty());
}

TEST_F(WriteFiles, TheSameFileNamedTwiceIsRefused) {
  fs::create_directory(at("sub"));
  fs::create_directory_symlink(dir_, at("link"));
  // Not there yet, then there (a first generation, a later one); one a hard link of the other.
  for (bool exists : {false, true}) {
    if (exists) put(at("a.hpp"), "old\n");
    for (const std::string& other : {at("./a.hpp"), at("sub/../a.hpp"), at("link/a.hpp")}) {
      EXPECT_EQ(error_of({{at("a.hpp"), "header\n"}, {at("b.cpp"), "source\n"}, {other, "report\n"}}),
                "cannot write " + other + ": it is the same file as the output " + at("a.hpp"));
      EXPECT_EQ(fs::exists(at("a.hpp")), exists);
      EXPECT_FALSE(fs::exists(at("b.cpp")));
    }
  }
  fs::create_hard_link(at("a.hpp"), at("hard.hpp"));
  EXPECT_EQ(error_of({{at("a.hpp"), "header\n"}, {at("hard.hpp"), "report\n"}}),
            "cannot write " + at("hard.hpp") + ": it is the same file as the output " + at("a.hpp"));
  EXPECT_EQ(slurp(at("a.hpp")), "old\n");
}

TEST_F(WriteFiles, AnInputIsNeverReplaced) {
  put(at("desc.yaml"), "mechanism: a\n");
  fs::create_symlink(at("desc.yaml"), at("desc_link.yaml"));
  EXPECT_EQ(error_of({{at("a.hpp"), "header\n"}, {at("./desc.yaml"), "report\n"}}, {at("desc.yaml")}),
            "cannot write " + at("./desc.yaml") + ": it is the input file " + at("desc.yaml"));
  // Replacing a link the input was read through would change what the input's path names.
  EXPECT_EQ(error_of({{at("a.hpp"), "header\n"}, {at("desc_link.yaml"), "report\n"}}, {at("desc_link.yaml")}),
            "cannot write " + at("desc_link.yaml") + ": it is a symbolic link to the input file " +
                at("desc_link.yaml"));
  EXPECT_EQ(slurp(at("desc.yaml")), "mechanism: a\n");
  EXPECT_TRUE(fs::is_symlink(at("desc_link.yaml")));
  EXPECT_FALSE(fs::exists(at("a.hpp")));
}

TEST_F(WriteFiles, ASymbolicLinkAtATargetIsReplacedNotWrittenThrough) {
  fs::create_directory(at("elsewhere"));
  put(at("elsewhere/victim"), "precious\n");
  fs::create_symlink(at("elsewhere/victim"), at("a.hpp"));
  EXPECT_EQ(stale_files({{at("a.hpp"), "precious\n"}}), std::vector<std::string>{at("a.hpp")});
  write_files({{at("a.hpp"), "header\n"}});
  EXPECT_EQ(slurp(at("elsewhere/victim")), "precious\n");
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(at("a.hpp"))));
  EXPECT_EQ(slurp(at("a.hpp")), "header\n");
}

TEST_F(WriteFiles, ASymbolicLinkAtAPredictableTemporaryNameIsNotFollowed) {
  // The name the temporaries used to have, <target>.tmp.<pid>: planted, it must stay as it is.
  put(at("victim"), "precious\n");
  const std::string planted = at("a.hpp") + ".tmp." + std::to_string(::getpid());
  fs::create_symlink(at("victim"), planted);
  write_files({{at("a.hpp"), "header\n"}});
  EXPECT_EQ(slurp(at("victim")), "precious\n");
  EXPECT_EQ(fs::read_symlink(planted), at("victim"));
  EXPECT_EQ(slurp(at("a.hpp")), "header\n");
  EXPECT_EQ(temporaries(dir_), std::vector<std::string>{planted});
}

TEST_F(WriteFiles, TemporariesAreHiddenBesideTheirTargetAndUnpredictable) {
  TemporaryFile one(at("a.hpp"), "1"), two(at("a.hpp"), "2");
  for (const TemporaryFile* t : {&one, &two}) {
    const std::string name = fs::path(t->path()).filename().string();
    EXPECT_EQ(fs::path(t->path()).parent_path(), dir_);
    EXPECT_EQ(name.rfind(".a.hpp.tmp.", 0), 0u) << name;
    EXPECT_EQ(name.size(), std::string(".a.hpp.tmp.").size() + 12) << name;
  }
  EXPECT_NE(one.path(), two.path());
  EXPECT_EQ(slurp(one.path()), "1");
}

TEST_F(WriteFiles, AFailedWriteLeavesEveryTargetAsItWas) {
  // A file size limit makes the second temporary's write(2) short, then fail (EFBIG), as a full
  // disk would.
  put(at("a.hpp"), "old header\n");
  put(at("b.cpp"), "old source\n");
  rlimit previous;
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &previous), 0);
  rlimit small = previous;
  small.rlim_cur = 4096;
  const auto previous_handler = std::signal(SIGXFSZ, SIG_IGN);
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const std::string error = error_of({{at("a.hpp"), "new header\n"}, {at("b.cpp"), std::string(10000, 'x')}});
  ::setrlimit(RLIMIT_FSIZE, &previous);
  std::signal(SIGXFSZ, previous_handler);
  EXPECT_EQ(error, "cannot write " + at("b.cpp") + ": File too large");
  EXPECT_EQ(slurp(at("a.hpp")), "old header\n");
  EXPECT_EQ(slurp(at("b.cpp")), "old source\n");
  EXPECT_TRUE(temporaries(dir_).empty());
}

using WriteFilesDeathTest = WriteFiles;

TEST_F(WriteFilesDeathTest, TheCleanupSignalsRemoveTheTemporaries) {
  for (int signal : {SIGINT, SIGTERM, SIGHUP}) {
    // The child dies of the signal itself (the handler puts the default action back and raises
    // it again) and leaves no temporary.
    EXPECT_EXIT(
        {
          TemporaryFile t(at("a.hpp"), "header\n");
          if (fs::exists(t.path())) std::raise(signal);
        },
        ::testing::KilledBySignal(signal), "")
        << strsignal(signal);
    EXPECT_TRUE(temporaries(dir_).empty()) << strsignal(signal);
  }
}

TEST_F(WriteFilesDeathTest, AnIgnoredSignalStaysIgnoredAndTheHandlersGoWithTheTemporaries) {
  EXPECT_EXIT(
      {
        std::signal(SIGHUP, SIG_IGN);  // as under nohup
        TemporaryFile t(at("a.hpp"), "header\n");
        std::raise(SIGHUP);
        if (!fs::exists(t.path())) std::_Exit(1);
        t.commit();
        struct sigaction now;
        sigaction(SIGTERM, nullptr, &now);
        std::_Exit(now.sa_handler == SIG_DFL ? 0 : 2);
      },
      ::testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace mechgen
