#include "shepherd/eval/evaluate.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace shepherd::eval {
namespace {

EvaluationRequest Request(const char* controller, shepherd::Mission mission, std::uint64_t seed) {
  EvaluationRequest r;
  r.controller = controller;
  r.scenario = {mission, shepherd::SheepKind::kAttraction};
  r.seed = seed;
  r.settings.control_steps = 300;  // 30 s keeps the test fast
  return r;
}

TEST(EvaluateTest, SameRequestSameResultBitForBit) {
  const auto a = Evaluate(Request("rwalk", shepherd::Mission::kHerding, 7));
  const auto b = Evaluate(Request("rwalk", shepherd::Mission::kHerding, 7));
  ASSERT_TRUE(a.ok()) << a.status();
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(a->cost, b->cost);
  EXPECT_EQ(a->score, b->score);
  EXPECT_GE(a->wall_seconds, 0.0);
}

TEST(EvaluateTest, CostFollowsTheMission) {
  const auto agg = Evaluate(Request("still", shepherd::Mission::kAggregation, 3));
  ASSERT_TRUE(agg.ok()) << agg.status();
  EXPECT_GT(agg->score, 0.0);
  EXPECT_EQ(agg->cost, agg->score);
  const auto disp = Evaluate(Request("still", shepherd::Mission::kDispersion, 3));
  ASSERT_TRUE(disp.ok());
  EXPECT_EQ(disp->cost, -disp->score);
  const auto herd = Evaluate(Request("manual", shepherd::Mission::kHerding, 3));
  ASSERT_TRUE(herd.ok());
  EXPECT_GE(herd->score, 0.0);
  EXPECT_LE(herd->score, 10.0);
}

TEST(EvaluateTest, DifferentControllersGiveDifferentRuns) {
  const auto a = Evaluate(Request("--nstates 1 --s0 8 --clr0 5 --cle0 5", shepherd::Mission::kAggregation, 5));
  const auto b = Evaluate(Request("still", shepherd::Mission::kAggregation, 5));
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_NE(a->cost, b->cost);
}

TEST(EvaluateTest, MalformedControllerIsInvalidArgument) {
  const auto r = Evaluate(Request("--nstates 9", shepherd::Mission::kHerding, 1));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(r.status().message(), ::testing::HasSubstr("--nstates"));
}

}  // namespace
}  // namespace shepherd::eval
