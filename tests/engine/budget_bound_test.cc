// Building and advancing an engine is bounded whatever the budget. Iterated
// F-race plans ceil(budget / minSurv) instance rows (irace); at the budget cap that would be
// over 10^8 rows (seconds and gigabytes before the first task), so it plans at most 2^18 at a
// time. Below that the plan, and so every task, is irace's (frace_test.cc).
#include <gtest/gtest.h>

#include <limits>

#include "shepherd/engine/engine.h"
#include "shepherd/engine/frace.h"
#include "shepherd/engine/job_config.h"
#include "shepherd/job/job_spec.h"

namespace shepherd::engine {
namespace {

constexpr std::int64_t kRowsAtOnce = std::int64_t{1} << 18;

proto::JobSpec Pistacchio(std::int64_t budget, int min_survivors) {
  proto::JobSpec spec;
  spec.set_method(proto::METHOD_PISTACCHIO);
  spec.set_scenario("herding-c2");
  spec.set_budget(budget);
  spec.set_seed(1);
  if (min_survivors > 0) spec.mutable_engine()->mutable_frace()->set_min_survivors(min_survivors);
  return spec;
}

// Feeds `batches` steps of results (a cost that depends on the controller only).
void Advance(Engine& engine, int batches) {
  for (int b = 0; b < batches && !engine.Done(); ++b) {
    const std::vector<EvaluationTask> tasks = engine.TakeReadyTasks();
    ASSERT_FALSE(tasks.empty());
    for (const EvaluationTask& t : tasks) {
      const double cost = static_cast<double>(std::hash<std::string>{}(t.controller) % 1000);
      ASSERT_TRUE(engine.AddResult({t.id, cost, cost}).ok());
    }
  }
}

TEST(BudgetBoundTest, AnEngineAtTheBudgetCapPlansABoundedNumberOfRows) {
  for (int min_survivors : {0, 1}) {  // 0: derived; 1: the most rows per budget
    auto engine = CreateEngineForJob(Pistacchio(kMaxBudget, min_survivors));
    ASSERT_TRUE(engine.ok()) << engine.status();
    auto race = InspectRace(**engine);
    ASSERT_TRUE(race.has_value());
    EXPECT_LE(race->planned_rows, kRowsAtOnce) << "min_survivors " << min_survivors;
    // The first batch is the first race's N_1 (at most 1024 configurations, SPEC 6).
    EXPECT_EQ((*engine)->TakeReadyTasks().size(), 1024u);
    EXPECT_EQ((*engine)->GetProgress().budget, kMaxBudget);
  }
}

TEST(BudgetBoundTest, AdvancingAtTheCapKeepsThePlanBounded) {
  auto engine = CreateEngineForJob(Pistacchio(kMaxBudget, 0));
  ASSERT_TRUE(engine.ok()) << engine.status();
  Advance(**engine, 5);
  auto race = InspectRace(**engine);
  ASSERT_TRUE(race.has_value());
  EXPECT_LE(race->planned_rows, 2 * kRowsAtOnce);
  // A checkpoint replays to the same engine.
  auto restored = RestoreEngine((*engine)->SaveState());
  ASSERT_TRUE(restored.ok()) << restored.status();
  EXPECT_EQ((*restored)->GetProgress().results, (*engine)->GetProgress().results);
}

TEST(BudgetBoundTest, OrdinaryBudgetsPlanIracesRows) {
  // ceil(budget / minSurv) rows, as irace: here 100 000 / 1 (below 2^17, so unchanged).
  auto engine = CreateEngineForJob(Pistacchio(100000, 1));
  ASSERT_TRUE(engine.ok()) << engine.status();
  EXPECT_EQ(InspectRace(**engine)->planned_rows, 100000);
}

TEST(BudgetBoundTest, EnginesRefuseABudgetAboveTheCap) {
  for (proto::Method method : {proto::METHOD_PISTACCHIO, proto::METHOD_EVOCMY}) {
    proto::EngineConfig config = EngineConfigForJob(Pistacchio(1000, 0));
    config.set_method(method);
    config.set_budget(std::numeric_limits<std::int64_t>::max());
    auto engine = CreateEngine(config);
    ASSERT_FALSE(engine.ok());
    EXPECT_EQ(engine.status().code(), absl::StatusCode::kInvalidArgument);
    EXPECT_EQ(engine.status().message(),
              "budget: must be at most 1000000000, got 9223372036854775807");
    proto::EngineState state;
    state.set_format_version(1);
    *state.mutable_config() = config;
    auto restored = RestoreEngine(state);
    ASSERT_FALSE(restored.ok());
    EXPECT_NE(restored.status().message().find("budget: must be at most"), std::string::npos)
        << restored.status();
  }
}

TEST(BudgetBoundTest, ExtremeFRaceOptionsAreRefusedWithoutOverflow) {
  proto::JobSpec spec = Pistacchio(kMaxBudget, 0);
  auto* f = spec.mutable_engine()->mutable_frace();
  f->set_iterations(2147483647);
  f->set_min_survivors(2147483647);
  f->set_mu(2147483647);
  f->set_elitist_new_instances(2147483647);
  auto engine = CreateEngineForJob(spec);  // the minimum budget saturates: refused, no overflow
  ASSERT_FALSE(engine.ok());
  EXPECT_NE(engine.status().message().find("budget"), std::string::npos) << engine.status();
}

TEST(BudgetBoundTest, AnEvoCMYGenerationIsBounded) {
  proto::JobSpec spec = Pistacchio(kMaxBudget, 0);
  spec.set_method(proto::METHOD_EVOCMY);
  spec.mutable_engine()->clear_frace();
  auto* ev = spec.mutable_engine()->mutable_evolution();
  ev->set_population(100000000);
  ev->set_elites(1);
  ev->set_seeds_per_generation(1);
  auto engine = CreateEngineForJob(spec);
  ASSERT_FALSE(engine.ok());
  EXPECT_NE(engine.status().message().find("evolution: population must be at most 2000"),
            std::string::npos)
      << engine.status();
  ev->set_population(1000);
  ev->set_seeds_per_generation(101);  // one generation over 100 000 tasks
  EXPECT_FALSE(CreateEngineForJob(spec).ok());
  ev->set_seeds_per_generation(10);
  engine = CreateEngineForJob(spec);
  ASSERT_TRUE(engine.ok()) << engine.status();
  // The generation of 10 000 comes in pieces of at most 1 024 a call, all of it before a result.
  size_t handed_out = 0;
  for (int call = 0; call < 20; ++call) {
    const size_t n = (*engine)->TakeReadyTasks().size();
    EXPECT_LE(n, 1024u);
    handed_out += n;
  }
  EXPECT_EQ(handed_out, 10000u);
}

}  // namespace
}  // namespace shepherd::engine
