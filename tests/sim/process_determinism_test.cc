// Determinism across processes: `shepherd simulate` run twice gives the same score and the
// same trace byte for byte; another seed gives another trace.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include "gtest/gtest.h"
#include "shepherd/common/subprocess.h"

namespace {

std::string Binary() {
  const char* dir = std::getenv("SHEPHERD_BINARY_DIR");
  return std::string(dir ? dir : ".") + "/cli/shepherd";
}

// Runs a shell command (common/subprocess.h); returns its stdout, and in *status its exit
// code (-1 if killed by a signal or not started).
std::string RunCommand(const std::string& command, int* status) {
  shepherd::SpawnOptions options;
  options.argv = {"/bin/sh", "-c", command};
  auto run = shepherd::RunCapturingStdout(options);
  *status = run.ok() && run->exit.signal == 0 ? run->exit.code : -1;
  return run.ok() ? run->out : std::string();
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string TempPath(const std::string& name) {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir ? dir : "/tmp") + "/shepherd_sim_" + std::to_string(::getpid()) + "_" +
         name;
}

TEST(ProcessDeterminismTest, TwoProcessesSameSeedSameScoreAndTrace) {
  ASSERT_EQ(std::ifstream(Binary()).good(), true) << "missing " << Binary();
  const std::string a = TempPath("a.csv"), b = TempPath("b.csv"), c = TempPath("c.csv");
  const std::string base = Binary() + " simulate --scenario herding-c3 --json --trace ";
  int sa = -1, sb = -1, sc = -1;
  const std::string out_a = RunCommand(base + a + " --seed 7", &sa);
  const std::string out_b = RunCommand(base + b + " --seed 7", &sb);
  const std::string out_c = RunCommand(base + c + " --seed 8", &sc);
  ASSERT_EQ(sa, 0);
  ASSERT_EQ(sb, 0);
  ASSERT_EQ(sc, 0);
  EXPECT_NE(out_a.find("\"seed\":7"), std::string::npos) << out_a;
  EXPECT_NE(out_a.find("\"score\":"), std::string::npos) << out_a;
  EXPECT_EQ(out_a, out_b);
  const std::string trace_a = ReadFile(a), trace_b = ReadFile(b), trace_c = ReadFile(c);
  // Header plus 1201 steps x 15 robots.
  EXPECT_EQ(std::count(trace_a.begin(), trace_a.end(), '\n'), 1 + 1201 * 15);
  EXPECT_EQ(trace_a, trace_b);
  EXPECT_NE(trace_a, trace_c);
  std::remove(a.c_str());
  std::remove(b.c_str());
  std::remove(c.c_str());
}

std::string WorkerBinary() {
  const char* dir = std::getenv("SHEPHERD_BINARY_DIR");
  return std::string(dir ? dir : ".") + "/worker/shepherd-worker";
}

// Why a master takes workers of one numeric platform only: glibc's FMA versions of its maths
// functions (chosen on CPUs with FMA and AVX2) round differently from the SSE2 ones, and an
// episode's trace shows it. GLIBC_TUNABLES turns the FMA versions off for one process, as a
// CPU without FMA would; the worker's platform string must tell the two apart.
TEST(ProcessDeterminismTest, TheNumericPlatformTellsMathsVariantsApart) {
  int status = -1;
  const std::string platform = RunCommand(WorkerBinary() + " --numeric-platform", &status);
  ASSERT_EQ(status, 0) << platform;
  EXPECT_EQ(platform.rfind("glibc ", 0), 0u) << platform;
  EXPECT_EQ(RunCommand(WorkerBinary() + " --numeric-platform", &status), platform);
  if (platform.find("maths fma,") == std::string::npos) {
    GTEST_SKIP() << "this CPU does not select glibc's FMA maths: " << platform;
  }
  const std::string no_fma = "GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA ";
  const std::string other = RunCommand(no_fma + WorkerBinary() + " --numeric-platform", &status);
  ASSERT_EQ(status, 0) << other;
  EXPECT_NE(other, platform);
  const std::string a = TempPath("fma.csv"), b = TempPath("sse2.csv");
  const std::string run = Binary() + " simulate --scenario aggregation-c2 --seed 5 --trace ";
  RunCommand(run + a, &status);
  ASSERT_EQ(status, 0);
  RunCommand(no_fma + run + b, &status);
  ASSERT_EQ(status, 0);
  EXPECT_NE(ReadFile(a), ReadFile(b)) << "the maths variants gave the same trace";
  std::remove(a.c_str());
  std::remove(b.c_str());
}

TEST(ProcessDeterminismTest, BadInputIsOneLineAndNonZeroExit) {
  int status = 0;
  const std::string cmd = Binary() + " simulate --scenario herding-c9 --seed 1 2>&1";
  const std::string out = RunCommand(cmd, &status);
  EXPECT_NE(status, 0);
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
  EXPECT_NE(out.find("c9"), std::string::npos) << out;
  const std::string bad_seed = RunCommand(Binary() + " simulate --scenario herding-c1 --seed x1 2>&1",
                                   &status);
  EXPECT_NE(status, 0);
  EXPECT_NE(bad_seed.find("--seed"), std::string::npos) << bad_seed;
  const std::string range = RunCommand(
      Binary() + " simulate --scenario dispersion-c1 --seeds 3-5 --shepherd still", &status);
  EXPECT_EQ(status, 0);
  // One line an episode, then the summary line (mean, median, quartiles).
  EXPECT_EQ(std::count(range.begin(), range.end(), '\n'), 4) << range;
  EXPECT_NE(range.find("summary of 3 episodes"), std::string::npos) << range;
  EXPECT_NE(range.find("seed 5:"), std::string::npos) << range;
}

}  // namespace
