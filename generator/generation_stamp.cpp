#include "generation_stamp.hpp"

#include <cstdio>

namespace mechgen {

std::uint64_t fnv1a_64(std::string_view text, std::uint64_t hash) {
  for (const char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ull;
  }
  return hash;
}

std::string generation_stamp(std::string_view header, std::string_view source) {
  // A NUL between the texts (neither holds one): moving text from one to the other changes it.
  const std::uint64_t hash = fnv1a_64(source, fnv1a_64(std::string_view("\0", 1), fnv1a_64(header)));
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

}  // namespace mechgen
