// Reference values computed with R 4.2 (stats::friedman.test, wilcox.test, pchisq, qt, pt,
// psignrank).
#include "shepherd/common/statistics.h"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

namespace shepherd {
namespace {

TEST(DistributionsTest, ChiSquareUpperTailMatchesR) {
  EXPECT_NEAR(ChiSquareUpperTail(3.5, 3), 0.32076212080563887, 1e-13);
  EXPECT_NEAR(ChiSquareUpperTail(0.2, 1), 0.65472084601857694, 1e-13);
  EXPECT_NEAR(ChiSquareUpperTail(50, 10), 2.6690834249044957e-07, 1e-18);
  EXPECT_NEAR(ChiSquareUpperTail(120, 99), 0.074243855805966805, 1e-13);
}

TEST(DistributionsTest, StudentTQuantileMatchesR) {
  EXPECT_NEAR(StudentTQuantile(0.975, 1), 12.706204736174694, 1e-9);
  EXPECT_NEAR(StudentTQuantile(0.975, 5), 2.5705818356363137, 1e-11);
  EXPECT_NEAR(StudentTQuantile(0.975, 18), 2.1009220402410382, 1e-11);
  EXPECT_NEAR(StudentTQuantile(0.975, 1000), 1.9623390808264076, 1e-11);
  EXPECT_NEAR(StudentTQuantile(0.995, 3), 5.8409093097333544, 1e-10);
  EXPECT_NEAR(StudentTQuantile(0.6, 7), 0.26316686135202277, 1e-11);
  EXPECT_NEAR(StudentTQuantile(0.025, 5), -2.5705818356363137, 1e-11);
}

TEST(DistributionsTest, StudentTCdfMatchesR) {
  EXPECT_NEAR(StudentTCdf(-2.1, 4), 0.051826643158801089, 1e-13);
  EXPECT_NEAR(StudentTCdf(0.3, 30), 0.61687694735782361, 1e-13);
  EXPECT_NEAR(StudentTCdf(10, 2), 0.99507377148833709, 1e-13);
}

TEST(DistributionsTest, SignRankCdfMatchesR) {
  EXPECT_DOUBLE_EQ(SignRankCdf(10, 10), 0.0419921875);
  EXPECT_DOUBLE_EQ(SignRankCdf(3, 5), 0.15625);
  EXPECT_NEAR(SignRankCdf(100, 20), 0.43474388122558594, 1e-15);
}

TEST(RanksTest, TiesGetTheAverageRank) {
  EXPECT_EQ(AverageRanks({5, 3, 3, 1}), (std::vector<double>{4, 2.5, 2.5, 1}));
  EXPECT_EQ(AverageRanks({1, 1, 1, 1}), (std::vector<double>{2.5, 2.5, 2.5, 2.5}));
}

TEST(FriedmanTest, WithTiesMatchesR) {
  const std::vector<std::vector<double>> y = {{1, 2, 3, 4}, {2, 2, 3, 1}, {5, 3, 3, 1}, {1, 1, 1, 1},
                                              {4, 2, 3, 2}, {3, 1, 2, 2}, {2, 3, 4, 1}};
  const FriedmanResult f = FriedmanTest(y, 0.95);
  EXPECT_NEAR(f.statistic, 4.7678571428571432, 1e-12);
  EXPECT_NEAR(f.p_value, 0.18960666116052324, 1e-12);
  EXPECT_EQ(f.rank_sums, (std::vector<double>{20, 15, 21.5, 13.5}));
  EXPECT_NEAR(f.critical_difference, 8.6197565253339885, 1e-10);
}

// set.seed(3); z <- matrix(round(rnorm(40), 1), ncol = 5); z[, 5] <- z[, 5] + 1.5
const std::vector<std::vector<double>> kRaceData = {
    {-1.0, -1.2, -1.0, -0.5, 2.2}, {-0.3, 1.3, -0.6, -0.7, 2.2}, {0.3, -0.7, 1.2, 1.2, 1.1},
    {-1.2, -1.1, 0.2, 1.0, 2.2},   {0.2, -0.7, -0.6, -0.1, 2.8}, {0.0, 0.3, -0.9, -1.1, 1.5},
    {0.1, 0.2, -0.2, 0.9, 0.5},    {1.1, -0.3, -1.7, 0.9, 2.3}};

TEST(FriedmanTest, ConoverCriticalDifferenceMatchesR) {
  const FriedmanResult f = FriedmanTest(kRaceData, 0.95);
  EXPECT_NEAR(f.statistic, 12.632911392405063, 1e-11);
  EXPECT_NEAR(f.p_value, 0.013215965403284265, 1e-12);
  EXPECT_EQ(f.rank_sums, (std::vector<double>{21.5, 18, 18, 25.5, 37}));
  EXPECT_NEAR(f.critical_difference, 10.70700445168737, 1e-10);
}

const std::vector<double> kX4 = {1.1, 2.3, 0.4, 3.9, 2.2, 1.7, 0.9, 4.4, 2.8, 1.5, 3.3, 0.2};
const std::vector<double> kY4 = {0.9, 2.9, 0.1, 3.0, 2.6, 0.6, 1.25, 3.9, 2.0, 1.6, 2.0, 0.45};

TEST(WilcoxonTest, ExactMatchesR) {
  const WilcoxonResult w = WilcoxonSignedRank(kX4, kY4);
  EXPECT_TRUE(w.exact);
  EXPECT_DOUBLE_EQ(w.statistic, 55);
  EXPECT_NEAR(w.p_value, 0.23339843750000019, 1e-14);
  EXPECT_NEAR(w.estimate, 0.27499999999999991, 1e-14);
}

TEST(WilcoxonTest, NormalApproximationWithTiesAndZerosMatchesR) {
  const std::vector<double> x = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  const std::vector<double> y = {2, 2, 1, 5, 3, 6, 9, 4, 8, 12};
  const WilcoxonResult w = WilcoxonSignedRank(x, y);
  EXPECT_FALSE(w.exact);
  EXPECT_DOUBLE_EQ(w.statistic, 21);
  EXPECT_NEAR(w.p_value, 0.72166439556009632, 1e-13);
  EXPECT_GT(w.estimate, 0);  // R's estimate: 0.306
}

TEST(WilcoxonTest, LargeSampleMatchesR) {
  // set.seed(5); x3 <- rnorm(60); y3 <- x3 + rnorm(60, 0.3)
  const std::vector<double> x = {
      -0.84085548078629846, 1.3843593434785844,   -1.2554918626276665,  0.070142766427326808,
      1.7114408727023733,   -0.60290798145466684, -0.47216638516694515, -0.63537131252428281,
      -0.28577363486615359, 0.13810822480392254,  1.2276303438534604,   -0.80177945465282396,
      -1.08039260002739,    -0.15753435610688235, -1.0717600398779163,  -0.13898614054984557,
      -0.59731309471292549, -2.1839667600915851,  0.24081725593669509,  -0.2593554067342505,
      0.90051194533325152,  0.94186939386774415,  1.4679619034197025,   0.70676108955791195,
      0.81900893026215182,  -0.2934818487024517,  1.4185890724859473,   1.4987738274064861,
      -0.65708209448566379, -0.85279544000200025, 0.31591503836146695,  1.1096941676588559,
      2.2154605716780496,   1.2171036389573404,   1.4792217866382742,   0.95157383241785831,
      -1.0095326459625655,  -2.0004727386379537,  -1.7621858724520585,  -0.14260812595506012,
      1.5500603694831296,   -0.80242318171477178, -0.074578919882671318, 1.8956679547224631,
      -0.45656894092043132, 0.56222336264301953,  -0.88700851151142712, -0.46024457619517839,
      -0.72432848606747091, -0.069211155834110943, 1.463248562948678,   0.18772609743313551,
      1.0220228613308391,   -0.59183483295103823, -0.11220065503613667, -0.92495308586568326,
      0.75330479829551666,  -0.11260907020304896, -0.064090928219796339, 0.23327529354576232};
  const std::vector<double> y = {
      -1.6774382839347906,  2.5391897666070404,   -1.5338622815895209,  0.86650430545747925,
      1.2513829420905851,   -0.64429425185409617, -2.2744955056447465,  -0.6370735938931783,
      -1.2581570770473571,  0.15844211499469346,  1.3235330230338844,   -0.72739364017017927,
      -0.43336414800529099, 0.17483348649104094,  -0.358228750206118,   0.0056653828247757443,
      0.67617229777012189,  -1.7628766173181067,  0.72999094741415016,  -0.52224047656020978,
      1.6989281103345828,   -0.50043309949534798, 2.7434910006233895,   0.98267821682147483,
      1.7946934055762358,   -0.70379145375584229, 4.1058217188633392,   1.3253418152100227,
      -0.43285465115243416, -1.0746354964802833,  1.5419621729238178,   0.34728299604464197,
      3.0724944379760091,   2.4178342238695119,   2.7691674703264573,   1.6351819199975364,
      -1.0561164596612835,  -2.2406619886423731,  -1.6447414657188113,  0.098092224051183285,
      -0.14532659834070838, 0.63288809945620783,  0.90121564587115455,  2.4041512178297362,
      -0.21441458300548566, 1.7560347767456133,   -0.81587389228699814, -2.1258972258357209,
      -1.1778389318910392,  1.5109404686060159,   0.81034360320651544,  2.1101054904425127,
      3.9221648814532779,   -0.15218632782908337, -1.1629203281636213,  0.1739779320822209,
      -0.50169104214974836, 0.65111098659094546,  0.28833863635339629,  0.33124349282521365};
  const WilcoxonResult w = WilcoxonSignedRank(x, y);
  EXPECT_FALSE(w.exact);
  EXPECT_DOUBLE_EQ(w.statistic, 604);
  EXPECT_NEAR(w.p_value, 0.02226726505018907, 1e-13);
  EXPECT_LT(w.estimate, 0);  // R's estimate: -0.279
}

}  // namespace
}  // namespace shepherd

namespace shepherd {
namespace {

// R 4.2: quantile(c(4, 1, 3, 2), c(0.25, 0.5, 0.75)) = 1.75 2.5 3.25;
// quantile(c(0, 10, 3, 3, 7), c(0, 0.25, 0.5, 0.75, 1)) = 0 3 3 7 10; quantile(5, 0.3) = 5.
TEST(QuantileTest, MatchesRsDefaultType7) {
  EXPECT_DOUBLE_EQ(Quantile({4, 1, 3, 2}, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(Quantile({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(Quantile({4, 1, 3, 2}, 0.75), 3.25);
  const std::vector<double> x = {0, 10, 3, 3, 7};
  EXPECT_EQ(Quantile(x, 0), 0);
  EXPECT_EQ(Quantile(x, 0.25), 3);
  EXPECT_EQ(Quantile(x, 0.5), 3);
  EXPECT_EQ(Quantile(x, 0.75), 7);
  EXPECT_EQ(Quantile(x, 1), 10);
  EXPECT_EQ(Quantile({5}, 0.3), 5);
}

TEST(RankSumTest, ExactMatchesR) {
  // R: wilcox.test(c(0.11, 0.52, 0.33, 0.24, 0.05), c(0.61, 0.45, 0.72, 0.38, 0.93, 0.84),
  //                alternative = "less"): W = 2, p = 0.008658008658008658 (exact)
  const RankSumResult r = RankSumLess({0.11, 0.52, 0.33, 0.24, 0.05}, {0.61, 0.45, 0.72, 0.38, 0.93, 0.84});
  EXPECT_TRUE(r.exact);
  EXPECT_EQ(r.statistic, 2);
  EXPECT_NEAR(r.p_value, 0.008658008658008658, 1e-15);
  EXPECT_NEAR(RankSumCdf(7, 4, 9), 0.053146853146853149, 1e-15);   // R: pwilcox(7, 4, 9)
  EXPECT_NEAR(RankSumCdf(12, 5, 7), 0.21590909090909094, 1e-15);   // R: pwilcox(12, 5, 7)
  // The other direction: x above y gives no evidence for "less" (R: p = 1).
  EXPECT_NEAR(RankSumLess({3, 1, 2}, {0.5, 0.7}).p_value, 1.0, 1e-15);
}

TEST(RankSumTest, NormalApproximationWithTiesMatchesR) {
  // R: wilcox.test(c(1, 2, 2, 3, 5, 5), c(2, 4, 5, 6, 6, 7, 8), alternative = "less",
  //                exact = FALSE): W = 7, p = 0.025417791140478162
  const RankSumResult r = RankSumLess({1, 2, 2, 3, 5, 5}, {2, 4, 5, 6, 6, 7, 8});
  EXPECT_FALSE(r.exact);
  EXPECT_EQ(r.statistic, 7);
  EXPECT_NEAR(r.p_value, 0.025417791140478162, 1e-12);
  // Every value tied: no evidence.
  EXPECT_EQ(RankSumLess({1, 1}, {1, 1, 1}).p_value, 1.0);
}

TEST(RankSumTest, LargeSamplesUseTheNormalApproximation) {
  // set.seed(3); x <- round(runif(60), 2); y <- round(runif(55) + 0.1, 2)
  // R: wilcox.test(x, y, alternative = "less"): W = 1236.5, p = 0.010371374901944532
  const std::vector<double> x = {0.17, 0.81, 0.38, 0.33, 0.6,  0.6,  0.12, 0.29, 0.58, 0.63, 0.51, 0.51,
                                 0.53, 0.56, 0.87, 0.83, 0.11, 0.7,  0.9,  0.28, 0.23, 0.02, 0.13, 0.09,
                                 0.24, 0.79, 0.6,  0.91, 0.56, 0.76, 0.38, 0.37, 0.17, 0.45, 0.26, 0.34,
                                 0.89, 0.2,  0.58, 0.21, 0.28, 0.79, 0.17, 0.57, 0.42, 0.27, 0.05, 0.1,
                                 0.31, 0.8,  0.23, 0.21, 0.88, 0.99, 0.84, 0.91, 0.47, 0.22, 0.13, 0.28};
  const std::vector<double> y = {0.92, 0.16, 0.9,  0.2,  0.87, 0.4,  0.87, 0.64, 0.46, 0.19, 0.86,
                                 0.86, 1,    1.07, 0.62, 0.65, 0.26, 0.26, 0.89, 0.85, 0.88, 0.75,
                                 0.48, 0.11, 1.06, 0.94, 0.31, 0.59, 0.74, 1.02, 0.11, 0.37, 0.54,
                                 0.93, 0.97, 0.35, 0.42, 0.41, 0.28, 0.78, 0.87, 0.78, 0.31, 0.81,
                                 0.71, 0.44, 0.14, 0.5,  0.18, 0.41, 0.43, 0.18, 0.25, 0.25, 1.01};
  const RankSumResult r = RankSumLess(x, y);
  EXPECT_FALSE(r.exact);
  EXPECT_EQ(r.statistic, 1236.5);
  EXPECT_NEAR(r.p_value, 0.010371374901944532, 1e-12);
}

// To the bit, as R computes it (so `shepherd report`'s median is R's median()): R 4.2,
// print(median(c(303.18594544552593, -10.101787042252369)), digits = 17) = 146.5420792016368
// (x[lo] + h (x[hi] - x[lo]) would give 146.54207920163677).
TEST(QuantileTest, TheMedianIsRsToTheBit) {
  const std::vector<double> x = {303.18594544552593, -10.101787042252369};
  EXPECT_EQ(Quantile(x, 0.5), 146.5420792016368);
  EXPECT_EQ(Quantile(x, 0.5), 0.5 * (x[0] + x[1]));
}

// Row by row, the same result as FriedmanTest of the rows so far, to the bit (ties, -0 and 0,
// and a fresh Reset included).
TEST(FriedmanTest, RowByRowEqualsTheWholeMatrix) {
  std::vector<std::vector<double>> rows;
  FriedmanSums sums;
  sums.Reset(6);
  unsigned state = 7;
  for (int r = 0; r < 40; ++r) {
    std::vector<double> row;
    for (int c = 0; c < 6; ++c) {
      state = state * 1103515245u + 12345u;
      const int v = static_cast<int>((state >> 16) % 5);
      row.push_back(v == 0 && c % 2 == 1 ? -0.0 : v * 0.1);
    }
    rows.push_back(row);
    sums.AddRow(row);
    if (r < 1) continue;
    const FriedmanResult whole = FriedmanTest(rows, 0.95), step = sums.Result(0.95);
    EXPECT_EQ(step.rank_sums, whole.rank_sums);
    EXPECT_EQ(std::memcmp(&step.statistic, &whole.statistic, sizeof(double)), 0) << r;
    EXPECT_EQ(std::memcmp(&step.p_value, &whole.p_value, sizeof(double)), 0) << r;
    EXPECT_EQ(std::memcmp(&step.critical_difference, &whole.critical_difference, sizeof(double)), 0) << r;
  }
  EXPECT_EQ(sums.rows(), 40u);
  sums.Reset(6);
  sums.AddRow(rows[0]);
  sums.AddRow(rows[1]);
  EXPECT_EQ(sums.Result(0.95).rank_sums, FriedmanTest({rows[0], rows[1]}, 0.95).rank_sums);
}

}  // namespace
}  // namespace shepherd
