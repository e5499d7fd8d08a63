#include "temporary_file.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <sys/random.h>
#include <unistd.h>

namespace mechgen {

namespace {

std::runtime_error write_error(const std::string& target, int error) {
  return std::runtime_error("cannot write " + target + ": " + std::strerror(error));
}

std::string random_letters() {
  static constexpr char alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
  unsigned char bytes[12];
  if (getrandom(bytes, sizeof bytes, 0) != static_cast<ssize_t>(sizeof bytes)) {
    std::random_device device;  // getrandom unavailable (an old kernel): the C++ library's source
    for (unsigned char& b : bytes) b = static_cast<unsigned char>(device());
  }
  std::string s;
  for (unsigned char b : bytes) s += alphabet[b % (sizeof alphabet - 1)];
  return s;
}

std::string temporary_path(const std::string& target) {
  const std::filesystem::path t(target);
  // At most 200 bytes of the target's name: the temporary's stays under NAME_MAX (255).
  std::string name = ".";  // append, not +: GCC 12's -Wrestrict misfires on the latter
  name.append(t.filename().string().substr(0, 200)).append(".tmp.").append(random_letters());
  return (t.parent_path() / name).string();
}

// 0, or the errno of the write, fsync or close that failed. fd is closed either way.
int write_and_close(int fd, const std::string& content) {
  const char* p = content.data();
  std::size_t left = content.size();
  int error = 0;
  while (left > 0 && !error) {
    const ssize_t n = ::write(fd, p, left);
    if (n > 0) {
      p += n;
      left -= static_cast<std::size_t>(n);
    } else if (n == 0) {
      error = ENOSPC;  // no progress and no errno: treat as a full disk rather than loop
    } else if (errno != EINTR) {
      error = errno;
    }
  }
  // fsync before the rename: after a crash the target is the old file or the whole new one.
  if (!error && ::fsync(fd) != 0) error = errno;
  if (::close(fd) != 0 && !error) error = errno;
  return error;
}

}  // namespace

TemporaryFile::TemporaryFile(std::string target, const std::string& content) : target_(std::move(target)) {
  // Written through the descriptor that created it: the name is never opened again.
  const int error = write_and_close(create(), content);
  if (error) {
    ::unlink(path_.c_str());
    throw write_error(target_, error);
  }
}

int TemporaryFile::create() {
  for (int attempt = 0;; ++attempt) {
    BlockCleanupSignals blocked;  // created and registered with no signal in between
    path_ = temporary_path(target_);
    const int fd = ::open(path_.c_str(), O_CREAT | O_EXCL | O_WRONLY | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd >= 0) {
      registration_.emplace(path_);
      return fd;
    }
    if (errno != EEXIST || attempt == 100) throw write_error(target_, errno);
  }
}

TemporaryFile::~TemporaryFile() {
  if (!committed_) ::unlink(path_.c_str());
}

void TemporaryFile::commit() {
  BlockCleanupSignals blocked;  // renamed and unregistered with no signal in between
  // rename(2) replaces the target's directory entry and never follows a symbolic link there: a
  // link at the target is replaced by the new file, and what it pointed to is left untouched.
  if (::rename(path_.c_str(), target_.c_str()) != 0) throw write_error(target_, errno);
  committed_ = true;
  registration_.reset();
}

}  // namespace mechgen
