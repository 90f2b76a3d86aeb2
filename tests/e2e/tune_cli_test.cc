// `shepherd tune` through the real binary with bench/synthetic_target: an irace scenario file
// gives exactly the run its flags give, flags override it, and what it cannot honour is one
// line naming the setting.
#include <fstream>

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
    dir_ = std::filesystem::temp_directory_path() /
           ("shepherd-tune-" + std::to_string(getpid()) + "-" +
            std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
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
             " --budget 300 --seed 6");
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
  CommandResult no_seed = RunCli("tune --parameters " + (dir_ / "parameters.txt").string() +
                                 " --target-runner " + target_ + " --instances " +
                                 (dir_ / "instances.txt").string() + " --budget 300");
  EXPECT_NE(no_seed.exit_code, 0);
  EXPECT_NE(no_seed.output.find("--seed: required"), std::string::npos) << no_seed.output;
}

}  // namespace
}  // namespace shepherd::e2e
