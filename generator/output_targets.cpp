#include "output_targets.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <sys/stat.h>

namespace mechgen {

namespace fs = std::filesystem;

namespace {

struct FileId {
  dev_t device;
  ino_t inode;
  bool operator==(const FileId&) const = default;
};

struct Named {
  std::string path;
  std::optional<FileId> id;  // none: nothing there (yet)
};

std::runtime_error refusal(const std::string& path, const std::string& reason) {
  return std::runtime_error("cannot write " + path + ": " + reason);
}

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "it is a directory";
  if (S_ISFIFO(mode)) return "it is a FIFO";
  if (S_ISCHR(mode)) return "it is a character device";
  if (S_ISBLK(mode)) return "it is a block device";
  if (S_ISSOCK(mode)) return "it is a socket";
  return "it is not a regular file";
}

// What is at the target, a symbolic link not followed: nothing, a regular file or a link.
std::optional<struct stat> check_kind(const std::string& path) {
  const fs::path name = fs::path(path).filename();
  if (name.empty() || name == "." || name == "..") throw refusal(path, "it names a folder, not a file");
  struct stat st;
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return std::nullopt;
    throw refusal(path, std::strerror(errno));
  }
  if (!S_ISREG(st.st_mode) && !S_ISLNK(st.st_mode)) throw refusal(path, kind_of(st.st_mode));
  return st;
}

// One spelling of the directory entry a path names: its folder resolved, then its name.
std::string entry_key(const std::string& path) {
  const fs::path p(path);
  const fs::path folder = fs::absolute(p.parent_path().empty() ? fs::path(".") : p.parent_path());
  std::error_code ec;
  const fs::path resolved = fs::weakly_canonical(folder, ec);
  return ((ec ? folder.lexically_normal() : resolved) / p.filename()).string();
}

void check_not_input(const std::string& path, const struct stat& at, const std::vector<Named>& inputs) {
  struct stat followed;
  const bool link = S_ISLNK(at.st_mode);
  const bool resolves = link && ::stat(path.c_str(), &followed) == 0;
  for (const Named& in : inputs) {
    if (in.id == FileId{at.st_dev, at.st_ino}) throw refusal(path, "it is the input file " + in.path);
    if (resolves && in.id == FileId{followed.st_dev, followed.st_ino})
      throw refusal(path, "it is a symbolic link to the input file " + in.path);
  }
}

}  // namespace

void check_output_targets(const std::vector<std::string>& targets, const std::vector<std::string>& inputs) {
  std::vector<Named> input_files;  // as read: links followed
  for (const std::string& in : inputs) {
    struct stat st;
    if (::stat(in.c_str(), &st) == 0) input_files.push_back({in, FileId{st.st_dev, st.st_ino}});
  }
  std::vector<std::pair<Named, std::string>> earlier;  // target, entry key
  for (const std::string& path : targets) {
    const std::optional<struct stat> at = check_kind(path);
    if (at) check_not_input(path, *at, input_files);
    Named here{path, at ? std::optional(FileId{at->st_dev, at->st_ino}) : std::nullopt};
    std::string key = entry_key(path);
    for (const auto& [other, other_key] : earlier)
      if (key == other_key || (here.id && here.id == other.id))
        throw refusal(path, "it is the same file as the output " + other.path);
    earlier.emplace_back(std::move(here), std::move(key));
  }
}

}  // namespace mechgen
