// `shepherd tune`'s log and recoveryFile through the real binary with bench/synthetic_target:
// a tune killed at random moments (SIGKILL: no chance to clean up) leaves a log of whole rows,
// and resumed from it with --recovery-file it ends with exactly the uninterrupted run's report
// and log; Ctrl-C prints the elites so far and exits 130.
#include <algorithm>
#include <chrono>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

#include "gtest/gtest.h"
#include "process.h"

namespace shepherd::e2e {
namespace {

namespace fs = std::filesystem;

// The rows of a log, sorted (with parallel target runners the rows of one race step come in
// any order; what they hold must not differ).
std::vector<std::string> SortedRows(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);) rows.push_back(line);
  std::sort(rows.begin(), rows.end());
  return rows;
}

class TuneRecoveryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string target = BinaryDir() + "/bench/synthetic_target";
    ASSERT_TRUE(fs::exists(target)) << target << " not built";
    dir_ = UniqueTempDir("tune-recovery");
    const std::string synthetic = SourceDir() + "/bench/synthetic/";
    fs::copy_file(synthetic + "sphere3.txt", dir_ / "parameters.txt");
    fs::copy_file(synthetic + "sphere3-instances.txt", dir_ / "instances.txt");
    std::ofstream(dir_ / "test.txt") << "sphere3/100\nsphere3/101\nsphere3/102\n";
    // A runner a little slower than the synthetic target alone, so that a kill lands anywhere.
    std::ofstream(dir_ / "runner") << "#!/bin/sh\nsleep 0.005\nexec " << target << " \"$@\"\n";
    fs::permissions(dir_ / "runner", fs::perms::owner_all);
    std::ofstream(dir_ / "scenario.txt")
        << "parameterFile = \"parameters.txt\"\ntrainInstancesFile = \"instances.txt\"\n"
        << "trainInstancesDir = \"\"\ntestInstancesFile = \"test.txt\"\ntestInstancesDir = \"\"\n"
        << "testNbElites = 2\ntargetRunner = \"./runner\"\nexecDir = \"" << dir_.string() << "\"\n"
        << "maxExperiments = 300\nseed = 6\nparallel = 2\n";
    scenario_ = (dir_ / "scenario.txt").string();
  }
  // `shepherd tune -s scenario ARGS`: its standard output alone.
  CommandResult Tune(const std::string& args) {
    return RunCli("tune -s " + scenario_ + " " + args + " 2>/dev/null");
  }
  std::unique_ptr<Process> Start(const std::string& log, const std::string& extra = "") {
    std::vector<std::string> args = {CliBinary(), "tune", "-s", scenario_, "--log-file", log};
    if (!extra.empty()) {
      args.push_back("--recovery-file");
      args.push_back(extra);
    }
    return std::make_unique<Process>(args, (dir_ / (log + ".out")).string());
  }
  fs::path dir_;
  std::string scenario_;
};

TEST_F(TuneRecoveryTest, AKilledRunResumedFromItsLogEndsAsTheUninterruptedOne) {
  const CommandResult full = Tune("--log-file full.csv");
  ASSERT_EQ(full.exit_code, 0) << full.output;
  ASSERT_NE(full.output.find("# Testing of elite configurations: 2"), std::string::npos) << full.output;
  const std::vector<std::string> full_rows = SortedRows(dir_ / "full.csv");
  const double seconds = full.seconds;

  std::random_device device;
  const unsigned seed = device();
  SCOPED_TRACE("kill times drawn with seed " + std::to_string(seed));
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> when(0.0, seconds * 1.1);
  for (int k = 0; k < 5; ++k) {
    const std::string log = "killed" + std::to_string(k) + ".csv";
    const double delay = when(random);
    SCOPED_TRACE("run " + std::to_string(k) + " killed after " + std::to_string(delay) + " s");
    {
      auto tune = Start(log);
      std::this_thread::sleep_for(std::chrono::duration<double>(delay));
      tune->Kill(SIGKILL);
      tune->Wait();
    }
    if (!fs::exists(dir_ / log)) continue;  // killed before it opened its log
    // Whole rows only.
    const std::string text = ReadAll((dir_ / log).string());
    EXPECT_TRUE(text.empty() || text.back() == '\n') << "a cut row at the end of " << log;
    std::string from = log;
    if (k == 4) {
      // A resumed run killed again: its own log resumes the run as well.
      const std::string again = "again.csv";
      auto tune = Start(again, (dir_ / log).string());
      std::this_thread::sleep_for(std::chrono::duration<double>(when(random) / 2));
      tune->Kill(SIGKILL);
      tune->Wait();
      if (fs::exists(dir_ / again) && ReadAll((dir_ / again).string()).find("\nrun,") != std::string::npos) {
        from = again;
      }
    }
    const CommandResult resumed = Tune("--recovery-file " + (dir_ / from).string() + " --log-file resumed.csv");
    ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
    EXPECT_EQ(resumed.output, full.output);
    EXPECT_EQ(SortedRows(dir_ / "resumed.csv"), full_rows);
  }
  // The recovery file and the log must differ (irace's rule), and a log of another run is refused.
  const CommandResult same = RunCli("tune -s " + scenario_ + " --recovery-file " + (dir_ / "full.csv").string() +
                                    " --log-file full.csv");
  EXPECT_EQ(same.exit_code, 1);
  EXPECT_NE(same.output.find("log file and recovery file should be different"), std::string::npos) << same.output;
  std::ofstream(dir_ / "other.txt") << "sphere3/50\nsphere3/51\nsphere3/52\n";
  const CommandResult other = RunCli("tune -s " + scenario_ + " --recovery-file " + (dir_ / "full.csv").string() +
                                     " --log-file other.csv --instances " + (dir_ / "other.txt").string());
  EXPECT_EQ(other.exit_code, 1) << other.output;
  EXPECT_NE(other.output.find("not the run of this scenario"), std::string::npos) << other.output;
}

TEST_F(TuneRecoveryTest, CtrlCPrintsTheElitesSoFarAndExits130) {
  const CommandResult full = Tune("--log-file full.csv");
  ASSERT_EQ(full.exit_code, 0) << full.output;
  auto tune = Start("stopped.csv");
  // Wait for the first race's elites, then interrupt.
  const fs::path log = dir_ / "stopped.csv";
  for (int i = 0; i < 3000 && ReadAll(log.string()).find("\nelite,1,") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  tune->Kill(SIGINT);
  EXPECT_EQ(tune->Wait(), 130);
  const std::string output = ReadAll((dir_ / "stopped.csv.out").string());
  EXPECT_NE(output.find("# Best configurations as commandlines"), std::string::npos) << output;
  EXPECT_NE(output.find("tune: interrupted; the elites so far are above"), std::string::npos) << output;
  // The first race's best is printed as the best so far.
  EXPECT_NE(output.find("Best-so-far configuration: "), std::string::npos) << output;
  const std::string text = ReadAll(log.string());
  EXPECT_EQ(text.back(), '\n');
  const CommandResult resumed = Tune("--recovery-file " + log.string() + " --log-file resumed.csv");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(resumed.output, full.output);
}

}  // namespace
}  // namespace shepherd::e2e
