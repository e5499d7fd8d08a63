#include "runtime/registry.hpp"

#include "delta.hpp"
#include "delta_balanced.hpp"
#include "delta_rods.hpp"
#include "five_bar.hpp"
#include "five_bar_balanced.hpp"
#include "five_bar_counter_masses.hpp"
#include "point_mass.hpp"
#include "rr.hpp"
#include "rr_balanced.hpp"
#include "rr_masses.hpp"
#include "spatial_arm.hpp"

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

// One line per mechanism in generated/.
const std::vector<Entry>& entries() {
  static const std::vector<Entry> all{
      entry<delta::Kernels>(),
      entry<delta_balanced::Kernels>(),
      entry<delta_rods::Kernels>(),
      entry<five_bar::Kernels>(),
      entry<five_bar_balanced::Kernels>(),
      entry<five_bar_counter_masses::Kernels>(),
      entry<point_mass::Kernels>(),
      entry<rr::Kernels>(),
      entry<rr_balanced::Kernels>(),
      entry<rr_masses::Kernels>(),
      entry<spatial_arm::Kernels>(),
  };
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
