// The one child-process starter: argv, environment, working folder, output files, exit status.
#include "shepherd/common/subprocess.h"

#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "gtest/gtest.h"
#include "testing/temp_dir.h"

namespace shepherd {
namespace {

namespace fs = std::filesystem;

SpawnOptions Shell(const std::string& script) {
  SpawnOptions o;
  o.argv = {"/bin/sh", "-c", script};
  return o;
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path TempFolder() { return test_support::UniqueTempDir("subprocess"); }

TEST(SubprocessTest, CapturesStdoutAndTheExitCode) {
  auto run = RunCapturingStdout(Shell("echo hello; echo oops >&2; exit 3"));
  ASSERT_TRUE(run.ok()) << run.status();
  EXPECT_EQ(run->out, "hello\n");
  EXPECT_EQ(run->exit.code, 3);
  EXPECT_EQ(run->exit.signal, 0);
  EXPECT_FALSE(run->exit.ok());
}

TEST(SubprocessTest, StderrCanFollowStdout) {
  SpawnOptions o = Shell("echo out; echo err >&2");
  o.stderr_to_stdout = true;
  auto run = RunCapturingStdout(o);
  ASSERT_TRUE(run.ok()) << run.status();
  EXPECT_EQ(run->out, "out\nerr\n");
  EXPECT_TRUE(run->exit.ok());
}

TEST(SubprocessTest, ASignalIsReportedAsSuch) {
  auto child = Subprocess::Spawn(Shell("kill -TERM $$; sleep 5"));
  ASSERT_TRUE(child.ok()) << child.status();
  const ExitStatus exit = child->Wait();
  EXPECT_EQ(exit.signal, SIGTERM);
  EXPECT_EQ(exit.code, 0);
  EXPECT_FALSE(child->Running());
  EXPECT_EQ(child->Wait().signal, SIGTERM);  // again: the same answer
}

TEST(SubprocessTest, SignalStopsARunningChild) {
  SpawnOptions o;
  o.argv = {"/bin/sleep", "30"};
  auto child = Subprocess::Spawn(o);
  ASSERT_TRUE(child.ok()) << child.status();
  EXPECT_TRUE(child->Running());
  EXPECT_FALSE(child->TryWait().has_value());
  child->Signal(SIGKILL);
  EXPECT_EQ(child->Wait().signal, SIGKILL);
}

TEST(SubprocessTest, WorkingFolderEnvironmentAndPath) {
  const fs::path dir = TempFolder();
  SpawnOptions o;
  o.argv = {"sh", "-c", "pwd; echo \"$GREETING\""};
  o.search_path = true;
  o.working_dir = dir.string();
  o.env = std::vector<std::string>{"GREETING=hi", "PATH=/bin:/usr/bin"};
  auto run = RunCapturingStdout(o);
  ASSERT_TRUE(run.ok()) << run.status();
  EXPECT_EQ(run->out, fs::canonical(dir).string() + "\nhi\n");
  fs::remove_all(dir);
}

TEST(SubprocessTest, OutputFilesAreAppendedOrTruncated) {
  const fs::path dir = TempFolder();
  const std::string log = (dir / "log").string();
  for (int i = 0; i < 2; ++i) {
    SpawnOptions o = Shell("echo out; echo err >&2");
    o.stdout_file = log;
    o.stderr_file = log;
    auto child = Subprocess::Spawn(o);
    ASSERT_TRUE(child.ok()) << child.status();
    EXPECT_TRUE(child->Wait().ok());
  }
  EXPECT_EQ(ReadFile(log), "out\nerr\nout\nerr\n");
  SpawnOptions o = Shell("echo again; echo err >&2");
  o.stdout_file = log;
  o.append = false;
  o.stderr_to_stdout = true;
  auto child = Subprocess::Spawn(o);
  ASSERT_TRUE(child.ok()) << child.status();
  EXPECT_TRUE(child->Wait().ok());
  EXPECT_EQ(ReadFile(log), "again\nerr\n");
  fs::remove_all(dir);
}

TEST(SubprocessTest, AProgramThatCannotStartIsNamed) {
  SpawnOptions o;
  o.argv = {"/no/such/program"};
  auto child = Subprocess::Spawn(o);
  ASSERT_FALSE(child.ok());
  EXPECT_EQ(child.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_NE(child.status().message().find("'/no/such/program': cannot start"), std::string::npos)
      << child.status();
  EXPECT_FALSE(RunCapturingStdout(o).ok());
}

}  // namespace
}  // namespace shepherd
