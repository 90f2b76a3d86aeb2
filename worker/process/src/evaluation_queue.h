// The worker's evaluations between its socket loop and its evaluation threads: what is queued,
// the stop flag of each job's evaluations, the finished results waiting to be sent, and the
// slots that stopped or dropped evaluations left free. Sessions: each hello to the master
// starts one; what was queued for an earlier session is the master's to dispatch again.
// Thread-safe (one mutex): the socket loop adds, cancels and collects; evaluation threads take
// and finish.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "shepherd/protocol.pb.h"
#include "shepherd/worker/worker.h"

namespace shepherd::worker {

using StopFlag = std::shared_ptr<std::atomic<bool>>;

class EvaluationQueue {
 public:
  struct Item {
    std::uint64_t session = 0;
    std::uint64_t job_id = 0;
    proto::Evaluation evaluation;
    std::shared_ptr<const BatchSettings> simulation;
    StopFlag stop;  // the job's: set when it is cancelled or the worker stops
  };
  struct Done {
    std::uint64_t session = 0;
    proto::EvaluationResult result;
  };

  // `threads`: evaluation threads; fewer queued items than that is "running low". `capacity`:
  // the worker's slots (result_hold.h).
  EvaluationQueue(int threads, int capacity) : threads_(threads), capacity_(capacity) {}

  // Starts a new session: drops the queued evaluations and forgets the freed slots.
  void NewSession();
  std::uint64_t session() const { return session_.load(); }
  // Queues a batch's evaluations of `job_id` for the current session.
  void Add(std::uint64_t job_id, const google::protobuf::RepeatedPtrField<proto::Evaluation>& evaluations,
           std::shared_ptr<const BatchSettings> simulation);
  // The master's CancelEvaluations: the job's running evaluations stop at their next control
  // step, its queued ones are dropped. Returns how many of this session were dropped (they
  // count as freed slots).
  int Cancel(std::uint64_t job_id);
  // The slots freed since the last call (to ask the master for again).
  int TakeFreedSlots();
  // Every running evaluation stops and Take() returns nullopt from now on (the worker stops).
  void StopAll();

  // Blocks until an item is queued (returned) or StopAll() (nullopt). `flush_now`: results are
  // held and taking this item leaves fewer queued than threads, so they should go now (the
  // master's refill then arrives while this evaluation runs).
  std::optional<Item> Take(bool* flush_now);
  // Records how a taken item ended: its result, or nullopt when it was stopped (its slot is
  // freed if it belongs to this session). True when the socket loop should be woken.
  bool Finish(const Item& item, std::optional<proto::EvaluationResult> result, std::int64_t now_ms);
  // The held results, if they must go at `now_ms`: `force`, `linger_ms` since the oldest
  // finished, running low, or `capacity` of them held. Otherwise none, and `*wait_ms` is the
  // time until they must go (-1 when none are held or they are returned).
  std::vector<Done> TakeDone(bool force, std::int64_t now_ms, int linger_ms, int capacity, int* wait_ms);

 private:
  bool RunningLowLocked() const { return queue_.size() < static_cast<std::size_t>(threads_); }

  const int threads_;
  const int capacity_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::deque<Item> queue_;
  std::vector<Done> done_;
  std::int64_t first_done_ms_ = 0;  // when the oldest held result finished
  std::map<std::uint64_t, StopFlag> stops_;  // by job: the flag its queued items carry
  int freed_slots_ = 0;  // of this session, by stopped or dropped evaluations
  bool stopping_ = false;
  std::atomic<std::uint64_t> session_{0};
};

}  // namespace shepherd::worker
