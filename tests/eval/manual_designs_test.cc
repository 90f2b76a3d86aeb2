// Every hand-made design beats R-Walk on its scenario by median cost over the report seeds
// 1000..1099, which nobody used while designing (the designs were made on seeds 1..100; the
// numbers of docs/controllers.md, "Manual designs").
#include <algorithm>
#include <cstdint>
#include <vector>

#include "gtest/gtest.h"
#include "shepherd/eval/evaluate.h"

namespace shepherd::eval {
namespace {

constexpr std::uint64_t kFirstReportSeed = 1000;
constexpr std::uint64_t kReportSeeds = 100;

double MedianCost(const char* controller, const shepherd::Scenario& scenario) {
  std::vector<double> costs;
  for (std::uint64_t seed = kFirstReportSeed; seed < kFirstReportSeed + kReportSeeds; ++seed) {
    EvaluationRequest r;
    r.controller = controller;
    r.scenario = scenario;
    r.seed = seed;
    auto outcome = Evaluate(r);
    EXPECT_TRUE(outcome.ok()) << outcome.status();
    costs.push_back(outcome.ok() ? outcome->cost : 1e9);
  }
  std::sort(costs.begin(), costs.end());
  return (costs[kReportSeeds / 2 - 1] + costs[kReportSeeds / 2]) / 2;
}

TEST(ManualDesignsTest, EachBeatsRWalkOnFreshSeeds) {
  for (const shepherd::Scenario& scenario : shepherd::AllScenarios()) {
    const double manual = MedianCost("manual", scenario);
    const double rwalk = MedianCost("rwalk", scenario);
    EXPECT_LT(manual, rwalk) << shepherd::ScenarioName(scenario);
  }
}

}  // namespace
}  // namespace shepherd::eval
