#include "shepherd/service/testing/synthetic_engine.h"

#include "gtest/gtest.h"
#include "shepherd/service/engine_factory.h"
#include "test_util.h"

namespace shepherd::service {
namespace {

TEST(SyntheticEngineTest, SameResultInAnyArrivalOrder) {
  proto::JobSpec spec = test::SyntheticJob(200, 5);
  test::ReferenceRun a = test::RunInProcess(SyntheticEngineFactory(), spec, 1);
  test::ReferenceRun b = test::RunInProcess(SyntheticEngineFactory(), spec, 2);
  EXPECT_EQ(a.evaluations.size(), 200u);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(a.best.controller, b.best.controller);
  EXPECT_EQ(a.best.estimated_cost, b.best.estimated_cost);
  // The search improves on its first generation.
  test::ReferenceRun shortrun = test::RunInProcess(SyntheticEngineFactory(),
                                                   test::SyntheticJob(24, 5), 1);
  EXPECT_LE(a.best.estimated_cost, shortrun.best.estimated_cost);
}

TEST(SyntheticEngineTest, RestoredEngineReissuesUnfinishedTasksAndEndsTheSame) {
  EngineFactory f = SyntheticEngineFactory();
  proto::JobSpec spec = test::SyntheticJob(100, 11);
  test::ReferenceRun reference = test::RunInProcess(f, spec, 3);
  auto engine = f.create(engine::EngineConfigForJob(spec));
  ASSERT_TRUE(engine.ok());
  // Half of the first generation, then save.
  std::vector<engine::EvaluationTask> tasks = (*engine)->TakeReadyTasks();
  ASSERT_EQ(tasks.size(), 24u);
  for (std::size_t i = 0; i < tasks.size(); i += 2) {
    auto o = worker::SyntheticEvaluate(tasks[i].controller, tasks[i].instance, tasks[i].seed);
    ASSERT_TRUE((*engine)->AddResult({tasks[i].id, o.cost, o.score}).ok());
  }
  EXPECT_TRUE(absl::IsFailedPrecondition((*engine)->AddResult({tasks[0].id, 0.0, 0.0})));
  EXPECT_TRUE(absl::IsFailedPrecondition((*engine)->AddResult({9999, 0.0, 0.0})));
  auto restored = f.restore((*engine)->SaveState());
  ASSERT_TRUE(restored.ok()) << restored.status();
  std::vector<engine::EvaluationTask> again = (*restored)->TakeReadyTasks();
  ASSERT_EQ(again.size(), 12u);
  for (std::size_t i = 0; i < again.size(); ++i) {
    EXPECT_EQ(again[i].id, tasks[2 * i + 1].id);
    EXPECT_EQ(again[i].seed, tasks[2 * i + 1].seed);
  }
  std::vector<test::ReferenceEvaluation> seen;
  while (!(*restored)->Done()) {
    for (const engine::EvaluationTask& t : again) {
      auto o = worker::SyntheticEvaluate(t.controller, t.instance, t.seed);
      ASSERT_TRUE((*restored)->AddResult({t.id, o.cost, o.score}).ok());
    }
    again = (*restored)->TakeReadyTasks();
    if (again.empty()) break;
  }
  EXPECT_TRUE((*restored)->Done());
  EXPECT_EQ((*restored)->BestDesign()->controller, reference.best.controller);
  EXPECT_EQ((*restored)->GetProgress().budget_used, 100);
}

TEST(SyntheticEngineTest, CorruptStateIsRefused) {
  proto::EngineState state;
  state.set_format_version(1);
  EXPECT_FALSE(SyntheticEngineFactory().restore(state).ok());
  state.set_format_version(7001);
  state.set_engine_data("garbage");
  EXPECT_FALSE(SyntheticEngineFactory().restore(state).ok());
}

}  // namespace
}  // namespace shepherd::service
