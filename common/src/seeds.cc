#include "shepherd/common/seeds.h"

#include "shepherd/common/fnv1a.h"
#include "shepherd/common/rng.h"

namespace shepherd {

std::uint64_t DeriveSeed(std::uint64_t parent, std::string_view purpose, std::uint64_t index) {
  // FNV-1a over the purpose, then mixed with the parent and the index.
  const std::uint64_t h = Fnv1a(purpose);
  std::uint64_t x = MixBits(parent ^ MixBits(h));
  x = MixBits(x ^ MixBits(index + 0x632be59bd9b4e019ULL));
  return ClampSeedForExport(x);
}

std::uint64_t ClampSeedForExport(std::uint64_t seed) { return seed & ((1ULL << 53) - 1); }

}  // namespace shepherd
