#include "shepherd/job/job_spec.h"

#include <cstdlib>
#include <filesystem>
#include <string>

#include "gtest/gtest.h"
#include "shepherd/common/start_disc.h"

namespace shepherd {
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
      {"method: METHOD_EVOCMY engine { instances: \"nope-c7\" } budget: 5",
       "engine.instances[0]"},
      {"method: METHOD_EVOCMY scenario: \"herding-c2\" engine { method: METHOD_PISTACCHIO }"
       " budget: 5",
       "engine.method"},
      // The settings' bounds are covered once, in simulation_settings_test.cc: here only that
      // a job uses that validator, with one line naming the field.
      {"method: METHOD_EVOCMY scenario: \"herding-c2\" budget: 5"
       " simulation { physics_substeps: 1000 }",
       "job: simulation.physics_substeps must be in [1, 100], got 1000"},
  };
  for (const Case& c : cases) {
    auto spec = ParseJobSpec(c.text, "job");
    ASSERT_FALSE(spec.ok()) << c.text;
    EXPECT_NE(std::string(spec.status().message()).find(c.field), std::string::npos)
        << c.text << " -> " << spec.status();
  }
}

TEST(JobSpecTest, TheBudgetIsTheEnginesRule) {
  // The budget rule is the engine's (engine::CheckBudget, through engine::ValidateJob): the job
  // file's rules leave it alone.
  auto spec = ParseJobSpec("method: METHOD_PISTACCHIO scenario: \"herding-c2\" budget: 1000000001",
                           "job");
  ASSERT_TRUE(spec.ok()) << spec.status();
  EXPECT_EQ(spec->budget(), 1000000001);
}

TEST(JobSpecTest, TargetRunnerJobsKeepTheirInstanceLines) {
  proto::JobSpec spec;
  spec.set_method(proto::METHOD_IRACE);
  spec.set_budget(100);
  spec.mutable_engine()->add_instances("instances/a.txt --size 3");
  spec.mutable_engine()->add_instances("\xe9t\xe9");  // Latin-1, as an irace user's file may be
  EXPECT_TRUE(ValidateJobSpec(spec, EvaluatedBy::kTargetRunner).ok());
  // The same job for the simulator: its instances must be scenarios, its texts UTF-8.
  const absl::Status simulated = ValidateJobSpec(spec);
  EXPECT_NE(simulated.message().find("engine.instances[1]: not valid UTF-8"), std::string_view::npos)
      << simulated;
  spec.mutable_engine()->mutable_instances()->RemoveLast();
  EXPECT_NE(ValidateJobSpec(spec).message().find("engine.instances[0]"), std::string_view::npos);
  // The job's own rules still hold.
  spec.mutable_engine()->set_method(proto::METHOD_EVOCMY);
  EXPECT_NE(ValidateJobSpec(spec, EvaluatedBy::kTargetRunner).message().find("engine.method"),
            std::string_view::npos);
}

TEST(JobSpecTest, SettingsTheSimulatorAcceptsAreAccepted) {
  // position_iterations: 0 skips Box2D's position correction; the simulator runs it.
  auto spec = ParseJobSpec("method: METHOD_EVOCMY scenario: \"herding-c2\" budget: 5"
                           " simulation { position_iterations: 0 }",
                           "job");
  EXPECT_TRUE(spec.ok()) << spec.status();
}

// 1 000 robots pass every setting's maximum, yet cannot be placed: refused at submit.
TEST(JobSpecTest, RobotsThatDoNotFitTheStartDiscAreRefused) {
  auto job = [](const std::string& scenario, int sheep, const std::string& more = "") {
    return ParseJobSpec("method: METHOD_EVOCMY scenario: \"" + scenario + "\" budget: 5" +
                            " simulation { shepherds: 5 sheep: " + std::to_string(sheep) + " }" + more,
                        "job");
  };
  auto many = job("herding-c2", 995);
  ASSERT_FALSE(many.ok());
  EXPECT_EQ(many.status().message(),
            "job: simulation: shepherds + sheep: 1000 robots do not fit the start disc of radius "
            "0.25 m (at most 23) of herding-c2");
  EXPECT_TRUE(job("herding-c2", 18).ok());   // 23 robots
  EXPECT_FALSE(job("herding-c2", 19).ok());  // 24
  EXPECT_TRUE(job("aggregation-c1", 194).ok());  // the larger disc: 199
  EXPECT_FALSE(job("aggregation-c1", 195).ok());
  // Every instance's scenario counts, not only the job's.
  auto instance = job("aggregation-c1", 100, " engine { instances: \"aggregation-c2\" instances: \"dispersion-c3\" }");
  ASSERT_FALSE(instance.ok());
  EXPECT_NE(instance.status().message().find("of dispersion-c3"), std::string::npos) << instance.status();
  EXPECT_EQ(MaxRobotsInStartDisc(0.25), 23);
  EXPECT_EQ(MaxRobotsInStartDisc(0.0), 0);
  EXPECT_TRUE(CheckRobotsFitStartDisc(15, StartDiscRadius(Mission::kHerding)).ok());  // SPEC's swarm
}

TEST(JobSpecTest, MissingFileIsNamed) {
  auto spec = LoadJobSpecFile("/no/such/job.txtpb");
  ASSERT_FALSE(spec.ok());
  EXPECT_NE(std::string(spec.status().message()).find("/no/such/job.txtpb"), std::string::npos);
}

}  // namespace
}  // namespace shepherd

namespace shepherd {
namespace {

// A bad byte in a text field is a job rule, refused naming the field.
TEST(JobSpecUtf8Test, TextFieldsMustBeUtf8) {
  proto::JobSpec spec;
  spec.set_name("ok \xc3\xa9");
  spec.set_method(proto::METHOD_EVOCMY);
  spec.set_scenario("herding-c2");
  spec.set_budget(10);
  EXPECT_TRUE(ValidateJobSpec(spec).ok());
  spec.set_name("bad\xff");
  EXPECT_EQ(std::string(ValidateJobSpec(spec).message()), "name: not valid UTF-8 (byte 4)");
  spec.set_name("ok");
  spec.mutable_engine()->add_instances("herding-c2");
  spec.mutable_engine()->add_instances("x\xc0\xaf");
  EXPECT_EQ(std::string(ValidateJobSpec(spec).message()),
            "engine.instances[1]: not valid UTF-8 (byte 2)");
}

TEST(JobSpecUtf8Test, JobFilesAreReadUpToTheCap) {
  auto zero = LoadJobSpecFile("/dev/zero");
  ASSERT_FALSE(zero.ok());
  EXPECT_NE(std::string(zero.status().message()).find("cap of 1 MiB"), std::string::npos)
      << zero.status();
}

}  // namespace
}  // namespace shepherd
