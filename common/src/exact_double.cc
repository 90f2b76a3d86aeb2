// AppendExactDouble (exact_double.h): std::to_chars's shortest form, with a faster path for
// the magnitudes of genome weights.
//
// std::to_chars(double) writes the shortest decimal that reads back as the same double, and of
// several such the nearest to the double's exact value; for 0.01 <= |x| < 8 that decimal in
// fixed notation is always shorter than in scientific notation, so it is what to_chars writes.
// The fast path finds the same decimal with exact integer arithmetic in units of 1e-20, where
// every double of that range and its rounding interval are exact 128-bit integers over a power
// of two. Whatever it cannot settle (a power of two, whose interval is lopsided; an exact tie
// between two nearest decimals; any value outside the range) goes to std::to_chars itself, so
// the text is to_chars's in every case (test: ExactDoubleTest.FastPathIsToCharsExactly).
#include "shepherd/common/exact_double.h"

#include <array>
#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>

namespace shepherd {
namespace {

using u128 = unsigned __int128;

constexpr std::uint64_t kPow10[] = {1ULL,
                                    10ULL,
                                    100ULL,
                                    1000ULL,
                                    10000ULL,
                                    100000ULL,
                                    1000000ULL,
                                    10000000ULL,
                                    100000000ULL,
                                    1000000000ULL,
                                    10000000000ULL,
                                    100000000000ULL,
                                    1000000000000ULL,
                                    10000000000000ULL,
                                    100000000000000ULL,
                                    1000000000000000ULL,
                                    10000000000000000ULL,
                                    100000000000000000ULL,
                                    1000000000000000000ULL,
                                    10000000000000000000ULL};
constexpr int kScale = 20;  // units of 10^-kScale
constexpr u128 kScalePow = static_cast<u128>(kPow10[19]) * 10;

// Per shift (below): a power of ten 10^t0 of which every interval of a double with that shift
// holds a multiple: any W + 1 consecutive integers do for 10^t0 <= W + 1, and an interval of
// length L = 10^20 / 2^(shift - 1) holds at least floor(L) - 1 of them.
constexpr std::array<int, 61> kStartLevel = [] {
  std::array<int, 61> levels{};
  for (int shift = 51; shift <= 60; ++shift) {
    const std::uint64_t integers = static_cast<std::uint64_t>(kScalePow >> (shift - 1)) - 1;
    int t = 0;
    while (t < 19 && kPow10[t + 1] <= integers) ++t;
    levels[shift] = t;
  }
  return levels;
}();

// The shortest decimal of |x| (0.01 <= |x| < 8, not a power of two) as digits c times
// 10^(t - kScale); false where the path cannot decide (the caller then asks to_chars).
bool ShortestDecimal(std::uint64_t bits, std::uint64_t& c, int& t) {
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  const std::uint64_t fraction = bits & ((std::uint64_t{1} << 52) - 1);
  if (fraction == 0) return false;  // a power of two: the interval below is half the one above
  const std::uint64_t m = fraction | (std::uint64_t{1} << 52);
  // |x| = m 2^e with e = biased - 1075; the interval's ends are (2m -+ 1) 2^(e - 1), so in
  // units of 10^-20 every value is (integer) / 2^shift with shift = 1 - e (51..60 here).
  const int shift = 1076 - biased;
  if (shift < 51 || shift > 60) return false;
  const u128 mask = (u128{1} << shift) - 1;
  const u128 low = static_cast<u128>(2 * m - 1) * kScalePow;
  const u128 mid = static_cast<u128>(2 * m) * kScalePow;
  const u128 high = static_cast<u128>(2 * m + 1) * kScalePow;
  const bool even = (m & 1) == 0;  // strtod rounds a tie to even: the ends belong to x then
  // The decimals D (units of 10^-20) that read back as x: d_lo <= D <= d_hi.
  const u128 d_lo = (low >> shift) + (((low & mask) != 0 || !even) ? 1 : 0);
  const u128 d_hi = (high >> shift) - (((high & mask) == 0 && !even) ? 1 : 0);
  const u128 v = mid >> shift;               // x's exact value, floor
  const bool sticky = (mid & mask) != 0;     // and whether anything is below that floor
  const std::uint64_t below = static_cast<std::uint64_t>(v - d_lo);
  const std::uint64_t above = static_cast<std::uint64_t>(d_hi - v);
  const std::uint64_t width = below + above;  // d_hi - d_lo
  const int t0 = kStartLevel[shift];
  if (width + 1 < kPow10[t0]) return false;  // cannot happen (kStartLevel); stay safe
  const std::uint64_t base = kPow10[t0];
  std::uint64_t q, r;  // v / base, v % base; q < 8e20 / 100 < 2^64
#if defined(__x86_64__)
  // One divq: v's high word (< 64) is below base, so the quotient fits (a u128 division is a
  // library call).
  const std::uint64_t v_high = static_cast<std::uint64_t>(v >> 64);
  const std::uint64_t v_low = static_cast<std::uint64_t>(v);
  asm("divq %4" : "=a"(q), "=d"(r) : "a"(v_low), "d"(v_high), "r"(base) : "cc");
#else
  q = static_cast<std::uint64_t>(v / base);
  r = static_cast<std::uint64_t>(v % base);
#endif
  // The multiples of 10^t0 in the interval, as quotients: q_lo .. q_hi (q_lo >= 1 here).
  auto floor_div = [base](std::int64_t a) {  // floor(a / base) for |a| < 2^62
    return a >= 0 ? a / static_cast<std::int64_t>(base)
                  : -((-a + static_cast<std::int64_t>(base) - 1) / static_cast<std::int64_t>(base));
  };
  const std::int64_t rr = static_cast<std::int64_t>(r);
  std::uint64_t q_lo =
      q + static_cast<std::uint64_t>(-floor_div(static_cast<std::int64_t>(below) - rr));  // ceil
  std::uint64_t q_hi = q + static_cast<std::uint64_t>(floor_div(rr + static_cast<std::int64_t>(above)));
  if (q_lo > q_hi) return false;  // cannot happen (t0's choice); stay safe
  // Up a power of ten while the interval still holds a multiple of it; x's quotient and how its
  // remainder compares with half a unit follow along.
  std::uint64_t vq = q;
  t = t0;
  int round;  // +1 up, 0 down, -1 tie
  const std::uint64_t half = base / 2;
  round = r > half || (r == half && sticky) ? 1 : r == half ? -1 : 0;
  bool nonzero = r != 0 || sticky;  // anything of x below 10^t
  for (;;) {
    const std::uint64_t next_lo = (q_lo + 9) / 10, next_hi = q_hi / 10;
    if (next_lo > next_hi) break;
    const std::uint64_t digit = vq % 10;
    round = digit > 5 || (digit == 5 && nonzero) ? 1 : digit == 5 ? -1 : 0;
    nonzero = nonzero || digit != 0;
    vq /= 10;
    q_lo = next_lo;
    q_hi = next_hi;
    ++t;
  }
  if (round < 0) return false;  // x halfway between two shortest decimals
  c = vq + static_cast<std::uint64_t>(round);
  return c >= q_lo && c <= q_hi && c % 10 != 0;
}

// "00" "01" ... "99": two digits a division.
constexpr std::array<char, 200> kDigitPairs = [] {
  std::array<char, 200> pairs{};
  for (int i = 0; i < 100; ++i) {
    pairs[2 * i] = static_cast<char>('0' + i / 10);
    pairs[2 * i + 1] = static_cast<char>('0' + i % 10);
  }
  return pairs;
}();

// Writes c 10^(t - kScale), which is below 8 and at least 0.01, in fixed notation.
char* WriteFixed(char* out, std::uint64_t c, int t) {
  char digits[24];
  char* first = digits + sizeof digits;  // c's digits end at the buffer's end
  // Eight digits at a time in 32-bit arithmetic (c < 10^17), then pairs.
  while (c >= 100000000) {
    const auto low = static_cast<std::uint32_t>(c % 100000000);
    c /= 100000000;
    const std::uint32_t a = low / 10000, b = low % 10000;
    first -= 8;
    std::memcpy(first, &kDigitPairs[2 * (a / 100)], 2);
    std::memcpy(first + 2, &kDigitPairs[2 * (a % 100)], 2);
    std::memcpy(first + 4, &kDigitPairs[2 * (b / 100)], 2);
    std::memcpy(first + 6, &kDigitPairs[2 * (b % 100)], 2);
  }
  while (c >= 100) {
    first -= 2;
    std::memcpy(first, &kDigitPairs[2 * (c % 100)], 2);
    c /= 100;
  }
  if (c >= 10) {
    first -= 2;
    std::memcpy(first, &kDigitPairs[2 * c], 2);
  } else {
    *--first = static_cast<char>('0' + c);
  }
  const int n = static_cast<int>(digits + sizeof digits - first);
  // The decimal point falls after `integer` digits: 1 (x >= 1) or <= 0 (zeros after "0.").
  const int integer = n + t - kScale;
  if (integer > 0) {
    *out++ = *first;
    if (n > 1) {
      *out++ = '.';
      std::memcpy(out, first + 1, static_cast<std::size_t>(n - 1));
      out += n - 1;
    }
  } else {
    *out++ = '0';
    *out++ = '.';
    for (int i = 0; i < -integer; ++i) *out++ = '0';
    std::memcpy(out, first, static_cast<std::size_t>(n));
    out += n;
  }
  return out;
}

}  // namespace

char* WriteExactDouble(double value, char* out) {
  const double magnitude = value < 0.0 ? -value : value;
  if (magnitude >= 0.01 && magnitude < 8.0) {
    std::uint64_t c = 0;
    int t = 0;
    if (ShortestDecimal(std::bit_cast<std::uint64_t>(magnitude), c, t)) {
      if (value < 0.0) *out++ = '-';
      return WriteFixed(out, c, t);
    }
  }
  return std::to_chars(out, out + 32, value).ptr;  // the longest shortest form has 24
}

void AppendExactDouble(double value, std::string* out) {
  char buffer[32];
  out->append(buffer, WriteExactDouble(value, buffer));
}

}  // namespace shepherd
