#include "src/checkpoint_rule.h"

#include <cstdint>

#include "gtest/gtest.h"

namespace shepherd::service {
namespace {

TEST(CheckpointRuleTest, TheFirstResultIsWorthACheckpointAndNothingNewNever) {
  EXPECT_FALSE(CheckpointWorthIt(0, 0));
  EXPECT_TRUE(CheckpointWorthIt(1, -1));
  EXPECT_TRUE(CheckpointWorthIt(1, 0));
  EXPECT_FALSE(CheckpointWorthIt(1000, 1000));
}

TEST(CheckpointRuleTest, AQuarterMoreResultsThanTheLastCheckpointHeld) {
  EXPECT_FALSE(CheckpointWorthIt(1249, 1000));
  EXPECT_TRUE(CheckpointWorthIt(1250, 1000));
  EXPECT_FALSE(CheckpointWorthIt(12'499'999, 10'000'000));
  EXPECT_TRUE(CheckpointWorthIt(12'500'000, 10'000'000));
}

// A job checkpointed whenever the rule allows (every interval, results arriving one by one):
// the checkpoints' total size stays within a constant factor of the results (geometric), where
// one checkpoint per result would be quadratic.
TEST(CheckpointRuleTest, TheCheckpointsTotalSizeIsLinearInTheResults) {
  const std::int64_t results = 18'000'000;
  std::int64_t last = -1, total = 0, checkpoints = 0;
  for (std::int64_t r = 0; r <= results; ++r) {
    if (!CheckpointWorthIt(r, last)) continue;
    last = r;
    total += r;
    ++checkpoints;
  }
  EXPECT_LE(total, 5 * results);
  EXPECT_GE(last, results * 4 / 5);  // at most a fifth of the results left to replay
  EXPECT_LT(checkpoints, 100);
}

}  // namespace
}  // namespace shepherd::service
