// module_toolchain.hpp — what turns a description into a loadable model module
// (runtime/model_module.hpp): the mechgen beside this program, a C++ compiler, the runtime's
// headers and the compiler's flags, with their identity, which keys the module cache
// (tools/module_cache.hpp).
//
// Installed (PREFIX/bin/mechsim), the mechgen is PREFIX/bin/mechgen and the headers are
// PREFIX/include/mechgen; in a build tree, that tree's mechgen and the source tree's headers. The
// compiler is $MECHGEN_CXX (a path, or a name looked up on PATH), else the one this program was
// built with, else `c++` on PATH.
#pragma once

#include <string>
#include <vector>

namespace mechgen::tools {

struct ModuleToolchain {
  std::string mechgen;           // the generator's path
  std::string compiler;          // the compiler's path; "" when none was found
  std::string compiler_request;  // what was asked for, for messages ("c++", "$MECHGEN_CXX 'clang++'")
  std::vector<std::string> flags;  // the compiler's arguments before the source and -o
  // Text that changes whenever a module would: MECHGEN_MODEL_ABI, mechgen's version, the path,
  // size and modification time of mechgen and of the compiler, and the flags.
  std::string identity;
};

// Throws InputError when no mechgen is found (neither beside this program nor in its build tree).
ModuleToolchain find_module_toolchain();

}  // namespace mechgen::tools
