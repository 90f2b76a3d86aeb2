// The EvoCMY genome text (common/genome_text.h), written by the engine, read by controllers.
#include "shepherd/common/genome_text.h"

#include <charconv>
#include <cmath>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "shepherd/common/rng.h"

namespace shepherd {
namespace {

using ::testing::HasSubstr;

TEST(GenomeTextTest, GenomeTextRoundTripsBitForBit) {
  Rng rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> w(kEvoWeights);
    for (double& x : w) x = rng.Uniform(-5.0, 5.0);
    w[0] = -5.0;
    w[1] = 5.0;
    w[2] = 0.1 + 0.2;
    const std::string text = PrintGenome(w);
    EXPECT_EQ(text.rfind("evocmy ", 0), 0u);
    EXPECT_EQ(text.find('\n'), std::string::npos);
    auto back = ParseGenome(text);
    ASSERT_TRUE(back.ok()) << back.status();
    for (int i = 0; i < kEvoWeights; ++i) ASSERT_EQ((*back)[i], w[i]) << i;
    EXPECT_TRUE(ParseGenome(text + "\n").ok());
  }
}

// The line is "evocmy" and each weight's std::to_chars text after a blank: the text the engine
// has always written (the journal and CSVs of earlier runs hold it).
TEST(GenomeTextTest, LineIsEachWeightsToChars) {
  Rng rng(9);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> w(kEvoWeights);
    for (double& x : w) x = rng.Uniform(-5.0, 5.0);
    w[3] = 0.0;
    w[4] = -1e-300;
    w[5] = 0.001;
    w[6] = 4.0;
    std::string want = "evocmy";
    for (double x : w) {
      char buffer[32];
      want += ' ';
      want.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, x).ptr);
    }
    ASSERT_EQ(PrintGenome(w), want);
  }
}

TEST(GenomeTextTest, WeightBounds) {
  std::vector<double> w(kEvoWeights, 0.0);
  EXPECT_TRUE(ValidateGenome(w).ok());
  w[17] = 5.0000001;
  EXPECT_THAT(ValidateGenome(w).message(), HasSubstr("weight 17"));
  w[17] = -5.0;
  EXPECT_TRUE(ValidateGenome(w).ok());
  w[191] = std::nan("");
  EXPECT_THAT(ValidateGenome(w).message(), HasSubstr("weight 191"));
  EXPECT_THAT(ValidateGenome(std::vector<double>(191, 0.0)).message(), HasSubstr("191 weights"));
}

TEST(GenomeTextTest, ParserRejectsMalformedGenomes) {
  const std::string zeros = [] {
    std::string s;
    for (int i = 0; i < kEvoWeights; ++i) s += " 0";
    return s;
  }();
  struct Case {
    std::string text;
    const char* error;
  } cases[] = {
      {"", "must start with the word 'evocmy'"},
      {"evo" + zeros, "must start with the word 'evocmy'"},
      {"evocmy", "0 weights, need 192"},
      {"evocmy" + zeros + " 0", "193 weights, need 192"},
      {"evocmy" + zeros.substr(2), "191 weights, need 192"},
      {"evocmy 0x1" + zeros.substr(2), "weight 0 '0x1' is not a number"},
      {"evocmy abc" + zeros.substr(2), "weight 0 'abc' is not a number"},
      {"evocmy" + zeros.substr(2) + " 1e3", "weight 191 = 1000 is out of [-5, 5]"},
      {"evocmy" + zeros.substr(2) + " inf", "weight 191 'inf' is not a number"},
      {"evocmy\n" + zeros, "must be one line"},
  };
  for (const auto& c : cases) {
    auto r = ParseGenome(c.text);
    ASSERT_FALSE(r.ok()) << c.text.substr(0, 30);
    EXPECT_THAT(r.status().message(), HasSubstr(c.error)) << c.text.substr(0, 30);
  }
}

}  // namespace
}  // namespace shepherd
