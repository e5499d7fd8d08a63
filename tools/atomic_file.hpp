// atomic_file.hpp — an output file that appears whole or not at all.
//
// The data goes to a temporary created beside the target (O_EXCL with an unpredictable name,
// so nothing planted there, a symlink included, is ever written through), and commit() renames
// it over the target. A target that exists must be a regular file or a symlink (the link itself
// is replaced, its target never written): a directory, FIFO or device is refused before any
// byte is written. Destroying an uncommitted AtomicFile removes the temporary.
//
//   AtomicFile out("run.csv");   // throws std::runtime_error naming the file
//   out.write(text);             // throws on a short write (a full disk)
//   out.commit();                // flushes to disk, renames; throws naming the file
#pragma once

#include <string>
#include <string_view>

namespace mechgen::tools {

class AtomicFile {
 public:
  explicit AtomicFile(std::string target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // The temporary's descriptor, for a child process to write into (gnuplot's stdout).
  int descriptor() const { return fd_; }
  void write(std::string_view data);
  void commit();

  const std::string& target() const { return target_; }

 private:
  [[noreturn]] void fail(const std::string& what, int error);
  std::string target_, temporary_;
  int fd_ = -1;
};

}  // namespace mechgen::tools
