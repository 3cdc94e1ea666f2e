#pragma once
// FNV-1a, 64 bits (Fowler, Noll and Vo): a fast, stable digest of bytes, for telling whether a
// file changed (course folders in a store's settings) and whether one arrived whole (the
// policy files' checksum). Not for anything an adversary chooses.
#include <cstdint>
#include <string_view>

namespace uavca {

inline constexpr std::uint64_t kFnv1aOffset = 0xcbf29ce484222325ULL;

// The digest of `bytes`, or, given the digest of what came before, of the two together.
[[nodiscard]] constexpr std::uint64_t fnv1a(std::string_view bytes,
                                            std::uint64_t h = kFnv1aOffset) {
  constexpr std::uint64_t kPrime = 0x100000001b3ULL;
  for (const char c : bytes) {
    h ^= static_cast<std::uint8_t>(c);
    h *= kPrime;
  }
  return h;
}

// The published test vectors: an empty input is the offset basis, "a" is 0xaf63dc4c8601ec8c.
static_assert(fnv1a("") == kFnv1aOffset);
static_assert(fnv1a("a") == 0xaf63dc4c8601ec8cULL);

}  // namespace uavca
