// Helpers of the service tests: temporary state directories, a master and workers on threads
// of the test process, and the reference in-process run of a job.
#pragma once

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "gtest/gtest.h"
#include "shepherd/client/client.h"
#include "shepherd/common/rng.h"
#include "shepherd/engine/engine.h"
#include "shepherd/engine/job_config.h"
#include "shepherd/service/master.h"
#include "shepherd/service/testing/synthetic_engine.h"
#include "shepherd/worker/synthetic.h"
#include "shepherd/worker/worker.h"
#include "testing/temp_dir.h"

namespace shepherd::service {

// The service tests talk to the master through the client library, as the CLI does.
using Client = ::shepherd::client::Client;

}  // namespace shepherd::service

namespace shepherd::service::test {

// A fresh state directory <tmp>/shepherd-<name>-<pid>-<clock> (testing/temp_dir.h).
inline std::string TempDir(const std::string& name) { return test_support::UniqueTempDir(name); }

// A master on its own thread; stopped (state saved) by the destructor.
class MasterThread {
 public:
  explicit MasterThread(MasterOptions options) {
    auto m = Master::Create(std::move(options));
    EXPECT_TRUE(m.ok()) << m.status();
    if (!m.ok()) return;
    master_ = std::move(*m);
    thread_ = std::thread([this] { status_ = master_->Run(stop_); });
  }
  ~MasterThread() { Stop(); }
  void Stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  std::string endpoint() const { return master_->listen_endpoint(); }
  std::string status_endpoint() const { return master_->status_endpoint(); }
  absl::Status status() const { return status_; }

 private:
  std::unique_ptr<Master> master_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  absl::Status status_;
};

// A worker on its own thread; stopped by the destructor.
class WorkerThread {
 public:
  explicit WorkerThread(worker::WorkerOptions options) : worker_(std::move(options)) {
    thread_ = std::thread([this] {
      status_ = worker_.Run(stop_);
      exited_ = true;
    });
  }
  ~WorkerThread() { Stop(); }
  void Stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  std::int64_t evaluations_run() const { return worker_.evaluations_run(); }
  // Waits up to `timeout` for the worker to stop by itself; then its Run status, else nullopt.
  std::optional<absl::Status> WaitForExit(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (!exited_ && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (!exited_) return std::nullopt;
    Stop();
    return status_;
  }

 private:
  worker::Worker worker_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> exited_{false};
  std::thread thread_;
  absl::Status status_;
};

inline MasterOptions FastMasterOptions(const std::string& state_dir) {
  MasterOptions o;
  o.listen_endpoint = "tcp://127.0.0.1:*";
  o.status_endpoint = "tcp://127.0.0.1:*";
  o.state_dir = state_dir;
  o.heartbeat_interval_ms = 100;
  o.liveness = 3;
  o.checkpoint_interval_ms = 50;
  o.progress_interval_ms = 50;
  o.engines = SyntheticEngineFactory();
  return o;
}

inline worker::WorkerOptions FastWorkerOptions(const std::string& endpoint, int threads,
                                               std::uint64_t shuffle_seed = 0) {
  worker::WorkerOptions o;
  o.master_endpoint = endpoint;
  o.threads = threads;
  o.prefetch = 3;
  o.heartbeat_interval_ms = 100;
  o.initial_backoff_ms = 20;
  o.max_backoff_ms = 200;
  // The synthetic cost, with a random delay so that results arrive in a scrambled order.
  auto rng = std::make_shared<std::atomic<std::uint64_t>>(shuffle_seed * 7919 + 1);
  o.evaluate = [rng](const proto::Evaluation& e, const proto::SimulationSettings&)
      -> absl::StatusOr<eval::EvaluationOutcome> {
    std::uint64_t r = rng->fetch_add(0x9E3779B97F4A7C15ull) * 0xBF58476D1CE4E5B9ull;
    std::this_thread::sleep_for(std::chrono::microseconds((r >> 40) % 3000));
    return worker::SyntheticEvaluate(e.controller(), e.instance(), e.seed());
  };
  return o;
}

inline proto::JobSpec SyntheticJob(std::int64_t budget, std::uint64_t seed) {
  proto::JobSpec spec;
  spec.set_name("synthetic");
  spec.set_method(proto::METHOD_EVOCMY);
  spec.set_scenario("herding-c2");
  spec.set_budget(budget);
  spec.set_seed(seed);
  return spec;
}

struct ReferenceEvaluation {
  std::uint64_t id, candidate, seed;
  double cost;
  bool operator==(const ReferenceEvaluation&) const = default;
};

struct ReferenceRun {
  std::vector<ReferenceEvaluation> evaluations;  // by id
  engine::Design best;
};

// The job run in-process: the same engine and evaluator, results fed in a shuffled order.
inline ReferenceRun RunInProcess(const EngineFactory& engines, const proto::JobSpec& spec,
                                 std::uint64_t shuffle_seed) {
  ReferenceRun run;
  auto engine = engines.create(engine::EngineConfigForJob(spec));
  EXPECT_TRUE(engine.ok()) << engine.status();
  Rng shuffle(shuffle_seed);  // order of arrival only, never a result's input
  while (!(*engine)->Done()) {
    std::vector<engine::EvaluationTask> tasks = (*engine)->TakeReadyTasks();
    if (tasks.empty()) break;
    for (std::size_t i = tasks.size(); i > 1; --i) {
      std::swap(tasks[i - 1], tasks[shuffle.UniformInt(0, static_cast<std::int64_t>(i) - 1)]);
    }
    for (const engine::EvaluationTask& t : tasks) {
      auto out = worker::SyntheticEvaluate(t.controller, t.instance, t.seed);
      run.evaluations.push_back({t.id, t.candidate, t.seed, out.cost});
      EXPECT_TRUE((*engine)->AddResult({t.id, out.cost, out.score}).ok());
    }
  }
  std::sort(run.evaluations.begin(), run.evaluations.end(),
            [](const auto& a, const auto& b) { return a.id < b.id; });
  run.best = *(*engine)->BestDesign();
  return run;
}

// Polls the job's status until it is finished or `timeout` passes.
inline proto::JobStatus WaitForJob(Client& client, std::uint64_t job_id,
                                   std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  proto::JobStatus last;
  while (std::chrono::steady_clock::now() < deadline) {
    proto::Envelope req;
    req.mutable_get_job_status()->set_job_id(job_id);
    auto reply = client.Call(req);
    if (reply.ok()) {
      last = reply->job_status();
      if (last.state() == proto::JOB_DONE || last.state() == proto::JOB_FAILED ||
          last.state() == proto::JOB_CANCELLED) {
        return last;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ADD_FAILURE() << "job " << job_id << " did not finish in time; last state "
                << proto::JobState_Name(last.state()) << ", results " << last.results();
  return last;
}

inline std::uint64_t Submit(Client& client, const proto::JobSpec& spec) {
  proto::Envelope req;
  *req.mutable_submit_job()->mutable_spec() = spec;
  auto reply = client.Call(req);
  EXPECT_TRUE(reply.ok()) << reply.status();
  return reply.ok() ? reply->submit_job_reply().job_id() : 0;
}

}  // namespace shepherd::service::test
