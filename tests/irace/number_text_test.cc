// The number text of a configuration's command line (irace's R formatting, irace_text.cc) is
// the same as the printf-based formatting it replaced, over many kinds of doubles: the master's
// tasks and every stored design depend on this text byte for byte.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

#include "gtest/gtest.h"
#include "shepherd/irace/parameter_space.h"

namespace shepherd {
namespace {

// The printf version, as it was before std::to_chars (the test's oracle).
std::string PrintfFormat(double x) {
  if (x == 0.0) return "0";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.15g", x);
  const double target = std::strtod(buf, nullptr);
  int precision = 15;
  for (int p = 1; p <= 15; ++p) {
    std::snprintf(buf, sizeof buf, "%.*g", p, x);
    if (std::strtod(buf, nullptr) == target) {
      precision = p;
      break;
    }
  }
  std::snprintf(buf, sizeof buf, "%.*e", precision - 1, x);
  const int exponent = std::atoi(std::strchr(buf, 'e') + 1);
  const int decimals = std::max(0, precision - 1 - exponent);
  char fixed[400];
  std::snprintf(fixed, sizeof fixed, "%.*f", decimals, target);
  std::string s = fixed;
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

TEST(NumberTextTest, CommandLineNumbersMatchThePrintfFormatting) {
  auto space = ParameterSpace::ParseIrace("x \"--x=\" r (-1e308, 1e308)\n");
  ASSERT_TRUE(space.ok()) << space.status();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int checked = 0;
  for (int i = 0; i < 100000; ++i) {
    double x = 0;
    switch (i % 6) {
      case 0: {  // any finite double
        const std::uint64_t bits = rng();
        std::memcpy(&x, &bits, sizeof x);
        if (!std::isfinite(x)) continue;
        break;
      }
      case 1: {  // sampled and rounded to 1-8 significant digits, as the engines do
        const int digits = 1 + static_cast<int>(rng() % 8);
        const double scale = std::pow(10.0, digits);
        x = std::round(unit(rng) * scale) / scale * (rng() % 2 ? 1 : -1) * 10.0;
        break;
      }
      case 2:  // ranges of the design spaces
        x = (unit(rng) - 0.5) * 200.0;
        break;
      case 4:  // integers, small and large, and powers of two
        x = i % 12 == 4 ? std::ldexp(1.0, static_cast<int>(rng() % 200) - 100)
                        : std::trunc((unit(rng) - 0.5) * std::pow(10.0, static_cast<int>(rng() % 25)));
        break;
      default:  // tiny and huge magnitudes
        x = std::ldexp(unit(rng), static_cast<int>(rng() % 2000) - 1000);
        break;
    }
    ASSERT_EQ(space->ToCommandLine({x}), "--x=" + PrintfFormat(x)) << "bits of " << x;
    ++checked;
  }
  EXPECT_GT(checked, 90000);
}

}  // namespace
}  // namespace shepherd
