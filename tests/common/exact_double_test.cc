// The one exact-number formatter's three spellings (common/exact_double.h).
#include "shepherd/common/exact_double.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "shepherd/common/rng.h"

namespace shepherd {
namespace {

std::string Shortest(double x) {
  std::string out;
  AppendExactDouble(x, &out);
  return out;
}

TEST(ExactDoubleTest, ShortestUsesAnExponentWhenShorter) {
  EXPECT_EQ(Shortest(0.1), "0.1");
  EXPECT_EQ(Shortest(1.0 / 3), "0.3333333333333333");
  EXPECT_EQ(Shortest(1e-7), "1e-07");
  EXPECT_EQ(Shortest(-5.0), "-5");
}

TEST(ExactDoubleTest, DecimalNeverUsesAnExponent) {
  EXPECT_EQ(ExactDecimal(0.1), "0.1");
  EXPECT_EQ(ExactDecimal(-45.5), "-45.5");
  EXPECT_EQ(ExactDecimal(1e-7), "0.0000001");
  EXPECT_EQ(ExactDecimal(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(ExactDecimal(90), "90");
  EXPECT_EQ(ExactDecimal(1e21), "1000000000000000000000");
  EXPECT_EQ(ExactDecimal(0.0), "0");
  EXPECT_EQ(ExactDecimal(-0.0), "0");
  EXPECT_EQ(ExactDecimal(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(ExactDecimal(std::numeric_limits<double>::infinity()), "inf");
}

TEST(ExactDoubleTest, SeventeenDigitsAsPrintf) {
  EXPECT_EQ(Exact17g(0.1), "0.10000000000000001");
  EXPECT_EQ(Exact17g(2.0), "2");
  EXPECT_EQ(Exact17g(-1e300), "-1.0000000000000001e+300");
  EXPECT_EQ(Exact17g(-std::numeric_limits<double>::quiet_NaN()), "nan");
}

TEST(ExactDoubleTest, EverySpellingReadsBackBitForBit) {
  Rng rng(3);
  for (int i = 0; i < 20000; ++i) {
    const double x = std::ldexp(rng.Uniform(-1.0, 1.0), static_cast<int>(rng.UniformInt(-60, 60)));
    EXPECT_EQ(std::strtod(Shortest(x).c_str(), nullptr), x);
    EXPECT_EQ(std::strtod(ExactDecimal(x).c_str(), nullptr), x);
    EXPECT_EQ(std::strtod(Exact17g(x).c_str(), nullptr), x);
  }
}


// AppendExactDouble's own path for 0.01 <= |x| < 8 (genome weights) against std::to_chars, the
// definition of its text: random weights as the engine draws them, every exponent of the range
// with random mantissas, short decimals and their neighbours, the range's ends.
TEST(ExactDoubleTest, FastPathIsToCharsExactly) {
  auto to_chars = [](double x) {
    char buffer[32];
    return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, x).ptr);
  };
  std::vector<double> xs = {0.01, -0.01, 8.0, -8.0, 0.5, 1.0, 2.0, 4.0, 5.0, -5.0, 7.0, 0.1,
                            0.25, 1.5, 0.125, 0.0099999999999999985, 7.9999999999999991};
  for (int i = 1; i < 8000; ++i) xs.push_back(i / 1000.0);  // short decimals
  for (int i = 1; i < 8000; ++i) xs.push_back(i / 1024.0);  // dyadic, exact ties possible
  Rng rng(11);
  for (int i = 0; i < 400000; ++i) xs.push_back(rng.Uniform(-5.0, 5.0));
  for (int i = 0; i < 200000; ++i) {
    xs.push_back(std::ldexp(1.0 + rng.Uniform(), static_cast<int>(rng.UniformInt(-7, 2))));
  }
  const std::size_t n = xs.size();
  for (std::size_t i = 0; i < n; ++i) {
    xs.push_back(std::nextafter(xs[i], 0.0));
    xs.push_back(std::nextafter(xs[i], 10.0));
  }
  int mismatches = 0;
  for (double x : xs) {
    for (double y : {x, -x}) {
      const std::string got = Shortest(y), want = to_chars(y);
      if (got != want && ++mismatches <= 10) ADD_FAILURE() << want << " written as " << got;
    }
  }
  EXPECT_EQ(mismatches, 0);
}

}  // namespace
}  // namespace shepherd
