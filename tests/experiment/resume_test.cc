// Stop and resume: an experiment stopped midway and started again redoes none of its finished
// runs, drops the leftovers of the interrupted one, and ends with exactly the tables of an
// uninterrupted run.
#include <atomic>

#include "gtest/gtest.h"
#include "shepherd/report/results.h"
#include "shepherd/experiment/runner.h"
#include "shepherd/experiment/spec.h"
#include "test_util.h"

namespace shepherd::experiment {
namespace {

constexpr const char* kSpec = R"(
name: "resume"
seed: 99
scenarios: ["herding-c1", "aggregation-c2"]
methods: ["evocmy", "manual", "rwalk"]
runs: 2
budget: 16
evolution { population: 4 elites: 1 seeds_per_generation: 2 }
simulation { control_steps: 200 }
)";

Experiment Spec() {
  auto e = ParseExperiment(kSpec, "resume.txtpb");
  EXPECT_TRUE(e.ok()) << e.status();
  return *e;
}

TEST(Resume, FinishedRunsAreNotRedone) {
  const Experiment e = Spec();
  const auto dir = testing::TempFolder("resume");
  RunOptions options;
  options.threads = 2;
  options.stop_after_runs = 5;
  auto first = RunExperiment(e, dir.string(), options);
  ASSERT_TRUE(first.ok()) << first.status();
  EXPECT_EQ(first->planned, 12);
  EXPECT_EQ(first->done_now, 5);
  EXPECT_TRUE(first->stopped);
  const std::string designs_before = testing::ReadFile(dir / "designs.csv");
  const std::string evaluations_before = testing::ReadFile(dir / "evaluations.csv");
  const std::string assessment_before = testing::ReadFile(dir / "assessment.csv");

  // What a kill in the middle of the next run leaves: some of its evaluations, half a line.
  {
    std::ofstream out(dir / "evaluations.csv", std::ios::app);
    out << "evocmy,aggregation-c2,1,0,0,0,12345,0.5,0.5\nevocmy,aggregation-c2,1,1,0,1,678";
  }
  {
    std::ofstream out(dir / "assessment.csv", std::ios::app);
    out << "evocmy,aggregation";
  }

  options.stop_after_runs = -1;
  auto second = RunExperiment(e, dir.string(), options);
  ASSERT_TRUE(second.ok()) << second.status();
  EXPECT_EQ(second->already_done, 5);
  EXPECT_EQ(second->done_now, 7);
  EXPECT_FALSE(second->stopped);
  // The finished runs' rows are kept as they were, first.
  EXPECT_EQ(testing::ReadFile(dir / "designs.csv").rfind(designs_before, 0), 0u);
  EXPECT_EQ(testing::ReadFile(dir / "evaluations.csv").rfind(evaluations_before, 0), 0u);
  EXPECT_EQ(testing::ReadFile(dir / "assessment.csv").rfind(assessment_before, 0), 0u);

  // A third call has nothing left to do.
  auto third = RunExperiment(e, dir.string(), options);
  ASSERT_TRUE(third.ok());
  EXPECT_EQ(third->already_done, 12);
  EXPECT_EQ(third->done_now, 0);
  EXPECT_EQ(third->simulations, 0);

  // Same tables as an uninterrupted run (the interrupted run was redone from its seeds).
  const auto fresh = testing::TempFolder("resume-fresh");
  options.threads = 1;
  auto whole = RunExperiment(e, fresh.string(), options);
  ASSERT_TRUE(whole.ok());
  for (const char* name : {"designs.csv", "evaluations.csv", "assessment.csv"}) {
    EXPECT_EQ(testing::ReadFile(dir / name), testing::ReadFile(fresh / name)) << name;
  }
}

TEST(Resume, StopFlagEndsTheExperimentAndAnotherSpecIsRefused) {
  const Experiment e = Spec();
  const auto dir = testing::TempFolder("resume-stop");
  std::atomic<bool> stop{true};
  RunOptions options;
  options.stop = &stop;
  auto stopped = RunExperiment(e, dir.string(), options);
  ASSERT_TRUE(stopped.ok());
  EXPECT_TRUE(stopped->stopped);
  EXPECT_EQ(stopped->done_now, 0);

  auto other = ParseExperiment(std::string(kSpec) + "confidence: 0.9\n", "other.txtpb");
  ASSERT_TRUE(other.ok());
  auto refused = RunExperiment(*other, dir.string(), RunOptions{});
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_NE(std::string(refused.status().message()).find("experiment.txtpb"), std::string::npos);
}

TEST(Spec, BadFieldsAreNamed) {
  auto bad_scenario = ParseExperiment("scenarios: [\"herding-c9\"]", "x.txtpb");
  ASSERT_FALSE(bad_scenario.ok());
  EXPECT_NE(std::string(bad_scenario.status().message()).find("x.txtpb: scenarios:"), std::string::npos);
  auto bad_method = ParseExperiment("methods: [\"human\"]", "x.txtpb");
  ASSERT_FALSE(bad_method.ok());
  EXPECT_NE(std::string(bad_method.status().message()).find("methods:"), std::string::npos);
  auto syntax = ParseExperiment("runs: ten", "x.txtpb");
  ASSERT_FALSE(syntax.ok());
  EXPECT_NE(std::string(syntax.status().message()).find("x.txtpb:1:"), std::string::npos);
  // An unknown field is pointed at by its name (the job files' parser, shepherd/job/text_format.h).
  auto unknown = ParseExperiment("runs: 2\n  budgett: 5\n", "x.txtpb");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(std::string(unknown.status().message()).find("x.txtpb:2:3: "), std::string::npos)
      << unknown.status().message();
  auto defaults = ParseExperiment("", "x.txtpb");
  ASSERT_TRUE(defaults.ok());
  EXPECT_EQ(defaults->scenarios.size(), 9u);
  EXPECT_EQ(defaults->methods.size(), 4u);
  EXPECT_EQ(defaults->runs, 10);
  EXPECT_EQ(defaults->budget, 100000);
  EXPECT_EQ(Plan(*defaults).size(), 360u);  // 9 scenarios x 4 methods x 10
}

TEST(Spec, PresetsParse) {
  for (const char* name : {"paper", "medium", "quick", "sweep"}) {
    auto e = LoadExperimentFile(testing::SourceDir() + "/configs/experiments/" + name + ".txtpb");
    EXPECT_TRUE(e.ok()) << name << ": " << e.status();
  }
}

}  // namespace
}  // namespace shepherd::experiment
