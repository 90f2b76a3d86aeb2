// A worker busy with long simulations: a cancel stops the job's
// running simulations so the next job's work starts within a second or two; SIGTERM and SIGINT
// stop the worker within about a second; bad flags, a bad address and resource limits give one
// line and exit 1. Real master, real worker, real simulator, on loopback.
#include <fstream>
#include <regex>

#include "gtest/gtest.h"
#include "process.h"

namespace shepherd::e2e {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

std::string TempDir(const std::string& name) { return UniqueTempDir("stop-" + name); }

std::string WriteFile(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

// One evaluation of this job takes about 40 s on one core (1 000 000 control steps, the cap).
std::string LongJob(const std::string& name) {
  return "name: \"" + name + "\"\nmethod: METHOD_EVOCMY\nscenario: \"herding-c2\"\n" +
         "budget: 1000\nseed: 3\nsimulation { control_steps: 1000000 }\n";
}

const char* kShortJob = R"(name: "short"
method: METHOD_EVOCMY
scenario: "herding-c2"
budget: 1000
seed: 4
simulation { control_steps: 10 }
)";

// The job's finished evaluations (`shepherd status`), or -1.
int Results(const std::string& master, int job) {
  CommandResult r = RunCli("status " + std::to_string(job) + " --master " + master);
  std::smatch m;
  static const std::regex kEvaluations("evaluations: +([0-9]+) of");
  if (r.exit_code != 0 || !std::regex_search(r.output, m, kEvaluations)) return -1;
  return std::stoi(m[1]);
}

// Until a worker has joined the master.
bool WaitForWorker(const std::string& master) {
  for (int i = 0; i < 200; ++i) {
    CommandResult r = RunCli("workers --json --master " + master);
    if (r.exit_code == 0 && r.output.find("\"worker_id\"") != std::string::npos) return true;
    std::this_thread::sleep_for(50ms);
  }
  return false;
}

// Starts a master and a one-thread worker and submits the long job: when this returns the
// worker is simulating the long job's evaluation.
struct BusyWorker {
  std::string dir;
  MasterEndpoints ep;
  std::unique_ptr<Process> master, worker;

  explicit BusyWorker(const std::string& name) : dir(TempDir(name)) {
    master = StartMaster(dir + "/state", "tcp://127.0.0.1:*", "tcp://127.0.0.1:*", &ep);
    worker = StartWorker(ep.listen, 1, dir + "/worker.log", {"--prefetch", "1"});
    EXPECT_TRUE(WaitForWorker(ep.listen));
    CommandResult submit = RunCli("submit " + WriteFile(dir + "/long.txtpb", LongJob("long")) +
                                  " --master " + ep.listen);
    EXPECT_EQ(submit.exit_code, 0) << submit.output;
    std::this_thread::sleep_for(1500ms);  // dispatched; the simulation runs
    EXPECT_EQ(Results(ep.listen, 1), 0);
  }
};

// Old code: the cancel returned 0 but the worker kept simulating the cancelled job's
// evaluation (about 40 s here), so the next job got nothing from it for that long.
TEST(WorkerStopE2eTest, ACancelledJobsSimulationStopsAndTheNextJobRuns) {
  BusyWorker busy("cancel");
  const std::string m = " --master " + busy.ep.listen;
  CommandResult cancel = RunCli("cancel 1" + m);
  ASSERT_EQ(cancel.exit_code, 0) << cancel.output;
  const auto cancelled = Clock::now();
  CommandResult submit = RunCli("submit " + WriteFile(busy.dir + "/short.txtpb", kShortJob) + m);
  ASSERT_EQ(submit.exit_code, 0) << submit.output;
  int results = 0;
  while (Clock::now() - cancelled < 20s && (results = Results(busy.ep.listen, 2)) <= 0) {
    std::this_thread::sleep_for(50ms);
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - cancelled).count();
  EXPECT_GT(results, 0) << "the worker took none of the next job's work in 20 s";
  // About one second is promised; the margin covers the client round trips on a busy machine.
  EXPECT_LT(seconds, 5.0) << "the next job's first result came " << seconds
                          << " s after the cancel";
  EXPECT_TRUE(busy.worker->Running());
}

// Old code: the worker joined its threads after the running simulation returned (40 s here).
void ExpectSignalStopsWithin(int signal, const std::string& name) {
  BusyWorker busy(name);
  const auto sent = Clock::now();
  busy.worker->Kill(signal);
  const int code = busy.worker->Wait(5000ms);
  const double seconds = std::chrono::duration<double>(Clock::now() - sent).count();
  EXPECT_EQ(code, 0) << "999: still running after 5 s";
  EXPECT_LT(seconds, 2.0) << "a second is promised";  // generous margin
}

TEST(WorkerStopE2eTest, SigtermStopsABusyWorkerWithinASecond) {
  ExpectSignalStopsWithin(SIGTERM, "sigterm");
}

TEST(WorkerStopE2eTest, SigintStopsABusyWorkerWithinASecond) {
  ExpectSignalStopsWithin(SIGINT, "sigint");
}

// `shepherd-worker ARGS` through the shell (so a test may lower `ulimit -n`).
CommandResult RunWorker(const std::string& args, const std::string& prefix = "") {
  CommandResult r;
  SpawnOptions options;
  options.argv = {"/bin/sh", "-c", prefix + WorkerBinary() + " " + args};
  options.stderr_to_stdout = true;
  auto run = RunCapturingStdout(options);
  if (!run.ok()) return r;
  r.output = std::move(run->out);
  r.exit_code = run->exit.signal == 0 ? run->exit.code : -run->exit.signal;
  return r;
}

// Old code: `--master garbage`, `--threads 1100` and `--threads 100000` aborted (SIGABRT, the
// shell's exit 134); CLI11's errors took two lines.
TEST(WorkerStopE2eTest, BadFlagsAndLimitsGiveOneLineAndExitOne) {
  struct Case {
    std::string args, prefix, says;
  };
  const std::vector<Case> cases = {
      {"--master garbage --threads 2", "", "garbage"},
      {"--master tcp://127.0.0.1:1 --threads 1100", "", "--threads"},
      {"--master tcp://127.0.0.1:1 --threads 100000", "", "--threads"},
      {"--master tcp://127.0.0.1:1 --threads 0", "", "--threads"},
      {"--master tcp://127.0.0.1:1 --prefetch 1000000000", "", "--prefetch"},
      {"--master tcp://127.0.0.1:1 --frobnicate", "", "frobnicate"},
      // Too many open files for the threads' sockets: a resource limit, not an abort.
      {"--master tcp://127.0.0.1:1 --threads 200", "ulimit -n 64; exec ", "open-files"},
  };
  for (const Case& c : cases) {
    CommandResult r = RunWorker(c.args, c.prefix);
    EXPECT_EQ(r.exit_code, 1) << c.args << ": " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << c.args << ": " << r.output;
    EXPECT_NE(r.output.find(c.says), std::string::npos) << c.args << ": " << r.output;
    EXPECT_EQ(r.output.rfind("shepherd-worker: ", 0), 0u) << c.args << ": " << r.output;
  }
}

}  // namespace
}  // namespace shepherd::e2e
