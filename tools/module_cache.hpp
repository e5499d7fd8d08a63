// module_cache.hpp — the folder of compiled model modules, and the keys that name them.
//
// A module is named by a SHA-256 of everything that determines it: the toolchain's identity
// (tools/module_toolchain.hpp) and the text of every file its generation read (the description,
// the parts it includes, mechgen's templates). Which files those are is known only after a
// generation (mechgen --inputs), so a lookup takes two steps: the description's key (the
// toolchain, the description's absolute path and its text) names the list of inputs its last
// generation read, `<description key>.inputs`; their texts now give the module's key, and the
// module is `<module key>.so`. A changed part changes the module's key; a changed description,
// both. Files appear by rename only, whole: two processes building the same module each rename a
// complete one into place, and an interrupted build leaves nothing under these names.
#pragma once

#include <string>
#include <vector>

namespace mechgen::tools {

class ModuleCache {
 public:
  explicit ModuleCache(std::string folder) : folder_(std::move(folder)) {}

  // $MECHGEN_CACHE_DIR, else $XDG_CACHE_HOME/mechgen, else $HOME/.cache/mechgen (each only when
  // set and absolute, as the XDG specification says); InputError when none is.
  static std::string default_folder();

  const std::string& folder() const noexcept { return folder_; }
  // Creates the folder and its parents; InputError naming it when it cannot be written.
  void create() const;

  std::string description_key(const std::string& toolchain, const std::string& path, const std::string& text) const;
  // From the files' present texts; "" when one cannot be read (the generation will say why).
  std::string module_key(const std::string& description_key, const std::vector<std::string>& inputs) const;

  // The inputs recorded for a description key, empty when none were; and recording them (the
  // list as mechgen --inputs wrote it), atomically.
  std::vector<std::string> recorded_inputs(const std::string& description_key) const;
  void record_inputs(const std::string& description_key, const std::string& list) const;

  // The module of a description key when it is in the cache, else "".
  std::string lookup(const std::string& description_key) const;

  std::string module_path(const std::string& module_key) const { return folder_ + "/" + module_key + ".so"; }
  std::string log_path(const std::string& module_key) const { return folder_ + "/" + module_key + ".log"; }

 private:
  std::string folder_;
};

// The lines of `list` (mechgen --inputs), without their newlines.
std::vector<std::string> input_lines(const std::string& list);

// A file's whole text; false when it cannot be read.
bool read_text(const std::string& path, std::string& text);

}  // namespace mechgen::tools
