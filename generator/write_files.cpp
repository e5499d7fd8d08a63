#include "write_files.hpp"

#include "output_targets.hpp"
#include "temporary_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace mechgen {

namespace fs = std::filesystem;

namespace {

// Whether `path` is a regular file holding exactly `content`. A symbolic link is never the same
// (it is replaced), and O_NONBLOCK keeps a FIFO planted at the path from hanging the read.
bool same_content(const std::string& path, const std::string& content) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return false;
  struct stat st;
  bool same = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) &&
              static_cast<std::size_t>(st.st_size) == content.size();
  std::size_t at = 0;
  char buffer[65536];
  while (same) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    same = at + static_cast<std::size_t>(n) <= content.size() &&
           content.compare(at, static_cast<std::size_t>(n), buffer, static_cast<std::size_t>(n)) == 0;
    at += static_cast<std::size_t>(n);
  }
  ::close(fd);
  return same && at == content.size();
}

// The command-line tests' hook (tests/mechgen_output_test.cpp): with
// MECHGEN_TEST_PAUSE_BEFORE_RENAME=N[,SECONDS] the process says so on stderr and sleeps (60 s by
// default) before the N-th rename, every temporary written, so that a test can signal it there.
void pause_before_rename(std::size_t n) {
  const char* hook = std::getenv("MECHGEN_TEST_PAUSE_BEFORE_RENAME");
  char* rest = nullptr;
  if (!hook || std::strtoul(hook, &rest, 10) != n) return;
  const unsigned long seconds = *rest == ',' ? std::strtoul(rest + 1, nullptr, 10) : 60;
  std::fprintf(stderr, "mechgen: test pause before rename %zu\n", n);
  ::sleep(static_cast<unsigned>(seconds));
}

// After the renames: the new directory entries survive a crash too.
void sync_folders(const std::vector<const OutputFile*>& written) {
  std::set<std::string> folders;
  for (const OutputFile* f : written) folders.insert(fs::path(f->path).parent_path().string());
  for (const std::string& folder : folders) {
    const int fd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) continue;
    ::fsync(fd);  // best effort: the files are in place already
    ::close(fd);
  }
}

void create_folder(const std::string& path) {
  const fs::path folder = fs::path(path).parent_path();
  std::error_code ec;
  if (!folder.empty()) fs::create_directories(folder, ec);
  if (ec) throw std::runtime_error("cannot write " + path + ": " + ec.message());
}

}  // namespace

std::vector<std::string> stale_files(const std::vector<OutputFile>& files) {
  std::vector<std::string> stale;
  for (const OutputFile& f : files)
    if (!same_content(f.path, f.content)) stale.push_back(f.path);
  return stale;
}

void write_files(const std::vector<OutputFile>& files, const std::vector<std::string>& inputs) {
  std::vector<std::string> targets;
  for (const OutputFile& f : files) targets.push_back(f.path);
  check_output_targets(targets, inputs);
  std::vector<const OutputFile*> changed;
  for (const OutputFile& f : files)
    if (!same_content(f.path, f.content)) changed.push_back(&f);
  // Every temporary complete before the first rename; whatever throws, the destructors remove
  // the temporaries not renamed yet.
  std::vector<std::unique_ptr<TemporaryFile>> temporaries;
  for (const OutputFile* f : changed) {
    create_folder(f->path);
    temporaries.push_back(std::make_unique<TemporaryFile>(f->path, f->content));
  }
  pause_before_rename(1);
  {
    // A SIGINT, SIGTERM or SIGHUP from here waits until every file is renamed: only what cannot
    // be caught (SIGKILL, a crash) can leave the set mixed.
    BlockCleanupSignals blocked;
    for (std::size_t i = 0; i < temporaries.size(); ++i) {
      if (i > 0) pause_before_rename(i + 1);
      temporaries[i]->commit();
    }
  }
  sync_folders(changed);
}

}  // namespace mechgen
