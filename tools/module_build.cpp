// module_build.cpp — see module_build.hpp.
#include "tools/module_build.hpp"

#include "tools/atomic_file.hpp"
#include "tools/child_process.hpp"

#include "remove_on_signal.hpp"  // BlockCleanupSignals (generator/, shared)

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace mechgen::tools {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void cache_unwritable(const std::string& folder, const std::string& reason) {
  throw FileInputError("cannot write the cache of compiled descriptions '" + folder + "': " + reason +
                   " (MECHGEN_CACHE_DIR chooses another folder)");
}

// A new folder inside the cache (so that the module's rename stays on one file system), removed
// with everything in it when the object goes.
class WorkFolder {
 public:
  explicit WorkFolder(const std::string& cache) {
    std::string pattern = cache + "/.build.XXXXXX";
    if (!::mkdtemp(pattern.data())) cache_unwritable(cache, std::strerror(errno));
    path_ = pattern;
  }
  ~WorkFolder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  WorkFolder(const WorkFolder&) = delete;
  WorkFolder& operator=(const WorkFolder&) = delete;
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

// Runs `program` with its standard output and error into the file `log`; its exit status.
int run_logged(const std::string& program, const std::vector<std::string>& args, const std::string& log) {
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw FileInputError("cannot write " + log + ": " + std::strerror(errno));
  try {
    const int status = run_program(program, args, fd);
    ::close(fd);
    return status;
  } catch (const std::runtime_error& e) {
    ::close(fd);
    throw FileInputError(e.what());
  }
}

// The last line of `text` that is not empty, without its newline.
std::string last_line(const std::string& text) {
  const auto end = text.find_last_not_of('\n');
  if (end == std::string::npos) return "";
  const auto newline = text.rfind('\n', end);
  return text.substr(newline == std::string::npos ? 0 : newline + 1, end - (newline == std::string::npos ? 0 : newline + 1) + 1);
}

// mechgen's kernels of `path` into work/kernels and the files it read into work/inputs; returns
// the mechanism's name (its header's).
std::string generate(const ModuleToolchain& t, const WorkFolder& work, const std::string& path) {
  const std::string kernels = work.file("kernels");
  if (::mkdir(kernels.c_str(), 0700) != 0) throw FileInputError("cannot write " + kernels + ": " + std::strerror(errno));
  const std::string log = work.file("mechgen.log");
  const int status = run_logged(t.mechgen, {path, "-o", kernels, "--inputs", work.file("inputs")}, log);
  if (status != 0) {
    std::string text;
    read_text(log, text);
    const std::string line = last_line(text);
    if (status == 1 && !line.empty()) throw PassedThroughError(line);  // FILE:LINE:COL: error: …
    throw FileInputError("mechgen failed on " + path + " (exit status " + std::to_string(status) + ")" +
                     (line.empty() ? std::string() : ": " + line));
  }
  for (const auto& entry : fs::directory_iterator(kernels))
    if (entry.path().extension() == ".hpp") return entry.path().stem().string();
  throw FileInputError("mechgen wrote no kernels for " + path);
}

// The module's one source: the kernels and the entry points.
void write_module_source(const WorkFolder& work, const std::string& name) {
  std::string text = "// The model module of " + name + " (runtime/model_module.hpp), made by mechsim.\n";
  text += "#include \"kernels/" + name + ".cpp\"\n";
  text += "#include \"runtime/model_module.hpp\"\n\n";
  text += "MECHGEN_MODEL_MODULE(mechgen::" + name + "::Kernels)\n";
  AtomicFile out(work.file("module.cpp"));
  out.write(text);
  out.commit();
}

// Compiles work/module.cpp into work/module.so; on failure keeps the compiler's output as the
// cache's `<key>.log` and says so.
void compile(const ModuleToolchain& t, const ModuleCache& cache, const WorkFolder& work, const std::string& key,
             const std::string& path) {
  std::vector<std::string> args = t.flags;
  args.insert(args.end(), {work.file("module.cpp"), "-o", work.file("module.so")});
  const int status = run_logged(t.compiler, args, work.file("compile.log"));
  if (status == 0) return;
  if (status > 128)  // stopped by a signal (Ctrl-C reaches it first): its output is no diagnosis
    throw FileInputError("the C++ compiler " + t.compiler + " was stopped (signal " + std::to_string(status - 128) +
                         ") while compiling the kernels of " + path);
  const std::string log = cache.log_path(key);
  const bool kept = std::rename(work.file("compile.log").c_str(), log.c_str()) == 0;
  throw FileInputError("the C++ compiler " + t.compiler + " failed on the kernels of " + path + " (exit status " +
                   std::to_string(status) + ")" + (kept ? "; its output is in " + log : std::string()));
}

}  // namespace

std::string build_module(const ModuleToolchain& t, const ModuleCache& cache, const std::string& description_key,
                         const std::string& path) {
  if (t.compiler.empty())
    throw FileInputError("no C++ compiler to build the kernels of " + path + ": " + t.compiler_request + " not found");
  cache.create();
  const BlockCleanupSignals held;  // until the work folder is gone (declared first: destroyed last)
  const WorkFolder work(cache.folder());
  const std::string name = generate(t, work, path);
  std::string inputs;
  if (!read_text(work.file("inputs"), inputs)) throw FileInputError("mechgen listed no inputs for " + path);
  const std::string key = cache.module_key(description_key, input_lines(inputs));
  if (key.empty()) throw FileInputError("a file of " + path + " went away during its generation");
  write_module_source(work, name);
  compile(t, cache, work, key, path);
  const std::string module = cache.module_path(key);
  if (std::rename(work.file("module.so").c_str(), module.c_str()) != 0)
    cache_unwritable(cache.folder(), std::strerror(errno));
  cache.record_inputs(description_key, inputs);
  return module;
}

}  // namespace mechgen::tools
