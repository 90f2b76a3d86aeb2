// The worker process's loop: connects to the master, says hello, asks for as many evaluations
// as it has room for, runs them on K threads and returns the results in batches. It keeps no
// state between evaluations: a worker may be killed at any time, the master re-dispatches.
//
// Failure handling (zguide's Paranoid Pirate): heartbeats both ways; when the master is silent
// for `liveness` intervals the worker drops the connection and reconnects with exponential
// backoff; results not yet acknowledged by the master are sent again after reconnecting.
// Threading: Run() owns the calling thread plus K evaluation threads; stop it with the flag.
// Cancel: on the master's CancelEvaluations the job's running simulations stop between control
// steps and its queued ones are dropped, without results (their slots are asked for again).
// Stopping the worker stops its running simulations the same way.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>

#include "absl/status/statusor.h"
#include "shepherd/eval/evaluate.h"
#include "shepherd/job.pb.h"
#include "shepherd/protocol.pb.h"
#include "shepherd/curve/curve.h"

namespace shepherd::worker {

// What a batch says of its job's evaluations besides each one's own fields: the simulation
// settings and the job's scenario file text (empty: each evaluation's `instance` names one of
// the paper's nine). It reads as the settings, and is made from settings alone, so evaluators
// that need nothing else take a proto::SimulationSettings.
struct BatchSettings {
  BatchSettings() = default;
  BatchSettings(const proto::SimulationSettings& s) : simulation(s) {}  // NOLINT: implicit
  BatchSettings(const proto::SimulationSettings& s, std::string text)
      : simulation(s), scenario_text(std::move(text)) {}
  operator const proto::SimulationSettings&() const { return simulation; }  // NOLINT: implicit
  proto::SimulationSettings simulation;
  std::string scenario_text;
};

// Runs one evaluation: eval::Evaluate's outcome (wall_seconds 0: the worker measures the call).
// Called from the evaluation threads concurrently: must be thread-safe.
using EvaluateFn = std::function<absl::StatusOr<eval::EvaluationOutcome>(
    const proto::Evaluation&, const BatchSettings&)>;

// The simulator: eval::Evaluate in the world of the batch's scenario (its text, else the
// evaluation's `instance`; eval::ScenarioCache: each built once per process) with the
// evaluation's controller and seed. `stop` (may be null): when it turns true the episode ends
// between control steps, Cancelled.
absl::StatusOr<eval::EvaluationOutcome> Simulate(const proto::Evaluation& e,
                                                 const BatchSettings& s,
                                                 const std::atomic<bool>* stop);
// Simulate without a stop flag.
EvaluateFn SimulatorEvaluator();
// The synthetic evaluator (synthetic.h): instant, a pure function of the request.
EvaluateFn ZeroCostEvaluator();

// The result message of evaluation `evaluation_id` (its `seed` echoed) of `job_id`: its cost
// and score, or its error; its wall time is the outcome's when set, else
// `measured_wall_seconds`. The one form of a result, for the worker's loop and its emulator
// (worker/process/testing).
proto::EvaluationResult ResultOf(std::uint64_t job_id, std::uint64_t evaluation_id,
                                 std::uint64_t seed,
                                 const absl::StatusOr<eval::EvaluationOutcome>& out,
                                 double measured_wall_seconds);

inline constexpr int kMaxThreads = 1024;   // evaluation threads of one worker
inline constexpr int kMaxPrefetch = 4096;  // evaluations held per thread

struct WorkerOptions {
  std::string master_endpoint = "tcp://127.0.0.1:5555";
  std::string worker_id;      // empty: hostname:pid:random
  int threads = 1;
  int prefetch = 8;           // evaluations held per thread (hides the round trip)
  // Finished results are held and sent together while the worker still has enough queued work
  // to keep every thread busy, for at most this long (less when its threads finish about 32
  // results sooner) and while they hold less than half of its slots (result_hold.h); they go
  // at once when a thread would otherwise run dry. Fewer, larger messages: the master's cost
  // per evaluation drops.
  int result_linger_ms = 100;
  bool zero_cost = false;     // evaluate inline with ZeroCostEvaluator, no threads
  int heartbeat_interval_ms = 1000;  // until the master's Welcome says otherwise
  int liveness = 3;
  int initial_backoff_ms = 100;
  int max_backoff_ms = 4000;
  EvaluateFn evaluate;        // empty: Simulate, stoppable (or ZeroCostEvaluator())
  // Sent in Hello (sim::NumericPlatform() in shepherd-worker); a master with workers of
  // another platform refuses this one and Run returns FailedPrecondition. Empty: unchecked.
  std::string numeric_platform;
  shepherd::CurveClientKeys curve;  // enabled: the connection is a CURVE client of the master
};

class Worker {
 public:
  explicit Worker(WorkerOptions options);
  ~Worker();
  // Serves until `stop` is true (checked at least every 50 ms), then says goodbye.
  // Error (one line): the options are invalid, the master's address or the CURVE keys are
  // unusable, or the threads cannot be started (a resource limit).
  absl::Status Run(const std::atomic<bool>& stop);

  // Counters, readable from any thread.
  std::int64_t evaluations_run() const { return evaluations_run_.load(); }
  std::int64_t connections() const { return connections_.load(); }

 private:
  class Impl;
  WorkerOptions options_;
  std::atomic<std::int64_t> evaluations_run_{0};
  std::atomic<std::int64_t> connections_{0};
};

}  // namespace shepherd::worker
