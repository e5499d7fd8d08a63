#include "template_dir.hpp"

#include <filesystem>
#include <system_error>

namespace mechgen {

std::string default_template_dir() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);  // Linux: the running executable
  if (!ec) {
    const fs::path installed = exe.parent_path() / MECHGEN_INSTALLED_TEMPLATE_DIR;
    if (fs::is_regular_file(installed / "kernel.hpp.mustache", ec))
      return installed.lexically_normal().string();
  }
  return MECHGEN_TEMPLATE_DIR;
}

}  // namespace mechgen
