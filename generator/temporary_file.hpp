// temporary_file.hpp — an output's content in a new file beside its target, renamed over the
// target once the whole output set is written.
//
// The name is `.<target's name>.tmp.<12 random letters and digits>` in the target's folder, so
// that nobody can plant a symbolic link there beforehand (mechgen often runs as root); the file is
// created with O_EXCL and O_NOFOLLOW (a name someone took meanwhile is retried, never opened),
// mode 0666 less the umask like any new file, and registered with RemoveOnSignal from its
// creation until it is renamed or removed.
#pragma once

#include "remove_on_signal.hpp"

#include <optional>
#include <string>

namespace mechgen {

class TemporaryFile {
 public:
  // Creates the temporary and writes `content` to it (every write(2) checked, short writes
  // continued, then fsync). Throws std::runtime_error("cannot write TARGET: reason"), with
  // nothing left behind.
  TemporaryFile(std::string target, const std::string& content);
  // Removes the temporary unless it was committed.
  ~TemporaryFile();
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;

  // Renames the temporary over the target. Throws like the constructor.
  void commit();
  const std::string& path() const { return path_; }

 private:
  int create();  // the new temporary's descriptor
  const std::string target_;
  std::string path_;
  std::optional<RemoveOnSignal> registration_;
  bool committed_ = false;
};

}  // namespace mechgen
