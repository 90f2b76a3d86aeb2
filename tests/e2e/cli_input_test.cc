// Hostile input to the command lines of shepherd, shepherd-master and shepherd-worker: each is
// refused with one line and exit code 1, without a master.
#include <fstream>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "process.h"

namespace shepherd::e2e {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

std::string TempDir(const std::string& name) { return UniqueTempDir("input-" + name); }

std::string WriteFile(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

int Lines(const std::string& output) {
  int n = 0;
  for (char c : output) n += c == '\n';
  return n;
}

// Refused: exit code 1 and exactly one line of output.
void ExpectOneLineRefusal(const CommandResult& r) {
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_EQ(Lines(r.output), 1) << r.output;
}

// Another binary of the build, through the shell (stdout and stderr together).
CommandResult RunBinary(const std::string& binary, const std::string& args) {
  CommandResult r;
  SpawnOptions options;
  options.argv = {"/bin/sh", "-c", binary + " " + args};
  options.stderr_to_stdout = true;
  auto run = RunCapturingStdout(options);
  if (!run.ok()) return r;
  r.output = std::move(run->out);
  r.exit_code = run->exit.signal == 0 ? run->exit.code : -1;
  return r;
}

TEST(CliInputTest, SubmitOfAnEndlessFileIsRefusedAtTheCap) {
  // The old client read /dev/zero until memory ran out; bounded by ulimit and timeout here so a
  // regression fails instead of taking the machine.
  const CommandResult r = RunBinary("ulimit -v 2000000; timeout -s KILL 20 " + CliBinary(),
                                    "submit /dev/zero --timeout-ms 200");
  ExpectOneLineRefusal(r);
  EXPECT_THAT(r.output, HasSubstr("1 MiB"));
}

TEST(CliInputTest, AJobFileOverTheCapNamesTheCap) {
  const std::string dir = TempDir("big");
  const std::string job = WriteFile(
      dir + "/big.txtpb", "name: \"" + std::string(17 << 20, 'n') +
                              "\"\nmethod: METHOD_EVOCMY\nscenario: \"herding-c2\"\nbudget: 10\n");
  const CommandResult r = RunCli("submit " + job + " --timeout-ms 200");
  ExpectOneLineRefusal(r);
  EXPECT_THAT(r.output, HasSubstr("cap of 1 MiB"));
  EXPECT_THAT(r.output, Not(HasSubstr("is it running")));
}

TEST(CliInputTest, InvalidUtf8InAJobNameIsOneLineNamingTheField) {
  const std::string dir = TempDir("utf8");
  const std::string job = WriteFile(
      dir + "/utf8.txtpb",
      "name: \"bad\xff\xfe\"\nmethod: METHOD_EVOCMY\nscenario: \"herding-c2\"\nbudget: 10\n");
  const CommandResult r = RunCli("submit " + job + " --timeout-ms 200");
  ExpectOneLineRefusal(r);
  EXPECT_THAT(r.output, HasSubstr("name: not valid UTF-8"));
  EXPECT_THAT(r.output, Not(HasSubstr("libprotobuf")));
}

TEST(CliInputTest, EvaluateTakesEveryIdIraceSendsAndRefusesAnEmptyOne) {
  // irace --check's configuration id, its test phase's instance id, a race's ids, and the
  // bound irace passes before the switches when boundMax is set.
  for (const std::string args : {"testConfig1 1 1234567 herding-c2 rwalk",
                                 "3 1t 5 herding-c2 rwalk", "3 2 5 herding-c2 rwalk",
                                 "3 2 5 herding-c2 60 rwalk"}) {
    const CommandResult r = RunCli("evaluate --control-steps 20 " + args);
    EXPECT_EQ(r.exit_code, 0) << args << ": " << r.output;
  }
  const CommandResult empty = RunCli("evaluate '' 1 5 herding-c2 rwalk");
  ExpectOneLineRefusal(empty);
  EXPECT_THAT(empty.output, HasSubstr("CONFIG_ID is empty"));
}

TEST(CliInputTest, ABudgetTheEnginesRefuseIsRefusedBeforeAnyMaster) {
  const std::string dir = TempDir("budget");
  for (const std::string budget : {"budget: 0", "budget: 1000000001",
                                    "budget: 5 engine { budget: 1000000001 }"}) {
    const std::string job = WriteFile(
        dir + "/budget.txtpb", "method: METHOD_EVOCMY\nscenario: \"herding-c2\"\n" + budget + "\n");
    for (const std::string& command : {"submit " + job + " --timeout-ms 200", "run " + job}) {
      const CommandResult r = RunCli(command);
      ExpectOneLineRefusal(r);
      EXPECT_THAT(r.output, HasSubstr(dir + "/budget.txtpb: "));
      EXPECT_THAT(r.output, HasSubstr(budget == "budget: 0" ? "budget: must be > 0, got 0"
                                                            : "must be at most 1000000000"))
          << command << budget;
      EXPECT_THAT(r.output, Not(HasSubstr("is it running")));
    }
  }
}

TEST(CliInputTest, ShepherdFileMissingOrBinaryIsNamed) {
  const CommandResult missing =
      RunCli("simulate --scenario herding-c2 --seed 1 --shepherd /nonexistent");
  ExpectOneLineRefusal(missing);
  EXPECT_THAT(missing.output, HasSubstr("no such file '/nonexistent'"));

  const std::string dir = TempDir("binary");
  std::string bytes = "\x7f" "ELF\x02\x01";
  bytes += std::string("\0\0\xff\xfe secret-bytes \x01\x02", 22);
  const std::string file = WriteFile(dir + "/design.fsm", bytes);
  const CommandResult binary = RunCli("replay --scenario herding-c2 --out " + dir + "/x.svg --shepherd " + file);
  ExpectOneLineRefusal(binary);
  EXPECT_THAT(binary.output, HasSubstr("is not a text file"));
  EXPECT_THAT(binary.output, Not(HasSubstr("secret-bytes")));
  EXPECT_THAT(binary.output, Not(HasSubstr("ELF")));
}

TEST(CliInputTest, MasterRefusesABadListenEndpointWithoutAWarning) {
  const std::string dir = TempDir("listen");
  const CommandResult r =
      RunBinary(MasterBinary(), "--listen garbage --state-dir " + dir + "/state");
  ExpectOneLineRefusal(r);
  EXPECT_THAT(r.output, HasSubstr("--listen: 'garbage' is not an endpoint"));
  EXPECT_THAT(r.output, Not(HasSubstr("reachable from other machines")));
}

TEST(CliInputTest, Cli11ErrorsAreOneLineWithSensibleRanges) {
  const CommandResult missing = RunCli("status");
  ExpectOneLineRefusal(missing);
  EXPECT_THAT(missing.output, HasSubstr("shepherd status: JOB is required"));

  const CommandResult range = RunCli("jobs --timeout-ms 0");
  ExpectOneLineRefusal(range);
  EXPECT_THAT(range.output, HasSubstr("--timeout-ms: must be a positive integer, got '0'"));
  EXPECT_THAT(range.output, Not(HasSubstr("e+308")));

  const CommandResult worker = RunBinary(WorkerBinary(), "--prefetch 0");
  ExpectOneLineRefusal(worker);
  EXPECT_THAT(worker.output, HasSubstr("--prefetch: must be an integer from 1 to 4096, got '0'"));

  const CommandResult master = RunBinary(MasterBinary(), "--liveness x --state-dir /tmp/none");
  ExpectOneLineRefusal(master);
}

TEST(CliInputTest, AnUnknownCommandIsNamedWithTheCommands) {
  const CommandResult r = RunCli("frobnicate");
  ExpectOneLineRefusal(r);
  EXPECT_THAT(r.output, HasSubstr("unknown command 'frobnicate'"));
  EXPECT_THAT(r.output, HasSubstr("submit"));
}

TEST(CliInputTest, JobIdsMustBePositiveIntegers) {
  for (const std::string command : {"status", "cancel", "result", "watch"}) {
    const CommandResult r = RunCli(command + " -1 --timeout-ms 200");
    ExpectOneLineRefusal(r);
    EXPECT_THAT(r.output, HasSubstr("JOB: must be a positive integer, got '-1'")) << command;
    EXPECT_THAT(r.output, Not(HasSubstr("18446744073709551615")));
  }
}

}  // namespace
}  // namespace shepherd::e2e
