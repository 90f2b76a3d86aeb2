// Job -> engine configuration, and the engine's checks reachable at submit (ValidateJob).
#include "shepherd/engine/job_config.h"

#include <cstdlib>
#include <filesystem>
#include <limits>
#include <string>

#include "absl/strings/str_cat.h"
#include "gtest/gtest.h"
#include "shepherd/common/seeds.h"
#include "shepherd/engine/engine.h"
#include "shepherd/job/job_spec.h"

namespace shepherd::engine {
namespace {

proto::JobSpec Job(proto::Method method) {
  proto::JobSpec spec;
  spec.set_method(method);
  spec.set_scenario("aggregation-c1");
  spec.set_budget(2000);
  spec.set_seed(9);
  return spec;
}

TEST(JobConfigTest, EngineConfigTakesTheJobsFields) {
  proto::JobSpec spec = Job(proto::METHOD_EVOCMY);
  spec.mutable_engine()->mutable_evolution()->set_population(20);
  proto::EngineConfig c = EngineConfigForJob(spec);
  EXPECT_EQ(c.method(), proto::METHOD_EVOCMY);
  EXPECT_EQ(c.budget(), 2000);
  EXPECT_EQ(c.seed(), DeriveSeed(9, "engine", 0));
  ASSERT_EQ(c.instances_size(), 1);
  EXPECT_EQ(c.instances(0), "aggregation-c1");
  EXPECT_EQ(c.evolution().population(), 20);
}

TEST(JobConfigTest, TheEnginesOwnFieldsWin) {
  proto::JobSpec spec = Job(proto::METHOD_PISTACCHIO);
  spec.mutable_engine()->set_budget(500);
  spec.mutable_engine()->set_seed(77);
  spec.mutable_engine()->add_instances("herding-c3");
  proto::EngineConfig c = EngineConfigForJob(spec);
  EXPECT_EQ(c.budget(), 500);
  EXPECT_EQ(c.seed(), 77u);
  ASSERT_EQ(c.instances_size(), 1);
  EXPECT_EQ(c.instances(0), "herding-c3");
}

TEST(JobConfigTest, ValidateJobRefusesWhatTheEngineRefusesNamingTheField) {
  proto::JobSpec spec = Job(proto::METHOD_EVOCMY);
  EXPECT_TRUE(ValidateJob(spec).ok()) << ValidateJob(spec);
  // Valid as a job file, refused by the evolution engine: elites must be below the population.
  spec.mutable_engine()->mutable_evolution()->set_population(20);
  spec.mutable_engine()->mutable_evolution()->set_elites(20);
  ASSERT_TRUE(ValidateJobSpec(spec).ok());
  const absl::Status refused = ValidateJob(spec);
  EXPECT_EQ(refused.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(refused.message(), absl::StrCat("engine: ", CreateEngine(EngineConfigForJob(spec))
                                                            .status()
                                                            .message()));
  EXPECT_EQ(ValidateEngineConfig(EngineConfigForJob(spec)).message(),
            CreateEngine(EngineConfigForJob(spec)).status().message());
}

TEST(JobConfigTest, ValidateJobRunsTheJobRulesFirst) {
  proto::JobSpec spec = Job(proto::METHOD_PISTACCHIO);
  spec.mutable_engine()->add_instances("nope-c7");
  EXPECT_NE(ValidateJob(spec).message().find("engine.instances[0]"), std::string_view::npos)
      << ValidateJob(spec);
  spec = Job(proto::METHOD_PISTACCHIO);
  spec.mutable_engine()->set_method(proto::METHOD_EVOCMY);
  EXPECT_NE(ValidateJob(spec).message().find("engine.method"), std::string_view::npos)
      << ValidateJob(spec);
}

TEST(JobConfigTest, CreateEngineForJobUsesTheGivenEngineAfterTheJobRules) {
  int calls = 0;
  proto::EngineConfig seen;
  const EngineCreator refuse = [&](const proto::EngineConfig& c)
      -> absl::StatusOr<std::unique_ptr<Engine>> {
    ++calls;
    seen = c;
    return absl::FailedPreconditionError("no such engine here");
  };
  proto::JobSpec spec = Job(proto::METHOD_EVOCMY);
  auto engine = CreateEngineForJob(spec, refuse);
  EXPECT_EQ(engine.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(engine.status().message(), "engine: no such engine here");
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(seen.seed(), EngineConfigForJob(spec).seed());
  spec.mutable_simulation()->set_physics_substeps(0);
  EXPECT_NE(CreateEngineForJob(spec, refuse).status().message().find("simulation.physics_substeps"),
            std::string_view::npos);
  EXPECT_EQ(calls, 1);  // a job the rules refuse never reaches its engine
}

TEST(JobConfigTest, TheBudgetRuleIsTheEnginesAndNamesTheField) {
  struct Case {
    std::int64_t budget, engine_budget;
    const char* message;  // "" when accepted
  } cases[] = {
      {0, 0, "budget: must be > 0, got 0"},
      {-5, 0, "budget: must be > 0, got -5"},
      {kMaxBudget + 1, 0, "budget: must be at most 1000000000, got 1000000001"},
      {std::numeric_limits<std::int64_t>::max(), 0,
       "budget: must be at most 1000000000, got 9223372036854775807"},
      {2000, kMaxBudget + 1, "engine.budget: must be at most 1000000000, got 1000000001"},
      // engine.budget wins; the job's budget must still be within the bound.
      {kMaxBudget + 1, 2000, "budget: must be at most 1000000000, got 1000000001"},
      {-5, 2000, ""},
      {0, 2000, ""},
  };
  for (const Case& c : cases) {
    proto::JobSpec spec = Job(proto::METHOD_EVOCMY);
    spec.set_budget(c.budget);
    spec.mutable_engine()->set_budget(c.engine_budget);
    int calls = 0;
    const EngineCreator count = [&](const proto::EngineConfig& config) {
      ++calls;
      return CreateEngine(config);
    };
    auto engine = CreateEngineForJob(spec, count);
    const std::string what = absl::StrCat(c.budget, " / ", c.engine_budget);
    if (*c.message == '\0') {
      EXPECT_TRUE(engine.ok()) << what << ": " << engine.status();
      continue;
    }
    EXPECT_EQ(engine.status().code(), absl::StatusCode::kInvalidArgument) << what;
    EXPECT_EQ(engine.status().message(), c.message) << what;
    EXPECT_EQ(calls, 0) << what;  // refused before any engine factory (the master's too)
    EXPECT_EQ(ValidateJob(spec).message(), c.message) << what;
  }
  EXPECT_TRUE(CheckBudget(kMaxBudget).ok());
  EXPECT_TRUE(CheckBudget(1).ok());
  EXPECT_EQ(CheckBudget(0, "--budget").message(), "--budget: must be > 0, got 0");
}

TEST(JobConfigTest, ATargetRunnerJobReachesItsEngine) {
  // `shepherd tune`'s job: irace instance lines, not scenarios.
  proto::JobSpec spec;
  spec.set_method(proto::METHOD_IRACE);
  spec.set_budget(600);
  spec.set_seed(3);
  spec.mutable_engine()->set_parameter_space("x \"--x \" r (0, 1)\ny \"--y \" c (a, b)\n");
  spec.mutable_engine()->add_instances("inst-1.txt");
  spec.mutable_engine()->add_instances("inst-2.txt");
  EXPECT_FALSE(CreateEngineForJob(spec).ok());  // not scenarios
  auto engine = CreateEngineForJob(spec, CreateEngine, EvaluatedBy::kTargetRunner);
  ASSERT_TRUE(engine.ok()) << engine.status();
  EXPECT_EQ((*engine)->GetProgress().budget, 600);
  spec.set_budget(kMaxBudget + 1);
  EXPECT_EQ(CreateEngineForJob(spec, CreateEngine, EvaluatedBy::kTargetRunner).status().message(),
            "budget: must be at most 1000000000, got 1000000001");
}

TEST(JobConfigTest, OneStepIsTheEnginesDefaultsUnlessSet) {
  proto::EngineConfig evocmy;
  evocmy.set_method(proto::METHOD_EVOCMY);
  evocmy.set_budget(kMaxBudget);
  EXPECT_EQ(EvaluationsPerStep(evocmy), 100 * 10);  // the paper's population x seeds
  evocmy.mutable_evolution()->set_population(30);
  EXPECT_EQ(EvaluationsPerStep(evocmy), 30 * 10);
  evocmy.mutable_evolution()->set_seeds_per_generation(4);
  EXPECT_EQ(EvaluationsPerStep(evocmy), 30 * 4);
  evocmy.set_budget(50);
  EXPECT_EQ(EvaluationsPerStep(evocmy), 50);  // never more than the budget

  proto::EngineConfig frace;
  frace.set_method(proto::METHOD_PISTACCHIO);
  frace.set_budget(kMaxBudget);
  EXPECT_EQ(EvaluationsPerStep(frace), 1024 * 5);  // irace's maxConfigurations x firstTest
  frace.mutable_frace()->set_max_configurations(200);
  frace.mutable_frace()->set_first_test(3);
  EXPECT_EQ(EvaluationsPerStep(frace), 200 * 3);
  frace.set_method(proto::METHOD_IRACE);
  EXPECT_EQ(EvaluationsPerStep(frace), 200 * 3);
  frace.set_budget(0);
  EXPECT_EQ(EvaluationsPerStep(frace), 0);
}

TEST(JobConfigTest, ShippedJobFilesAreValidForTheirEngines) {
  const char* source = std::getenv("SHEPHERD_SOURCE_DIR");
  const std::filesystem::path dir = std::filesystem::path(source ? source : ".") / "configs/jobs";
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".txtpb") continue;
    ++files;
    auto spec = LoadJobSpecFile(entry.path().string());
    ASSERT_TRUE(spec.ok()) << spec.status();
    EXPECT_TRUE(ValidateJob(*spec).ok()) << entry.path() << ": " << ValidateJob(*spec);
  }
  EXPECT_GE(files, 2);
}

}  // namespace
}  // namespace shepherd::engine
