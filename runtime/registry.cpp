#include "runtime/registry.hpp"

// The registered mechanisms' headers and their kernel sets (RegisteredKernels), written by CMake
// from the list in the top CMakeLists.txt.
#include "runtime/registered_mechanisms.hpp"

#include <algorithm>

namespace mechgen::runtime {
namespace {

struct Entry {
  std::string_view name;
  std::unique_ptr<Model> (*make)();
};

template <class K>
Entry entry() {
  return {K::mechanism_name,
          []() -> std::unique_ptr<Model> { return std::make_unique<GeneratedModel<K>>(); }};
}

template <class... K>
std::vector<Entry> entries_of(KernelList<K...>) {
  return {entry<K>()...};
}

// One entry per registered mechanism.
const std::vector<Entry>& entries() {
  static const std::vector<Entry> all = entries_of(RegisteredKernels{});
  return all;
}

}  // namespace

const std::vector<std::string_view>& model_names() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> result;
    for (const Entry& e : entries()) result.push_back(e.name);
    std::sort(result.begin(), result.end());
    return result;
  }();
  return names;
}

std::unique_ptr<Model> make_model(std::string_view name) {
  for (const Entry& e : entries())
    if (e.name == name) return e.make();
  return nullptr;
}

}  // namespace mechgen::runtime
