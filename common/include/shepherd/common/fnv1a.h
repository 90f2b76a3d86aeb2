// FNV-1a, 64 bits, over bytes: the one implementation (seed derivation, the synthetic
// evaluator, the numeric-platform probe, the synthetic target runner).
// Pure constexpr functions; thread-safe.
#pragma once

#include <cstdint>
#include <string_view>

namespace shepherd {

inline constexpr std::uint64_t kFnvPrime = 1099511628211ull;
// The standard offset basis (0xcbf29ce484222325).
inline constexpr std::uint64_t kFnvOffsetBasis = 14695981039346656037ull;
// The standard basis without its last digit: where the synthetic evaluator's and the numeric
// platform probe's hashes start, kept so that their scores and fingerprints stay the same.
inline constexpr std::uint64_t kFnvShortBasis = 1469598103934665603ull;

// `bytes` hashed on from `h` (a basis above, or an earlier hash to continue it).
constexpr std::uint64_t Fnv1a(std::string_view bytes, std::uint64_t h = kFnvOffsetBasis) {
  for (unsigned char c : bytes) h = (h ^ c) * kFnvPrime;
  return h;
}

// The 8 bytes of `word`, least significant first, hashed on from `h`.
constexpr std::uint64_t Fnv1aWord(std::uint64_t word, std::uint64_t h) {
  for (int i = 0; i < 8; ++i) h = (h ^ ((word >> (8 * i)) & 0xffu)) * kFnvPrime;
  return h;
}

}  // namespace shepherd
