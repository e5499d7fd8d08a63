#include "write_files.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace mechgen {

namespace fs = std::filesystem;

namespace {

bool same_content(const OutputFile& f) {
  std::ifstream in(f.path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str() == f.content;
}

}  // namespace

std::vector<std::string> stale_files(const std::vector<OutputFile>& files) {
  std::vector<std::string> stale;
  for (const OutputFile& f : files)
    if (!same_content(f)) stale.push_back(f.path);
  return stale;
}

void write_files(const std::vector<OutputFile>& files) {
  // Write every temporary first, then rename them all: a failure while writing leaves every
  // target as it was.
  std::vector<std::pair<std::string, std::string>> renames;
  auto discard = [&] {
    std::error_code ignored;
    for (const auto& r : renames) fs::remove(r.first, ignored);
  };
  for (const OutputFile& f : files) {
    if (same_content(f)) continue;
    const fs::path target(f.path);
    std::error_code ec;
    if (!target.parent_path().empty()) fs::create_directories(target.parent_path(), ec);
    const std::string tmp = f.path + ".tmp." + std::to_string(::getpid());
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << f.content;
    out.close();
    if (!out) {
      const std::string reason = std::strerror(errno);
      std::error_code ignored;
      fs::remove(tmp, ignored);
      discard();
      throw std::runtime_error("cannot write " + f.path + ": " + reason);
    }
    renames.emplace_back(tmp, f.path);
  }
  for (const auto& [tmp, path] : renames) {
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) {
      discard();
      throw std::runtime_error("cannot write " + path + ": " + ec.message());
    }
  }
}

}  // namespace mechgen
