// The one exact-number formatter's three spellings (common/exact_double.h).
#include "shepherd/common/exact_double.h"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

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

}  // namespace
}  // namespace shepherd
