// The master's workers: who is connected, how much work each asked for (credit), what each
// holds, and when each was last heard from or sent to (liveness and heartbeats). Pure
// bookkeeping: no sockets, no clock of its own (every time is passed in, in the monotonic
// milliseconds of the master's Clock).
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "absl/container/btree_set.h"
#include "shepherd/protocol.pb.h"

namespace shepherd::service {

// A worker can hold at most this much credit (slots asked for and not yet used).
inline constexpr std::int64_t kMaxCredit = 1 << 20;

struct Worker {
  std::string identity;  // its ROUTER routing identity
  proto::WorkerInfo info;
  std::int64_t credit = 0;
  std::int64_t last_seen_ms = 0;  // last message received from it
  std::int64_t last_sent_ms = 0;  // last message sent to it
  // (job, evaluation), ordered (given back in order when the worker leaves); a B-tree: one
  // insert and one erase per evaluation without a node allocation each.
  absl::btree_set<std::pair<std::uint64_t, std::uint64_t>> in_flight;
  proto::ResultAck pending_ack;  // journaled results not yet acknowledged to the worker
  bool repeated_controllers = false;  // its Hello: it takes Evaluation.same_controller
};

class WorkerRegistry {
 public:
  // A worker silent for more than heartbeat_interval_ms x liveness is dead; one not sent
  // anything for heartbeat_interval_ms is due a heartbeat.
  WorkerRegistry(std::int64_t heartbeat_interval_ms, std::int64_t liveness);

  // The worker on `identity`, or nullptr.
  Worker* Find(const std::string& identity);
  // The workers a Hello from `identity` with `worker_id` replaces: the same connection or
  // the same worker on a new one (it reconnected). In identity order.
  std::vector<std::string> Replaced(const std::string& identity,
                                    const std::string& worker_id) const;
  // Registers a worker (replacing none: remove Replaced() first). Its credit is the hello's
  // slots (capped at kMaxCredit); it counts as seen at `now`.
  Worker& Add(const std::string& identity, const proto::Hello& hello, std::int64_t now,
              std::int64_t now_unix_ms);
  // Forgets the worker; what it held is the caller's to give back first.
  void Erase(const std::string& identity);

  // Adds `slots` (negative takes away) to the worker's credit, within [0, kMaxCredit].
  static void AddCredit(Worker& w, std::int64_t slots);
  // The worker holds nothing more of `job_id` (the job failed or was cancelled). Returns the
  // identities of the workers that held some of its evaluations, in identity order.
  std::vector<std::string> ForgetJob(std::uint64_t job_id);

  // The workers silent for longer than the deadline at `now`, in identity order.
  std::vector<std::string> Silent(std::int64_t now) const;
  // The workers sent nothing for a heartbeat interval at `now`, in identity order.
  std::vector<Worker*> HeartbeatDue(std::int64_t now);
  // The earliest time after which Silent() or HeartbeatDue() may change, or `due` if earlier.
  std::int64_t NextDue(std::int64_t due) const;
  std::int64_t deadline_ms() const { return heartbeat_interval_ms_ * liveness_; }

  // The worker as `shepherd workers` and status events show it.
  static proto::WorkerInfo InfoOf(const Worker& w, std::int64_t now);

  // Every worker, in identity order.
  std::vector<Worker*> All();
  std::size_t size() const { return workers_.size(); }
  bool empty() const { return workers_.empty(); }

 private:
  std::int64_t heartbeat_interval_ms_;
  std::int64_t liveness_;
  std::map<std::string, Worker> workers_;  // by routing identity
};

}  // namespace shepherd::service
