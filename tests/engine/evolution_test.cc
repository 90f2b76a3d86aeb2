#include <gtest/gtest.h>

#include <cmath>

#include "engine_driver.h"
#include "shepherd/common/genome_text.h"
#include "shepherd/common/seeds.h"
#include "shepherd/engine/engine.h"

namespace shepherd::engine {
namespace {

using testing::Drive;

// The weights of a task's genome line, read with the one genome-text parser.
std::vector<double> GenomeWeights(const std::string& line) {
  auto weights = ParseGenome(line);
  EXPECT_TRUE(weights.ok()) << weights.status();
  return weights.ok() ? *weights : std::vector<double>{};
}

// A noisy sphere around 0.5 in every weight: lower is better.
double SphereCost(const EvaluationTask& t) {
  const std::vector<double> w = GenomeWeights(t.controller);
  EXPECT_EQ(w.size(), 192u);
  double s = 0;
  for (double x : w) s += (x - 0.5) * (x - 0.5);
  Rng noise(DeriveSeed(t.seed, "noise", 0));
  return s + noise.Normal(0.0, 1.0);
}

proto::EngineConfig SmallConfig(std::uint64_t seed) {
  proto::EngineConfig c;
  c.set_method(proto::METHOD_EVOCMY);
  c.set_budget(20 * 3 * 8 + 17);  // 8 generations and a remainder that cannot be used
  c.set_seed(seed);
  c.add_instances("aggregation-c1");
  c.mutable_evolution()->set_population(20);
  c.mutable_evolution()->set_elites(4);
  c.mutable_evolution()->set_seeds_per_generation(3);
  return c;
}

TEST(EvolutionTest, RejectsBadConfiguration) {
  proto::EngineConfig c = SmallConfig(1);
  c.set_budget(59);
  EXPECT_EQ(CreateEngine(c).status().code(), absl::StatusCode::kInvalidArgument);
  c = SmallConfig(1);
  c.clear_instances();
  EXPECT_EQ(CreateEngine(c).status().code(), absl::StatusCode::kInvalidArgument);
  c = SmallConfig(1);
  c.mutable_evolution()->set_elites(20);
  EXPECT_EQ(CreateEngine(c).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(EvolutionTest, DefaultsArePopulation100With10SharedSeeds) {
  proto::EngineConfig c;
  c.set_method(proto::METHOD_EVOCMY);
  c.set_budget(2000);
  c.set_seed(7);
  c.add_instances("herding-c2");
  auto engine = CreateEngine(c);
  ASSERT_TRUE(engine.ok()) << engine.status();
  const std::vector<EvaluationTask> tasks = (*engine)->TakeReadyTasks();
  ASSERT_EQ(tasks.size(), 1000u);
  std::set<std::uint64_t> candidates, seeds;
  for (const auto& t : tasks) {
    candidates.insert(t.candidate);
    seeds.insert(t.seed);
    EXPECT_EQ(t.instance, "herding-c2");
    EXPECT_EQ(t.instance_position, 0);  // the only instance of the list
    const std::vector<double> w = GenomeWeights(t.controller);
    for (double x : w) {
      EXPECT_GE(x, -1.0);
      EXPECT_LE(x, 1.0);
    }
  }
  EXPECT_EQ(candidates.size(), 100u);
  EXPECT_EQ(seeds.size(), 10u);
  EXPECT_TRUE((*engine)->TakeReadyTasks().empty());  // nothing twice
  EXPECT_EQ((*engine)->AddResult({tasks[0].id, 1.0, 0}).code(), absl::StatusCode::kOk);
  EXPECT_EQ((*engine)->AddResult({tasks[0].id, 1.0, 0}).code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ((*engine)->AddResult({999999, 1.0, 0}).code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ((*engine)->AddResult({tasks[1].id, NAN, 0}).code(), absl::StatusCode::kInvalidArgument);
}

TEST(EvolutionTest, ElitesPassUnchangedAndOffspringStayInRange) {
  proto::EngineConfig c = SmallConfig(3);
  auto engine = std::move(*CreateEngine(c));
  std::vector<EvaluationTask> gen1 = engine->TakeReadyTasks();
  std::map<std::uint64_t, double> mean;
  std::map<std::uint64_t, std::string> genome;
  for (const auto& t : gen1) {
    const double cost = SphereCost(t);
    mean[t.candidate] += cost / 3;
    genome[t.candidate] = t.controller;
    ASSERT_TRUE(engine->AddResult({t.id, cost, -cost}).ok());
  }
  std::vector<std::pair<double, std::uint64_t>> ranked;
  for (auto [id, m] : mean) ranked.push_back({m, id});
  std::sort(ranked.begin(), ranked.end());
  std::vector<EvaluationTask> gen2 = engine->TakeReadyTasks();
  ASSERT_EQ(gen2.size(), 60u);
  std::set<std::uint64_t> gen2_candidates;
  for (const auto& t : gen2) {
    gen2_candidates.insert(t.candidate);
    if (genome.count(t.candidate)) {
      EXPECT_EQ(genome[t.candidate], t.controller);
    } else {
      for (double x : GenomeWeights(t.controller)) {
        EXPECT_GE(x, -5.0);
        EXPECT_LE(x, 5.0);
      }
    }
  }
  for (int e = 0; e < 4; ++e) EXPECT_TRUE(gen2_candidates.count(ranked[e].second)) << e;
  EXPECT_EQ(gen2_candidates.size(), 20u);
  // New seeds every generation, shared by all.
  EXPECT_NE(gen1[0].seed, gen2[0].seed);
}

TEST(EvolutionTest, ImprovesAndNeverExceedsBudget) {
  const proto::EngineConfig c = SmallConfig(11);
  auto record = Drive(std::move(*CreateEngine(c)), SphereCost, 5, 0, c.budget());
  ASSERT_TRUE(record.design.has_value());
  EXPECT_EQ(record.max_tasks_created, 20 * 3 * 8);
  // The initial population's weights are uniform in [-1, 1]: expected sphere cost about
  // 192 * (1/3 + 0.25) = 112; eight generations of selection must do clearly better.
  EXPECT_LT(record.design->estimated_cost, 100.0);
}

TEST(EvolutionTest, ResumeAtManyPointsGivesTheSameRun) {
  const proto::EngineConfig c = SmallConfig(21);
  const auto reference = Drive(std::move(*CreateEngine(c)), SphereCost, 99, 0, c.budget());
  for (int every : {1, 7, 59, 60, 61, 200}) {
    const auto resumed = Drive(std::move(*CreateEngine(c)), SphereCost, 1234 + every, every, c.budget());
    EXPECT_GT(resumed.restores, 0);
    EXPECT_EQ(resumed.tasks, reference.tasks) << "checkpoint every " << every;
    EXPECT_EQ(resumed.order, reference.order);
    ASSERT_TRUE(resumed.design && reference.design);
    EXPECT_EQ(resumed.design->controller, reference.design->controller);
    EXPECT_EQ(resumed.design->candidate, reference.design->candidate);
    EXPECT_EQ(resumed.design->estimated_cost, reference.design->estimated_cost);
  }
}

TEST(EvolutionTest, CorruptStateIsRejected) {
  const proto::EngineConfig c = SmallConfig(21);
  auto engine = std::move(*CreateEngine(c));
  proto::EngineState s = engine->SaveState();
  s.set_engine_data("garbage");
  EXPECT_FALSE(RestoreEngine(s).ok());
  s = engine->SaveState();
  s.set_format_version(77);
  EXPECT_FALSE(RestoreEngine(s).ok());
}

}  // namespace
}  // namespace shepherd::engine
