// `shepherd experiment --master`: the design runs go to a real master (shepherd-master) with a
// real worker (shepherd-worker), on loopback; the results folder must be byte-identical to a
// --local run of the same experiment (the run seed is the job seed). Label: slow, e2e.
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <thread>

#include "gtest/gtest.h"
#include "shepherd/client/client.h"
#include "shepherd/common/subprocess.h"
#include "shepherd/experiment/runner.h"
#include "shepherd/experiment/spec.h"
#include "test_util.h"

namespace shepherd::experiment {
namespace {

constexpr const char* kSpec = R"(
name: "tiny"
seed: 5
scenarios: ["herding-c1"]
methods: ["evocmy", "pistacchio", "manual"]
runs: 1
budget: 130
frace { iterations: 2 }
evolution { population: 4 elites: 1 seeds_per_generation: 2 }
simulation { control_steps: 300 }
)";

// The same as a budget sweep with two assessments a design (the sweep layout, budgets per job).
std::string SweepSpec() {
  std::string spec = kSpec;
  spec.replace(spec.find("budget: 130"), 11, "budgets: [130, 150] assessments_per_design: 2");
  spec.replace(spec.find("\"tiny\""), 6, "\"tiny-sweep\"");
  return spec;
}

// Starts `argv` as a child process (common/subprocess.h) with its output in `log`.
std::optional<shepherd::Subprocess> Spawn(const std::vector<std::string>& argv,
                                          const std::filesystem::path& log) {
  shepherd::SpawnOptions options;
  options.argv = argv;
  options.stdout_file = log.string();
  options.append = false;
  options.stderr_to_stdout = true;
  auto child = shepherd::Subprocess::Spawn(options);
  EXPECT_TRUE(child.ok()) << child.status();
  if (!child.ok()) return std::nullopt;
  return *std::move(child);
}

// SIGTERM, then SIGKILL after 5 s.
void Stop(std::optional<shepherd::Subprocess>& child) {
  if (!child) return;
  child->Signal(SIGTERM);
  for (int i = 0; i < 50; ++i) {
    if (!child->Running()) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  child->Signal(SIGKILL);
  child->Wait();
}

TEST(Master, SameResultsAsLocal) {
  // ctest sets SHEPHERD_BINARY_DIR and builds both binaries first (dependencies of this test).
  const char* bin = std::getenv("SHEPHERD_BINARY_DIR");
  ASSERT_NE(bin, nullptr) << "SHEPHERD_BINARY_DIR is not set (run through ctest)";
  const std::string master_bin = std::string(bin) + "/master/shepherd-master";
  const std::string worker_bin = std::string(bin) + "/worker/shepherd-worker";
  ASSERT_TRUE(std::filesystem::exists(master_bin)) << master_bin << " not built";
  ASSERT_TRUE(std::filesystem::exists(worker_bin)) << worker_bin << " not built";
  auto e = ParseExperiment(kSpec, "tiny.txtpb");
  ASSERT_TRUE(e.ok()) << e.status();
  const auto dir = testing::TempFolder("master");
  // Below Linux's ephemeral range (32768-60999), where other tests' client connections live.
  const int port = 21000 + static_cast<int>(getpid() % 11000);
  const std::string endpoint = "tcp://127.0.0.1:" + std::to_string(port);
  auto master = Spawn({master_bin, "--listen", endpoint, "--status",
                      "tcp://127.0.0.1:" + std::to_string(port + 1), "--state-dir",
                      (dir / "state").string()},
                     dir / "master.log");
  auto worker = Spawn({worker_bin, "--master", endpoint, "--threads", "2"}, dir / "worker.log");
  RunOptions remote;
  remote.master = endpoint;
  remote.master_timeout_ms = 5000;
  auto on_master = RunExperiment(*e, (dir / "master").string(), remote);
  auto sweep = ParseExperiment(SweepSpec(), "tiny-sweep.txtpb");
  ASSERT_TRUE(sweep.ok()) << sweep.status();
  auto sweep_on_master = RunExperiment(*sweep, (dir / "sweep-master").string(), remote);
  Stop(worker);
  Stop(master);
  ASSERT_TRUE(on_master.ok()) << on_master.status() << "\n" << testing::ReadFile(dir / "master.log");
  EXPECT_EQ(on_master->done_now, 3);
  ASSERT_TRUE(sweep_on_master.ok()) << sweep_on_master.status();
  EXPECT_EQ(sweep_on_master->done_now, 5);  // 2 automatic methods x 2 budgets, manual
  RunOptions local;
  auto here = RunExperiment(*e, (dir / "local").string(), local);
  ASSERT_TRUE(here.ok()) << here.status();
  auto sweep_here = RunExperiment(*sweep, (dir / "sweep-local").string(), local);
  ASSERT_TRUE(sweep_here.ok()) << sweep_here.status();
  for (const char* name : {"designs.csv", "evaluations.csv", "assessment.csv"}) {
    EXPECT_EQ(testing::ReadFile(dir / "master" / name), testing::ReadFile(dir / "local" / name)) << name;
    EXPECT_EQ(testing::ReadFile(dir / "sweep-master" / name), testing::ReadFile(dir / "sweep-local" / name))
        << "sweep " << name;
  }
  EXPECT_NE(testing::ReadFile(dir / "sweep-master" / "evaluations.csv").find("pistacchio,herding-c1,150,1,"),
            std::string::npos);
  EXPECT_GT(testing::ReadFile(dir / "master" / "evaluations.csv").size(), 1000u);
  // Everything came over the connection: the master wrote no file of its own for a client to
  // read (so a client on another machine gets the same).
  EXPECT_TRUE(!std::filesystem::exists(dir / "state" / "results") ||
              std::filesystem::is_empty(dir / "state" / "results"));
}

// A client stopped without cancelling its jobs (--keep-jobs; as a SIGKILL leaves them) and run
// again follows the jobs the master already has instead of submitting them again: every run's
// job exists once, none was cancelled, and the folder is the same as --local's.
TEST(Master, ARestartedClientFollowsItsJobs) {
  const char* bin = std::getenv("SHEPHERD_BINARY_DIR");
  ASSERT_NE(bin, nullptr) << "SHEPHERD_BINARY_DIR is not set (run through ctest)";
  auto e = ParseExperiment(kSpec, "tiny.txtpb");
  ASSERT_TRUE(e.ok()) << e.status();
  const auto dir = testing::TempFolder("follow");
  const int port = 21000 + static_cast<int>((getpid() + 2) % 11000);
  const std::string endpoint = "tcp://127.0.0.1:" + std::to_string(port);
  auto master = Spawn({std::string(bin) + "/master/shepherd-master", "--listen", endpoint,
                       "--status", "tcp://127.0.0.1:" + std::to_string(port + 1), "--state-dir",
                       (dir / "state").string()},
                      dir / "master.log");
  auto worker = Spawn({std::string(bin) + "/worker/shepherd-worker", "--master", endpoint,
                       "--threads", "2"},
                      dir / "worker.log");
  client::Client watcher(endpoint, 5000);
  std::atomic<bool> stop{false};
  RunOptions remote;
  remote.master = endpoint;
  remote.keep_jobs = true;
  remote.stop = &stop;
  // Stop the first client as soon as both design runs are jobs on the master.
  std::thread stopper([&] {
    for (int i = 0; i < 600 && !stop.load(); ++i) {
      auto jobs = watcher.Jobs();
      if (jobs.ok() && jobs->jobs_size() >= 2) stop.store(true);
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    stop.store(true);
  });
  auto first = RunExperiment(*e, (dir / "master").string(), remote);
  stopper.join();
  ASSERT_TRUE(first.ok()) << first.status();
  EXPECT_TRUE(first->stopped);
  remote.stop = nullptr;
  auto second = RunExperiment(*e, (dir / "master").string(), remote);
  auto jobs = watcher.Jobs();
  Stop(worker);
  Stop(master);
  ASSERT_TRUE(second.ok()) << second.status() << "\n" << testing::ReadFile(dir / "master.log");
  EXPECT_FALSE(second->stopped);
  ASSERT_TRUE(jobs.ok()) << jobs.status();
  std::map<std::string, int> per_name;
  for (const auto& job : jobs->jobs()) {
    ++per_name[job.name()];
    EXPECT_EQ(job.state(), proto::JOB_DONE) << job.name();
  }
  EXPECT_EQ(per_name.size(), 2u);
  for (const auto& [name, count] : per_name) EXPECT_EQ(count, 1) << name << " submitted twice";
  auto here = RunExperiment(*e, (dir / "local").string(), RunOptions{});
  ASSERT_TRUE(here.ok()) << here.status();
  for (const char* name : {"designs.csv", "evaluations.csv", "assessment.csv"}) {
    EXPECT_EQ(testing::ReadFile(dir / "master" / name), testing::ReadFile(dir / "local" / name)) << name;
  }
}

TEST(Master, NoMasterIsAClearError) {
  auto e = ParseExperiment(kSpec, "tiny.txtpb");
  ASSERT_TRUE(e.ok());
  RunOptions remote;
  remote.master = "tcp://127.0.0.1:9";  // nothing listens on the discard port
  remote.master_timeout_ms = 300;
  auto result = RunExperiment(*e, testing::TempFolder("nomaster").string(), remote);
  ASSERT_FALSE(result.ok());
  EXPECT_NE(std::string(result.status().message()).find("tcp://127.0.0.1:9"), std::string::npos)
      << result.status();
}

}  // namespace
}  // namespace shepherd::experiment
