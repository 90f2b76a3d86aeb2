// `shepherd tune` and the real irace 3.5 on the same scenario file (bench/synthetic_target, a
// test phase): both count every target-runner call of the race in maxExperiments and report
// that count (irace's "# experimentsUsedSoFar"), and both run the test phase on top of it.
// Needs irace (label "irace"; scripts/install-deps.sh --with-extras).
#include <cstdlib>
#include <fstream>
#include <regex>

#include "gtest/gtest.h"
#include "process.h"

namespace shepherd::e2e {
namespace {

namespace fs = std::filesystem;

int CountLines(const fs::path& path) {
  std::ifstream in(path);
  int n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

// The last "# experimentsUsedSoFar: N" of a run's output; -1 if none.
int ExperimentsUsed(const std::string& output) {
  static const std::regex re("# experimentsUsedSoFar: ([0-9]+)");
  int used = -1;
  for (std::sregex_iterator it(output.begin(), output.end(), re), end; it != end; ++it) {
    used = std::stoi((*it)[1]);
  }
  return used;
}

// `command` through the shell, stdout and stderr captured.
CommandResult Shell(const std::string& command) {
  CommandResult r;
  SpawnOptions options;
  options.argv = {"/bin/sh", "-c", command};
  options.stderr_to_stdout = true;
  auto run = RunCapturingStdout(options);
  if (!run.ok()) return r;
  r.output = run->out;
  r.exit_code = run->exit.code;
  return r;
}

TEST(TuneIraceTest, BudgetUseIsCountedAsIraceCountsIt) {
  const char* irace = std::getenv("SHEPHERD_IRACE");
  ASSERT_NE(irace, nullptr) << "irace not found at configure time (scripts/install-deps.sh --with-extras)";
  const fs::path dir = UniqueTempDir("tune-irace");
  fs::create_directories(dir / "work");
  const std::string synthetic = SourceDir() + "/bench/synthetic/";
  fs::copy_file(synthetic + "sphere3.txt", dir / "parameters.txt");
  fs::copy_file(synthetic + "sphere3-instances.txt", dir / "instances.txt");
  std::ofstream(dir / "test.txt") << "sphere3/100\nsphere3/101\nsphere3/102\nsphere3/103\n";
  std::ofstream(dir / "runner") << "#!/bin/sh\necho \"$@\" >> ../calls.txt\nexec " << BinaryDir()
                                << "/bench/synthetic_target \"$@\"\n";
  fs::permissions(dir / "runner", fs::perms::owner_all);
  const int budget = 300, test_runs = 2 * 4;
  std::ofstream(dir / "scenario.txt")
      << "parameterFile = \"parameters.txt\"\ntrainInstancesFile = \"instances.txt\"\n"
      << "trainInstancesDir = \"\"\ntestInstancesFile = \"test.txt\"\ntestInstancesDir = \"\"\n"
      << "testNbElites = 2\ntargetRunner = \"./runner\"\nexecDir = \"work\"\n"
      << "maxExperiments = " << budget << "\nseed = 6\ndigits = 4\nfirstTest = 5\neachTest = 1\n"
      << "logFile = \"irace.Rdata\"\n";  // irace tests only with a log; ours: work/irace.csv
  const std::string scenario = (dir / "scenario.txt").string();

  CommandResult ours = RunCli("tune --scenario " + scenario);
  ASSERT_EQ(ours.exit_code, 0) << ours.output;
  const int our_used = ExperimentsUsed(ours.output);
  const int our_calls = CountLines(dir / "calls.txt");
  fs::remove(dir / "calls.txt");

  CommandResult theirs = Shell(std::string(irace) + " --scenario " + scenario);
  ASSERT_EQ(theirs.exit_code, 0) << theirs.output;
  const int irace_used = ExperimentsUsed(theirs.output);
  const int irace_calls = CountLines(dir / "calls.txt");

  // The same accounting: the race's calls are the experiments reported, within the budget,
  // and the test phase (testNbElites x test instances) comes on top of them.
  EXPECT_EQ(irace_calls, irace_used + test_runs) << theirs.output;
  EXPECT_EQ(our_calls, our_used + test_runs) << ours.output;
  EXPECT_LE(irace_used, budget);
  EXPECT_LE(our_used, budget);
  // Both stop when the budget left cannot pay for another iteration: most of it is used.
  EXPECT_GE(irace_used, budget * 85 / 100);
  EXPECT_GE(our_used, budget * 85 / 100) << ours.output;
  // The same final report's headings.
  for (const std::string heading :
       {"# Best configurations (first number is the configuration ID; listed from best to worst "
        "according to the sum of ranks):",
        "# Best configurations as commandlines (first number is the configuration ID; same order as above):",
        "# Testing of elite configurations: 2", "Best-so-far configuration: "}) {
    EXPECT_NE(theirs.output.find(heading), std::string::npos) << heading;
    EXPECT_NE(ours.output.find(heading), std::string::npos) << heading;
  }
  // Our log (irace's logFile relative to execDir, as CSV) loads in R in one call, and the
  // shipped script draws irace's two most used plots from it (R comes with irace).
  const fs::path log = dir / "work" / "irace.csv";
  ASSERT_TRUE(fs::exists(log)) << ours.output;
  CommandResult plots = Shell("Rscript " + SourceDir() + "/configs/irace/plot-tune-log.R " +
                              log.string() + " " + (dir / "plots.pdf").string());
  EXPECT_EQ(plots.exit_code, 0) << plots.output;
  EXPECT_GT(fs::file_size(dir / "plots.pdf"), 1000u) << plots.output;
  CommandResult rows = Shell("Rscript -e 'log <- read.csv(\"" + log.string() +
                             "\"); cat(sum(log$event == \"experiment\"), sum(log$event == \"test\"))'");
  EXPECT_EQ(rows.output, std::to_string(our_used) + " " + std::to_string(test_runs)) << rows.output;
  std::printf("budget %d: shepherd tune used %d, irace %d\n", budget, our_used, irace_used);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace shepherd::e2e
