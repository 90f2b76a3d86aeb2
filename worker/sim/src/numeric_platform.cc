#include "shepherd/sim/numeric_platform.h"

#include <gnu/libc-version.h>

#include <bit>
#include <cmath>
#include <cstdint>

#include "absl/strings/str_format.h"
#include "shepherd/common/fnv1a.h"

namespace shepherd::sim {
namespace {

// glibc 2.36's selector for its x86-64 maths functions (sysdeps/x86_64/fpu/multiarch): the FMA
// versions need FMA and AVX2, the FMA4 ones FMA4 and AVX.
const char* MathsVariant() {
#if defined(__x86_64__)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("fma") && __builtin_cpu_supports("avx2")) return "fma";
  if (__builtin_cpu_supports("fma4") && __builtin_cpu_supports("avx")) return "fma4";
  return "sse2";
#else
  return "generic";
#endif
}

struct Fnv1a {
  std::uint64_t h = kFnvShortBasis;
  void Add(std::uint64_t v) { h = Fnv1aWord(v, h); }
  void Add(double x) { Add(std::bit_cast<std::uint64_t>(x)); }
  void Add(float x) { Add(static_cast<std::uint64_t>(std::bit_cast<std::uint32_t>(x))); }
};

std::uint64_t Probe() {
  // The arguments come from a volatile seed so that the compiler cannot fold the calls (GCC
  // would compute them correctly rounded at compile time, which is not what the library does).
  volatile std::uint64_t seed = 0x9e3779b97f4a7c15ull;
  std::uint64_t state = seed;
  auto next_unit = [&state] {  // in [0, 1)
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  Fnv1a hash;
  for (int i = 0; i < 2048; ++i) {
    const double a = (next_unit() - 0.5) * 40.0;  // angles within +-20 rad
    const double b = (next_unit() - 0.5) * 8.0;
    const double u = next_unit();
    hash.Add(std::sin(a));
    hash.Add(std::cos(a));
    hash.Add(std::tan(a * 0.07));
    hash.Add(std::atan2(b, a));
    hash.Add(std::exp(b * 4.0));
    hash.Add(std::log(u + 1e-300));
    hash.Add(std::sin(static_cast<float>(a)));
    hash.Add(std::cos(static_cast<float>(a)));
  }
  return hash.h;
}

}  // namespace

const std::string& NumericPlatform() {
  static const std::string platform =
      absl::StrFormat("glibc %s, maths %s, probe %016x", gnu_get_libc_version(), MathsVariant(),
                      Probe());
  return platform;
}

}  // namespace shepherd::sim
