// write_files.hpp — output that never leaves a file half-written: every file goes to a
// temporary beside its target and is renamed over it only when complete.
#pragma once

#include <string>
#include <vector>

namespace mechgen {

struct OutputFile {
  std::string path;
  std::string content;
};

// Files whose content differs from what is on disk (missing files differ).
std::vector<std::string> stale_files(const std::vector<OutputFile>& files);

// Writes the files that differ (a file whose content is unchanged keeps its timestamp, so
// builds stay incremental). Throws std::runtime_error naming the path on failure; on failure no
// target is left half-written.
void write_files(const std::vector<OutputFile>& files);

}  // namespace mechgen
