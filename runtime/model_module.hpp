// model_module.hpp — a kernel set as a loadable module: a shared library whose C entry points make
// the runtime's Model of its mechanism, for a program that loads kernels compiled after it was
// built (mechsim, given a description's path: tools/compiled_model.hpp).
//
// The module's one source includes the generated kernels and ends with
//   MECHGEN_MODEL_MODULE(mechgen::NAME::Kernels)
// The loader dlopens it, checks that mechgen_model_abi() returns its own MECHGEN_MODEL_ABI (a Model
// crosses the boundary, so both sides must have compiled the same model.hpp), then calls
// mechgen_make_model(). The model's vtable and names live in the module: it must stay loaded as
// long as the model lives. Compile it with -fvisibility=hidden: only these two symbols are
// exported, so its kernels never clash with a mechanism of the same name in the loader.
#pragma once

#include "runtime/model.hpp"
#include "runtime/model_abi.hpp"

namespace mechgen::runtime {

inline constexpr const char* model_abi_symbol = "mechgen_model_abi";
inline constexpr const char* make_model_symbol = "mechgen_make_model";
// MECHGEN_MODEL_ABI as the module was compiled.
using ModelAbiFunction = const char* (*)();
// A new model with the description's defaults, owned by the caller; nullptr when out of memory.
using MakeModelFunction = Model* (*)();

}  // namespace mechgen::runtime

#define MECHGEN_MODEL_MODULE(KERNELS)                                                              \
  extern "C" __attribute__((visibility("default"))) const char* mechgen_model_abi() {            \
    return MECHGEN_MODEL_ABI;                                                                      \
  }                                                                                                \
  extern "C" __attribute__((visibility("default"))) ::mechgen::runtime::Model* mechgen_make_model() { \
    try {                                                                                          \
      return new ::mechgen::runtime::GeneratedModel<KERNELS>();                                    \
    } catch (...) {                                                                                \
      return nullptr;                                                                              \
    }                                                                                              \
  }
