// Every hand-made design beats R-Walk on its scenario: median cost over seeds 1..20 (the
// numbers of docs/controllers.md).
#include <algorithm>
#include <vector>

#include "gtest/gtest.h"
#include "shepherd/eval/evaluate.h"

namespace shepherd::eval {
namespace {

double MedianCost(const char* controller, const shepherd::Scenario& scenario) {
  std::vector<double> costs;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    EvaluationRequest r;
    r.controller = controller;
    r.scenario = scenario;
    r.seed = seed;
    auto outcome = Evaluate(r);
    EXPECT_TRUE(outcome.ok()) << outcome.status();
    costs.push_back(outcome.ok() ? outcome->cost : 1e9);
  }
  std::sort(costs.begin(), costs.end());
  return (costs[9] + costs[10]) / 2;
}

TEST(ManualDesignsTest, EachBeatsRWalkOnItsScenario) {
  for (const shepherd::Scenario& scenario : shepherd::AllScenarios()) {
    const double manual = MedianCost("manual", scenario);
    const double rwalk = MedianCost("rwalk", scenario);
    EXPECT_LT(manual, rwalk) << shepherd::ScenarioName(scenario);
  }
}

}  // namespace
}  // namespace shepherd::eval
