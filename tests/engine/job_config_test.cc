// Job -> engine configuration, and the engine's checks reachable at submit (ValidateJob).
#include "shepherd/engine/job_config.h"

#include <cstdlib>
#include <filesystem>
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
