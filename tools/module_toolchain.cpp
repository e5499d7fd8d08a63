// module_toolchain.cpp — see module_toolchain.hpp.
#include "tools/module_toolchain.hpp"

#include "tools/child_process.hpp"
#include "tools/input_error.hpp"

#include "runtime/model_abi.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace mechgen::tools {
namespace {

namespace fs = std::filesystem;

// The folder of the running executable (Linux), or "" when it cannot be read.
fs::path executable_folder() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

bool is_executable(const fs::path& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec) && ::access(path.c_str(), X_OK) == 0;
}

// An installed mechsim has mechgen beside it and the headers under ../include/mechgen.
bool installed_layout(const fs::path& bin) {
  return !bin.empty() && is_executable(bin / "mechgen") &&
         fs::exists(bin / MECHGEN_INSTALLED_INCLUDE_DIR / "runtime/model_module.hpp");
}

// What the compiler is, as far as a cheap look tells: its resolved path, size and time.
std::string file_identity(const std::string& path) {
  std::error_code ec;
  const fs::path real = fs::canonical(path, ec);
  struct stat st {};
  if (ec || ::stat(real.c_str(), &st) != 0) return path + " (missing)";
  return real.string() + " " + std::to_string(st.st_size) + " " + std::to_string(st.st_mtim.tv_sec) + "." +
         std::to_string(st.st_mtim.tv_nsec);
}

// $MECHGEN_CXX, else the compiler this program was built with, else c++ on PATH.
void find_compiler(ModuleToolchain& t) {
  const char* requested = std::getenv("MECHGEN_CXX");
  if (requested && *requested) {
    const std::string name = requested;
    t.compiler_request = "$MECHGEN_CXX '" + name + "'";
    t.compiler = name.find('/') != std::string::npos ? (is_executable(name) ? name : "") : find_on_path(name);
    return;
  }
  t.compiler_request = "'" MECHGEN_BUILD_CXX "' (or c++ on PATH; MECHGEN_CXX chooses another)";
  t.compiler = is_executable(MECHGEN_BUILD_CXX) ? std::string(MECHGEN_BUILD_CXX) : find_on_path("c++");
}

std::vector<std::string> module_flags(const std::vector<std::string>& include_dirs) {
  // Optimised (the kernels are long straight-line code), position-independent, only the module's
  // two entry points exported, every symbol resolved at link time rather than at dlopen.
  std::vector<std::string> flags{"-std=c++20", "-O2", "-DNDEBUG", "-fPIC", "-shared", "-fvisibility=hidden",
                                 "-fvisibility-inlines-hidden", "-Wl,-z,defs"};
  for (const std::string& dir : include_dirs) flags.push_back("-I" + dir);
  return flags;
}

}  // namespace

ModuleToolchain find_module_toolchain() {
  ModuleToolchain t;
  const fs::path bin = executable_folder();
  std::vector<std::string> include_dirs;
  if (installed_layout(bin)) {
    t.mechgen = (bin / "mechgen").string();
    include_dirs = {(bin / MECHGEN_INSTALLED_INCLUDE_DIR).lexically_normal().string()};
  } else {
    t.mechgen = MECHGEN_BUILD_MECHGEN;
    include_dirs = {MECHGEN_BUILD_RUNTIME_INCLUDE, MECHGEN_BUILD_ABI_INCLUDE};
  }
  if (!is_executable(t.mechgen))
    throw FileInputError("cannot find mechgen, which generates the kernels of a description: neither " +
                     (bin / "mechgen").string() + " nor " + MECHGEN_BUILD_MECHGEN + " is a program");
  find_compiler(t);
  t.flags = module_flags(include_dirs);
  t.identity = std::string("abi ") + MECHGEN_MODEL_ABI + "\nmechgen " MECHGEN_VERSION_STRING " " +
               file_identity(t.mechgen) + "\ncompiler " +
               (t.compiler.empty() ? "(none)" : file_identity(t.compiler)) + "\nflags";
  for (const std::string& f : t.flags) t.identity.append(" ").append(f);
  return t;
}

}  // namespace mechgen::tools
