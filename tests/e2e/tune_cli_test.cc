// `shepherd tune` through the real binary with bench/synthetic_target: an irace scenario file
// gives exactly the run its flags give, flags override it, and what it cannot honour is one
// line naming the setting.
#include <fstream>
#include <set>
#include <sstream>

#include "gtest/gtest.h"
#include "process.h"

namespace shepherd::e2e {
namespace {

std::string Line(const std::string& output, const std::string& marker) {
  const std::size_t at = output.find(marker);
  if (at == std::string::npos) return "";
  return output.substr(at, output.find('\n', at) - at);
}

class TuneCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    target_ = BinaryDir() + "/bench/synthetic_target";
    // Built with the tests (bench/CMakeLists.txt, a dependency of this test): missing is a failure.
    ASSERT_TRUE(std::filesystem::exists(target_)) << target_ << " not built";
    dir_ = UniqueTempDir("tune");
    std::filesystem::create_directories(dir_ / "work");
    const std::string synthetic = SourceDir() + "/bench/synthetic/";
    std::filesystem::copy_file(synthetic + "sphere3.txt", dir_ / "parameters.txt");
    std::filesystem::copy_file(synthetic + "sphere3-instances.txt", dir_ / "instances.txt");
  }
  std::string WriteScenario(const std::string& extra) {
    const auto path = dir_ / "scenario.txt";
    std::ofstream(path) << "parameterFile = \"parameters.txt\"\n"
                        << "trainInstancesFile = \"instances.txt\"\n"
                        << "trainInstancesDir = \"\"\n"
                        << "targetRunner = \"" << target_ << "\"\n"
                        << "execDir = \"work\"\n"
                        << "maxExperiments = 300\n"
                        << "seed = 6\n"
                        << extra;
    return path.string();
  }
  std::string target_;
  std::filesystem::path dir_;
};

TEST_F(TuneCliTest, AScenarioFileRunsWhatItsFlagsRun) {
  const std::string scenario = WriteScenario("logFile = \"\"\n");
  CommandResult from_file = RunCli("tune --scenario " + scenario);
  ASSERT_EQ(from_file.exit_code, 0) << from_file.output;
  CommandResult from_flags =
      RunCli("tune --parameters " + (dir_ / "parameters.txt").string() + " --target-runner " +
             target_ + " --instances " + (dir_ / "instances.txt").string() +
             " --budget 300 --seed 6 --log ''");
  ASSERT_EQ(from_flags.exit_code, 0) << from_flags.output;
  const std::string controller = Line(from_file.output, "controller: ");
  EXPECT_FALSE(controller.empty()) << from_file.output;
  EXPECT_EQ(controller, Line(from_flags.output, "controller: "));
  EXPECT_EQ(Line(from_file.output, "runs used: "), Line(from_flags.output, "runs used: "));
  // A flag overrides the file: another seed, another budget.
  CommandResult overridden = RunCli("tune --scenario " + scenario + " --budget 200 --seed 7");
  ASSERT_EQ(overridden.exit_code, 0) << overridden.output;
  EXPECT_NE(Line(overridden.output, "runs used: ").find("of 200"), std::string::npos)
      << overridden.output;
}

TEST_F(TuneCliTest, WhatTheScenarioCannotHaveIsOneLine) {
  CommandResult capping = RunCli("tune --scenario " + WriteScenario("capping = 1\n"));
  EXPECT_NE(capping.exit_code, 0);
  EXPECT_EQ(std::count(capping.output.begin(), capping.output.end(), '\n'), 1) << capping.output;
  EXPECT_NE(capping.output.find("scenario.txt:8: 'capping' is not supported by shepherd tune"),
            std::string::npos)
      << capping.output;
  // No seed (irace's seed = NA): one is drawn and printed, and repeats the run.
  CommandResult no_seed = RunCli("tune --parameters " + (dir_ / "parameters.txt").string() +
                                 " --target-runner " + target_ + " --instances " +
                                 (dir_ / "instances.txt").string() + " --budget 300 --log ''");
  ASSERT_EQ(no_seed.exit_code, 0) << no_seed.output;
  const std::string seed = Line(no_seed.output, "--seed ");
  ASSERT_FALSE(seed.empty()) << no_seed.output;
  CommandResult again = RunCli("tune --parameters " + (dir_ / "parameters.txt").string() +
                               " --target-runner " + target_ + " --instances " +
                               (dir_ / "instances.txt").string() + " --budget 300 --log '' " +
                               seed.substr(0, seed.find(" repeats")));
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(Line(again.output, "controller: "), Line(no_seed.output, "controller: "));
}

int CountLines(const std::filesystem::path& path, const std::string& with = "") {
  std::ifstream in(path);
  int n = 0;
  for (std::string line; std::getline(in, line);) n += line.find(with) != std::string::npos;
  return n;
}

// Rows of the tune log (CSV) whose event is `event`; with `rank`, only those of that rank
// (the 11th column).
int CountRows(const std::filesystem::path& path, const std::string& event, const std::string& rank = "") {
  std::ifstream in(path);
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    if (!line.starts_with(event + ",")) continue;
    std::stringstream fields(line);
    std::string field;
    for (int i = 0; i < 11 && std::getline(fields, field, ',');) ++i;
    n += rank.empty() || field == rank;
  }
  return n;
}

// A test phase and a race log: the log holds every experiment, the budget counts every
// target-runner call of the race (irace's maxExperiments), the test runs are on top of it.
TEST_F(TuneCliTest, ATestPhaseAndARaceLogAccountForEveryTargetRunnerCall) {
  const auto wrapper = dir_ / "counting-runner";
  std::ofstream(wrapper) << "#!/bin/sh\necho \"$@\" >> " << (dir_ / "calls.txt").string()
                         << "\nexec " << target_ << " \"$@\"\n";
  std::filesystem::permissions(wrapper, std::filesystem::perms::owner_all);
  std::ofstream(dir_ / "test.txt") << "sphere3/100\nsphere3/101\nsphere3/102\n";
  const std::string scenario = WriteScenario(
      "digits = 4\nfirstTest = 5\neachTest = 1\ntestInstancesFile = \"test.txt\"\n"
      "testInstancesDir = \"\"\ntestNbElites = 2\nlogFile = \"race.Rdata\"\n");
  CommandResult run = RunCli("tune --scenario " + scenario + " --target-runner " + wrapper.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string used_line = Line(run.output, "# experimentsUsedSoFar: ");
  ASSERT_FALSE(used_line.empty()) << run.output;
  const int used = std::stoi(used_line.substr(used_line.find(':') + 2));
  EXPECT_GT(used, 200);
  EXPECT_LE(used, 300);
  EXPECT_NE(run.output.find("runs used: " + std::to_string(used) + " of 300"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("# Best configurations (first number is the configuration ID"), std::string::npos);
  EXPECT_NE(run.output.find("# Testing of elite configurations: 2"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("\n3t "), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("test runs: 6 "), std::string::npos) << run.output;
  // Every call is in the log: the race's experiments are the budget used, then the tests.
  // irace's .Rdata name relative to execDir, as CSV.
  const auto log = dir_ / "work" / "race.csv";
  ASSERT_TRUE(std::filesystem::exists(log)) << run.output;
  EXPECT_EQ(CountLines(dir_ / "calls.txt"), used + 6);
  EXPECT_EQ(CountRows(log, "experiment"), used);
  EXPECT_EQ(CountRows(log, "test"), 6);
  EXPECT_EQ(CountRows(log, "test_elite"), 2);
  EXPECT_GT(CountRows(log, "eliminated"), 0);
  const std::string iterations = Line(run.output, "# Iterations: ");
  ASSERT_FALSE(iterations.empty());
  EXPECT_EQ(CountRows(log, "elite", "1"), std::stoi(iterations.substr(14)));
  // The same run as JSON: numbers as numbers.
  CommandResult json = RunCli("tune --json --scenario " + scenario + " --target-runner " + target_ +
                              " 2>/dev/null");
  ASSERT_EQ(json.exit_code, 0) << json.output;
  EXPECT_NE(json.output.find("\"runs_used\":" + std::to_string(used) + ",\"budget\":300,\"seed\":6,\"test_runs\":6,"),
            std::string::npos)
      << json.output;
  EXPECT_NE(json.output.find("{\"elites\":[{\"configuration\":"), std::string::npos) << json.output;
}

// irace's forbiddenFile: no target-runner call of the run (every one recorded by a wrapper) has
// a forbidden configuration, where the same run without it has many; a bad expression is one
// line naming the file, line and what is wrong.
TEST_F(TuneCliTest, AForbiddenConfigurationIsNeverRun) {
  const auto wrapper = dir_ / "counting-runner";
  std::ofstream(wrapper) << "#!/bin/sh\necho \"$@\" >> " << (dir_ / "calls.txt").string()
                         << "\nexec " << target_ << " \"$@\"\n";
  std::filesystem::permissions(wrapper, std::filesystem::perms::owner_all);
  std::ofstream(dir_ / "forbidden.txt") << "# the quadrant where x and y are both positive\n"
                                        << "x > 0 & y > 0\nz < -2.5  # and a slab\n";
  // Calls whose switches fall in the forbidden set.
  auto forbidden_calls = [&] {
    std::ifstream in(dir_ / "calls.txt");
    int n = 0, calls = 0;
    for (std::string line; std::getline(in, line); ++calls) {
      auto value = [&](const std::string& name) {
        return std::stod(line.substr(line.find("--" + name + " ") + name.size() + 3));
      };
      n += (value("x") > 0 && value("y") > 0) || value("z") < -2.5;
    }
    std::filesystem::remove(dir_ / "calls.txt");
    return std::make_pair(n, calls);
  };
  CommandResult run = RunCli("tune --scenario " + WriteScenario("forbiddenFile = \"forbidden.txt\"\n") +
                             " --target-runner " + wrapper.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto [forbidden, calls] = forbidden_calls();
  EXPECT_GT(calls, 200);
  EXPECT_EQ(forbidden, 0);
  CommandResult plain = RunCli("tune --scenario " + WriteScenario("") + " --target-runner " + wrapper.string());
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  EXPECT_GT(forbidden_calls().first, 20) << "the rules do forbid what the run would try";  // 50

  std::ofstream(dir_ / "bad.txt") << "x > 0\nw > 1\n";
  CommandResult bad = RunCli("tune --scenario " + WriteScenario("") + " --forbidden " + (dir_ / "bad.txt").string());
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_EQ(bad.output, "shepherd: " + (dir_ / "bad.txt").string() + ":2: unknown parameter 'w' in 'w > 1'\n");
  std::ofstream(dir_ / "bad.txt") << "x > \n";
  bad = RunCli("tune --scenario " + WriteScenario("") + " --forbidden " + (dir_ / "bad.txt").string());
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_EQ(std::count(bad.output.begin(), bad.output.end(), '\n'), 1) << bad.output;
  EXPECT_NE(bad.output.find("bad.txt:1: "), std::string::npos) << bad.output;
}

// irace's own command line runs: its long and short flags with irace's meaning (the same run as
// shepherd's names), and the ids irace passes: "Nt" in the test phase, "testConfigN" under
// --check; --only-test runs a configurations file on the test instances; --version.
TEST_F(TuneCliTest, IracesFlagsAndIdsWorkAsInIrace) {
  const auto wrapper = dir_ / "counting-runner";
  std::ofstream(wrapper) << "#!/bin/sh\necho \"$@\" >> " << (dir_ / "calls.txt").string()
                         << "\nexec " << target_ << " \"$@\"\n";
  std::filesystem::permissions(wrapper, std::filesystem::perms::owner_all);
  std::ofstream(dir_ / "test.txt") << "sphere3/100\nsphere3/101\n";
  const std::string scenario = WriteScenario("testInstancesFile = \"test.txt\"\ntestInstancesDir = \"\"\n");
  const std::string exec = " --exec-dir " + (dir_ / "work").string();
  CommandResult irace_style = RunCli("tune -s " + scenario + " --max-experiments 250 -p " +
                                     (dir_ / "parameters.txt").string() + " -l irace-flags.Rdata" +
                                     " --target-runner " + wrapper.string() + " --test-num-elites 2" + exec);
  ASSERT_EQ(irace_style.exit_code, 0) << irace_style.output;
  CommandResult own_names = RunCli("tune --scenario " + scenario + " --budget 250 --parameters " +
                                   (dir_ / "parameters.txt").string() + " --log own.Rdata --test-elites 2" + exec);
  ASSERT_EQ(own_names.exit_code, 0) << own_names.output;
  EXPECT_EQ(Line(irace_style.output, "controller: "), Line(own_names.output, "controller: "));
  EXPECT_NE(irace_style.output.find("runs used: "), std::string::npos);
  EXPECT_NE(Line(irace_style.output, "runs used: ").find("of 250"), std::string::npos) << irace_style.output;
  // The log by default name given: relative to execDir, as CSV.
  EXPECT_TRUE(std::filesystem::exists(dir_ / "work" / "irace-flags.csv"));
  // The test phase's instance ids, as irace passes them.
  std::set<std::string> test_ids;
  {
    std::ifstream in(dir_ / "calls.txt");
    for (std::string line; std::getline(in, line);) {
      std::stringstream words(line);
      std::string id, instance_id;
      words >> id >> instance_id;
      if (instance_id.back() == 't') test_ids.insert(instance_id);
    }
  }
  EXPECT_EQ(test_ids, (std::set<std::string>{"1t", "2t"}));
  std::filesystem::remove(dir_ / "calls.txt");

  CommandResult check = RunCli("tune -s " + scenario + " --check --target-runner " + wrapper.string() + exec);
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_NE(check.output.find("Check successful."), std::string::npos) << check.output;
  EXPECT_EQ(ReadAll((dir_ / "calls.txt").string()).substr(0, 12), "testConfig1 ");
  std::ofstream(dir_ / "failing") << "#!/bin/sh\nexit 3\n";
  std::filesystem::permissions(dir_ / "failing", std::filesystem::perms::owner_all);
  CommandResult failed = RunCli("tune -s " + scenario + " -c --target-runner " + (dir_ / "failing").string() + exec);
  EXPECT_EQ(failed.exit_code, 1) << failed.output;
  EXPECT_NE(failed.output.find("Check unsuccessful."), std::string::npos) << failed.output;

  std::ofstream(dir_ / "configurations.txt") << "x y z\n1 2 3\n0 0 0\n";
  CommandResult only = RunCli("tune -s " + scenario + " --only-test " + (dir_ / "configurations.txt").string() + exec);
  ASSERT_EQ(only.exit_code, 0) << only.output;
  EXPECT_NE(only.output.find("# Testing of elite configurations: 2"), std::string::npos) << only.output;
  EXPECT_NE(only.output.find("\n2t "), std::string::npos) << only.output;
  EXPECT_EQ(only.output.find("# Best configurations"), std::string::npos) << "no race: " << only.output;

  CommandResult version = RunCli("tune --version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.output.find("irace 3.5"), std::string::npos) << version.output;
  CommandResult unknown = RunCli("tune -s " + scenario + " --no-such-flag 1");
  EXPECT_NE(unknown.exit_code, 0);
  EXPECT_EQ(std::count(unknown.output.begin(), unknown.output.end(), '\n'), 1) << unknown.output;
  CommandResult refused = RunCli("tune -s " + scenario + " --capping 1");
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.output.find("--capping: 'capping' is not supported"), std::string::npos) << refused.output;
}

// The project's own scenario file (digits = 4, irace's defaults) is read: what stops this run
// is the budget given on the command line, not a setting.
TEST_F(TuneCliTest, TheProjectsScenarioFileIsAccepted) {
  CommandResult run = RunCli("tune --scenario " + SourceDir() + "/configs/irace/scenario.txt --budget 10 --log-file ''");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("budget: 10 is too small for Iterated F-race"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace shepherd::e2e
