// write_files.hpp — an output set written whole or not at all, and never through a planted link.
//
// Every target is checked first (output_targets.hpp); then every file whose content changes is
// written to a temporary beside its target (temporary_file.hpp) and only when all are complete
// are they renamed over their targets, in the order given. A failure, or SIGINT, SIGTERM or
// SIGHUP, before the renames leaves every target as it was and no temporary behind; during them
// those signals wait until the set is whole. A kill between two renames (SIGKILL, a power cut)
// can leave a new file beside an old one: mechgen's header and source carry one generation stamp
// (generation_stamp.hpp), so such a pair does not compile, and `mechgen --check` calls the set
// stale.
#pragma once

#include <string>
#include <vector>

namespace mechgen {

struct OutputFile {
  std::string path;
  std::string content;
};

// Files whose content differs from what is on disk (missing files differ, and so does a symbolic
// link, which writing replaces by a regular file).
std::vector<std::string> stale_files(const std::vector<OutputFile>& files);

// Writes the files that differ (a file whose content is unchanged keeps its timestamp, so
// builds stay incremental). `inputs`: the files the generation read, which no output may
// replace. Throws std::runtime_error("cannot write PATH: reason") on failure.
void write_files(const std::vector<OutputFile>& files, const std::vector<std::string>& inputs = {});

}  // namespace mechgen
