#include "shepherd/service/job_spec.h"

#include <cstdlib>
#include <filesystem>

#include "gtest/gtest.h"
#include "shepherd/service/engine_factory.h"
#include "shepherd/common/seeds.h"

namespace shepherd::service {
namespace {

TEST(JobSpecTest, ParsesTextFormat) {
  auto spec = ParseJobSpec(R"(
    name: "quick"
    method: METHOD_PISTACCHIO
    scenario: "herding-c2"
    budget: 1000
    seed: 42
    simulation { physics_substeps: 2 noise: true }
  )", "quick.txtpb");
  ASSERT_TRUE(spec.ok()) << spec.status();
  EXPECT_EQ(spec->budget(), 1000);
  EXPECT_TRUE(spec->simulation().has_physics_substeps());
  EXPECT_FALSE(spec->simulation().has_sheep());
}

TEST(JobSpecTest, TypoNamesLineAndColumn) {
  auto spec = ParseJobSpec("name: \"x\"\nmethod: METHOD_EVOCMY\n  budgt: 10\n", "bad.txtpb");
  ASSERT_FALSE(spec.ok());
  EXPECT_TRUE(absl::IsInvalidArgument(spec.status()));
  const std::string msg(spec.status().message());
  EXPECT_NE(msg.find("bad.txtpb:3:3:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("budgt"), std::string::npos) << msg;
}

TEST(JobSpecTest, BadValueNamesLineAndColumn) {
  auto spec = ParseJobSpec("method: METHOD_NOPE\n", "bad.txtpb");
  ASSERT_FALSE(spec.ok());
  EXPECT_NE(std::string(spec.status().message()).find("bad.txtpb:1:9"), std::string::npos)
      << spec.status();
}

TEST(JobSpecTest, ValidationNamesTheField) {
  struct Case {
    const char* text;
    const char* field;
  } cases[] = {
      {"scenario: \"herding-c2\" budget: 5", "method"},
      {"method: METHOD_EVOCMY budget: 5", "scenario"},
      {"method: METHOD_EVOCMY scenario: \"herding-c9\" budget: 5", "scenario"},
      {"method: METHOD_EVOCMY scenario: \"herding-c2\"", "budget"},
      {"method: METHOD_EVOCMY scenario: \"herding-c2\" budget: 5 simulation { shepherds: 0 }",
       "simulation.shepherds"},
  };
  for (const Case& c : cases) {
    auto spec = ParseJobSpec(c.text, "job");
    ASSERT_FALSE(spec.ok()) << c.text;
    EXPECT_NE(std::string(spec.status().message()).find(c.field), std::string::npos)
        << c.text << " -> " << spec.status();
  }
}

TEST(JobSpecTest, EngineConfigTakesTheJobsFields) {
  proto::JobSpec spec;
  spec.set_method(proto::METHOD_EVOCMY);
  spec.set_scenario("aggregation-c1");
  spec.set_budget(2000);
  spec.set_seed(9);
  spec.mutable_engine()->mutable_evolution()->set_population(20);
  proto::EngineConfig c = EngineConfigForJob(spec);
  EXPECT_EQ(c.method(), proto::METHOD_EVOCMY);
  EXPECT_EQ(c.budget(), 2000);
  EXPECT_EQ(c.seed(), DeriveSeed(9, "engine", 0));
  ASSERT_EQ(c.instances_size(), 1);
  EXPECT_EQ(c.instances(0), "aggregation-c1");
  EXPECT_EQ(c.evolution().population(), 20);
}

TEST(JobSpecTest, MissingFileIsNamed) {
  auto spec = LoadJobSpecFile("/no/such/job.txtpb");
  ASSERT_FALSE(spec.ok());
  EXPECT_NE(std::string(spec.status().message()).find("/no/such/job.txtpb"), std::string::npos);
}

}  // namespace
}  // namespace shepherd::service

namespace shepherd::service {
namespace {

TEST(JobSpecTest, ShippedJobFilesAreValidForTheirEngines) {
  const char* source = std::getenv("SHEPHERD_SOURCE_DIR");
  const std::filesystem::path dir = std::filesystem::path(source ? source : ".") / "configs/jobs";
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".txtpb") continue;
    ++files;
    auto spec = LoadJobSpecFile(entry.path().string());
    ASSERT_TRUE(spec.ok()) << spec.status();
    auto engine = DefaultEngineFactory().create(EngineConfigForJob(*spec));
    EXPECT_TRUE(engine.ok()) << entry.path() << ": " << engine.status();
  }
  EXPECT_GE(files, 2);
}

}  // namespace
}  // namespace shepherd::service
