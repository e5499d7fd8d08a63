// atomic_file.cpp — see atomic_file.hpp.
#include "tools/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace mechgen::tools {

namespace {

// Refuses a target that is neither absent, a regular file nor a symlink.
void check_target(const std::string& target) {
  struct stat st {};
  if (::lstat(target.c_str(), &st) != 0) {
    if (errno == ENOENT) return;
    throw std::runtime_error("cannot write '" + target + "': " + std::strerror(errno));
  }
  if (S_ISREG(st.st_mode) || S_ISLNK(st.st_mode)) return;
  const char* kind = S_ISDIR(st.st_mode) ? "a directory" : "not a regular file";
  throw std::runtime_error("cannot write '" + target + "': it is " + kind);
}

std::string folder_of(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

std::string name_of(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

AtomicFile::AtomicFile(std::string target) : target_(std::move(target)) {
  if (target_.empty() || target_.back() == '/')
    throw std::runtime_error("cannot write '" + target_ + "': not a file name");
  check_target(target_);
  // mkostemp opens with O_CREAT | O_EXCL: a name that exists, a symlink included, is never
  // opened, and the random suffix cannot be predicted.
  std::string pattern = folder_of(target_) + "." + name_of(target_) + ".tmp.XXXXXX";
  fd_ = ::mkostemp(pattern.data(), O_CLOEXEC);
  if (fd_ < 0) fail("cannot write", errno);
  temporary_ = pattern;
  // mkostemp makes the file 0600; give it what a plain create would (0666 less the umask).
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd_, 0666 & ~mask);
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!temporary_.empty()) ::unlink(temporary_.c_str());
}

void AtomicFile::fail(const std::string& what, int error) {
  throw std::runtime_error(what + " '" + target_ + "': " + std::strerror(error));
}

void AtomicFile::write(std::string_view data) {
  while (!data.empty()) {
    const ssize_t n = ::write(fd_, data.data(), data.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("cannot write", n < 0 ? errno : ENOSPC);
    data.remove_prefix(static_cast<std::size_t>(n));
  }
}

void AtomicFile::commit() {
  check_target(target_);  // again: the target may have changed while the data was written
  if (::fsync(fd_) != 0) fail("cannot write", errno);
  const int closed = ::close(fd_);
  fd_ = -1;
  if (closed != 0) fail("cannot write", errno);
  if (::rename(temporary_.c_str(), target_.c_str()) != 0) fail("cannot write", errno);
  temporary_.clear();
}

}  // namespace mechgen::tools
