// compiled_model.cpp — see compiled_model.hpp.
#include "tools/compiled_model.hpp"

#include "tools/input_error.hpp"
#include "tools/module_build.hpp"
#include "tools/module_cache.hpp"
#include "tools/module_toolchain.hpp"

#include "runtime/model_module.hpp"

#include <dlfcn.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>
#include <new>
#include <system_error>

namespace mechgen::tools {
namespace {

namespace fs = std::filesystem;

std::ostream* notes_stream = nullptr;

void note(const std::string& line) {
  if (notes_stream) *notes_stream << "mechsim: " << line << '\n';
}

// dlopens the module and checks that it was compiled against this program's Model. The handle is
// never closed: every model it makes points into it.
runtime::MakeModelFunction load_module(const std::string& module, const std::string& path) {
  void* handle = ::dlopen(module.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw FileInputError("cannot load the compiled kernels of " + path + ": " + ::dlerror());
  const auto abi = reinterpret_cast<runtime::ModelAbiFunction>(::dlsym(handle, runtime::model_abi_symbol));
  const auto make = reinterpret_cast<runtime::MakeModelFunction>(::dlsym(handle, runtime::make_model_symbol));
  if (!abi || !make) {
    ::dlclose(handle);
    throw FileInputError(module + " (the compiled kernels of " + path + ") is not a model module");
  }
  if (std::string_view(abi()) != MECHGEN_MODEL_ABI) {
    const std::string built_for = abi();
    ::dlclose(handle);
    throw FileInputError("the compiled kernels of " + path + " were built for the runtime '" + built_for +
                     "', this mechsim is '" MECHGEN_MODEL_ABI "': the runtime's headers are not this mechsim's");
  }
  return make;
}

// The module of the description: from the cache, else built into it.
std::string module_of(const std::string& path) {
  std::error_code ec;
  std::string text;
  if (!fs::is_regular_file(path, ec) || !read_text(path, text))
    throw FileInputError("cannot read the description '" + path + "': " +
                     (fs::exists(path, ec) ? "not a readable file" : std::strerror(ENOENT)));
  const ModuleToolchain toolchain = find_module_toolchain();
  const ModuleCache cache(ModuleCache::default_folder());
  const std::string key = cache.description_key(toolchain.identity, path, text);
  if (std::string module = cache.lookup(key); !module.empty()) {
    note(path + ": compiled kernels from the cache, " + module);
    return module;
  }
  note(path + ": generating (" + toolchain.mechgen + ") and compiling its kernels into " + cache.folder());
  std::string module = build_module(toolchain, cache, key, path);
  note(path + ": compiled into " + module);
  return module;
}

}  // namespace

bool is_description_path(std::string_view name) {
  return name.find('/') != std::string_view::npos || name.ends_with(".yaml") || name.ends_with(".yml");
}

std::unique_ptr<runtime::Model> compiled_model(const std::string& path) {
  // Made once a process (simulate asks for two models: the plant and the controller's).
  static std::map<std::string, runtime::MakeModelFunction> loaded;
  const std::string absolute = fs::absolute(path).lexically_normal().string();
  runtime::MakeModelFunction& make = loaded[absolute];
  if (!make) make = load_module(module_of(absolute), absolute);
  std::unique_ptr<runtime::Model> model(make());
  if (!model) throw std::bad_alloc();
  return model;
}

void set_module_notes(std::ostream* notes) { notes_stream = notes; }

}  // namespace mechgen::tools
