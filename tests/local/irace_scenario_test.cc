// irace scenario files for `shepherd tune --scenario`: what is read, how paths resolve, what is
// refused; and the target runner's working folder (execDir).
#include "shepherd/local/irace_scenario.h"

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "shepherd/local/local_runner.h"
#include "testing/temp_dir.h"

namespace shepherd::local {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::shepherd::test_support::UniqueTempDir;

fs::path TempDir(const std::string& name) { return UniqueTempDir("scenario-" + name); }

std::string SourceDir() {
  const char* dir = std::getenv("SHEPHERD_SOURCE_DIR");  // set by ctest (cmake/ShepherdTargets.cmake)
  return dir ? dir : ".";
}

void Write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

TEST(IraceScenarioTest, ReadsSettingsAndResolvesPathsAgainstTheFile) {
  const fs::path dir = TempDir("read");
  Write(dir / "tuning" / "scenario.txt",
        "## irace scenario\n"
        "parameterFile = \"./parameters.txt\"\n"
        "trainInstancesFile <- 'lists/train.txt'   # a comment\n"
        "trainInstancesDir = \"\"\n"
        "targetRunner = \"/opt/bin/run # not a comment\"\n"
        "execDir = \"../exec\"\n"
        "maxExperiments = 5000\n"
        "seed = 123L\n"
        "parallel = 4\n"
        "logFile = \"\"\n"
        "debugLevel = 0\n"
        ".myOwn = 7\n");
  auto s = ReadIraceScenario((dir / "tuning" / "scenario.txt").string());
  ASSERT_TRUE(s.ok()) << s.status();
  EXPECT_EQ(s->parameter_file, (dir / "tuning" / "parameters.txt").string());
  EXPECT_EQ(s->train_instances_file, (dir / "tuning" / "lists" / "train.txt").string());
  EXPECT_EQ(s->train_instances_dir, "");
  EXPECT_EQ(s->target_runner, "/opt/bin/run # not a comment");
  EXPECT_EQ(s->exec_dir, (dir / "exec").string());
  EXPECT_EQ(s->max_experiments, 5000);
  EXPECT_EQ(s->seed, 123u);
  EXPECT_EQ(s->parallel, 4);
}

TEST(IraceScenarioTest, UnsetSettingsKeepIracesDefaults) {
  const fs::path dir = TempDir("defaults");
  Write(dir / "scenario.txt", "maxExperiments = 300\n");
  auto s = ReadIraceScenario((dir / "scenario.txt").string());
  ASSERT_TRUE(s.ok()) << s.status();
  EXPECT_EQ(s->parameter_file, "./parameters.txt");
  EXPECT_EQ(s->train_instances_dir, "./Instances");
  EXPECT_EQ(s->target_runner, "./target-runner");
  EXPECT_FALSE(s->seed.has_value());
  EXPECT_FALSE(s->parallel.has_value());
}

TEST(IraceScenarioTest, SettingsThatWouldChangeTheAlgorithmAreRefusedByName) {
  const fs::path dir = TempDir("refused");
  const std::string path = (dir / "scenario.txt").string();
  Write(path, "maxExperiments = 300\n\ncapping = 1\n");
  auto capping = ReadIraceScenario(path);
  ASSERT_FALSE(capping.ok());
  EXPECT_THAT(std::string(capping.status().message()),
              HasSubstr(path + ":3: 'capping' is not supported by shepherd tune"));
  Write(path, "maxExperiments = \"lots\"\n");
  auto lots = ReadIraceScenario(path);
  ASSERT_FALSE(lots.ok());
  EXPECT_THAT(std::string(lots.status().message()),
              HasSubstr(path + ":1: maxExperiments: must be a positive integer"));
  Write(path, "parameterFile = parameters.txt\n");
  auto unquoted = ReadIraceScenario(path);
  ASSERT_FALSE(unquoted.ok());
  EXPECT_THAT(std::string(unquoted.status().message()), HasSubstr(":1: parameterFile: cannot read"));
  Write(path, "just some words\n");
  EXPECT_THAT(std::string(ReadIraceScenario(path).status().message()), HasSubstr(":1: not a setting"));
  EXPECT_THAT(std::string(ReadIraceScenario((dir / "none.txt").string()).status().message()),
              HasSubstr("no such file"));
}

TEST(IraceScenarioTest, EveryIraceSettingIsAcceptedAtItsDefault) {
  const fs::path dir = TempDir("all-defaults");
  const std::string path = (dir / "scenario.txt").string();
  // irace 3.5's defaultScenario() values, written as users write them.
  Write(path,
        "digits = 4\nfirstTest = 5\neachTest = 1\ntestNbElites = 1\ntestIterationElites = 0\n"
        "mu = 5\nconfidence = 0.95\nminNbSurvival = 0\nnbIterations = 0\n"
        "elitistNewInstances = 1\nelitist = 1\nelitistLimit = 2\nsoftRestart = TRUE\n"
        "softRestartThreshold = \"\"\ncapping = FALSE\ncappingType = \"median\"\n"
        "boundType = \"candidate\"\nboundMax = 0\nboundDigits = 0\nboundPar = 1\n"
        "boundAsTimeout = 1\npostselection = 0\ndeterministic = 0\nmaxTime = 0\n"
        "budgetEstimation = 0.02\nminMeasurableTime = 0.01\nsampleInstances = 1\n"
        "configurationsFile = \"\"\nforbiddenFile = \"\"\nrecoveryFile = \"\"\n"
        "targetRunnerRetries = 0\ntargetRunnerLauncher = \"\"\n"
        "targetRunnerLauncherArgs = \"{targetRunner} {targetRunnerArgs}\"\ntargetEvaluator = \"\"\n"
        "loadBalancing = 1\nmpi = 0\nbatchmode = 0\nquiet = 0\ndebugLevel = 2\naclib = 0\n"
        "nbExperimentsPerIteration = 0\nnbConfigurations = 0\nlogFile = \"./irace.Rdata\"\n"
        "testInstancesFile = \"test.txt\"\ntestInstancesDir = \"\"\n");
  auto s = ReadIraceScenario(path);
  ASSERT_TRUE(s.ok()) << s.status();
  EXPECT_EQ(s->digits, 4);
  EXPECT_EQ(s->first_test, 5);
  EXPECT_EQ(s->each_test, 1);
  EXPECT_EQ(s->confidence, 0.95);
  // irace's logFile is relative to execDir, not to the scenario file; written as CSV.
  EXPECT_EQ(s->log_file, "./irace.Rdata");
  EXPECT_EQ(IraceLogPath(*s), (fs::current_path() / "irace.csv").string());
  EXPECT_EQ(s->test_instances_file, (dir / "test.txt").string());
  // The project's own scenario file.
  auto project = ReadIraceScenario(SourceDir() + "/configs/irace/scenario.txt");
  ASSERT_TRUE(project.ok()) << project.status();
  EXPECT_EQ(project->digits, 4);
}

TEST(IraceScenarioTest, NonDefaultsThatChangeTheAlgorithmAreRefusedNamingIracesDefault) {
  const fs::path dir = TempDir("non-default");
  const std::string path = (dir / "scenario.txt").string();
  for (const std::string line : {"elitist = 0", "maxTime = 3600", "capping = TRUE",
                                  "testIterationElites = 1", "targetEvaluator = \"./eval\""}) {
    Write(path, line + "\n");
    auto s = ReadIraceScenario(path);
    ASSERT_FALSE(s.ok()) << line;
    const std::string name = line.substr(0, line.find(' '));
    EXPECT_THAT(std::string(s.status().message()),
                HasSubstr(path + ":1: '" + name + "' is not supported by shepherd tune, which runs "
                          "irace 3.5's algorithm with " + name + " = "))
        << line;
  }
  Write(path, "eachTest = 2\nfirstTest = 6\ndigits = 6\nmu = 8\nconfidence = 0.99\n");
  auto read = ReadIraceScenario(path);
  ASSERT_TRUE(read.ok()) << read.status();
  EXPECT_EQ(read->each_test, 2);
  EXPECT_EQ(read->first_test, 6);
  EXPECT_EQ(read->digits, 6);
  EXPECT_EQ(read->mu, 8);
  EXPECT_EQ(read->confidence, 0.99);
  Write(path, "confidence = 1.5\n");
  EXPECT_THAT(std::string(ReadIraceScenario(path).status().message()),
              HasSubstr(":1: confidence: must be a number in (0, 1)"));
  Write(path, "noSuchSetting = 1\n");
  EXPECT_THAT(std::string(ReadIraceScenario(path).status().message()),
              HasSubstr(":1: 'noSuchSetting' is not an irace 3.5 scenario setting"));
}

TEST(IraceScenarioTest, TheEngineAndRunnerOptionsBeyondTheDefaultsAreRead) {
  const fs::path dir = TempDir("options");
  const std::string path = (dir / "scenario.txt").string();
  Write(path, "deterministic = TRUE\nsoftRestart = 0\nsoftRestartThreshold = 0.01\n"
              "elitistLimit = 0\nnbConfigurations = 20\ntargetRunnerRetries = 3\n"
              "sampleInstances = FALSE\nrecoveryFile = \"old.csv\"\nexecDir = \"run\"\n"
              "logFile = \"log.Rdata\"\n");
  auto s = ReadIraceScenario(path);
  ASSERT_TRUE(s.ok()) << s.status();
  EXPECT_TRUE(s->deterministic);
  EXPECT_FALSE(s->soft_restart);
  EXPECT_EQ(s->soft_restart_threshold, 0.01);
  EXPECT_EQ(s->elitist_limit, 0);
  EXPECT_EQ(s->nb_configurations, 20);
  EXPECT_EQ(s->target_runner_retries, 3);
  EXPECT_FALSE(s->sample_instances);
  EXPECT_EQ(s->recovery_file, (dir / "old.csv").string());
  EXPECT_EQ(IraceLogPath(*s), (dir / "run" / "log.csv").string());
  for (const std::string line : {"deterministic = 2", "softRestart = \"yes\"",
                                  "softRestartThreshold = 1.5", "elitistLimit = -1"}) {
    Write(path, line + "\n");
    EXPECT_FALSE(ReadIraceScenario(path).ok()) << line;
  }
}

TEST(IraceScenarioTest, CommandLineFlagsHaveTheScenarioFilesMeaning) {
  IraceScenario s;
  ASSERT_TRUE(SetIraceSetting("maxExperiments", "1100", &s).ok());
  EXPECT_EQ(s.max_experiments, 1100);
  ASSERT_TRUE(SetIraceSetting("parameterFile", "p.txt", &s).ok());
  // A path on the command line is relative to the current folder, not to any scenario file.
  EXPECT_EQ(s.parameter_file, (fs::current_path() / "p.txt").string());
  ASSERT_TRUE(SetIraceSetting("deterministic", "1", &s).ok());
  EXPECT_TRUE(s.deterministic);
  ASSERT_TRUE(SetIraceSetting("debugLevel", "3", &s).ok());  // no effect, accepted
  ASSERT_TRUE(SetIraceSetting("cappingType", "median", &s).ok());  // irace's default
  EXPECT_THAT(std::string(SetIraceSetting("maxExperiments", "lots", &s).message()),
              HasSubstr("--max-experiments: maxExperiments: cannot read the value 'lots'"));
  EXPECT_THAT(std::string(SetIraceSetting("maxExperiments", "-5", &s).message()),
              HasSubstr("--max-experiments: maxExperiments: must be a positive integer"));
  const absl::Status refused = SetIraceSetting("capping", "1", &s);
  EXPECT_THAT(std::string(refused.message()), HasSubstr("--capping: 'capping' is not supported"));
  EXPECT_THAT(std::string(SetIraceSetting("elitist", "0", &s).message()), HasSubstr("--elitist: 'elitist'"));
}

TEST(IraceScenarioTest, TestInstancesComeFromTheirOwnSettings) {
  const fs::path dir = TempDir("test-instances");
  Write(dir / "train.txt", "a\n");
  Write(dir / "test.txt", "# tests\nt1\n\nt2\n");
  Write(dir / "scenario.txt", "trainInstancesFile = \"train.txt\"\ntrainInstancesDir = \"\"\n");
  auto none = ReadIraceScenario((dir / "scenario.txt").string());
  ASSERT_TRUE(none.ok()) << none.status();
  auto no_tests = ReadIraceTestInstances(*none);
  ASSERT_TRUE(no_tests.ok());
  EXPECT_TRUE(no_tests->empty());
  Write(dir / "scenario.txt", "testInstancesFile = \"test.txt\"\ntestInstancesDir = \"/d\"\n");
  auto s = ReadIraceScenario((dir / "scenario.txt").string());
  ASSERT_TRUE(s.ok()) << s.status();
  auto tests = ReadIraceTestInstances(*s);
  ASSERT_TRUE(tests.ok()) << tests.status();
  EXPECT_EQ(*tests, (std::vector<std::string>{"/d/t1", "/d/t2"}));
}

TEST(IraceScenarioTest, InstancesComeFromTheFileOrTheFolder) {
  const fs::path dir = TempDir("instances");
  Write(dir / "train.txt", "# instances\n  a.tsp\n\nb.tsp # the second\n   \n");
  IraceScenario s;
  s.train_instances_file = (dir / "train.txt").string();
  s.train_instances_dir = "";
  auto plain = ReadIraceInstances(s);
  ASSERT_TRUE(plain.ok()) << plain.status();
  EXPECT_EQ(*plain, (std::vector<std::string>{"a.tsp", "b.tsp "}));  // irace keeps trailing blanks
  s.train_instances_dir = "/data";
  EXPECT_EQ(*ReadIraceInstances(s), (std::vector<std::string>{"/data/a.tsp", "/data/b.tsp "}));
  // Without a file: every file under the folder, sorted.
  Write(dir / "set" / "z.txt", "");
  Write(dir / "set" / "sub" / "m.txt", "");
  Write(dir / "set" / "a.txt", "");
  s.train_instances_file = "";
  s.train_instances_dir = (dir / "set").string();
  auto listed = ReadIraceInstances(s);
  ASSERT_TRUE(listed.ok()) << listed.status();
  EXPECT_EQ(*listed, (std::vector<std::string>{(dir / "set" / "a.txt").string(),
                                               (dir / "set" / "sub" / "m.txt").string(),
                                               (dir / "set" / "z.txt").string()}));
  Write(dir / "empty.txt", "# nothing\n");
  s.train_instances_file = (dir / "empty.txt").string();
  EXPECT_THAT(std::string(ReadIraceInstances(s).status().message()), HasSubstr("no instance"));
}

TEST(IraceScenarioTest, TheTargetRunnerRunsInTheExecFolder) {
  const fs::path dir = TempDir("exec");
  const fs::path runner = dir / "runner.sh";
  Write(runner, "#!/bin/sh\npwd > where.txt\necho 2.5\n");
  fs::permissions(runner, fs::perms::owner_all);
  fs::create_directories(dir / "exec");
  engine::EvaluationTask task;
  task.candidate = 1;
  task.instance = "i";
  task.controller = "--x 1";
  auto result = TargetRunnerEvaluator(runner.string(), (dir / "exec").string())(task);
  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_EQ(result->cost, 2.5);
  std::ifstream where(dir / "exec" / "where.txt");
  std::string line;
  std::getline(where, line);
  EXPECT_EQ(fs::canonical(line), fs::canonical(dir / "exec"));
}

}  // namespace
}  // namespace shepherd::local
