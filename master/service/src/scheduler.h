// The master's scheduler: which queued evaluation goes to which worker, in which batch. Pure:
// no sockets and no clock; the batches leave through a BatchSink, so that tests can run every
// decision without a network and without waiting.
//
// The rule (Dispatch): one evaluation at a time, to the worker with credit that holds the
// fewest evaluations per thread (ties: the first in a worker order that rotates by one every
// round), from the running job with the fewest in flight (ties: the lowest job id). Small race
// steps are so spread over every thread instead of filling the first worker's prefetch, and
// jobs share the workers fairly. The job's next evaluations with the same controller (a
// candidate's seeds) then go to the same worker while it stays at most one evaluation a thread
// ahead of the least loaded other worker (workers that restore a left-out controller only): the
// controller, kilobytes for an EvoCMY genome, is sent once for the run instead of once an
// evaluation. A batch is sent when it reaches max_batch evaluations, the rest when no worker
// has credit or no job has work left.
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "absl/container/node_hash_map.h"
#include "shepherd/engine/engine.h"
#include "shepherd/protocol.pb.h"
#include "src/worker_registry.h"

namespace shepherd::service {

// An evaluation handed out by an engine and not yet journaled.
struct Outstanding {
  engine::EvaluationTask task;
  std::string worker;  // routing identity of the worker running it; empty while queued
};

// One job's evaluations between its engine and the workers.
struct JobQueue {
  std::uint64_t job_id = 0;
  proto::SimulationSettings simulation;  // sent with every batch
  std::string scenario_text;             // the job's scenario file, sent with every batch (or empty)
  absl::node_hash_map<std::uint64_t, Outstanding> outstanding;  // nodes: pointers stay valid
  std::deque<std::uint64_t> queue;  // ids waiting for a worker (may hold stale ids)
  std::int64_t in_flight = 0;       // outstanding evaluations a worker holds
  std::int64_t dispatched = 0;      // evaluations sent to workers, ever

  // Queues a task the engine handed out, at the back.
  void Add(engine::EvaluationTask task);
  // The first queued evaluation still waiting for a worker (stale ids at the front dropped),
  // or nullptr.
  Outstanding* NextQueued();
  // Puts evaluation `id` back at the front of the queue if `worker` holds it (it left).
  bool Unassign(std::uint64_t id, const std::string& worker);
};

class BatchSink {
 public:
  virtual ~BatchSink() = default;
  // Sends `batch` (an Envelope holding an EvaluationBatch) to `worker`. False when it cannot
  // be queued (the worker does not read, or is gone): the scheduler takes the batch back.
  virtual bool SendBatch(Worker& worker, proto::Envelope& batch) = 0;
};

class Scheduler {
 public:
  explicit Scheduler(int max_batch) : max_batch_(max_batch) {}

  // Hands out the queued evaluations of `jobs` (running jobs, in id order) to `workers`
  // (every worker, in identity order) as far as their credit goes, updating the queues,
  // in-flight counts and credit. A worker whose send fails gets nothing more this round; its
  // batch goes back to the front of its job's queue, in order.
  void Dispatch(const std::vector<JobQueue*>& jobs, const std::vector<Worker*>& workers,
                BatchSink& sink);

 private:
  int max_batch_;
  std::uint64_t next_batch_id_ = 1;
  std::size_t cursor_ = 0;  // rotates the worker order, so ties do not favour one worker
};

}  // namespace shepherd::service
