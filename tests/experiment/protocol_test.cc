// The quick preset end to end (label "slow"): every expected row in every CSV, seeds distinct
// and recorded as the plan derives them, and every design re-simulated from designs.csv gives
// the recorded assessment bit for bit, and the tables equal the recorded ones (data/quick).
#include <map>
#include <set>
#include <tuple>

#include "gtest/gtest.h"
#include "shepherd/control/manual_designs.h"
#include "shepherd/eval/evaluate.h"
#include "shepherd/report/report.h"
#include "shepherd/report/results.h"
#include "shepherd/experiment/runner.h"
#include "shepherd/experiment/spec.h"
#include "test_util.h"

namespace shepherd::experiment {
namespace {

using Key = std::tuple<std::string, std::string, int>;

TEST(Protocol, QuickPresetEndToEnd) {
  auto e = LoadExperimentFile(testing::SourceDir() + "/configs/experiments/quick.txtpb");
  ASSERT_TRUE(e.ok()) << e.status();
  const auto dir = testing::TempFolder("protocol");
  RunOptions options;
  options.threads = 2;
  auto summary = RunExperiment(*e, dir.string(), options);
  ASSERT_TRUE(summary.ok()) << summary.status();
  const int expected_runs = static_cast<int>(e->scenarios.size() * e->methods.size()) * e->runs;
  EXPECT_EQ(summary->planned, expected_runs);
  EXPECT_EQ(summary->done_now, expected_runs);
  EXPECT_FALSE(summary->stopped);

  auto t = ReadResults(dir.string(), true);
  ASSERT_TRUE(t.ok()) << t.status();
  ASSERT_EQ(t->designs.size(), static_cast<size_t>(expected_runs));
  ASSERT_EQ(t->assessments.size(), static_cast<size_t>(expected_runs));

  std::map<Key, const DesignRow*> designs;
  for (const auto& d : t->designs) designs[{d.method, d.scenario, d.run}] = &d;
  std::map<Key, int> evaluations_per_run;
  std::set<std::uint64_t> evaluation_seeds;
  for (const auto& r : t->evaluations) {
    ++evaluations_per_run[{r.method, r.scenario, r.run}];
    evaluation_seeds.insert(r.seed);
  }
  std::set<std::uint64_t> run_seeds;
  std::map<std::pair<std::string, std::string>, std::set<std::uint64_t>> assessment_seeds;
  for (const PlannedRun& p : Plan(*e)) {
    const Key key{MethodName(p.method), p.scenario.name, p.run};
    ASSERT_TRUE(designs.count(key)) << std::get<0>(key) << " " << std::get<1>(key) << " " << p.run;
    const DesignRow& d = *designs[key];
    EXPECT_TRUE(std::filesystem::exists(dir / d.design_file)) << d.design_file;
    if (IsAutomatic(p.method)) {
      EXPECT_EQ(d.seed, p.run_seed);
      EXPECT_EQ(d.seed, DesignRunSeed(*e, p.method, p.scenario, p.run));
      EXPECT_EQ(d.engine_seed, EngineSeed(p.run_seed));
      EXPECT_TRUE(run_seeds.insert(d.seed).second) << "design-run seeds are distinct";
      EXPECT_EQ(d.budget, e->budget);
      EXPECT_GT(evaluations_per_run[key], 0);
      EXPECT_LE(evaluations_per_run[key], e->budget);
      EXPECT_EQ(d.evaluations, evaluations_per_run[key]);
    } else {
      EXPECT_EQ(evaluations_per_run[key], 0);
      EXPECT_EQ(d.seed, 0u);
    }
  }
  // Every assessment: recorded seed = the plan's, distinct per method and scenario, never an
  // engine's evaluation seed, and re-simulating the design gives the recorded numbers.
  for (const auto& a : t->assessments) {
    const Key key{a.method, a.scenario, a.run};
    ASSERT_TRUE(designs.count(key));
    auto scenario = shepherd::ParseScenario(a.scenario);
    ASSERT_TRUE(scenario.ok());
    EXPECT_EQ(a.seed, AssessmentSeed(*e, ExperimentScenario{a.scenario, *scenario, "", nullptr}, a.run));
    EXPECT_TRUE((assessment_seeds[{a.method, a.scenario}].insert(a.seed).second));
    EXPECT_FALSE(evaluation_seeds.count(a.seed)) << "assessment seeds are fresh";
    const DesignRow& d = *designs[key];
    eval::EvaluationRequest request;
    request.controller = d.design_file.ends_with(".genome")
                             ? testing::ReadFile(dir / d.design_file)
                             : d.design;
    if (d.design_file.ends_with(".fsm")) {
      // The design file holds the same FSM string (after its comment line).
      EXPECT_EQ(control::StripCommentLines(testing::ReadFile(dir / d.design_file)), d.design);
    }
    request.scenario = *scenario;
    request.seed = a.seed;
    request.settings = e->settings;
    auto outcome = eval::Evaluate(request);
    ASSERT_TRUE(outcome.ok()) << outcome.status();
    EXPECT_EQ(outcome->score, a.score) << a.method << " " << a.scenario << " " << a.run;
    EXPECT_EQ(outcome->cost, a.cost);
  }
  // The tables are byte for byte those recorded by the program before budget sweeps existed
  // (data/quick/README.md): an experiment without budgets and with one assessment a design is
  // what it was.
  for (const char* name : {"evaluations.csv", "designs.csv", "assessment.csv"}) {
    EXPECT_EQ(testing::ReadFile(dir / name),
              testing::ReadFile(testing::SourceDir() + "/tests/experiment/data/quick/" + name))
        << name << " differs from tests/experiment/data/quick";
  }
  // And a report can be made of it.
  auto report = WriteReport(dir.string(), (dir / "report").string());
  ASSERT_TRUE(report.ok()) << report.status();
  EXPECT_TRUE(std::filesystem::exists(dir / "report" / "report.html"));
}

}  // namespace
}  // namespace shepherd::experiment
