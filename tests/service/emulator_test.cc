// The emulated cluster (shepherd/worker/testing/emulator.h) against a real master: a job's
// result is the one real zero-cost workers give, its emulated cores keep their evaluation
// time, and it refuses bad options.
#include "shepherd/worker/testing/emulator.h"

#include <cmath>
#include <limits>

#include "gtest/gtest.h"
#include "shepherd/service/engine_factory.h"
#include "shepherd/service/job_store.h"
#include "test_util.h"

namespace shepherd::service {
namespace {

using namespace std::chrono_literals;
using worker::testing::Emulator;
using worker::testing::EmulatorOptions;

class EmulatorThread {
 public:
  explicit EmulatorThread(EmulatorOptions options) : emulator_(std::move(options)) {
    thread_ = std::thread([this] { status_ = emulator_.Run(stop_); });
  }
  ~EmulatorThread() { Stop().IgnoreError(); }
  absl::Status Stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    return status_;
  }
  Emulator& emulator() { return emulator_; }

 private:
  Emulator emulator_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  absl::Status status_;
};

EmulatorOptions FastEmulatorOptions(const std::string& endpoint, int nodes, int threads,
                                    double evaluation_ms) {
  EmulatorOptions o;
  o.master_endpoint = endpoint;
  o.nodes = nodes;
  o.threads = threads;
  o.prefetch = 3;
  o.evaluation_ms = evaluation_ms;
  o.result_linger_ms = 5;
  o.heartbeat_interval_ms = 100;
  return o;
}

struct Row {
  std::uint64_t id, candidate, seed;
  std::string instance, controller;
  double cost, score;
  bool operator==(const Row&) const = default;
};

struct Run {
  std::vector<Row> rows;
  std::vector<double> wall_seconds;
  proto::JobStatus status;
};

// `spec` on a master with the design engines and the workers `start` connects to it.
template <typename StartWorkers>
Run RunJob(const std::string& name, const proto::JobSpec& spec, StartWorkers start) {
  const std::string dir = test::TempDir(name);
  Run run;
  std::uint64_t job = 0;
  {
    MasterOptions options = test::FastMasterOptions(dir);
    options.engines = DefaultEngineFactory();
    test::MasterThread master(options);
    auto workers = start(master.endpoint());
    Client client(master.endpoint(), 2000);
    job = test::Submit(client, spec);
    run.status = test::WaitForJob(client, job, 60s);
  }
  auto store = JobStore::Open(dir + "/jobs.db");
  EXPECT_TRUE(store.ok()) << store.status();
  if (!store.ok()) return run;
  auto records = (*store)->LoadEvaluations(job);
  EXPECT_TRUE(records.ok()) << records.status();
  if (!records.ok()) return run;
  for (const EvaluationRecord& r : *records) {
    run.rows.push_back(
        {r.evaluation_id, r.candidate, r.seed, r.instance, r.controller, r.cost, r.score});
    run.wall_seconds.push_back(r.wall_seconds);
  }
  return run;
}

void ExpectTheZeroCostWorkersResult(const proto::JobSpec& spec) {
  const test::ReferenceRun reference = test::RunInProcess(DefaultEngineFactory(), spec, 3);
  const Run zero_cost = RunJob("emulator-zero", spec, [](const std::string& endpoint) {
    worker::WorkerOptions o = test::FastWorkerOptions(endpoint, 2);
    o.evaluate = nullptr;
    o.zero_cost = true;
    return std::make_unique<test::WorkerThread>(o);
  });
  const Run emulated = RunJob("emulator", spec, [](const std::string& endpoint) {
    return std::make_unique<EmulatorThread>(FastEmulatorOptions(endpoint, 3, 4, 2));
  });
  ASSERT_EQ(zero_cost.status.state(), proto::JOB_DONE);
  ASSERT_EQ(emulated.status.state(), proto::JOB_DONE);
  EXPECT_EQ(emulated.status.results(), static_cast<std::int64_t>(reference.evaluations.size()));
  EXPECT_EQ(emulated.rows.size(), reference.evaluations.size());
  EXPECT_GT(emulated.rows.size(), 1000u);
  EXPECT_TRUE(emulated.rows == zero_cost.rows) << "the journals differ";
  for (std::size_t i = 0; i < emulated.rows.size() && i < reference.evaluations.size(); ++i) {
    EXPECT_EQ(emulated.rows[i].id, reference.evaluations[i].id);
    EXPECT_EQ(emulated.rows[i].cost, reference.evaluations[i].cost) << "evaluation " << i;
  }
  EXPECT_EQ(emulated.status.best().controller(), reference.best.controller);
  EXPECT_EQ(emulated.status.best().estimated_cost(), reference.best.estimated_cost);
  EXPECT_EQ(emulated.status.best().controller(), zero_cost.status.best().controller());
  // Each result says how long its emulated evaluation took.
  for (double wall : emulated.wall_seconds) ASSERT_DOUBLE_EQ(wall, 0.002);
}

TEST(EmulatorTest, APistacchioJobsResultIsTheZeroCostWorkersResult) {
  proto::JobSpec spec = test::SyntheticJob(2000, 11);
  spec.set_method(proto::METHOD_PISTACCHIO);
  ExpectTheZeroCostWorkersResult(spec);
}

TEST(EmulatorTest, AnEvoCmyJobsResultIsTheZeroCostWorkersResult) {
  proto::JobSpec spec = test::SyntheticJob(1200, 12);
  spec.mutable_engine()->mutable_evolution()->set_population(40);
  spec.mutable_engine()->mutable_evolution()->set_elites(8);
  spec.mutable_engine()->mutable_evolution()->set_seeds_per_generation(5);
  ExpectTheZeroCostWorkersResult(spec);
}

TEST(EmulatorTest, EmulatedCoresTakeTheirEvaluationTimeAndAWindowIsMeasured) {
  const std::string dir = test::TempDir("emulator-window");
  test::MasterThread master(test::FastMasterOptions(dir));  // the synthetic engine
  const double ms = 20;
  EmulatorThread emulated(FastEmulatorOptions(master.endpoint(), 2, 4, ms));
  Client client(master.endpoint(), 2000);
  const std::uint64_t job = test::Submit(client, test::SyntheticJob(100000, 5));
  ASSERT_NE(job, 0u);
  std::this_thread::sleep_for(300ms);
  emulated.emulator().StartWindow();
  std::this_thread::sleep_for(1s);
  emulated.emulator().EndWindow();
  for (int i = 0; i < 100 && emulated.emulator().last_stats().window_seconds == 0; ++i) {
    std::this_thread::sleep_for(10ms);
  }
  const worker::testing::EmulatorStats s = emulated.emulator().last_stats();
  ASSERT_GT(s.window_seconds, 0.9);
  EXPECT_EQ(s.cores, 8);
  const double ideal = static_cast<double>(s.cores) * s.window_seconds * 1000 / ms;
  // No core runs faster than its evaluation time; a loaded test machine may slow the master.
  EXPECT_LE(static_cast<double>(s.evaluations), ideal + static_cast<double>(s.cores));
  EXPECT_GE(static_cast<double>(s.evaluations), 0.5 * ideal);
  EXPECT_LE(s.busy_core_seconds, static_cast<double>(s.cores) * s.window_seconds * 1.001);
  // Evaluations that straddle the window's start count whole, those at its end not at all.
  EXPECT_NEAR(s.busy_core_seconds, static_cast<double>(s.evaluations) * ms / 1000,
              2 * static_cast<double>(s.cores) * ms / 1000 + 1e-9);
  EXPECT_GT(s.gaps, 0);
  EXPECT_GT(s.gap_p99_ms, 0);
  EXPECT_GE(s.gap_p99_ms, s.gap_median_ms);
  EXPECT_GT(s.messages_out, 0);
  EXPECT_TRUE(emulated.Stop().ok());
}

TEST(EmulatorTest, RefusesBadOptions) {
  auto run = [](EmulatorOptions o) {
    std::atomic<bool> stop{true};
    return Emulator(std::move(o)).Run(stop);
  };
  EmulatorOptions o = FastEmulatorOptions("tcp://127.0.0.1:1", 1, 1, 1);
  EXPECT_TRUE(absl::IsInvalidArgument(run([&] {
    auto b = o;
    b.nodes = 0;
    return b;
  }())));
  EXPECT_TRUE(absl::IsInvalidArgument(run([&] {
    auto b = o;
    b.evaluation_ms = std::numeric_limits<double>::quiet_NaN();
    return b;
  }())));
  EXPECT_TRUE(absl::IsInvalidArgument(run([&] {
    auto b = o;
    b.evaluation_ms = -1;
    return b;
  }())));
  EXPECT_TRUE(absl::IsInvalidArgument(run([&] {
    auto b = o;
    b.threads = 100000;
    return b;
  }())));
  EXPECT_TRUE(absl::IsInvalidArgument(run([&] {
    auto b = o;
    b.master_endpoint = "not an address";
    return b;
  }())));
}

}  // namespace
}  // namespace shepherd::service
