// The report's statistics against R 4.2 (Rscript; the script is in the comments): box-plot
// statistics as boxplot.stats / boxplot(notch = TRUE) give them, and the Friedman test across
// scenarios with Conover's critical difference on a fixed table.
#include <cmath>
#include <vector>

#include "gtest/gtest.h"
#include "shepherd/report/report.h"

namespace shepherd::experiment {
namespace {

// R: x <- c(3.1, 0.2, 5.5, 2.2, 2.9, 4.0, 12.0, 2.5, 3.3, 1.0); boxplot.stats(x)
//    $stats 0.2 2.2 3.0 4.0 5.5; $out 12; $conf 2.1006482334481129 3.8993517665518871
TEST(BoxStats, MatchesRBoxplotStats) {
  const BoxStats s = ComputeBoxStats({3.1, 0.2, 5.5, 2.2, 2.9, 4.0, 12.0, 2.5, 3.3, 1.0});
  EXPECT_EQ(s.n, 10);
  EXPECT_DOUBLE_EQ(s.lower_whisker, 0.2);
  EXPECT_DOUBLE_EQ(s.lower_hinge, 2.2);
  EXPECT_DOUBLE_EQ(s.median, 3.0);
  EXPECT_DOUBLE_EQ(s.upper_hinge, 4.0);
  EXPECT_DOUBLE_EQ(s.upper_whisker, 5.5);
  ASSERT_EQ(s.outliers.size(), 1u);
  EXPECT_DOUBLE_EQ(s.outliers[0], 12.0);
  EXPECT_NEAR(s.notch_low, 2.1006482334481129, 1e-12);
  EXPECT_NEAR(s.notch_high, 3.8993517665518871, 1e-12);
  EXPECT_NEAR(s.mean, 3.67, 1e-12);
}

TEST(BoxStats, OddCountAndSingleValue) {
  // R: fivenum(c(1, 2, 3, 4, 100)) = 1 2 3 4 100; boxplot.stats: stats 1 2 3 4 4, out 100
  const BoxStats s = ComputeBoxStats({4, 100, 2, 1, 3});
  EXPECT_DOUBLE_EQ(s.lower_hinge, 2);
  EXPECT_DOUBLE_EQ(s.median, 3);
  EXPECT_DOUBLE_EQ(s.upper_hinge, 4);
  EXPECT_DOUBLE_EQ(s.upper_whisker, 4);
  ASSERT_EQ(s.outliers.size(), 1u);
  const BoxStats one = ComputeBoxStats({7});
  EXPECT_DOUBLE_EQ(one.median, 7);
  EXPECT_DOUBLE_EQ(one.lower_whisker, 7);
  EXPECT_DOUBLE_EQ(one.upper_whisker, 7);
  EXPECT_TRUE(one.outliers.empty());
}

// Five scenarios x four methods, three assessments each (costs). R:
//   m <- medians (rows scenarios, columns rwalk, manual, evocmy, pistacchio)
//   friedman.test(m): chi-squared 13.775510204081632, p 0.0032272069567491081
//   colSums(t(apply(m, 1, rank))): 20 15 7.5 7.5
//   qt(0.975, (n-1)(k-1)) * sqrt(2 (n A - sum(R^2)) / ((n-1)(k-1))) = 2.8128352679347444
ResultsTables FixedTable() {
  const std::vector<std::pair<const char*, std::vector<double>>> cells = {
      {"aggregation-c1", {0.50, 0.52, 0.49, 0.40, 0.45, 0.41, 0.30, 0.28, 0.35, 0.31, 0.29, 0.27}},
      {"aggregation-c2", {0.55, 0.51, 0.53, 0.47, 0.44, 0.46, 0.33, 0.36, 0.30, 0.37, 0.34, 0.32}},
      {"dispersion-c1", {-0.30, -0.31, -0.29, -0.35, -0.33, -0.36, -0.45, -0.47, -0.44, -0.43, -0.48, -0.46}},
      {"herding-c1", {10, 10, 9, 8, 9, 9, 5, 6, 4, 6, 5, 7}},
      {"herding-c2", {10, 10, 10, 9, 10, 9, 6, 6, 7, 6, 5, 6}},
  };
  const char* methods[] = {"rwalk", "manual", "evocmy", "pistacchio"};
  ResultsTables t;
  for (const auto& [scenario, values] : cells) {
    for (int m = 0; m < 4; ++m) {
      for (int r = 0; r < 3; ++r) {
        const double cost = values[m * 3 + r];
        t.assessments.push_back({methods[m], scenario, r + 1, static_cast<std::uint64_t>(100 + r),
                                 std::abs(cost), cost});
      }
    }
  }
  return t;
}

TEST(Friedman, RankSumsAndIntervalsMatchR) {
  auto f = FriedmanAcrossScenarios(FixedTable(), 0.95);
  ASSERT_TRUE(f.ok()) << f.status();
  ASSERT_EQ(f->methods, (std::vector<std::string>{"rwalk", "manual", "evocmy", "pistacchio"}));
  ASSERT_EQ(f->scenarios.size(), 5u);
  const std::vector<double> expected = {20, 15, 7.5, 7.5};
  for (int i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(f->rank_sums[i], expected[i]);
  EXPECT_NEAR(f->statistic, 13.775510204081632, 1e-9);
  EXPECT_NEAR(f->p_value, 0.0032272069567491081, 1e-9);
  EXPECT_NEAR(f->critical_difference, 2.8128352679347444, 1e-9);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(f->intervals[i].first, expected[i] - 2.8128352679347444 / 2, 1e-9);
    EXPECT_NEAR(f->intervals[i].second, expected[i] + 2.8128352679347444 / 2, 1e-9);
  }
  // Medians per block: pistacchio's herding-c2 median (6) ties evocmy's (6).
  EXPECT_DOUBLE_EQ(f->values[4][2], 6);
  EXPECT_DOUBLE_EQ(f->values[4][3], 6);
}

TEST(Friedman, SkipsIncompleteScenariosAndNeedsTwoMethods) {
  ResultsTables t = FixedTable();
  // A scenario where only two methods were assessed is not a block.
  t.assessments.push_back({"rwalk", "herding-c3", 1, 5, 10, 10});
  t.assessments.push_back({"manual", "herding-c3", 1, 5, 9, 9});
  auto f = FriedmanAcrossScenarios(t, 0.95);
  ASSERT_TRUE(f.ok());
  EXPECT_EQ(f->scenarios.size(), 5u);
  ResultsTables single;
  single.assessments.push_back({"rwalk", "herding-c3", 1, 5, 10, 10});
  EXPECT_FALSE(FriedmanAcrossScenarios(single, 0.95).ok());
}

TEST(Convergence, BestMeanCostOfCandidatesWithEnoughEvaluations) {
  ResultsTables t;
  // Candidate 1: costs 5, 5 (mean 5); candidate 2: 1 then 9 (mean 5 after 2); candidate 3: 3.
  // min(5, m) = 2 evaluations are needed (m = 2).
  const std::vector<std::pair<int, double>> rows = {{1, 5}, {2, 1}, {1, 5}, {3, 3}, {2, 9}};
  for (size_t i = 0; i < rows.size(); ++i) {
    t.evaluations.push_back({"evocmy", "herding-c1", 1, i, static_cast<std::uint64_t>(rows[i].first),
                             0, 10 + i, rows[i].second, rows[i].second});
  }
  auto curves = ConvergenceCurves(t);
  ASSERT_EQ(curves.size(), 1u);
  const auto& p = curves[0].points;
  // No candidate has 2 evaluations before the third simulation.
  ASSERT_EQ(p.size(), 3u);
  EXPECT_DOUBLE_EQ(p[0].first, 3);
  EXPECT_DOUBLE_EQ(p[0].second, 5);
  EXPECT_DOUBLE_EQ(p[2].first, 5);
  EXPECT_DOUBLE_EQ(p[2].second, 5);
}

}  // namespace
}  // namespace shepherd::experiment
