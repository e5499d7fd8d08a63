// generation_stamp.hpp — the value a header and its source share, so that a pair from different
// runs of mechgen does not compile.
//
// mechgen renames its outputs one at a time (POSIX has no rename of several files at once): a
// run killed between two renames leaves a new header beside an old source. The header defines
// `generation_stamp` and the source static_asserts the same value, so such a pair fails to
// compile with a message saying to regenerate instead of linking into a silently wrong model.
// The stamp is a hash of the two texts, hence as deterministic as they are.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace mechgen {

// 64-bit FNV-1a of `text`, continuing from `hash` (the offset basis by default).
std::uint64_t fnv1a_64(std::string_view text, std::uint64_t hash = 0xcbf29ce484222325ull);

// The stamp of a header and a source, each rendered with an empty stamp: 16 hex digits.
std::string generation_stamp(std::string_view header, std::string_view source);

}  // namespace mechgen
