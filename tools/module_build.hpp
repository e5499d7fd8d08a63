// module_build.hpp — a description made into a model module in the cache: mechgen writes its
// kernels and the list of the files it read into a work folder inside the cache, the compiler
// makes the module (runtime/model_module.hpp) there, and it is renamed into place.
//
// The work folder is removed on every way out; SIGINT, SIGTERM and SIGHUP wait until it is (the
// children get them at once: Ctrl-C stops the compiler, then mechsim). Errors are InputError,
// one line each: mechgen's own line for a bad description (PassedThroughError), else FileInputError: no compiler, a
// compiler's failure (its output kept in the cache, the line says where), a cache that cannot be
// written.
#pragma once

#include "tools/input_error.hpp"
#include "tools/module_cache.hpp"
#include "tools/module_toolchain.hpp"

#include <string>

namespace mechgen::tools {

// Builds the module of the description at `path` (absolute) whose key is `description_key`;
// returns the module's path in the cache.
std::string build_module(const ModuleToolchain& toolchain, const ModuleCache& cache,
                         const std::string& description_key, const std::string& path);

}  // namespace mechgen::tools
