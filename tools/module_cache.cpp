// module_cache.cpp — see module_cache.hpp.
#include "tools/module_cache.hpp"

#include "tools/atomic_file.hpp"
#include "tools/input_error.hpp"

#include <nettle/sha2.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

namespace mechgen::tools {
namespace {

// SHA-256 (Nettle: plain functions, nothing to initialise at start-up), fed piece by piece.
class Sha256 {
 public:
  Sha256() { sha256_init(&context_); }
  // Each piece with its length first, so that no two sequences of pieces hash alike.
  Sha256& add(std::string_view piece) {
    const std::string length = std::to_string(piece.size()) + ":";
    sha256_update(&context_, length.size(), reinterpret_cast<const std::uint8_t*>(length.data()));
    sha256_update(&context_, piece.size(), reinterpret_cast<const std::uint8_t*>(piece.data()));
    return *this;
  }
  std::string hex() {
    std::uint8_t digest[SHA256_DIGEST_SIZE];
    sha256_digest(&context_, SHA256_DIGEST_SIZE, digest);
    static constexpr char digits[] = "0123456789abcdef";
    std::string text;
    for (const std::uint8_t byte : digest) {
      text += digits[byte >> 4];
      text += digits[byte & 15];
    }
    return text;
  }

 private:
  sha256_ctx context_;
};

// An environment variable that is set to an absolute path, else "".
std::string absolute_variable(const char* name) {
  const char* value = std::getenv(name);
  return value && value[0] == '/' ? std::string(value) : std::string();
}

}  // namespace

bool read_text(const std::string& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  text = s.str();
  return !in.bad();
}

std::vector<std::string> input_lines(const std::string& list) {
  std::vector<std::string> lines;
  std::istringstream in(list);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  return lines;
}

std::string ModuleCache::default_folder() {
  if (const char* chosen = std::getenv("MECHGEN_CACHE_DIR"); chosen && *chosen) return chosen;
  if (std::string xdg = absolute_variable("XDG_CACHE_HOME"); !xdg.empty()) return xdg + "/mechgen";
  if (std::string home = absolute_variable("HOME"); !home.empty()) return home + "/.cache/mechgen";
  throw FileInputError("no folder for the compiled descriptions: set MECHGEN_CACHE_DIR, XDG_CACHE_HOME or HOME");
}

void ModuleCache::create() const {
  std::error_code ec;
  std::filesystem::create_directories(folder_, ec);
  if (!ec && ::access(folder_.c_str(), W_OK | X_OK) != 0) ec = std::error_code(errno, std::generic_category());
  if (ec)
    throw FileInputError("cannot write the cache of compiled descriptions '" + folder_ + "': " + ec.message() +
                     " (MECHGEN_CACHE_DIR chooses another folder)");
}

std::string ModuleCache::description_key(const std::string& toolchain, const std::string& path,
                                         const std::string& text) const {
  return Sha256().add("mechsim description").add(toolchain).add(path).add(text).hex();
}

std::string ModuleCache::module_key(const std::string& description_key, const std::vector<std::string>& inputs) const {
  Sha256 hash;
  hash.add("mechsim module").add(description_key);
  for (const std::string& path : inputs) {
    std::string text;
    if (!read_text(path, text)) return "";
    hash.add(path).add(text);
  }
  return hash.hex();
}

std::vector<std::string> ModuleCache::recorded_inputs(const std::string& description_key) const {
  std::string list;
  if (!read_text(folder_ + "/" + description_key + ".inputs", list)) return {};
  return input_lines(list);
}

void ModuleCache::record_inputs(const std::string& description_key, const std::string& list) const {
  try {
    AtomicFile out(folder_ + "/" + description_key + ".inputs");
    out.write(list);
    out.commit();
  } catch (const std::runtime_error& e) {
    throw FileInputError(std::string("the cache of compiled descriptions: ") + e.what());
  }
}

std::string ModuleCache::lookup(const std::string& description_key) const {
  const std::vector<std::string> inputs = recorded_inputs(description_key);
  if (inputs.empty()) return "";
  const std::string key = module_key(description_key, inputs);
  if (key.empty()) return "";
  std::error_code ec;
  const std::string module = module_path(key);
  return std::filesystem::is_regular_file(module, ec) ? module : "";
}

}  // namespace mechgen::tools
