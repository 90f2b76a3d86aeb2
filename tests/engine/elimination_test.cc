// RaceTest against irace 3.5's own aux2.friedman / aux_friedman (the data and the R calls are
// in the comments; the same tables test the underlying statistics in
// tests/common/statistics_test.cc).
#include "shepherd/engine/elimination.h"

#include <gtest/gtest.h>

#include <vector>

namespace shepherd::engine {
namespace {

// set.seed(3); z <- matrix(round(rnorm(40), 1), ncol = 5); z[, 5] <- z[, 5] + 1.5
const std::vector<std::vector<double>> kRaceData = {
    {-1.0, -1.2, -1.0, -0.5, 2.2}, {-0.3, 1.3, -0.6, -0.7, 2.2}, {0.3, -0.7, 1.2, 1.2, 1.1},
    {-1.2, -1.1, 0.2, 1.0, 2.2},   {0.2, -0.7, -0.6, -0.1, 2.8}, {0.0, 0.3, -0.9, -1.1, 1.5},
    {0.1, 0.2, -0.2, 0.9, 0.5},    {1.1, -0.3, -1.7, 0.9, 2.3}};

const std::vector<double> kX4 = {1.1, 2.3, 0.4, 3.9, 2.2, 1.7, 0.9, 4.4, 2.8, 1.5, 3.3, 0.2};
const std::vector<double> kY4 = {0.9, 2.9, 0.1, 3.0, 2.6, 0.6, 1.25, 3.9, 2.0, 1.6, 2.0, 0.45};

TEST(RaceTestTest, FriedmanEliminationMatchesIrace) {
  // irace:::aux2.friedman(z, 1:5, rep(TRUE, 5), 0.95): best 2, alive T T T T F.
  const RaceTestResult r = RaceTest(kRaceData, 0.95);
  EXPECT_EQ(r.best, 1);
  EXPECT_TRUE(r.dropped_any);
  EXPECT_EQ(r.survives, (std::vector<bool>{true, true, true, true, false}));
}

TEST(RaceTestTest, NoEliminationWhenNotSignificant) {
  const std::vector<std::vector<double>> y = {{1, 2, 3, 4}, {2, 2, 3, 1}, {5, 3, 3, 1}, {1, 1, 1, 1},
                                              {4, 2, 3, 2}, {3, 1, 2, 2}, {2, 3, 4, 1}};
  const RaceTestResult r = RaceTest(y, 0.95);
  EXPECT_FALSE(r.dropped_any);
  EXPECT_EQ(r.survives, (std::vector<bool>(4, true)));
  EXPECT_EQ(r.best, 3);
}

TEST(RaceTestTest, TwoSurvivorsUseWilcoxonAsIrace) {
  // irace:::aux_friedman(cbind(x4, y4), ...): best 2, nobody dropped, p = 0.2334.
  std::vector<std::vector<double>> rows;
  for (size_t i = 0; i < kX4.size(); ++i) rows.push_back({kX4[i], kY4[i]});
  const RaceTestResult r = RaceTest(rows, 0.95);
  EXPECT_EQ(r.best, 1);
  EXPECT_FALSE(r.dropped_any);
  EXPECT_NEAR(r.p_value, 0.23339843750000019, 1e-14);
}

TEST(RaceTestTest, TwoSurvivorsOneDominatingDropsTheOther) {
  // irace drops the dominated one without a test: alive TRUE FALSE.
  std::vector<std::vector<double>> rows;
  for (int i = 1; i <= 6; ++i) rows.push_back({double(i), i + 0.5});
  const RaceTestResult r = RaceTest(rows, 0.95);
  EXPECT_EQ(r.best, 0);
  EXPECT_EQ(r.survives, (std::vector<bool>{true, false}));
}

}  // namespace
}  // namespace shepherd::engine
