// The `shepherd` client commands against a live master (synthetic engine, zero-cost worker),
// against no master, and with bad job files.
#include <fstream>

#include "gtest/gtest.h"
#include "process.h"

namespace shepherd::e2e {
namespace {

using namespace std::chrono_literals;

std::string TempDir(const std::string& name) { return UniqueTempDir("cli-" + name); }

std::string WriteFile(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

int CountLines(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) ++n;
  return n;
}

const char* kJob = R"(name: "cli"
method: METHOD_EVOCMY
scenario: "herding-c2"
budget: 3000
seed: 5
)";

TEST(CliE2eTest, EmptyListsAreAnswersNotErrors) {
  // A fresh master has no jobs and no workers: `jobs` and `workers` must still succeed
  // (an empty reply once came back as "envelope without a message body").
  const std::string dir = TempDir("empty");
  MasterEndpoints ep;
  auto master = StartMaster(dir + "/state", "tcp://127.0.0.1:*", "tcp://127.0.0.1:*", &ep, {},
                            SyntheticMasterBinary());
  const std::string m = " --master " + ep.listen;
  CommandResult jobs = RunCli("jobs" + m);
  EXPECT_EQ(jobs.exit_code, 0) << jobs.output;
  CommandResult workers = RunCli("workers" + m);
  EXPECT_EQ(workers.exit_code, 0) << workers.output;
  CommandResult workers_json = RunCli("workers --json" + m);
  EXPECT_EQ(workers_json.exit_code, 0) << workers_json.output;
}

TEST(CliE2eTest, EveryCommandAgainstALiveMaster) {
  const std::string dir = TempDir("live");
  MasterEndpoints ep;
  auto master = StartMaster(dir + "/state", "tcp://127.0.0.1:*", "tcp://127.0.0.1:*", &ep, {},
                            SyntheticMasterBinary());
  const std::string m = " --master " + ep.listen;
  const std::string job_file = WriteFile(dir + "/job.txtpb", kJob);

  CommandResult submit = RunCli("submit " + job_file + m);
  ASSERT_EQ(submit.exit_code, 0) << submit.output;
  EXPECT_EQ(Trim(submit.output), "1");
  // No worker yet: the job waits.
  CommandResult status = RunCli("status 1" + m);
  EXPECT_EQ(status.exit_code, 0) << status.output;
  EXPECT_NE(status.output.find("running"), std::string::npos) << status.output;

  auto worker = StartWorker(ep.listen, 2, dir + "/worker.log", {"--zero-cost"});
  CommandResult watch = RunCli("watch 1" + m);
  EXPECT_EQ(watch.exit_code, 0) << watch.output;
  EXPECT_NE(watch.output.find("100%"), std::string::npos) << watch.output;
  EXPECT_NE(watch.output.find("3000/3000 evaluations"), std::string::npos) << watch.output;
  EXPECT_NE(watch.output.find("done"), std::string::npos) << watch.output;

  CommandResult jobs = RunCli("jobs" + m);
  EXPECT_EQ(jobs.exit_code, 0);
  EXPECT_NE(jobs.output.find("3000/3000"), std::string::npos) << jobs.output;
  EXPECT_NE(jobs.output.find("OWNER"), std::string::npos) << jobs.output;
  EXPECT_NE(jobs.output.find("  127.0.0.1\n"), std::string::npos) << jobs.output;  // who submitted
  CommandResult jobs_json = RunCli("jobs --json" + m);
  // One JSON convention (docs/service.md): int64 fields are numbers, not protobuf's strings.
  EXPECT_NE(jobs_json.output.find("\"job_id\":1,"), std::string::npos) << jobs_json.output;
  EXPECT_NE(jobs_json.output.find("\"budget\":3000,"), std::string::npos) << jobs_json.output;
  EXPECT_EQ(jobs_json.output.find("\"budget\":\""), std::string::npos) << jobs_json.output;
  EXPECT_NE(jobs_json.output.find("\"state\":\"JOB_DONE\""), std::string::npos);

  status = RunCli("status 1" + m);
  EXPECT_NE(status.output.find("done"), std::string::npos) << status.output;
  EXPECT_NE(status.output.find("best design: synthetic"), std::string::npos) << status.output;
  EXPECT_EQ(RunCli("status 1 --json" + m).output.find("{\"job_id\":1,"), 0u);

  CommandResult result = RunCli("result 1" + m);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("best design: synthetic"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("cost: "), std::string::npos);
  const std::string marker = "evaluations: ";
  const std::size_t at = result.output.find(marker);
  ASSERT_NE(at, std::string::npos);
  const std::string csv = Trim(result.output.substr(at + marker.size()));
  EXPECT_EQ(CountLines(csv), 3001) << csv;
  EXPECT_NE(RunCli("result 1 --json" + m).output.find("\"evaluations_csv\""), std::string::npos);
  // --evaluations fetches the same rows over the connection (a client on another machine).
  CommandResult fetched = RunCli("result 1 --evaluations -" + m);
  EXPECT_EQ(fetched.exit_code, 0) << fetched.output;
  EXPECT_EQ(fetched.output, ReadAll(csv));
  EXPECT_EQ(RunCli("result 1 --evaluations " + dir + "/fetched.csv" + m).exit_code, 0);
  EXPECT_EQ(ReadAll(dir + "/fetched.csv"), ReadAll(csv));
  CommandResult unknown = RunCli("result 77 --evaluations -" + m);
  EXPECT_NE(unknown.exit_code, 0);
  EXPECT_NE(unknown.output.find("no job 77"), std::string::npos) << unknown.output;
  // The synthetic engine's designs are not state machines: --dot says so in one line.
  CommandResult dot = RunCli("result 1 --dot -" + m);
  EXPECT_NE(dot.exit_code, 0);
  EXPECT_NE(dot.output.find("--dot: the design is not a Pistacchio finite-state machine"),
            std::string::npos) << dot.output;

  CommandResult workers = RunCli("workers" + m);
  EXPECT_EQ(workers.exit_code, 0);
  EXPECT_NE(workers.output.find("zero-cost"), std::string::npos) << workers.output;
  EXPECT_NE(RunCli("workers --json" + m).output.find("\"threads\":2"), std::string::npos);

  // A long job, cancelled.
  const std::string long_job =
      WriteFile(dir + "/long.txtpb", "method: METHOD_EVOCMY scenario: \"herding-c1\" budget: 100000000");
  ASSERT_EQ(Trim(RunCli("submit " + long_job + m).output), "2");
  CommandResult cancel = RunCli("cancel 2" + m);
  EXPECT_EQ(cancel.exit_code, 0);
  EXPECT_EQ(Trim(cancel.output), "job 2: cancelled");
  EXPECT_NE(RunCli("status 2" + m).output.find("cancelled"), std::string::npos);

  CommandResult missing = RunCli("status 77" + m);
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE(missing.output.find("no job 77"), std::string::npos) << missing.output;
  EXPECT_NE(RunCli("result 77" + m).exit_code, 0);
  EXPECT_NE(RunCli("cancel 77" + m).exit_code, 0);

  worker->Kill(SIGTERM);
  master->Kill(SIGTERM);
  EXPECT_EQ(worker->Wait(), 0);
  EXPECT_EQ(master->Wait(), 0);
}

TEST(CliE2eTest, NoMasterGivesOneLineAndNonZeroExit) {
  const std::string dir = TempDir("nomaster");
  const std::string job_file = WriteFile(dir + "/job.txtpb", kJob);
  const std::string m =
      " --master tcp://127.0.0.1:" + std::to_string(FreePort()) + " --timeout-ms 500";
  for (const std::string& command :
       {"submit " + job_file, std::string("jobs"), std::string("status 1"), std::string("watch 1"),
        std::string("watch"), std::string("result 1"), std::string("cancel 1"),
        std::string("workers")}) {
    CommandResult r = RunCli(command + m);
    EXPECT_NE(r.exit_code, 0) << command;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << command << ": " << r.output;
    EXPECT_NE(r.output.find("no reply from the master"), std::string::npos) << r.output;
    EXPECT_LT(r.seconds, 3.0) << command;
  }
}

TEST(CliE2eTest, ASubmitOverALimitGivesOneLineAndNonZeroExit) {
  const std::string dir = TempDir("limit");
  MasterEndpoints ep;
  auto master = StartMaster(dir + "/state", "tcp://127.0.0.1:*", "tcp://127.0.0.1:*", &ep,
                            {"--max-open-jobs-per-client", "1"}, SyntheticMasterBinary());
  const std::string m = " --master " + ep.listen;
  const std::string job_file = WriteFile(dir + "/job.txtpb", kJob);
  CommandResult first = RunCli("submit " + job_file + m);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  CommandResult second = RunCli("submit " + job_file + m);
  EXPECT_NE(second.exit_code, 0) << second.output;
  EXPECT_EQ(std::count(second.output.begin(), second.output.end(), '\n'), 1) << second.output;
  EXPECT_EQ(second.output.find("shepherd: limit reached: client 127.0.0.1 has 1 open jobs"), 0u)
      << second.output;
  EXPECT_NE(second.output.find("--max-open-jobs-per-client 1"), std::string::npos)
      << second.output;
  // Cancelled, it no longer counts.
  EXPECT_EQ(RunCli("cancel " + Trim(first.output) + m).exit_code, 0);
  EXPECT_EQ(RunCli("submit " + job_file + m).exit_code, 0);
}

TEST(CliE2eTest, OverIpcTheLimitIsPerUserNotPerProcess) {
  // libzmq names an ipc peer "localhost:UID:GID:PID"; two `shepherd` processes of one user
  // are one client.
  const std::string dir = TempDir("limit-ipc");
  MasterEndpoints ep;
  auto master = StartMaster(dir + "/state", "ipc://" + dir + "/master.sock",
                            "ipc://" + dir + "/status.sock", &ep,
                            {"--max-open-jobs-per-client", "1"}, SyntheticMasterBinary());
  const std::string m = " --master " + ep.listen;
  const std::string job_file = WriteFile(dir + "/job.txtpb", kJob);
  CommandResult first = RunCli("submit " + job_file + m);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  CommandResult second = RunCli("submit " + job_file + m);
  EXPECT_NE(second.exit_code, 0) << second.output;
  const std::string user = "client localhost:" + std::to_string(getuid()) + ":" +
                           std::to_string(getgid()) + " has 1 open jobs";
  EXPECT_NE(second.output.find(user), std::string::npos) << second.output;
}

TEST(CliE2eTest, BadJobFileNamesLineAndColumn) {
  const std::string dir = TempDir("badjob");
  const std::string bad = WriteFile(dir + "/bad.txtpb",
                                    "name: \"typo\"\nmethod: METHOD_EVOCMY\nscenario: \"herding-c2\"\n"
                                    "  budgte: 10\n");
  for (const std::string& command : {"submit " + bad + " --master tcp://127.0.0.1:1", "run " + bad}) {
    CommandResult r = RunCli(command);
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find("bad.txtpb:4:3:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("budgte"), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
  const std::string invalid = WriteFile(dir + "/invalid.txtpb",
                                        "method: METHOD_EVOCMY\nscenario: \"herding-c7\"\nbudget: 5\n");
  CommandResult r = RunCli("submit " + invalid);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("scenario"), std::string::npos) << r.output;
  CommandResult absent = RunCli("submit " + dir + "/absent.txtpb");
  EXPECT_NE(absent.exit_code, 0);
  EXPECT_NE(absent.output.find("absent.txtpb"), std::string::npos) << absent.output;
}

TEST(CliE2eTest, RunStartsAndStopsItsOwnService) {
  const std::string dir = TempDir("run");
  const std::string job_file = WriteFile(dir + "/job.txtpb", kJob);
  CommandResult r = RunCli("run " + job_file + " --workers 2 --threads 1 --state-dir " + dir +
                           "/state --zero-cost --master-binary " + SyntheticMasterBinary());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("best design: synthetic"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("cost: "), std::string::npos);
  EXPECT_NE(r.output.find("3000/3000"), std::string::npos);
  // Its master and workers are gone: the port in the endpoints file no longer answers.
  std::ifstream in(dir + "/state/master.endpoints");
  std::string listen;
  in >> listen;
  CommandResult after = RunCli("jobs --timeout-ms 300 --master " + listen);
  EXPECT_NE(after.exit_code, 0) << after.output;
}

}  // namespace
}  // namespace shepherd::e2e
